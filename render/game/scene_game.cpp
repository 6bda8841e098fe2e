// Scene 3, playable: the game (umirope_game) with the keys of game::kButtons. Plugged into the
// scene list with setSceneMaker by useGameScene(), since umirope_render does not link the game.
#include <algorithm>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "umirope_game/game.hpp"
#include "umirope_game/input.hpp"
#include "umirope_game/level.hpp"
#include "umirope_render/game_view.hpp"
#include "umirope_render/scene.hpp"
#include "umirope_render/scenes.hpp"

#ifndef UMIROPE_LEVELS_DIR
#define UMIROPE_LEVELS_DIR "levels"
#endif

namespace umirope::render {

namespace {

std::string gLevelPath; // set by useGameScene

// Breaks text into lines of at most width px of the built-in font, at spaces where it can.
std::string wrapText(const std::string& text, int width) {
    const std::size_t perLine = static_cast<std::size_t>(std::max(1, width / Canvas::kAdvance));
    std::string out, line;
    std::size_t i = 0;
    while (i < text.size()) {
        std::size_t end = text.find(' ', i);
        if (end == std::string::npos) end = text.size();
        std::string word = text.substr(i, end - i);
        i = end + 1;
        while (word.size() > perLine) { // a path longer than the screen: cut it
            if (!line.empty()) out += line + "\n", line.clear();
            out += word.substr(0, perLine) + "\n";
            word.erase(0, perLine);
        }
        if (!line.empty() && line.size() + 1 + word.size() > perLine) out += line + "\n", line.clear();
        line += (line.empty() ? "" : " ") + word;
    }
    return out + line;
}

class GameScene final : public Scene {
public:
    GameScene() : help_(gameKeyHelp()) { reset(); }
    int number() const override { return 3; }
    std::string_view title() const override { return "game"; }
    std::string_view keyHelp() const override { return help_; }

    void reset() override {
        held_ = {};
        frame_ = 0;
        error_.clear();
        game_.reset();
        auto level = game::loadLevel(gLevelPath);
        if (!level) {
            error_ = level.error().message;
            return;
        }
        auto made = game::Game::create(std::move(level).value());
        if (!made) {
            error_ = made.error().message;
            return;
        }
        game_.emplace(std::move(made).value());
    }

    void handle(const SceneEvent& e) override {
        const bool down = e.type == SceneEvent::Type::Key;
        if (!down && e.type != SceneEvent::Type::KeyUp) return;
        if (down && e.key == "r") {
            reset();
            return;
        }
        std::uint8_t bit = 0;
        for (const auto& b : game::kButtons)
            if (e.key == b.key) bit = b.button;
        if (down) held_.bits = static_cast<std::uint8_t>(held_.bits | bit);
        else held_.bits = static_cast<std::uint8_t>(held_.bits & ~bit);
    }

    void step() override {
        if (!game_) return;
        game_->step(held_);
        ++frame_;
    }

    void draw(Canvas& canvas) const override {
        canvas.clear(theme::kBackground);
        if (!game_) {
            drawTitle(canvas, *this);
            canvas.text(4, 14, wrapText("cannot load the level: " + error_, kScreenWidth - 8), theme::kWarn);
            return;
        }
        drawGame(canvas, *game_, camera());
        drawTitle(canvas, *this);
        std::string hud;
        switch (game_->lure().state) {
        case game::LureState::Idle: hud = "lure in hand"; break;
        case game::LureState::Flying: hud = "lure flying"; break;
        case game::LureState::Returning: hud = "lure coming back"; break;
        case game::LureState::Hooked: {
            char buf[96];
            std::snprintf(buf, sizeof buf, "hooked  rest %.0f px  stretch %.1f  bends %zu",
                          static_cast<double>(game_->restLength()), static_cast<double>(game_->stretch()),
                          game_->rope() ? game_->rope()->bends().size() : std::size_t{0});
            hud = buf;
            break;
        }
        }
        if (game_->goalReached()) hud = "goal! R to play again";
        drawLabel(canvas, 2, kScreenHeight - 11, hud, theme::kText, theme::kLabelBox);
    }

    std::vector<RopeTrace> ropeTraces() const override {
        if (!game_) return {};
        RopeTrace t;
        t.name = "line";
        game_->linePoints(t.points);
        if (t.points.empty()) return {};
        const Vec2<int> o = camera();
        t.view.offset = {static_cast<float>(o.x), static_cast<float>(o.y)};
        return {t};
    }

private:
    Vec2<int> camera() const { return followCamera(*game_, kScreenWidth, kScreenHeight); }

    std::string help_;
    std::optional<game::Game> game_;
    game::Input held_{};
    std::string error_;
};

std::unique_ptr<Scene> makeGame() { return std::make_unique<GameScene>(); }

} // namespace

std::string defaultLevelPath() { return std::string(UMIROPE_LEVELS_DIR) + "/level1.tmj"; }

void useGameScene(const std::string& levelPath) {
    gLevelPath = levelPath;
    setSceneMaker(3, &makeGame);
}

std::string gameKeyHelp() {
    std::string s;
    for (const auto& b : game::kButtons) {
        std::string label(b.keyLabel);
        label.resize(std::max<std::size_t>(label.size() + 1, 6), ' ');
        s += label + std::string(b.what) + "\n";
    }
    s += "R     restart the level";
    return s;
}

} // namespace umirope::render
