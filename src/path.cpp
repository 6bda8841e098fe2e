#include "umirope/path.hpp"
#include "umirope/detail/lines.hpp"
#include "umirope/detail/read_file.hpp"
#include "umirope/limits.hpp"

#include <charconv>
#include <cmath>

namespace umirope {

namespace {

// Reads the number as a double first, so a value just past the range (16777217) is refused
// rather than rounded into it.
bool parseFloat(std::string_view s, float& out, bool& tooFar) {
    if (s.empty()) return false;
    if (s.front() == '+') s.remove_prefix(1);
    double v = 0.0;
    const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || ptr != s.data() + s.size() || !std::isfinite(v)) return false;
    tooFar = std::fabs(v) > static_cast<double>(kCoordinateLimit);
    out = static_cast<float>(v);
    return true;
}

} // namespace

Result<std::vector<Vec2<float>>> parsePath(std::string_view text, std::string_view sourceName) {
    std::vector<Vec2<float>> pts;
    LineReader lines(text);
    while (const auto next = lines.next()) {
        const std::string_view line = next->text;
        const int lineNo = next->number;
        // Split into fields.
        std::vector<std::string_view> fields;
        std::size_t i = 0;
        while (i < line.size()) {
            while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == ',' || line[i] == '\r')) ++i;
            std::size_t j = i;
            while (j < line.size() && !(line[j] == ' ' || line[j] == '\t' || line[j] == ',' || line[j] == '\r')) ++j;
            if (j > i) fields.push_back(line.substr(i, j - i));
            i = j;
        }
        if (!fields.empty() && fields[0][0] != ';' && fields[0][0] != '#') {
            Vec2<float> p{};
            bool farX = false, farY = false;
            if (fields.size() != 2 || !parseFloat(fields[0], p.x, farX) || !parseFloat(fields[1], p.y, farY))
                return Error{std::string(sourceName) + ":" + std::to_string(lineNo) +
                             ": expected two finite numbers 'x y' (px)"};
            if (farX || farY)
                return Error{std::string(sourceName) + ":" + std::to_string(lineNo) + ": point is over " +
                             coordinateLimitText() + " px from the origin"};
            pts.push_back(p);
        }
    }
    if (pts.empty()) return Error{std::string(sourceName) + ": the path has no points"};
    return pts;
}

Result<std::vector<Vec2<float>>> loadPath(const std::string& file) {
    auto text = readWholeFile(file, "path");
    if (!text) return text.error();
    return parsePath(text.value(), file);
}

Result<std::vector<std::vector<Vec2<float>>>> resamplePath(const std::vector<Vec2<float>>& path, float spacing) {
    if (!std::isfinite(spacing) || !(spacing > 0.0f))
        return Error{"path spacing (speed) must be a finite number above 0 px/frame"};
    if (path.empty()) return Error{"the path has no points"};
    double total = 0.0;
    for (std::size_t i = 1; i < path.size(); ++i)
        total += std::hypot(double(path[i].x) - path[i - 1].x, double(path[i].y) - path[i - 1].y);
    if (total / spacing > 1.0e7) return Error{"the path needs over 10 million frames at this speed"};
    std::vector<std::vector<Vec2<float>>> frames;
    frames.push_back({path[0]});
    std::size_t seg = 1; // next path vertex
    double along = 0.0;  // distance covered along segment seg-1 → seg
    std::vector<Vec2<float>> pending;
    while (seg < path.size()) {
        double budget = spacing;
        pending.clear();
        Vec2<float> here = path[seg - 1];
        bool done = false;
        while (budget > 0.0) {
            const Vec2<float> a = path[seg - 1], b = path[seg];
            const double len = std::hypot(double(b.x) - a.x, double(b.y) - a.y);
            const double left = len - along;
            if (left <= budget) {
                budget -= left;
                along = 0.0;
                ++seg;
                if (seg >= path.size()) {
                    here = b;
                    done = true;
                    break;
                }
                pending.push_back(b);
                here = b;
                continue;
            }
            along += budget;
            const double t = along / len;
            here = Vec2<float>{static_cast<float>(a.x + (double(b.x) - a.x) * t),
                               static_cast<float>(a.y + (double(b.y) - a.y) * t)};
            budget = 0.0;
        }
        if (done) {
            // The last frame ends exactly on the path's last point.
            pending.push_back(here);
            frames.push_back(pending);
            break;
        }
        pending.push_back(here);
        frames.push_back(pending);
    }
    return frames;
}

} // namespace umirope
