// Scene 3 where the game is not built: the render library does not link the gameplay library,
// so here the scene says so. Wherever umirope_game is built, umirope_render_game's
// useGameScene() replaces this with the playable game (the window, `umirope render 3`).
#include "scenes_internal.hpp"

namespace umirope::render::detail {

namespace {

class GameNoteScene final : public Scene {
public:
    int number() const override { return 3; }
    std::string_view title() const override { return "game scene"; }
    std::string_view keyHelp() const override { return "(no keys: this build has no game scene)"; }
    void reset() override { frame_ = 0; }
    void handle(const SceneEvent&) override {}
    void step() override { ++frame_; }
    void draw(Canvas& canvas) const override {
        canvas.clear(theme::kBackground);
        drawTitle(canvas, *this);
        const std::string_view msg = "this build has no game layer";
        canvas.text((kScreenWidth - Canvas::textWidth(msg)) / 2, kScreenHeight / 2 - 4, msg, theme::kText);
    }
    std::vector<RopeTrace> ropeTraces() const override { return {}; }
};

} // namespace

std::unique_ptr<Scene> makeGameScene() { return std::make_unique<GameNoteScene>(); }

} // namespace umirope::render::detail
