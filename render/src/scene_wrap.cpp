// Scene 2: the wrap playground. A cave; end A hangs from a hook in the ceiling, end B follows
// the mouse while the button is down (driven through the cave with World::driveEnd, so it stops
// at walls), and the rope wraps around corners and unwraps live. Released, B swings.
#include <cmath>

#include "scenes_internal.hpp"
#include "umirope/rope.hpp"
#include "umirope/tilemap.hpp"
#include "umirope/world.hpp"
#include "umirope_render/scene.hpp"

namespace umirope::render::detail {

namespace {

// 32 × 28 tiles of 8 px: the whole 256 × 224 screen (the top row sits under the title strip).
constexpr const char* kCave = "################################\n"
                              "################################\n"
                              "##.........####.........########\n"
                              "#...........##...........#######\n"
                              "#.............................##\n"
                              "#.....................#........#\n"
                              "#....###..............##.......#\n"
                              "#....###.......................#\n"
                              "#..............................#\n"
                              "#..........#.........###.......#\n"
                              "#..........##........###.......#\n"
                              "#..............................#\n"
                              "#...##.........................#\n"
                              "#...##..............#..........#\n"
                              "#..................###.........#\n"
                              "#.........#.........#.......####\n"
                              "#.........#....................#\n"
                              "#.........#....................#\n"
                              "#..............####............#\n"
                              "#..............####.....#......#\n"
                              "#.......................#......#\n"
                              "#...###................###.....#\n"
                              "#..............................#\n"
                              "#..............................#\n"
                              "##.........##........#........##\n"
                              "###......######.....###......###\n"
                              "################################\n"
                              "################################\n";

constexpr Vec2<float> kHook{100.0f, 32.0f}; // px, on the underside of a ceiling tile
constexpr float kStartLength = 64.0f;       // px
constexpr float kReelStep = 4.0f;           // px per key press
constexpr float kMinLength = 8.0f;          // px

class WrapScene final : public Scene {
public:
    WrapScene() : map_(TileMap::fromAscii(kCave, 8, "cave").value()) { reset(); }
    int number() const override { return 2; }
    std::string_view title() const override { return "wrap playground"; }
    std::string_view keyHelp() const override {
        return "drag  move end B (the rope pays out)\n"
               "UP/DOWN  reel in / out 4 px\n"
               "R     reset";
    }

    void reset() override {
        RopeDef<float> def;
        def.endA = kHook;
        def.endB = kHook + Vec2<float>{kStartLength, 0.0f};
        def.length = kStartLength;
        def.kindA = EndKind::Hooked;
        def.friction = 0.995f;
        world_.emplace(World::create(WorldDef<float>{}, map_).value()); // Umihara's gravity
        rope_ = world_->createRope(def).value();
        dragging_ = false;
        frame_ = 0;
    }

    void handle(const SceneEvent& e) override {
        switch (e.type) {
        case SceneEvent::Type::Key:
            if (e.key == "r") reset();
            if (e.key == "up") (void)world_->reel(rope_, kReelStep, kMinLength);
            if (e.key == "down") (void)world_->reel(rope_, -kReelStep, kMinLength);
            break;
        case SceneEvent::Type::MouseDown:
            dragging_ = true;
            mouse_ = e.at;
            (void)world_->setEndKind(rope_, RopeEnd::B, EndKind::Driven);
            break;
        case SceneEvent::Type::KeyUp:
            break;
        case SceneEvent::Type::MouseMove:
            mouse_ = e.at;
            break;
        case SceneEvent::Type::MouseUp:
            mouse_ = e.at;
            if (dragging_) {
                dragging_ = false;
                (void)world_->setEndKind(rope_, RopeEnd::B, EndKind::Free);
                // Let go with the hand's last motion, so a flick throws the end.
                (void)world_->setVelocity(rope_, RopeEnd::B, fling_);
            }
            break;
        }
    }

    void step() override {
        if (dragging_) {
            const Vec2<float> before = rope().endB().position;
            (void)world_->driveEnd(rope_, RopeEnd::B, mouse_);
            fling_ = rope().endB().position - before;
            // The rope pays out or takes in as the hand moves: it stays taut at its new length.
            (void)world_->setLength(rope_, std::max(rope().currentLength(), kMinLength));
        }
        world_->step();
        ++frame_;
    }

    void draw(Canvas& canvas) const override {
        canvas.clear(theme::kBackground);
        drawTileMap(canvas, map_, View{}, theme::kTile, frame_);
        drawRope(canvas, rope(), View{});
        if (dragging_) canvas.fillCircle(mouse_, 1.5f, theme::kDimText);
        drawTitle(canvas, *this);
        const std::string hud = format("bends %zu  length %.1f px (set %.1f)", rope().bends().size(),
                                       static_cast<double>(rope().trueLength()), static_cast<double>(rope().length()));
        drawLabel(canvas, 2, kScreenHeight - 11, hud, theme::kText, theme::kLabelBox);
        const std::string counts =
            format("wraps %llu unwraps %llu", static_cast<unsigned long long>(rope().stats().wraps),
                   static_cast<unsigned long long>(rope().stats().unwraps));
        canvas.text(kScreenWidth - Canvas::textWidth(counts) - 3, 11, counts, theme::kDimText);
    }

    std::vector<RopeTrace> ropeTraces() const override {
        RopeTrace t;
        t.name = "wrap";
        rope().points(t.points);
        return {t};
    }

private:
    TileMap map_;
    const Rope& rope() const { return world_->rope(rope_); }
    std::optional<World> world_; ///< the cave (a copy of map_) and the rope
    RopeId rope_{};
    bool dragging_ = false;
    Vec2<float> mouse_{};
    Vec2<float> fling_{};
};

} // namespace

std::unique_ptr<Scene> makeWrapScene() { return std::make_unique<WrapScene>(); }

} // namespace umirope::render::detail
