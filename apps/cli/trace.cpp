// umirope trace: the kinematic trace. End A is locked at the anchor, end B follows a path at a
// set speed; the rope's length follows the motion (no solve), so only the geometry is shown.
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_util.hpp"
#include "command.hpp"
#include "umirope/detail/collide.hpp"
#include "umirope/path.hpp"
#include "umirope/raycast.hpp"
#include "umirope/rope.hpp"
#include "umirope/tilemap.hpp"
#include "umirope/world.hpp"

namespace umirope::cli {
namespace {

/// The fastest end B may be driven, px/frame (as fast as stress drives its ends).
constexpr double kMaxSpeed = 100000.0;

struct TraceOptions {
    std::string map;
    int tile = 8;
    std::string anchor;
    std::string pathFile;
    float speed = 1.0f;
};

// Drives end B to a frame's target; reached tells whether it got there (or to a float within
// two ulps of it). A target interpolated along a free path segment is rounded off the segment;
// where the segment passes within rounding of a corner that can make the motion clip the
// corner, so the nearest floats around the target are tried before the end is called blocked.
struct Drive {
    Vec2<float> at{};
    bool reached = false;
};

Result<Drive> driveAlongPath(World& world, RopeId id, Vec2<float> target) {
    const World before = world; // a copy is the same world: id names the rope in it too
    auto moved = world.driveEnd(id, RopeEnd::B, target);
    if (!moved) return moved.error();
    if (moved.value().stopped == target) return Drive{target, true};
    for (int k = 1; k <= 2; ++k)
        for (const float dx : {-1.0f, 0.0f, 1.0f})
            for (const float dy : {-1.0f, 0.0f, 1.0f}) {
                Vec2<float> t = target;
                for (int i = 0; i < k; ++i) {
                    if (dx != 0.0f) t.x = std::nextafter(t.x, dx * 1e30f);
                    if (dy != 0.0f) t.y = std::nextafter(t.y, dy * 1e30f);
                }
                World attempt = before;
                auto r = attempt.driveEnd(id, RopeEnd::B, t);
                if (r && r.value().stopped == t) {
                    world = std::move(attempt);
                    return Drive{t, true};
                }
            }
    return Drive{moved.value().stopped, false};
}

// A coordinate of a JSON line. trace has always spelled a float as num() does, the shortest text
// that reads back as the same float ("4", "12.18"), while nlohmann prints a double by Grisu2, a
// whole one with ".0", and takes no ready-made number text. So the value stored is the double
// num()'s text spells, as an integer when it is whole: every point of the shipped cases prints as
// before, byte for byte (test TraceGolden.*). Checked over every float: so does every non-whole
// float from 256 px on and every one with at most 5 digits; of the others from 0.001 to 256 px,
// 1 in 676 prints longer (28.304176 as 28.304175999999998), and numbers num() writes with an
// exponent (1e+05, 1e-04) come out in another notation; each still reads back as the same float.
// Keeping even those would take our own number formatter and the structure written by hand again.
nlohmann::ordered_json coordinate(float v) {
    const std::string text = num(v);
    double d = 0.0;
    std::from_chars(text.data(), text.data() + text.size(), d);
    const bool whole = d == std::floor(d) && std::fabs(d) < 0x1p63;
    if (whole && !(d == 0.0 && std::signbit(d))) return static_cast<std::int64_t>(d);
    return d; // -0 stays a double ("-0.0"), keeping its sign
}

/// One frame's line: {"frame":F,"points":[[x,y],...]}, px.
std::string frameLine(std::size_t frame, const std::vector<Vec2<float>>& pts) {
    nlohmann::ordered_json points = nlohmann::ordered_json::array();
    for (const Vec2<float> p : pts) points.push_back({coordinate(p.x), coordinate(p.y)});
    return nlohmann::ordered_json{{"frame", frame}, {"points", std::move(points)}}.dump();
}

int runTrace(const TraceOptions& o) {
    auto map = TileMap::loadAscii(o.map, o.tile);
    if (!map) return fail(map.error().message);
    const TileMap& m = map.value();
    // The anchor may lie anywhere a path point may: outside the map is free space, as it is to
    // the library. Within kCoordinateLimit the rope's length is a px count the float holds.
    const std::string anchorRange = "X,Y in px, each under " + coordinateLimitText() + " from the origin";
    const auto anchor = parsePair(o.anchor);
    if (!anchor || !(std::abs(anchor->x) < kCoordinateLimit) || !(std::abs(anchor->y) < kCoordinateLimit))
        return fail(optionError("trace", "--anchor", anchorRange, o.anchor));
    auto path = loadPath(o.pathFile);
    if (!path) return fail(path.error().message);
    // The library's exact test (slopes' diagonals included): a point on a face is outside.
    auto inside = [&](Vec2<float> p) { return umirope::detail::insideSolid(m, p); };
    if (inside(*anchor)) return fail(optionError("trace", "--anchor", "a point outside the solid tiles", o.anchor));
    for (std::size_t i = 0; i < path.value().size(); ++i)
        if (inside(path.value()[i]))
            return fail(o.pathFile + ": point " + std::to_string(i + 1) + " (" + num(path.value()[i].x) + " " +
                        num(path.value()[i].y) + ") is inside a solid tile");
    // The path is checked exactly, segment by segment: touching a corner or passing through a
    // pinch point is free. The grid vertices it passes through become path points, so that the
    // frames' interpolated (rounded) points never shift the end off such a contact.
    std::vector<Vec2<float>> exact{path.value().front()};
    for (std::size_t i = 1; i < path.value().size(); ++i) {
        const Vec2<float> a = path.value()[i - 1], b = path.value()[i];
        if (const MapHit hit = firstSolidHit(m, a, b); hit.hit)
            return fail(o.pathFile + ": the path from point " + std::to_string(i) + " (" + num(a.x) + " " + num(a.y) +
                        ") to point " + std::to_string(i + 1) + " (" + num(b.x) + " " + num(b.y) +
                        ") enters solid tile (" + std::to_string(hit.tileX) + ", " + std::to_string(hit.tileY) +
                        ") at (" + num(hit.stop.x) + " " + num(hit.stop.y) + ")");
        for (const Vec2<float> v : gridVerticesOn(m, a, b)) exact.push_back(v);
        exact.push_back(b);
    }
    auto frames = resamplePath(exact, o.speed);
    if (!frames) return fail(frames.error().message);

    RopeDef<float> def;
    def.endA = *anchor;
    def.endB = path.value().front();
    def.kindA = EndKind::Hooked;
    def.kindB = EndKind::Driven;
    const float start = length(def.endB - def.endA, Metric::Magnitude);
    def.length = start > 0.0f ? start : 1.0f;
    World world = World::create(WorldDef<float>{}, m).value(); // never stepped: both ends held
    auto made = world.createRope(def);
    if (!made) return fail("the starting rope is blocked: " + made.error().message);
    const RopeId id = made.value();

    std::vector<Vec2<float>> pts;
    for (std::size_t f = 0; f < frames.value().size(); ++f) {
        for (const auto& target : frames.value()[f]) {
            const auto moved = driveAlongPath(world, id, target);
            if (!moved) return fail(moved.error().message);
            if (!moved.value().reached) {
                const Vec2<float> at = moved.value().at;
                const MapHit hit = firstSolidHit(m, at, target);
                return fail(o.pathFile + ": end B stopped at (" + num(at.x) + " " + num(at.y) + ") short of (" +
                            num(target.x) + " " + num(target.y) + ") at frame " + std::to_string(f) +
                            ", against solid tile (" + std::to_string(hit.tileX) + ", " + std::to_string(hit.tileY) +
                            ")");
            }
        }
        const float len = world.rope(id).currentLength();
        if (len > 0.0f) (void)world.setLength(id, len);
        world.rope(id).points(pts);
        std::puts(frameLine(f, pts).c_str());
    }
    return 0;
}

const Registrar reg{
    "trace", "Drive end B along a path past the scenery and print the rope each frame (JSON lines)",
    [](CLI::App& sub) -> Runner {
        auto o = std::make_shared<TraceOptions>();
        sub.add_option("--map", o->map, "ASCII map file ('#' solid, '.' empty, slopes / \\ 7 r, belts < >)")
            ->required();
        addWhole(sub, "--tile", o->tile, "tile size, px", 1, TileMap::kMaxTileSize);
        sub.add_option("--anchor", o->anchor, "end A, locked: X,Y in px (outside the map is free space)")->required();
        sub.add_option("--path-file", o->pathFile, "end B's path: 'x y' lines, px")->required();
        addNumber(sub, "--speed", o->speed, "px of arc length per frame",
                  NumberRange{0.0, kMaxSpeed, true, "px/frame"});
        return [o] { return runTrace(*o); };
    }};

} // namespace
} // namespace umirope::cli
