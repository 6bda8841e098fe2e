// Scene 4: the seed author's three ropes, side by side on the same swing past the same tiles:
// the single spring from A to B (his first rope), the segmented chain (his second: "visually
// it's nice ... this one's functionality is crap") and the stiff wrapping rope he went back to.
#include <cmath>

#include "scenes_internal.hpp"
#include "umirope/rope.hpp"
#include "umirope/tilemap.hpp"
#include "umirope/world.hpp"
#include "umirope_render/scene.hpp"
#include "umirope_tools/chain.hpp"
#include "umirope_tools/spring.hpp"

namespace umirope::render::detail {

namespace {

// One panel: 10 × 24 tiles of 8 px. A ceiling with the hook, and a block that the swing
// passes: the stiff rope wraps on its top-right corner, the chain drapes over it, the spring
// passes through it.
// One panel: 10 × 24 tiles of 8 px. A ceiling with the hook and a one-tile peg to its lower
// left: the swing passes under the peg, the stiff rope wraps round its corner and winds on,
// the chain drapes over it, the spring passes through it.
constexpr const char* kPanel = "##########\n"
                               "..........\n"
                               "..........\n"
                               "..........\n"
                               "..#.......\n"
                               "..........\n"
                               "..........\n"
                               "..........\n"
                               "..........\n"
                               "..........\n"
                               "..........\n"
                               "..........\n"
                               "..........\n"
                               "..........\n"
                               "..........\n"
                               "..........\n"
                               "..........\n"
                               "..........\n"
                               "..........\n"
                               "..........\n"
                               "..........\n"
                               "..........\n"
                               "..........\n"
                               "##########\n";

constexpr Vec2<float> kHook{40.0f, 8.0f};    // px, under the ceiling
constexpr Vec2<float> kStartB{76.0f, 45.5f}; // px, out to the right: 52 px from the hook
constexpr float kFriction = 0.998f;          // velocity kept per frame (all three)
constexpr Vec2<float> kGravity{0.0f, kUmiharaGravity};
constexpr int kPanelWidth = 85; // px on screen
constexpr int kPanelTop = 20;   // px

float dist(Vec2<float> a, Vec2<float> b) {
    const Vec2<float> d = b - a;
    return std::sqrt(d.x * d.x + d.y * d.y);
}

class ThreeRopesScene final : public Scene {
public:
    ThreeRopesScene() : map_(TileMap::fromAscii(kPanel, 8, "panel").value()) { reset(); }
    int number() const override { return 4; }
    std::string_view title() const override { return "the author's three ropes"; }
    std::string_view keyHelp() const override {
        return "R or SPACE  swing again\n"
               "left: spring A-B, no wrap\n"
               "middle: segmented chain\n"
               "right: stiff wrapping rope";
    }

    void reset() override {
        const float length = dist(kHook, kStartB);
        SpringDef sd;
        sd.endA = kHook;
        sd.endB = kStartB;
        sd.restLength = length;
        sd.friction = kFriction;
        spring_.emplace(Spring::create(sd, &map_).value());
        ChainDef cd;
        cd.endA = kHook;
        cd.endB = kStartB;
        cd.length = length;
        cd.segments = 14;
        cd.iterations = 8;
        cd.friction = kFriction;
        chain_.emplace(Chain::create(cd, &map_).value());
        RopeDef<float> rd;
        rd.endA = kHook;
        rd.endB = kStartB;
        rd.length = length;
        rd.kindA = EndKind::Hooked;
        rd.friction = kFriction;
        world_.emplace(World::create(WorldDef<float>{kGravity}, map_).value());
        rope_ = world_->createRope(rd).value();
        frame_ = 0;
    }

    void handle(const SceneEvent& e) override {
        if (e.type == SceneEvent::Type::Key && (e.key == "r" || e.key == "space")) reset();
    }

    void step() override {
        spring_->step(kGravity, &map_);
        chain_->step(kGravity, &map_);
        world_->step();
        ++frame_;
    }

    void draw(Canvas& canvas) const override {
        canvas.clear(theme::kBackground);
        drawTitle(canvas, *this);
        const char* names[3] = {"spring", "chain", "stiff rope"};
        const auto traces = ropeTraces();
        // Numbers under each panel: length now against the length it should have.
        const float lengths[3] = {spring_->currentLength(), chain_->currentLength(), rope().trueLength()};
        const float sets[3] = {spring_->restLength(), chain_->restLength(), rope().length()};
        for (int i = 0; i < 3; ++i) {
            const View v = view(i);
            const int x = static_cast<int>(v.offset.x);
            const int w = map_.width() * map_.tileSize(), h = map_.height() * map_.tileSize();
            canvas.text(x, 11, names[i], theme::kText);
            // Each rope stays in its panel even where its swing would leave it.
            canvas.setClip(x, kPanelTop, w, h);
            canvas.fillRect(x, kPanelTop, w, h, theme::kPanel);
            drawTileMap(canvas, map_, v, theme::kTile, frame_);
            RopeStyle style;
            if (i == 1) style.bendRadius = 0.5f; // the chain: a small dot per particle
            drawRopePolyline(canvas, traces[static_cast<std::size_t>(i)].points, true, false, v, style);
            canvas.resetClip();
            const float stretch = lengths[i] / sets[i] - 1.0f;
            std::string line = format("%+5.1f%%", static_cast<double>(stretch * 100.0f));
            if (i == 2) line += format(" %zu bends", rope().bends().size());
            canvas.text(x, kPanelTop + h + 2, line, std::fabs(stretch) > 0.03f ? theme::kWarn : theme::kDimText);
        }
    }

    std::vector<RopeTrace> ropeTraces() const override {
        std::vector<RopeTrace> out(3);
        out[0].name = "spring";
        out[0].points = {spring_->endA().position, spring_->endB().position};
        out[1].name = "chain";
        chain_->points(out[1].points);
        out[2].name = "stiff";
        rope().points(out[2].points);
        for (int i = 0; i < 3; ++i) out[static_cast<std::size_t>(i)].view = view(i);
        return out;
    }

private:
    static View view(int panel) {
        View v;
        v.offset = {static_cast<float>(panel * kPanelWidth + 3), static_cast<float>(kPanelTop)};
        return v;
    }

    TileMap map_;
    std::optional<Spring> spring_;
    std::optional<Chain> chain_;
    const Rope& rope() const { return world_->rope(rope_); }
    std::optional<World> world_; ///< the panel (a copy of map_) and the stiff rope
    RopeId rope_{};
};

} // namespace

std::unique_ptr<Scene> makeThreeRopesScene() { return std::make_unique<ThreeRopesScene>(); }

} // namespace umirope::render::detail
