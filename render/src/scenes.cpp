#include "umirope_render/scenes.hpp"
#include "umirope/detail/lines.hpp"
#include "umirope/detail/read_file.hpp"

#include <SDL.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include <nlohmann/json.hpp>

#include "scenes_internal.hpp"
#include "umirope_render/scene.hpp"

namespace umirope::render {

namespace {

std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
    return s;
}

std::vector<std::string_view> words(std::string_view s) {
    std::vector<std::string_view> out;
    std::size_t i = 0;
    while (i < s.size()) {
        while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
        const std::size_t start = i;
        while (i < s.size() && s[i] != ' ' && s[i] != '\t') ++i;
        if (i > start) out.push_back(s.substr(start, i - start));
    }
    return out;
}

bool parseFloat(std::string_view s, float& out) {
    // std::from_chars for float is in libstdc++ 11+; guard against trailing junk ourselves.
    const char* end = s.data() + s.size();
    const auto r = std::from_chars(s.data(), end, out);
    return r.ec == std::errc{} && r.ptr == end && std::isfinite(out);
}

} // namespace

Result<std::vector<ScriptEvent>> parseScript(std::string_view text, std::string_view sourceName) {
    std::vector<ScriptEvent> events;
    int lastFrame = 0;
    LineReader lines(text);
    while (const auto next = lines.next()) {
        const std::string_view line = trim(next->text);
        const int lineNo = next->number;
        if (line.empty() || line.front() == '#') continue;
        const std::string where = std::string(sourceName) + ":" + std::to_string(lineNo) + ": ";
        const auto w = words(line);
        int frame = 0;
        const auto fr = std::from_chars(w[0].data(), w[0].data() + w[0].size(), frame);
        if (fr.ec != std::errc{} || fr.ptr != w[0].data() + w[0].size() || frame < 0)
            return Error{where + "expected a frame number (0 or more) first, got '" + std::string(w[0]) + "'"};
        if (frame < lastFrame)
            return Error{where + "frame " + std::to_string(frame) + " comes before frame " + std::to_string(lastFrame) +
                         " of an earlier line; list events in frame order"};
        lastFrame = frame;
        if (w.size() < 2)
            return Error{where + "expected 'key', 'keyup', 'mousedown', 'mouseup' or 'mousemove' after the frame"};
        ScriptEvent ev;
        ev.frame = frame;
        if (w[1] == "key" || w[1] == "keyup") {
            if (w.size() != 3)
                return Error{where + "expected 'FRAME " + std::string(w[1]) +
                             " NAME' (one key name, e.g. r, 1, f1, escape)"};
            ev.event.type = w[1] == "key" ? SceneEvent::Type::Key : SceneEvent::Type::KeyUp;
            ev.event.key = std::string(w[2]);
            std::transform(ev.event.key.begin(), ev.event.key.end(), ev.event.key.begin(),
                           [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        } else if (w[1] == "mousedown" || w[1] == "mouseup" || w[1] == "mousemove") {
            if (w.size() != 4) return Error{where + "expected 'FRAME " + std::string(w[1]) + " X Y' (screen px)"};
            ev.event.type = w[1] == "mousedown" ? SceneEvent::Type::MouseDown
                            : w[1] == "mouseup" ? SceneEvent::Type::MouseUp
                                                : SceneEvent::Type::MouseMove;
            if (!parseFloat(w[2], ev.event.at.x) || !parseFloat(w[3], ev.event.at.y))
                return Error{where + "expected two finite numbers X Y, got '" + std::string(w[2]) + " " +
                             std::string(w[3]) + "'"};
        } else {
            return Error{where + "unknown event '" + std::string(w[1]) +
                         "'; expected key, keyup, mousedown, mouseup or mousemove"};
        }
        events.push_back(std::move(ev));
    }
    return events;
}

Result<std::vector<ScriptEvent>> loadScript(const std::string& path) {
    auto text = readWholeFile(path, "script");
    if (!text) return text.error();
    return parseScript(text.value(), path);
}

namespace {
SceneMaker gMakers[5] = {nullptr, nullptr, nullptr, nullptr, nullptr};
} // namespace

void setSceneMaker(int n, SceneMaker maker) {
    if (n >= 1 && n <= 4) gMakers[n] = maker;
}

std::unique_ptr<Scene> makeScene(int n) {
    if (n >= 1 && n <= 4 && gMakers[n]) return gMakers[n]();
    switch (n) {
    case 1:
        return detail::makeCompareScene();
    case 2:
        return detail::makeWrapScene();
    case 3:
        return detail::makeGameScene();
    case 4:
        return detail::makeThreeRopesScene();
    default:
        return nullptr;
    }
}

std::optional<int> parseSceneName(std::string_view s) {
    if (s == "1" || s == "compare") return 1;
    if (s == "2" || s == "wrap") return 2;
    if (s == "3" || s == "game") return 3;
    if (s == "4" || s == "three") return 4;
    return std::nullopt;
}

Session::Session(int first) : scene_(makeScene(first)) {
    if (!scene_) scene_ = makeScene(1);
}

void Session::handle(const SceneEvent& e) {
    if (e.type == SceneEvent::Type::Key) {
        if (e.key.size() == 1 && e.key[0] >= '1' && e.key[0] <= '4') {
            scene_ = makeScene(e.key[0] - '0');
            return;
        }
        if (e.key == "f1") {
            help_ = !help_;
            return;
        }
        if (e.key == "escape") {
            quit_ = true;
            return;
        }
    }
    scene_->handle(e);
}

void Session::draw(Canvas& canvas) const {
    scene_->draw(canvas);
    if (help_) drawHelp(canvas, *scene_);
}

void drawHelp(Canvas& canvas, const Scene& scene) {
    std::string text = "KEYS (F1 hides)\n"
                       "1-4   switch scene\n"
                       "ESC   quit\n";
    text += scene.keyHelp();
    int lines = 1;
    for (char c : text)
        if (c == '\n') ++lines;
    const int w = Canvas::textWidth(text) + 8;
    const int h = lines * Canvas::kLineHeight + 6;
    const int x = (kScreenWidth - w) / 2, y = (kScreenHeight - h) / 2;
    canvas.fillRect(x - 1, y - 1, w + 2, h + 2, theme::kText);
    canvas.fillRect(x, y, w, h, theme::kLabelBox);
    canvas.text(x + 4, y + 4, text, theme::kText);
}

std::vector<Rgb> scenePalette() {
    std::vector<Rgb> out;
    auto add = [&](Color c) { out.push_back({c.r, c.g, c.b}); };
    for (Color c : {theme::kBackground, theme::kTile, theme::kPanel, theme::kText, theme::kDimText, theme::kLabelBox,
                    theme::kWarn})
        add(c);
    const RopeStyle style;
    for (Color c : {style.rope, style.asleep, style.bend, style.freeEnd, style.lockedEnd, style.outline}) add(c);
    return out;
}

Canvas scaledUp(const Canvas& canvas, int k) {
    k = std::max(k, 1);
    Canvas out(canvas.width() * k, canvas.height() * k);
    const SDL_Surface* src = canvas.surface();
    SDL_Surface* dst = out.surface();
    if (!src || !dst) return out;
    for (int y = 0; y < out.height(); ++y) {
        const auto* srow =
            static_cast<const std::uint8_t*>(src->pixels) + static_cast<std::ptrdiff_t>(y / k) * src->pitch;
        auto* drow = static_cast<std::uint8_t*>(dst->pixels) + static_cast<std::ptrdiff_t>(y) * dst->pitch;
        for (int x = 0; x < out.width(); ++x) std::memcpy(drow + 4 * x, srow + 4 * (x / k), 4);
    }
    return out;
}

namespace {

// A px value or a scale for the JSON, to 1/1000: the double that "%.3f" spells, which is what the
// sidecar printed before it was written with nlohmann, so every value is as it was; only the
// spelling is nlohmann's, the shortest ("96.0", "89.312"). (std::round(v * 1000) / 1000 would
// settle exact ties such as k/16 px the other way: 0.0625 is 0.062 with %.3f, 0.063 rounded.)
double thousandths(float v) { return std::strtod(detail::format("%.3f", static_cast<double>(v)).c_str(), nullptr); }

nlohmann::ordered_json pointJson(Vec2<float> p) { return {thousandths(p.x), thousandths(p.y)}; }

} // namespace

std::string traceJson(const Scene& scene) {
    nlohmann::ordered_json ropes = nlohmann::ordered_json::array();
    for (const RopeTrace& t : scene.ropeTraces()) {
        nlohmann::ordered_json points = nlohmann::ordered_json::array();
        for (const Vec2<float> p : t.points) points.push_back(pointJson(p));
        ropes.push_back({{"name", t.name},
                         {"points", std::move(points)},
                         {"view", {{"offset", pointJson(t.view.offset)}, {"scale", thousandths(t.view.scale)}}}});
    }
    return nlohmann::ordered_json{{"frame", scene.frame()}, {"scene", scene.number()}, {"ropes", std::move(ropes)}}
        .dump();
}

void drawTitle(Canvas& canvas, const Scene& scene) {
    canvas.fillRect(0, 0, kScreenWidth, 9, theme::kLabelBox);
    canvas.text(2, 1, std::to_string(scene.number()) + " " + std::string(scene.title()), theme::kText);
    const std::string f1 = "F1 keys";
    canvas.text(kScreenWidth - Canvas::textWidth(f1) - 2, 1, f1, theme::kDimText);
}

} // namespace umirope::render
