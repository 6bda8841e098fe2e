// umirope render SCENE: runs a demo scene headless (the same scene code as the window) and
// writes its last frame as a PNG and/or every frame as an animated GIF.
#include <cstdio>
#include <memory>
#include <string>

#include <SDL.h>

#include "command.hpp"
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
        return fail("render: unknown scene '" + o.scene + "'; expected 1..4 or compare, wrap, game, three");
    if (o.frames < 0 || o.frames > 1000000) return fail("render: --frames must be in 0..1000000");
    if (o.scale < 1 || o.scale > 8) return fail("render: --scale must be a whole number in 1..8");
    if (o.gifStep < 1 || o.gifStep > 60) return fail("render: --gif-step must be in 1..60");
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
                                               render::standardPalette(render::scenePalette()));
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
    for (int f = 0; f < o.frames; ++f) {
        while (next < script.size() && script[next].frame <= f) session.handle(script[next++].event);
        session.step();
        if (gif && (f + 1) % o.gifStep == 0) record();
    }
    session.draw(canvas);
    std::printf("scene %d (%s): %d frames\n", session.scene().number(), std::string(session.scene().title()).c_str(),
                o.frames);
    for (const auto& t : session.scene().ropeTraces()) {
        if (t.points.empty()) continue;
        std::printf("  %-16s %zu points, A (%.1f, %.1f), B (%.1f, %.1f) screen px\n", t.name.c_str(), t.points.size(),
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
                        sub.add_option("--frames", o->frames, "frames to run at 60 Hz (default 180)");
                        sub.add_option("--png", o->png, "write the last frame to this PNG file");
                        sub.add_option("--gif", o->gif, "write the run as an animated GIF");
                        sub.add_option("--scale", o->scale, "whole-pixel scale of the 256x224 screen, 1..8 (default 2)");
                        sub.add_option("--input", o->input, "scripted events: lines 'FRAME key NAME' or "
                                                            "'FRAME mousedown|mouseup|mousemove X Y'")
                            ->check(CLI::ExistingFile);
                        sub.add_option("--gif-step", o->gifStep, "record every Nth frame in the GIF (default 2)");
                        sub.add_option("--json", o->json, "write the ropes' polylines (screen px) as JSON");
                        return [o] { return run(*o); };
                    }};

} // namespace

} // namespace umirope::cli
