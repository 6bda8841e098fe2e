#include "umirope_tools/stress.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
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
    rd.kindA = kind != Kind::BothFree ? EndKind::Hooked : EndKind::Free;
    const double throwAngle = rng.uniform(0, 2 * M_PI);
    const double throwSpeed = rng.uniform(0, def.speedMax);
    rd.velocityB = {static_cast<float>(throwSpeed * std::cos(throwAngle)),
                    static_cast<float>(throwSpeed * std::sin(throwAngle))};
    if (kind == Kind::BothFree)
        rd.velocityA = {static_cast<float>(rng.uniform(-def.speedMax, def.speedMax) * 0.5),
                        static_cast<float>(rng.uniform(-def.speedMax, def.speedMax) * 0.5)};
    return rd;
}

// The fastest drive, throw or box under --fixed, px/frame: a velocity and the cave position it
// is taken from must both fit in Q16.16's ±32768 px, so half of that range.
constexpr float kFixedSpeedMax = 16384.0f;

// A setting as the user typed it: 40000, not 40000.000000.
std::string numberText(float v) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", static_cast<double>(v));
    return text;
}

template <class T>
Vec2<T> toScalar(Vec2<float> v) {
    return {ScalarTraits<T>::fromFloat(v.x), ScalarTraits<T>::fromFloat(v.y)};
}

template <class T>
Vec2<T> toScalar(Vec2<double> v) {
    return toScalar<T>(Vec2<float>{static_cast<float>(v.x), static_cast<float>(v.y)});
}

// A world on the run's next cave.
template <class T>
Result<BasicWorld<T>> nextWorld(Random& rng, const StressDef& def) {
    auto cave = drawCave(rng, def);
    if (!cave) return cave.error();
    return BasicWorld<T>::create(WorldDef<T>{}, std::move(cave).value());
}

// Draws `count` ropes for cave `mapIndex` and creates them in world, with how each is driven.
// lockDriven: a driven end B is locked, for a world that steps it (World::step); the run without
// boxes solves a driven rope itself and leaves the end free.
template <class T>
Status placeRopes(BasicWorld<T>& world, Random& rng, const StressDef& def, int mapIndex, int count, bool lockDriven,
                  std::vector<Driven>& ropes) {
    using Tr = ScalarTraits<T>;
    for (int r = 0; r < count; ++r) {
        Kind kind = Kind::Swing;
        auto drawn = drawRope(*world.map(), rng, def, mapIndex, kind);
        if (!drawn) return drawn.error();
        const RopeDef<float> rd = std::move(drawn).value();
        RopeDef<T> td;
        td.endA = toScalar<T>(rd.endA);
        td.endB = toScalar<T>(rd.endB);
        td.length = Tr::fromFloat(rd.length);
        td.stiffness = Tr::fromFloat(rd.stiffness);
        td.metric = rd.metric;
        td.mode = rd.mode;
        td.friction = Tr::fromFloat(rd.friction);
        td.kindA = rd.kindA;
        td.kindB = lockDriven && kind == Kind::Driven ? EndKind::Driven : EndKind::Free;
        td.velocityA = toScalar<T>(rd.velocityA);
        td.velocityB = toScalar<T>(rd.velocityB);
        auto id = world.createRope(td);
        if (!id) return Error{"stress: " + id.error().message};
        ropes.push_back({id.value(), kind, rd.length, static_cast<float>(rng.uniform(0, 6.28)),
                         rng.uniform(0, 2 * M_PI), static_cast<float>(rng.uniform(0.5, def.speedMax))});
    }
    return {};
}

// One frame of what the run does to a rope before it steps: a reeling rope's set length follows
// its sine; a driven rope's end B is carried (a player running, teleport-fast at times) and turns
// when something stops it. The turns are drawn from rng.
template <class T>
void driveRope(BasicWorld<T>& world, Driven& d, int frame, Random& rng) {
    using Tr = ScalarTraits<T>;
    if (d.kind == Kind::Reel) {
        const float target = d.baseLength * (1.0f + 0.6f * std::sin(d.phase + 0.02f * static_cast<float>(frame)));
        (void)world.setLength(d.id, Tr::fromFloat(std::max(2.0f, target)));
    }
    if (d.kind == Kind::Driven) {
        d.heading += rng.uniform(-0.5, 0.5);
        const auto& rope = world.rope(d.id);
        const Vec2<float> b{Tr::toFloat(rope.endB().position.x), Tr::toFloat(rope.endB().position.y)};
        const Vec2<T> target = toScalar<T>(Vec2<float>{static_cast<float>(b.x + d.speed * std::cos(d.heading)),
                                                       static_cast<float>(b.y + d.speed * std::sin(d.heading))});
        const auto moved = world.driveEnd(d.id, RopeEnd::B, target);
        if (!moved || !(moved.value().stopped == target)) d.heading += M_PI * rng.uniform(0.5, 1.5);
    }
}

// A rope's counts at the end of its cave.
template <class R>
void addStats(StressReport& report, const R& rope) {
    const auto& st = rope.stats();
    report.wraps += st.wraps;
    report.unwraps += st.unwraps;
    report.endBlocks += st.endBlocks;
}

// --- The run without boxes ------------------------------------------------------------------

// Checks one rope after its step, as the run without boxes always has (tiles only).
void checkUnboxed(const TileMap& map, const Rope& rope, RopeId id, int mapIndex, int f, StressReport& report) {
    ++report.ropeFrames;
    report.maxBends = std::max<std::uint64_t>(report.maxBends, rope.bends().size());
    const Vec2<float> a = rope.endA().position, b = rope.endB().position;
    if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(b.x) || !std::isfinite(b.y)) {
        ++report.violations[0];
        if (report.firstProblems.size() < 10)
            report.firstProblems.push_back("cave " + std::to_string(mapIndex) + " frame " + std::to_string(f) +
                                           ": non-finite end position");
        return;
    }
    if (pointInSolid(map, {a.x, a.y}) || pointInSolid(map, {b.x, b.y})) {
        ++report.endsInSolid;
        if (report.firstProblems.size() < 10)
            report.firstProblems.push_back("cave " + std::to_string(mapIndex) + " frame " + std::to_string(f) +
                                           ": an end is inside a solid tile");
    }
    for (const auto& v : checkRope(map, rope)) {
        ++report.violations[v.invariant];
        if (report.firstProblems.size() < 10)
            report.firstProblems.push_back("cave " + std::to_string(mapIndex) + " rope " + std::to_string(id.index) +
                                           " frame " + std::to_string(f) + ": " + v.what);
    }
}

// The run without boxes: each rope is stepped (or, driven, solved) by hand and checked at once.
Result<StressReport> runUnboxedStress(const StressDef& def) {
    StressReport report;
    Random rng(def.seed);
    for (int made = 0; made < def.ropes;) {
        auto wm = nextWorld<float>(rng, def);
        if (!wm) return wm.error();
        World world = std::move(wm).value();
        ++report.maps;
        std::vector<Driven> ropes;
        const int here = std::min(def.ropesPerMap, def.ropes - made);
        if (auto ok = placeRopes(world, rng, def, report.maps, here, false, ropes); !ok) return ok.error();
        made += here;
        const StepContext<float> ctx = world.context();
        for (int f = 0; f < def.frames; ++f)
            for (Driven& d : ropes) {
                driveRope(world, d, f, rng);
                Rope& rope = world.rope(d.id);
                if (d.kind == Kind::Driven)
                    rope.solve(ctx); // end B was carried (driveRope), the solve on top
                else
                    rope.step(ctx);
                checkUnboxed(*world.map(), rope, d.id, report.maps, f, report);
            }
        for (const Driven& d : ropes) addStats(report, world.rope(d.id));
    }
    return report;
}

// --- Boxed runs: what they share ----------------------------------------------------------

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

// The ropes of one boxed cave as a run goes: cutAt[r] is the frame the world cut ropes[r] on, or
// −1 while it lives. run prefixes its problems ("" for the run asked for).
struct CaveRopes {
    std::vector<Driven> ropes;
    std::vector<int> cutAt;
    std::vector<std::string> cutWhy; // the cut's reason and place (World::cuts)
    int cave = 0;
    std::string run;
    bool alive(std::size_t r) const { return cutAt[r] < 0; }
};

// Marks and counts the ropes the world's last step (or stepBoxes) cut.
template <class T>
void takeCuts(const BasicWorld<T>& world, CaveRopes& c, int frame, StressReport& report) {
    for (const RopeCut<T>& cut : world.cuts())
        for (std::size_t r = 0; r < c.ropes.size(); ++r)
            if (c.alive(r) && c.ropes[r].id == cut.rope) {
                c.cutAt[r] = frame;
                if (c.cutWhy.size() < c.ropes.size()) c.cutWhy.resize(c.ropes.size());
                c.cutWhy[r] = std::string(describe(cut.reason)) + " at (" +
                              std::to_string(ScalarTraits<T>::toFloat(cut.point.x)) + ", " +
                              std::to_string(ScalarTraits<T>::toFloat(cut.point.y)) + ")";
                ++report.cut;
            }
}

// Checks one live rope after a frame: the checker against the tiles and the boxes, then
// StressDef's judge.
template <class T>
void checkBoxed(const BasicWorld<T>& world, const CaveRopes& c, std::size_t r, int f, const StressDef& def,
                StressReport& report) {
    using Tr = ScalarTraits<T>;
    const TileMap& map = *world.map();
    const auto boxes = world.boxes();
    const auto& rope = world.rope(c.ropes[r].id);
    ++report.ropeFrames;
    report.maxBends = std::max<std::uint64_t>(report.maxBends, rope.bends().size());
    auto where = [&] {
        return c.run + "cave " + std::to_string(c.cave) + " rope " + std::to_string(c.ropes[r].id.index) + " frame " +
               std::to_string(f) + ": ";
    };
    const Vec2<float> a{Tr::toFloat(rope.endA().position.x), Tr::toFloat(rope.endA().position.y)};
    const Vec2<float> b{Tr::toFloat(rope.endB().position.x), Tr::toFloat(rope.endB().position.y)};
    if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(b.x) || !std::isfinite(b.y)) {
        ++report.violations[0];
        if (report.firstProblems.size() < 10) report.firstProblems.push_back(where() + "non-finite end");
        return;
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

// After the frame: the cuts, then every live rope checked.
template <class T>
void endFrame(const BasicWorld<T>& world, CaveRopes& c, int f, const StressDef& def, StressReport& report) {
    takeCuts(world, c, f, report);
    for (std::size_t r = 0; r < c.ropes.size(); ++r)
        if (c.alive(r)) checkBoxed(world, c, r, f, def, report);
}

// A cave's ropes placed in a new boxed world, alive.
template <class T>
Result<BasicWorld<T>> boxedCave(Random& rng, const StressDef& def, int made, StressReport& report, CaveRopes& c) {
    auto wm = nextWorld<T>(rng, def);
    if (!wm) return wm.error();
    BasicWorld<T> world = std::move(wm).value();
    c.cave = ++report.maps;
    const int here = std::min(def.ropesPerMap, def.ropes - made);
    if (auto ok = placeRopes(world, rng, def, c.cave, here, true, c.ropes); !ok) return ok.error();
    c.cutAt.assign(c.ropes.size(), -1);
    return world;
}

// --- Boxes on random paths, through tiles too ---------------------------------------------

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

// The boxes, where they meet no rope and no tile (createBox refuses the rest).
template <class T>
std::vector<Mover> placeMovers(BasicWorld<T>& world, Random& boxRng, const StressDef& def, StressReport& report) {
    std::vector<Mover> movers;
    for (int b = 0; b < def.boxes; ++b)
        for (int tries = 0; tries < 200; ++tries) {
            Mover m;
            m.size = {std::floor(boxRng.uniform(8, 49)), std::floor(boxRng.uniform(8, 49))};
            m.at = waypoint(*world.map(), m.size, boxRng);
            auto id = world.createBox(BoxDef<T>{toScalar<T>(m.at), toScalar<T>(m.size)});
            if (!id) continue;
            m.id = id.value();
            m.to = waypoint(*world.map(), m.size, boxRng);
            m.speed = boxRng.uniform(0.01, 1.0) * def.boxSpeed;
            movers.push_back(m);
            ++report.boxes;
            break;
        }
    return movers;
}

// One frame of each box's leg (moveBox); a box at its waypoint draws the next leg.
template <class T>
Status stepMovers(BasicWorld<T>& world, std::vector<Mover>& movers, Random& boxRng, const StressDef& def) {
    for (Mover& m : movers) {
        const double dx = m.to.x - m.at.x, dy = m.to.y - m.at.y, dist = std::hypot(dx, dy);
        if (dist <= m.speed) {
            m.at = m.to;
            m.to = waypoint(*world.map(), m.size, boxRng);
            m.speed = boxRng.uniform(0.01, 1.0) * def.boxSpeed;
        } else {
            m.at = {m.at.x + dx / dist * m.speed, m.at.y + dy / dist * m.speed};
        }
        const Status moved = world.moveBox(m.id, toScalar<T>(m.at));
        if (!moved) return Error{"stress: moveBox: " + moved.error().message};
    }
    return {};
}

// Up to def.tileEdits cells of the world changed, each with chance 1/8 a frame, next to a point of
// a live rope (its own tile or one of the eight round it): a solid one made empty, or (one time
// in 16 it is empty) given a random shape (World::setTile). Mostly removals, so the ropes
// live long enough to wrap what is left and to lose it again; a placed tile often cuts.
template <class T>
Status editTiles(BasicWorld<T>& world, const CaveRopes& c, Random& editRng, const StressDef& def,
                 StressReport& report) {
    using Tr = ScalarTraits<T>;
    std::vector<Vec2<T>> pts;
    for (int k = 0; k < def.tileEdits; ++k) {
        if (editRng.below(8) != 0) continue;
        std::vector<std::size_t> live;
        for (std::size_t r = 0; r < c.ropes.size(); ++r)
            if (c.alive(r) && world.contains(c.ropes[r].id)) live.push_back(r);
        if (live.empty()) return {};
        world.rope(c.ropes[live[editRng.below(live.size())]].id).points(pts);
        const Vec2<T> p = pts[editRng.below(pts.size())];
        const int ts = world.map()->tileSize();
        const int cx = static_cast<int>(std::floor(Tr::toFloat(p.x) / ts)) + static_cast<int>(editRng.below(3)) - 1;
        const int cy = static_cast<int>(std::floor(Tr::toFloat(p.y) / ts)) + static_cast<int>(editRng.below(3)) - 1;
        if (cx < 0 || cy < 0 || cx >= world.map()->width() || cy >= world.map()->height()) continue;
        const bool solid = world.map()->shape(cx, cy) != TileShape::Empty;
        if (!solid && editRng.below(16) != 0) continue;
        const auto next = solid ? TileShape::Empty : static_cast<TileShape>(1 + editRng.below(kTileShapeCount - 1));
        const std::size_t before = world.cuts().size();
        if (Status ok = world.setTile(cx, cy, next); !ok) return Error{"stress: setTile: " + ok.error().message};
        ++report.tileEdits;
        report.tileCuts += world.cuts().size() - before;
    }
    return {};
}

// The stress run with moving boxes, in float or Q16.16: the caves and ropes are the ones the
// run without boxes makes from the seed (the same draws), the boxes come from their own stream.
// Every frame moves each box one step of its leg (moveBox), then World::step() moves the boxes
// and steps every rope; driven ropes have their end B locked and driven before the step.
template <class T>
Result<StressReport> runBoxedStress(const StressDef& def) {
    StressReport report;
    Random rng(def.seed);
    Random boxRng(def.seed ^ 0xB0C5B0C5B0C5B0C5ull);
    Random editRng(def.seed ^ 0xED175ED175ED175Eull);
    for (int made = 0; made < def.ropes; made += def.ropesPerMap) {
        CaveRopes c;
        auto wm = boxedCave<T>(rng, def, made, report, c);
        if (!wm) return wm.error();
        BasicWorld<T> world = std::move(wm).value();
        std::vector<Mover> movers = placeMovers(world, boxRng, def, report);
        for (int f = 0; f < def.frames; ++f) {
            if (auto ok = stepMovers(world, movers, boxRng, def); !ok) return ok.error();
            for (std::size_t r = 0; r < c.ropes.size(); ++r)
                if (c.alive(r)) driveRope(world, c.ropes[r], f, rng);
            world.step();
            if (auto ok = editTiles(world, c, editRng, def, report); !ok) return ok.error();
            endFrame(world, c, f, def, report);
        }
        for (std::size_t r = 0; r < c.ropes.size(); ++r)
            if (c.alive(r)) addStats(report, world.rope(c.ropes[r].id));
    }
    return report;
}

// --- Fair boxes: free lanes, judged against sub-steps -------------------------------------

// A box of `size` px whose top-left goes from `from` to `to` in a straight line, px.
struct Leg {
    Vec2<double> from, to, size;
};

// Whether the extents two legs sweep come within gap px of each other, measured per axis (so a
// Euclidean gap a little over gap px may count as meeting: the test errs towards "meet"). The
// boxes overlap when the difference of their top-lefts lies in an axis-aligned box D; over the
// two motions that difference fills a parallelogram, tested against D on the 4 axes that can
// separate them.
bool legsMeet(const Leg& a, const Leg& b, double gap) {
    const Vec2<double> lo{-a.size.x - gap, -a.size.y - gap}, hi{b.size.x + gap, b.size.y + gap};
    const Vec2<double> quad[4] = {a.from - b.from, a.to - b.from, a.from - b.to, a.to - b.to};
    const Vec2<double> da = a.to - a.from, db = b.to - b.from;
    const Vec2<double> axes[4] = {{1.0, 0.0}, {0.0, 1.0}, {-da.y, da.x}, {-db.y, db.x}};
    for (const Vec2<double> axis : axes) {
        if (axis.x == 0.0 && axis.y == 0.0) continue; // a leg that does not move has no edge
        double qlo = 1e300, qhi = -1e300, dlo = 1e300, dhi = -1e300;
        for (const Vec2<double> q : quad) {
            qlo = std::min(qlo, q.x * axis.x + q.y * axis.y);
            qhi = std::max(qhi, q.x * axis.x + q.y * axis.y);
        }
        for (const Vec2<double> d : {lo, hi, Vec2<double>{lo.x, hi.y}, Vec2<double>{hi.x, lo.y}}) {
            dlo = std::min(dlo, d.x * axis.x + d.y * axis.y);
            dhi = std::max(dhi, d.x * axis.x + d.y * axis.y);
        }
        if (qhi < dlo || dhi < qlo) return false;
    }
    return true;
}

// Whether a leg's swept extent comes within gap px of a solid tile (a slope counted whole) or
// leaves the map.
bool legMeetsTiles(const TileMap& map, const Leg& leg, double gap) {
    const double ts = map.tileSize();
    const double x0 = std::min(leg.from.x, leg.to.x) - gap, x1 = std::max(leg.from.x, leg.to.x) + leg.size.x + gap;
    const double y0 = std::min(leg.from.y, leg.to.y) - gap, y1 = std::max(leg.from.y, leg.to.y) + leg.size.y + gap;
    if (x0 < 0.0 || y0 < 0.0 || x1 > map.width() * ts || y1 > map.height() * ts) return true;
    for (int cy = static_cast<int>(std::floor(y0 / ts)); cy <= static_cast<int>(std::floor(y1 / ts)); ++cy)
        for (int cx = static_cast<int>(std::floor(x0 / ts)); cx <= static_cast<int>(std::floor(x1 / ts)); ++cx) {
            if (!map.solid(cx, cy)) continue;
            const Vec2<double> at{cx * ts, cy * ts};
            if (legsMeet(leg, Leg{at, at, {ts, ts}}, gap)) return true;
        }
    return false;
}

// A fair box's lane: it goes round its waypoints (px, top-left) in a loop at --box-speed; the
// legs between them keep kLaneGap px from every tile and every other lane.
struct Lane {
    BoxId id;
    Vec2<double> size;                   // px
    std::vector<Vec2<double>> waypoints; // 2 (back and forth) or 3 (a triangle), px
    std::vector<Leg> legs() const {
        std::vector<Leg> out;
        const std::size_t n = waypoints.size() == 2 ? 1 : waypoints.size();
        for (std::size_t k = 0; k < n; ++k) out.push_back({waypoints[k], waypoints[(k + 1) % waypoints.size()], size});
        return out;
    }
};

constexpr double kLaneGap = 1.0; // px a lane keeps from the tiles and the other lanes

// A random lane for the cave, or none when it meets a tile or a lane already placed.
std::optional<Lane> drawLane(const TileMap& map, Random& boxRng, const std::vector<Lane>& placed) {
    Lane lane;
    lane.size = {std::floor(boxRng.uniform(8, 33)), std::floor(boxRng.uniform(8, 33))};
    lane.waypoints.push_back(waypoint(map, lane.size, boxRng));
    const int n = 2 + static_cast<int>(boxRng.below(2));
    for (int k = 1; k < n; ++k) {
        const double angle = boxRng.uniform(0, 2 * M_PI), reach = boxRng.uniform(16, 160);
        const Vec2<double> p = lane.waypoints.back();
        lane.waypoints.push_back(
            {std::floor(p.x + reach * std::cos(angle)), std::floor(p.y + reach * std::sin(angle))});
    }
    for (const Leg& leg : lane.legs()) {
        if (legMeetsTiles(map, leg, kLaneGap)) return std::nullopt;
        for (const Lane& other : placed)
            for (const Leg& o : other.legs())
                if (legsMeet(leg, o, kLaneGap)) return std::nullopt;
    }
    return lane;
}

// The fair boxes: each in a lane of its own, made where it meets no rope (createBox refuses the
// rest); a cave with no room for one has fewer.
template <class T>
std::vector<Lane> placeLanes(BasicWorld<T>& world, Random& boxRng, const StressDef& def, StressReport& report) {
    std::vector<Lane> lanes;
    for (int b = 0; b < def.boxes; ++b)
        for (int tries = 0; tries < 400; ++tries) {
            std::optional<Lane> lane = drawLane(*world.map(), boxRng, lanes);
            if (!lane) continue;
            auto id = world.createBox(BoxDef<T>{toScalar<T>(lane->waypoints[0]), toScalar<T>(lane->size)});
            if (!id) continue;
            lane->id = id.value();
            lanes.push_back(std::move(*lane));
            ++report.boxes;
            break;
        }
    return lanes;
}

// Where a fair box is (px, top-left) and the waypoint it heads for.
struct LaneMover {
    Vec2<double> at;
    std::size_t next = 1;
};

// One frame of a fair box along its lane: at most `speed` px, stopping at a waypoint.
void advance(const Lane& lane, LaneMover& m, double speed) {
    const Vec2<double> to = lane.waypoints[m.next];
    const double dx = to.x - m.at.x, dy = to.y - m.at.y, dist = std::hypot(dx, dy);
    if (dist <= speed) {
        m.at = to;
        m.next = (m.next + 1) % lane.waypoints.size();
    } else {
        m.at = {m.at.x + dx / dist * speed, m.at.y + dy / dist * speed};
    }
}

// One cave of the fair run, from the same start, with every box move split into subSteps equal
// parts (World::stepBoxes after each but the last, World::step after it). The ropes are driven
// first, each from its own stream (seeded from driveSeed), so a rope cut in one run and not the
// other leaves the other ropes' drives the same. Returns the frame each rope was cut on, or −1.
template <class T>
Result<CaveRopes> runFairCave(BasicWorld<T> world, CaveRopes c, const std::vector<Lane>& lanes, std::uint64_t driveSeed,
                              int subSteps, const StressDef& def, StressReport& report) {
    Random seeder(driveSeed);
    std::vector<Random> streams;
    for (std::size_t r = 0; r < c.ropes.size(); ++r) streams.emplace_back(seeder.next());
    std::vector<LaneMover> movers;
    for (const Lane& lane : lanes) movers.push_back({lane.waypoints[0], 1});
    for (int f = 0; f < def.frames; ++f) {
        for (std::size_t r = 0; r < c.ropes.size(); ++r)
            if (c.alive(r)) driveRope(world, c.ropes[r], f, streams[r]);
        std::vector<Vec2<double>> from;
        for (std::size_t i = 0; i < lanes.size(); ++i) {
            from.push_back(movers[i].at);
            advance(lanes[i], movers[i], def.boxSpeed);
        }
        for (int k = 1; k <= subSteps; ++k) {
            const double t = static_cast<double>(k) / subSteps;
            for (std::size_t i = 0; i < lanes.size(); ++i) {
                const Vec2<double> at = k == subSteps ? movers[i].at : from[i] + (movers[i].at - from[i]) * t;
                const Status moved = world.moveBox(lanes[i].id, toScalar<T>(at));
                if (!moved) return Error{"stress: moveBox: " + moved.error().message};
            }
            if (k == subSteps) break;
            world.stepBoxes();
            takeCuts(world, c, f, report);
        }
        world.step();
        endFrame(world, c, f, def, report);
    }
    for (std::size_t r = 0; r < c.ropes.size(); ++r)
        if (c.alive(r)) addStats(report, world.rope(c.ropes[r].id));
    return c;
}

// The reference's broken checks, added to the run's (its problems already name it).
void addBroken(StressReport& into, const StressReport& from) {
    for (int i = 0; i < 4; ++i) into.violations[i] += from.violations[i];
    into.endsInSolid += from.endsInSolid;
    into.judged += from.judged;
    for (const std::string& p : from.firstProblems)
        if (into.firstProblems.size() < 10) into.firstProblems.push_back(p);
}

// Counts the coarse run's spurious cuts: a rope the reference did not cut by the same frame.
void countSpurious(const CaveRopes& c, const std::vector<int>& coarse, const std::vector<int>& fine,
                   StressReport& report) {
    for (std::size_t r = 0; r < coarse.size(); ++r) {
        if (coarse[r] < 0 || (fine[r] >= 0 && fine[r] <= coarse[r])) continue;
        ++report.spurious;
        if (report.firstSpurious.size() >= 10) continue;
        report.firstSpurious.push_back(
            "cave " + std::to_string(c.cave) + " rope " + std::to_string(c.ropes[r].id.index) + " cut on frame " +
            std::to_string(coarse[r]) + (r < c.cutWhy.size() ? " (" + c.cutWhy[r] + ")" : std::string()) +
            ", the reference " + (fine[r] < 0 ? "never" : "on frame " + std::to_string(fine[r])));
    }
}

// The fair stress run (StressDef::fairBoxes): the same caves and ropes as the boxed run, boxes in
// free lanes, each cave run twice from the same start: as asked, and as the reference with every
// box move in kReferenceSubSteps.
template <class T>
Result<StressReport> runFairStress(const StressDef& def) {
    StressReport report, fine;
    Random rng(def.seed);
    Random boxRng(def.seed ^ 0xB0C5B0C5B0C5B0C5ull);
    Random driveRng(def.seed ^ 0xD21E5D21E5D21E5Dull);
    for (int made = 0; made < def.ropes; made += def.ropesPerMap) {
        CaveRopes c;
        auto wm = boxedCave<T>(rng, def, made, report, c);
        if (!wm) return wm.error();
        const std::vector<Lane> lanes = placeLanes(wm.value(), boxRng, def, report);
        const std::uint64_t driveSeed = driveRng.next();
        auto coarse = runFairCave(wm.value(), c, lanes, driveSeed, 1, def, report);
        if (!coarse) return coarse.error();
        c.run = "reference: ";
        auto ref = runFairCave(wm.value(), c, lanes, driveSeed, kReferenceSubSteps, def, fine);
        if (!ref) return ref.error();
        // The spurious cuts are the coarse run's, with its reasons.
        countSpurious(coarse.value(), coarse.value().cutAt, ref.value().cutAt, report);
    }
    report.referenceCut = fine.cut;
    report.referenceRopeFrames = fine.ropeFrames;
    addBroken(report, fine);
    return report;
}

} // namespace

Status checkStressDef(const StressDef& def) {
    if (def.ropes <= 0 || def.ropes > 1000000) return Error{"stress: the number of ropes must be in [1, 1000000]"};
    if (def.frames < 0 || def.frames > 100000000)
        return Error{"stress: the number of frames must be in [0, 100000000]"};
    if (!std::isfinite(def.speedMax) || !(def.speedMax > 0.0f) || def.speedMax > 100000.0f)
        return Error{"stress: --speed-max must be in (0, 100000] px/frame"};
    if (def.ropesPerMap <= 0) return Error{"stress: ropes per map must be above 0"};
    if (!std::isfinite(def.slopes) || def.slopes < 0.0 || def.slopes > 1.0)
        return Error{"stress: --slopes must be a chance in [0, 1]"};
    if (def.boxes < 0 || def.boxes > 64) return Error{"stress: --boxes must be in [0, 64]"};
    if (def.tileEdits < 0 || def.tileEdits > 64) return Error{"stress: --tile-edits must be in [0, 64]"};
    if (def.fairBoxes && def.tileEdits > 0)
        return Error{"stress: --fair judges box moves against sub-steps; --tile-edits goes without it"};
    if (!std::isfinite(def.boxSpeed) || !(def.boxSpeed > 0.0f) || def.boxSpeed > 100000.0f)
        return Error{"stress: --box-speed must be in (0, 100000] px/frame"};
    if (def.fairBoxes && def.boxes == 0) return Error{"stress: --fair needs boxes to judge (--boxes N, N above 0)"};
    if (def.fixedPoint && (def.speedMax > kFixedSpeedMax || def.boxSpeed > kFixedSpeedMax))
        return Error{"stress: --fixed runs in Q16.16, whose values stop at 32768 px: --speed-max and --box-speed "
                     "must be at most 16384 px/frame there (got " +
                     numberText(def.speedMax) + " and " + numberText(def.boxSpeed) + ")"};
    return {};
}

Result<StressReport> runStress(const StressDef& def) {
    if (auto ok = checkStressDef(def); !ok) return ok.error();
    if (def.fairBoxes) return def.fixedPoint ? runFairStress<Fixed>(def) : runFairStress<float>(def);
    if (def.boxes > 0 || def.fixedPoint || def.tileEdits > 0)
        return def.fixedPoint ? runBoxedStress<Fixed>(def) : runBoxedStress<float>(def);
    return runUnboxedStress(def);
}

} // namespace umirope
