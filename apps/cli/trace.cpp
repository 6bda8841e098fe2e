// umirope trace: the kinematic trace. End A is locked at the anchor, end B follows a path at a
// set speed; the rope's length follows the motion (no solve), so only the geometry is shown.
#include <cmath>
#include <cstdio>
#include <string>

#include "cli_util.hpp"
#include "command.hpp"
#include "umirope/path.hpp"
#include "umirope/rope.hpp"
#include "umirope/tilemap.hpp"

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

int runTrace(const TraceOptions& o) {
    auto map = TileMap::loadAscii(o.map, o.tile);
    if (!map) return fail(map.error().message);
    const TileMap& m = map.value();
    // The anchor must be a point of the map: elsewhere the rope's length is not a px count the
    // float can hold (1e30 squared is inf), and no tile is there to wrap.
    const float mapW = static_cast<float>(m.width() * m.tileSize()), mapH = static_cast<float>(m.height() * m.tileSize());
    const std::string anchorRange = "X,Y in px inside the map (X from 0 to " + num(mapW) + ", Y from 0 to " + num(mapH) + ")";
    const auto anchor = parsePair(o.anchor);
    if (!anchor || anchor->x < 0.0f || anchor->y < 0.0f || anchor->x > mapW || anchor->y > mapH)
        return fail(optionError("trace", "--anchor", anchorRange, o.anchor));
    auto path = loadPath(o.pathFile);
    if (!path) return fail(path.error().message);
    auto inside = [&](Vec2<float> p) {
        const int ts = m.tileSize();
        const auto cx = static_cast<long>(std::floor(p.x / ts)), cy = static_cast<long>(std::floor(p.y / ts));
        return cx >= 0 && cy >= 0 && cx < m.width() && cy < m.height() && m.solid(int(cx), int(cy)) &&
               p.x != float(cx * ts) && p.y != float(cy * ts);
    };
    if (inside(*anchor)) return fail(optionError("trace", "--anchor", "a point outside the solid tiles", o.anchor));
    for (std::size_t i = 0; i < path.value().size(); ++i)
        if (inside(path.value()[i]))
            return fail(o.pathFile + ": point " + std::to_string(i + 1) + " (" + num(path.value()[i].x) + " " +
                        num(path.value()[i].y) + ") is inside a solid tile");
    auto frames = resamplePath(path.value(), o.speed);
    if (!frames) return fail(frames.error().message);

    RopeDef<float> def;
    def.endA = *anchor;
    def.endB = path.value().front();
    def.lockedA = true;
    def.lockedB = true;
    const float start = length(def.endB - def.endA, Metric::Magnitude);
    def.length = start > 0.0f ? start : 1.0f;
    auto made = Rope::create(def, &m);
    if (!made) return fail("the starting rope is blocked: " + made.error().message);
    Rope rope = std::move(made).value();

    std::vector<Vec2<float>> pts;
    std::string line;
    for (std::size_t f = 0; f < frames.value().size(); ++f) {
        for (const auto& target : frames.value()[f]) {
            const auto moved = rope.driveEnd(RopeEnd::B, target, &m);
            if (!moved) return fail(moved.error().message);
            if (!(moved.value() == target))
                return fail(o.pathFile + ": end B is blocked by a solid tile near (" + num(target.x) + " " +
                            num(target.y) + ") at frame " + std::to_string(f));
        }
        const float len = rope.currentLength();
        if (len > 0.0f) (void)rope.setLength(len);
        rope.points(pts);
        line = "{\"frame\":" + std::to_string(f) + ",\"points\":[";
        for (std::size_t i = 0; i < pts.size(); ++i) {
            if (i) line += ',';
            line += '[' + num(pts[i].x) + ',' + num(pts[i].y) + ']';
        }
        line += "]}";
        std::puts(line.c_str());
    }
    return 0;
}

const Registrar reg{"trace", "Drive end B along a path past the scenery and print the rope each frame (JSON lines)",
                    [](CLI::App& sub) -> Runner {
                        auto o = std::make_shared<TraceOptions>();
                        sub.add_option("--map", o->map, "ASCII map file ('#' solid, '.' empty)")->required();
                        addWhole(sub, "--tile", o->tile, "tile size, px", 1, TileMap::kMaxTileSize);
                        sub.add_option("--anchor", o->anchor, "end A, locked: X,Y in px, inside the map")->required();
                        sub.add_option("--path-file", o->pathFile, "end B's path: 'x y' lines, px")->required();
                        addNumber(sub, "--speed", o->speed, "px of arc length per frame",
                                  NumberRange{0.0, kMaxSpeed, true, "px/frame"});
                        return [o] { return runTrace(*o); };
                    }};

} // namespace
} // namespace umirope::cli
