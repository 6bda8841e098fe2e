// umirope render SCENE: runs a demo scene headless (the same scene code as the window) and
// writes its last frame as a PNG and/or every frame as an animated GIF.
#include <cstdio>
#include <memory>
#include <string>

#include <SDL.h>

#include "cli_util.hpp"
#include "command.hpp"
#include "umirope_game/game.hpp"
#include "umirope_game/level.hpp"
#include "umirope_render/game_view.hpp"
#include "umirope_render/canvas.hpp"
#include "umirope_render/gif.hpp"
#include "umirope_render/png.hpp"
#include "umirope_render/scenes.hpp"

namespace umirope::cli {

namespace {

struct RenderOptions {
    std::string scene;
    int frames = 180;
    std::string png;
    std::string gif;
    int scale = 2;
    std::string input;
    int gifStep = 2;
    std::string json;
    std::string level;
};

// Frame f of the GIF is shown until 60 Hz frame f·step: delays in whole centiseconds that add
// up to the true time (1/60 s is not a whole number of centiseconds).
int delayFor(int recorded, int step) {
    const auto at = [&](int n) { return static_cast<int>((static_cast<long long>(n) * step * 100 + 30) / 60); };
    return at(recorded + 1) - at(recorded);
}

int run(const RenderOptions& o) {
    const auto number = render::parseSceneName(o.scene);
    if (!number)
        return fail(optionError("render", "SCENE", "one of 1, 2, 3, 4, compare, wrap, game or three", o.scene));
    if (*number == 3) {
        // The game: the level must load (bad input, exit 2, before anything is drawn).
        const std::string level = o.level.empty() ? render::defaultLevelPath() : o.level;
        auto loaded = game::loadLevel(level);
        if (!loaded) return fail(loaded.error().message);
        if (auto made = game::Game::create(std::move(loaded).value()); !made)
            return fail(level + ": " + made.error().message);
        render::useGameScene(level);
    } else if (!o.level.empty()) {
        return fail(optionError("render", "--level", "given with scene 3 (the game) only", o.level));
    }
    std::vector<render::ScriptEvent> script;
    if (!o.input.empty()) {
        auto loaded = render::loadScript(o.input);
        if (!loaded) return fail("render: " + loaded.error().message);
        script = std::move(loaded).value();
    }
    render::Session session(*number);
    render::Canvas canvas(render::kScreenWidth, render::kScreenHeight);
    if (!canvas.valid()) return fail(std::string("render: cannot make a canvas: ") + SDL_GetError());
    std::unique_ptr<render::GifEncoder> gif;
    if (!o.gif.empty()) {
        auto made = render::GifEncoder::create(render::kScreenWidth * o.scale, render::kScreenHeight * o.scale,
                                               render::standardPalette(*number == 3 ? render::gamePalette()
                                                                                    : render::scenePalette()));
        if (!made) return fail("render: " + made.error().message);
        gif = std::make_unique<render::GifEncoder>(std::move(made).value());
    }
    auto record = [&] {
        session.draw(canvas);
        const render::Canvas big = render::scaledUp(canvas, o.scale);
        const SDL_Surface* s = big.surface();
        gif->addFrame(static_cast<const std::uint8_t*>(s->pixels), s->pitch, delayFor(gif->frameCount(), o.gifStep));
    };
    std::size_t next = 0;
    if (gif) record();
    Progress progress("render", static_cast<std::uint64_t>(o.frames), "frames");
    for (int f = 0; f < o.frames; ++f) {
        while (next < script.size() && script[next].frame <= f) session.handle(script[next++].event);
        session.step();
        if (gif && (f + 1) % o.gifStep == 0) record();
        progress.update(static_cast<std::uint64_t>(f + 1));
    }
    progress.finish();
    session.draw(canvas);
    std::printf("scene %d (%s): %d frames\n", session.scene().number(), std::string(session.scene().title()).c_str(),
                o.frames);
    for (const auto& t : session.scene().ropeTraces()) {
        if (t.points.empty()) continue;
        std::printf("  %-16s %zu points, A (%.1f, %.1f), B (%.1f, %.1f) px\n", t.name.c_str(), t.points.size(),
                    static_cast<double>(t.points.front().x), static_cast<double>(t.points.front().y),
                    static_cast<double>(t.points.back().x), static_cast<double>(t.points.back().y));
    }
    if (!o.png.empty()) {
        const render::Canvas big = render::scaledUp(canvas, o.scale);
        if (auto err = render::writePng(big.surface(), o.png); !err) return fail("render: " + err.error().message);
        std::printf("wrote %s (%dx%d)\n", o.png.c_str(), big.width(), big.height());
    }
    if (gif) {
        if (auto err = gif->writeFile(o.gif); !err) return fail("render: " + err.error().message);
        std::printf("wrote %s (%dx%d, %d frames, %zu bytes)\n", o.gif.c_str(), gif->width(), gif->height(),
                    gif->frameCount(), gif->finish().size());
    }
    if (!o.json.empty()) {
        std::FILE* f = std::fopen(o.json.c_str(), "wb");
        if (!f) return fail("render: " + o.json + ": cannot open for writing");
        const std::string text = render::traceJson(session.scene()) + "\n";
        const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
        if (std::fclose(f) != 0 || !ok) return fail("render: " + o.json + ": write failed");
        std::printf("wrote %s\n", o.json.c_str());
    }
    return 0;
}

const Registrar reg{"render", "run a demo scene headless and write PNG / animated GIF pictures",
                    [](CLI::App& sub) -> Runner {
                        auto o = std::make_shared<RenderOptions>();
                        sub.add_option("scene", o->scene, "1 compare, 2 wrap, 3 game, 4 three (number or name)")
                            ->required();
                        addWhole(sub, "--frames", o->frames, "frames to run at 60 Hz", 0, 1000000);
                        addText(sub, "--png", o->png, "write the last frame to this PNG file");
                        addText(sub, "--gif", o->gif, "write the run as an animated GIF");
                        addWhole(sub, "--scale", o->scale, "whole-pixel scale of the 256x224 screen", 1, 8);
                        addText(sub, "--input", o->input,
                                "scripted events, one a line: 'FRAME key NAME' (press), 'FRAME keyup NAME' "
                                "(release a held key), 'FRAME mousedown|mouseup|mousemove X Y' (screen px)")
                            ->check(CLI::ExistingFile);
                        addWhole(sub, "--gif-step", o->gifStep, "record every Nth frame in the GIF", 1, 60);
                        addText(sub, "--json", o->json,
                                "write the ropes' polylines as JSON: world px and the view to the screen");
                        addText(sub, "--level", o->level, "scene 3's level (Tiled .tmj or ASCII .txt)",
                                render::defaultLevelPath());
                        return [o] { return run(*o); };
                    }};

} // namespace

} // namespace umirope::cli
