// Scene 1: the seed's experiment. The ropes of `umirope compare`, one per metric (columns) and
// end lock (rows), fed the same data, drawn in a grid with their live numbers.
#include <algorithm>
#include <cmath>

#include "scenes_internal.hpp"
#include "umirope_tools/experiment.hpp"
#include "umirope_render/scene.hpp"

namespace umirope::render::detail {

namespace {

std::string metricLabel(Metric m) {
    switch (m) {
    case Metric::Magnitude: return "Magnitude";
    case Metric::Manhattan: return "Manhattan";
    case Metric::Octagonal: return "Octagonal";
    }
    return "?";
}

class CompareScene final : public Scene {
public:
    CompareScene() { rebuild(); }
    int number() const override { return 1; }
    std::string_view title() const override { return def_.stiffness < 1.0f ? "seed experiment: bouncy" : "seed experiment: rigid"; }
    std::string_view keyHelp() const override {
        return "R     reset\n"
               "B     rigid / bouncy (20%)\n"
               "M     add / drop Octagonal";
    }
    void reset() override { rebuild(); }
    void handle(const SceneEvent& e) override {
        if (e.type != SceneEvent::Type::Key) return;
        if (e.key == "r") rebuild();
        if (e.key == "b") {
            def_.stiffness = def_.stiffness < 1.0f ? 1.0f : 0.2f;
            rebuild();
        }
        if (e.key == "m") {
            def_.allMetrics = !def_.allMetrics;
            rebuild();
        }
    }
    void step() override {
        if (!experiment_) return;
        experiment_->step();
        ++frame_;
    }

    void draw(Canvas& canvas) const override {
        canvas.clear(theme::kBackground);
        drawTitle(canvas, *this);
        if (!experiment_) return;
        const auto& metrics = experiment_->metrics();
        const int cols = static_cast<int>(metrics.size());
        for (std::size_t i = 0; i < experiment_->variantCount(); ++i) {
            const Cell c = cell(i);
            canvas.fillRect(c.x, c.y, c.w, c.h, theme::kPanel);
            const View view = cellView(c);
            RopeStyle style;
            style.endRadius = 2.0f / view.scale;
            style.bendRadius = 1.0f / view.scale;
            // Pulleys: drawn first so the rope passes over them.
            for (const auto& b : def_.scene.bends) canvas.fillCircle(view.toCanvas(b), 2.0f, theme::kTile);
            drawRope(canvas, experiment_->rope(i), view, style);
            const VariantStats& s = experiment_->stats(i);
            const int tx = c.x + 2;
            int ty = c.y + c.h - 3 * Canvas::kLineHeight - 1;
            const std::string name = metricLabel(s.metric) + (cols > 2 ? "" : " ") +
                                     (cols > 2 ? (s.ends == CompareEnds::Free ? " F" : " L")
                                               : std::string(compareEndsName(s.ends)));
            canvas.text(tx, ty, name, theme::kText);
            ty += Canvas::kLineHeight;
            const float stretch = s.trueLength / s.setLength - 1.0f;
            canvas.text(tx, ty, format("L%.1f %+.1f%%", static_cast<double>(s.trueLength),
                                       static_cast<double>(stretch * 100.0f)),
                        std::fabs(stretch) > 0.02f ? theme::kWarn : theme::kDimText);
            ty += Canvas::kLineHeight;
            const std::string rest = s.restFrame ? format("rest@%llu", static_cast<unsigned long long>(*s.restFrame))
                                                 : format("E%.4f", static_cast<double>(s.kineticEnergy));
            canvas.text(tx, ty, rest, theme::kDimText);
        }
        canvas.text(2, kScreenHeight - 8, format("frame %llu", static_cast<unsigned long long>(frame_)),
                    theme::kDimText);
    }

    std::vector<RopeTrace> ropeTraces() const override {
        std::vector<RopeTrace> out;
        if (!experiment_) return out;
        std::vector<Vec2<float>> pts;
        for (std::size_t i = 0; i < experiment_->variantCount(); ++i) {
            const View view = cellView(cell(i));
            experiment_->rope(i).points(pts);
            RopeTrace t;
            const VariantStats& s = experiment_->stats(i);
            t.name = std::string(metricName(s.metric)) + " " + std::string(compareEndsName(s.ends));
            t.points = pts;
            t.view = view;
            out.push_back(std::move(t));
        }
        return out;
    }

private:
    struct Cell {
        int x, y, w, h;
    };

    Cell cell(std::size_t i) const {
        const int cols = static_cast<int>(experiment_->metrics().size());
        const int row = static_cast<int>(i) / cols, col = static_cast<int>(i) % cols;
        const int top = 10, bottom = 9;
        const int w = kScreenWidth / cols;
        const int h = (kScreenHeight - top - bottom) / 2;
        return {col * w + 1, top + row * h + 1, w - 2, h - 2};
    }

    // The scene box (CompareScene::size) fitted into the part of the cell above the text.
    View cellView(const Cell& c) const {
        const Vec2<float> size = def_.scene.size;
        const float availH = static_cast<float>(c.h - 3 * Canvas::kLineHeight - 2);
        const float scale = std::min(static_cast<float>(c.w - 2) / size.x, availH / size.y);
        View v;
        v.scale = scale;
        v.offset = {static_cast<float>(c.x) + (static_cast<float>(c.w) - size.x * scale) * 0.5f,
                    static_cast<float>(c.y) + 1.0f};
        return v;
    }

    void rebuild() {
        auto made = CompareExperiment::create(def_);
        // The default scene is valid; only a broken library could refuse it.
        if (made) experiment_.emplace(std::move(made).value());
        frame_ = 0;
    }

    CompareDef def_{};
    std::optional<CompareExperiment> experiment_;
};

} // namespace

std::unique_ptr<Scene> makeCompareScene() { return std::make_unique<CompareScene>(); }

} // namespace umirope::render::detail
