#include "umirope_tools/stress.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <span>
#include <string>
#include <type_traits>
#include <utility>

#include "umirope/fixed.hpp"
#include "umirope/world.hpp"
#include "umirope_tools/cave.hpp"
#include "umirope_tools/check.hpp"

namespace umirope {

namespace {

enum class Kind { Swing, Reel, BothFree, Driven };

struct Driven {
    RopeId id;
    Kind kind;
    float baseLength;
    float phase;
    double heading;
    float speed;
};

Vec2<float> freePoint(const TileMap& map, Random& rng) {
    for (int i = 0; i < 100000; ++i) {
        const Vec2<float> p{static_cast<float>(rng.uniform(1, map.width() * map.tileSize() - 1)),
                            static_cast<float>(rng.uniform(1, map.height() * map.tileSize() - 1))};
        // A slope's empty half is free too: the ends collide with the triangle itself.
        if (!pointInSolid(map, {p.x, p.y}, -0.5)) return p;
    }
    return {-100.0f, -100.0f}; // outside the map is open space
}

// The next random cave of a run (its draws in the order every seed has always made them).
Result<TileMap> drawCave(Random& rng, const StressDef& def) {
    CaveDef cd;
    cd.width = def.mapWidth;
    cd.height = def.mapHeight;
    cd.density = rng.uniform(0.30, 0.45);
    cd.smoothing = static_cast<int>(rng.below(4));
    cd.slopes = def.slopes;
    return randomCave(rng.next(), cd);
}

// One random rope for cave `mapIndex`: its definition and the way the run drives it (`kind`),
// drawn in the order every seed has always drawn them.
template <class N>
Result<RopeDef<float>> drawRope(const TileMap& map, Random& rng, const StressDef& def, N mapIndex, Kind& kind) {
    RopeDef<float> rd;
    for (int tries = 0;; ++tries) {
        rd.endA = freePoint(map, rng);
        rd.endB = freePoint(map, rng);
        const float len = length(rd.endB - rd.endA, Metric::Magnitude);
        if (len > 4.0f && len < 200.0f &&
            !segmentCrossesSolid(map, {rd.endA.x, rd.endA.y}, {rd.endB.x, rd.endB.y}, 0.0))
            break;
        if (tries > 10000) return Error{"stress: could not place a rope in cave " + std::to_string(mapIndex)};
    }
    kind = static_cast<Kind>(rng.below(4));
    rd.length = length(rd.endB - rd.endA, Metric::Magnitude);
    rd.stiffness = rng.uniform() < 0.5 ? 1.0f : 0.2f;
    rd.metric = static_cast<Metric>(rng.below(3));
    rd.mode = rng.uniform() < 0.5 ? RopeMode::Rod : RopeMode::Rope;
    rd.friction = static_cast<float>(rng.uniform(0.98, 1.0));
    rd.lockedA = kind != Kind::BothFree;
    const double throwAngle = rng.uniform(0, 2 * M_PI);
    const double throwSpeed = rng.uniform(0, def.speedMax);
    rd.velocityB = {static_cast<float>(throwSpeed * std::cos(throwAngle)),
                    static_cast<float>(throwSpeed * std::sin(throwAngle))};
    if (kind == Kind::BothFree)
        rd.velocityA = {static_cast<float>(rng.uniform(-def.speedMax, def.speedMax) * 0.5),
                        static_cast<float>(rng.uniform(-def.speedMax, def.speedMax) * 0.5)};
    return rd;
}

// A moving box on a random path: legs from waypoint to waypoint (anywhere in the map, through
// tiles too), each at its own speed.
struct Mover {
    BoxId id;
    Vec2<double> at;    // top-left now, px
    Vec2<double> to;    // the waypoint, px
    Vec2<double> size;  // px
    double speed = 0.0; // px/frame on this leg
};

Vec2<double> waypoint(const TileMap& map, Vec2<double> size, Random& rng) {
    const double w = map.width() * map.tileSize(), h = map.height() * map.tileSize();
    return {std::floor(rng.uniform(0, w - size.x)), std::floor(rng.uniform(0, h - size.y))};
}

// The rope's points (A, bends, B) and the boxes, px, to 9 digits: enough to rebuild the frame.
template <class R, class T>
std::string sceneText(const R& rope, std::span<const Box<T>> boxes) {
    std::string out = "rope";
    char buf[96];
    auto add = [&](Vec2<T> p) {
        std::snprintf(buf, sizeof buf, " (%.9g, %.9g)", static_cast<double>(ScalarTraits<T>::toFloat(p.x)),
                      static_cast<double>(ScalarTraits<T>::toFloat(p.y)));
        out += buf;
    };
    add(rope.endA().position);
    for (std::size_t i = 0; i < rope.bends().size(); ++i) add(rope.bends()[i].point);
    add(rope.endB().position);
    out += " | boxes";
    for (const Box<T>& b : boxes) {
        out += " [";
        add(b.lo);
        add(b.hi);
        out += " ]";
    }
    return out;
}

// The stress run with moving boxes, in float or Q16.16: the caves and ropes are the ones the
// run without boxes makes from the seed (the same draws), the boxes come from their own stream.
// Every frame moves each box one step of its leg (moveBox), then World::step() moves the boxes
// and steps every rope; driven ropes have their end B locked and driven before the step.
template <class T>
Result<StressReport> runBoxedStress(const StressDef& def) {
    using Tr = ScalarTraits<T>;
    auto fv = [](Vec2<float> v) { return Vec2<T>{Tr::fromFloat(v.x), Tr::fromFloat(v.y)}; };
    auto fd = [](Vec2<double> v) {
        return Vec2<T>{Tr::fromFloat(static_cast<float>(v.x)), Tr::fromFloat(static_cast<float>(v.y))};
    };
    StressReport report;
    Random rng(def.seed);
    Random boxRng(def.seed ^ 0xB0C5B0C5B0C5B0C5ull);
    int made = 0;
    while (made < def.ropes) {
        auto cave = drawCave(rng, def);
        if (!cave) return cave.error();
        auto wm = BasicWorld<T>::create(WorldDef<T>{}, std::move(cave).value());
        if (!wm) return wm.error();
        BasicWorld<T> world = std::move(wm).value();
        ++report.maps;
        const TileMap& map = *world.map();
        std::vector<Driven> ropes;
        std::vector<bool> alive;
        const int here = std::min(def.ropesPerMap, def.ropes - made);
        for (int r = 0; r < here; ++r) {
            Kind kind = Kind::Swing;
            auto drawn = drawRope(map, rng, def, report.maps, kind);
            if (!drawn) return drawn.error();
            RopeDef<float> rd = std::move(drawn).value();
            RopeDef<T> td;
            td.endA = fv(rd.endA);
            td.endB = fv(rd.endB);
            td.length = Tr::fromFloat(rd.length);
            td.stiffness = Tr::fromFloat(rd.stiffness);
            td.metric = rd.metric;
            td.mode = rd.mode;
            td.friction = Tr::fromFloat(rd.friction);
            td.lockedA = rd.lockedA;
            td.lockedB = kind == Kind::Driven; // the world steps it: a driven end stays where it was driven
            td.velocityA = fv(rd.velocityA);
            td.velocityB = fv(rd.velocityB);
            auto id = world.createRope(td);
            if (!id) return Error{"stress: " + id.error().message};
            ropes.push_back({id.value(), kind, rd.length, static_cast<float>(rng.uniform(0, 6.28)),
                             rng.uniform(0, 2 * M_PI), static_cast<float>(rng.uniform(0.5, def.speedMax))});
            alive.push_back(true);
        }
        made += here;
        // The boxes, where they meet no rope and no tile (createBox refuses the rest).
        std::vector<Mover> movers;
        for (int b = 0; b < def.boxes; ++b)
            for (int tries = 0; tries < 200; ++tries) {
                Mover m;
                m.size = {std::floor(boxRng.uniform(8, 49)), std::floor(boxRng.uniform(8, 49))};
                m.at = waypoint(map, m.size, boxRng);
                auto id = world.createBox(BoxDef<T>{fd(m.at), fd(m.size)});
                if (!id) continue;
                m.id = id.value();
                m.to = waypoint(map, m.size, boxRng);
                m.speed = boxRng.uniform(0.01, 1.0) * def.boxSpeed;
                movers.push_back(m);
                ++report.boxes;
                break;
            }
        for (int f = 0; f < def.frames; ++f) {
            for (Mover& m : movers) {
                const double dx = m.to.x - m.at.x, dy = m.to.y - m.at.y, dist = std::hypot(dx, dy);
                if (dist <= m.speed) {
                    m.at = m.to;
                    m.to = waypoint(map, m.size, boxRng);
                    m.speed = boxRng.uniform(0.01, 1.0) * def.boxSpeed;
                } else {
                    m.at = {m.at.x + dx / dist * m.speed, m.at.y + dy / dist * m.speed};
                }
                const Status moved = world.moveBox(m.id, fd(m.at));
                if (!moved) return Error{"stress: moveBox: " + moved.error().message};
            }
            for (std::size_t r = 0; r < ropes.size(); ++r) {
                Driven& d = ropes[r];
                if (!alive[r]) continue;
                auto& rope = world.rope(d.id);
                if (d.kind == Kind::Reel) {
                    const float target =
                        d.baseLength * (1.0f + 0.6f * std::sin(d.phase + 0.02f * static_cast<float>(f)));
                    (void)world.setLength(d.id, Tr::fromFloat(std::max(2.0f, target)));
                }
                if (d.kind == Kind::Driven) {
                    d.heading += rng.uniform(-0.5, 0.5);
                    const Vec2<float> b{Tr::toFloat(rope.endB().position.x), Tr::toFloat(rope.endB().position.y)};
                    const Vec2<T> target = fv({static_cast<float>(b.x + d.speed * std::cos(d.heading)),
                                               static_cast<float>(b.y + d.speed * std::sin(d.heading))});
                    const auto moved = world.driveEnd(d.id, RopeEnd::B, target);
                    if (!moved || !(moved.value() == target)) d.heading += M_PI * rng.uniform(0.5, 1.5);
                }
            }
            world.step();
            for (const RopeId cut : world.cutRopes())
                for (std::size_t r = 0; r < ropes.size(); ++r)
                    if (alive[r] && ropes[r].id == cut) {
                        alive[r] = false;
                        ++report.cut;
                    }
            const auto boxes = world.boxes();
            for (std::size_t r = 0; r < ropes.size(); ++r) {
                if (!alive[r]) continue;
                const Driven& d = ropes[r];
                const auto& rope = world.rope(d.id);
                ++report.ropeFrames;
                report.maxBends = std::max<std::uint64_t>(report.maxBends, rope.bends().size());
                auto where = [&] {
                    return "cave " + std::to_string(report.maps) + " rope " + std::to_string(d.id.index) + " frame " +
                           std::to_string(f) + ": ";
                };
                const Vec2<float> a{Tr::toFloat(rope.endA().position.x), Tr::toFloat(rope.endA().position.y)};
                const Vec2<float> b{Tr::toFloat(rope.endB().position.x), Tr::toFloat(rope.endB().position.y)};
                if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(b.x) || !std::isfinite(b.y)) {
                    ++report.violations[0];
                    if (report.firstProblems.size() < 10) report.firstProblems.push_back(where() + "non-finite end");
                    continue;
                }
                for (const auto& v : checkRope(map, boxes, rope)) {
                    if (v.invariant == 4)
                        ++report.endsInSolid;
                    else
                        ++report.violations[v.invariant];
                    if (report.firstProblems.size() < 10)
                        report.firstProblems.push_back(where() + v.what + " | " + sceneText(rope, boxes));
                }
                std::vector<std::string> judged;
                if constexpr (std::is_same_v<T, Fixed>) {
                    if (def.judgeFixed) judged = def.judgeFixed(map, boxes, rope);
                } else {
                    if (def.judgeFloat) judged = def.judgeFloat(map, boxes, rope);
                }
                for (const std::string& what : judged) {
                    ++report.judged;
                    if (report.firstProblems.size() < 10) report.firstProblems.push_back(where() + what);
                }
            }
        }
        for (std::size_t r = 0; r < ropes.size(); ++r) {
            if (!alive[r]) continue;
            const auto& st = world.rope(ropes[r].id).stats();
            report.wraps += st.wraps;
            report.unwraps += st.unwraps;
            report.endBlocks += st.endBlocks;
        }
    }
    return report;
}

} // namespace

Result<StressReport> runStress(const StressDef& def) {
    if (def.ropes <= 0 || def.ropes > 1000000) return Error{"stress: the number of ropes must be in [1, 1000000]"};
    if (def.frames < 0 || def.frames > 100000000)
        return Error{"stress: the number of frames must be in [0, 100000000]"};
    if (!std::isfinite(def.speedMax) || !(def.speedMax > 0.0f) || def.speedMax > 100000.0f)
        return Error{"stress: --speed-max must be in (0, 100000] px/frame"};
    if (def.ropesPerMap <= 0) return Error{"stress: ropes per map must be above 0"};
    if (!std::isfinite(def.slopes) || def.slopes < 0.0 || def.slopes > 1.0)
        return Error{"stress: --slopes must be a chance in [0, 1]"};
    if (def.boxes < 0 || def.boxes > 64) return Error{"stress: --boxes must be in [0, 64]"};
    if (!std::isfinite(def.boxSpeed) || !(def.boxSpeed > 0.0f) || def.boxSpeed > 100000.0f)
        return Error{"stress: --box-speed must be in (0, 100000] px/frame"};
    if (def.boxes > 0 || def.fixedPoint)
        return def.fixedPoint ? runBoxedStress<Fixed>(def) : runBoxedStress<float>(def);
    StressReport report;
    Random rng(def.seed);
    int made = 0;
    while (made < def.ropes) {
        auto cave = drawCave(rng, def);
        if (!cave) return cave.error();
        auto wm = World::create(WorldDef<float>{}, std::move(cave).value());
        if (!wm) return wm.error();
        World world = std::move(wm).value();
        ++report.maps;
        const TileMap& map = *world.map();
        std::vector<Driven> ropes;
        const int here = std::min(def.ropesPerMap, def.ropes - made);
        for (int r = 0; r < here; ++r) {
            Kind kind = Kind::Swing;
            auto drawn = drawRope(map, rng, def, report.maps, kind);
            if (!drawn) return drawn.error();
            RopeDef<float> rd = std::move(drawn).value();
            auto id = world.createRope(rd);
            if (!id) return Error{"stress: " + id.error().message};
            ropes.push_back({id.value(), kind, rd.length, static_cast<float>(rng.uniform(0, 6.28)),
                             rng.uniform(0, 2 * M_PI), static_cast<float>(rng.uniform(0.5, def.speedMax))});
        }
        made += here;
        const StepContext<float> ctx = world.context();
        for (int f = 0; f < def.frames; ++f) {
            for (auto& d : ropes) {
                Rope& rope = world.rope(d.id);
                if (d.kind == Kind::Reel) {
                    const float target =
                        d.baseLength * (1.0f + 0.6f * std::sin(d.phase + 0.02f * static_cast<float>(f)));
                    (void)world.setLength(d.id, std::max(2.0f, target));
                }
                if (d.kind == Kind::Driven) {
                    // End B is carried (a player running, teleport-fast at times), the solve on top.
                    d.heading += rng.uniform(-0.5, 0.5);
                    const Vec2<float> b = rope.endB().position;
                    const Vec2<float> target{static_cast<float>(b.x + d.speed * std::cos(d.heading)),
                                             static_cast<float>(b.y + d.speed * std::sin(d.heading))};
                    const auto moved = world.driveEnd(d.id, RopeEnd::B, target);
                    if (!moved || !(moved.value() == target)) d.heading += M_PI * rng.uniform(0.5, 1.5);
                    rope.solve(ctx);
                } else {
                    rope.step(ctx);
                }
                ++report.ropeFrames;
                report.maxBends = std::max<std::uint64_t>(report.maxBends, rope.bends().size());
                const Vec2<float> a = rope.endA().position, b = rope.endB().position;
                if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(b.x) || !std::isfinite(b.y)) {
                    ++report.violations[0];
                    if (report.firstProblems.size() < 10)
                        report.firstProblems.push_back("cave " + std::to_string(report.maps) + " frame " +
                                                       std::to_string(f) + ": non-finite end position");
                    continue;
                }
                if (pointInSolid(map, {a.x, a.y}) || pointInSolid(map, {b.x, b.y})) {
                    ++report.endsInSolid;
                    if (report.firstProblems.size() < 10)
                        report.firstProblems.push_back("cave " + std::to_string(report.maps) + " frame " +
                                                       std::to_string(f) + ": an end is inside a solid tile");
                }
                for (const auto& v : checkRope(map, rope)) {
                    ++report.violations[v.invariant];
                    if (report.firstProblems.size() < 10)
                        report.firstProblems.push_back("cave " + std::to_string(report.maps) + " rope " +
                                                       std::to_string(d.id.index) + " frame " + std::to_string(f) +
                                                       ": " + v.what);
                }
            }
        }
        for (auto& d : ropes) {
            const auto& st = world.rope(d.id).stats();
            report.wraps += st.wraps;
            report.unwraps += st.unwraps;
            report.endBlocks += st.endBlocks;
        }
    }
    return report;
}

} // namespace umirope
