// Hostile input at the API edge: millions of random calls on worlds with maps, a share of them
// with values no caller should pass (NaN, ±inf, huge, denormals, negative lengths, stiffness 2,
// more bends than the ring holds). After every call: nothing non-finite entered the state, and a
// refused call (an error value) left the state exactly as it was.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <optional>
#include <type_traits>
#include <vector>

#include "umirope/bend_ring.hpp"
#include "umirope/snapshot.hpp"
#include "umirope/world.hpp"
#include "umirope_tools/cave.hpp"

namespace umirope {
namespace {

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_UNDEFINED__)
constexpr bool kSanitized = true; // ASan/UBSan make every call ~10x slower: run a tenth
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif

// Values a careless or malicious caller might pass, mixed with ordinary ones.
class Hostile {
public:
    explicit Hostile(std::uint64_t seed) : rng_(seed) {}

    Random& rng() { return rng_; }
    bool chance(double p) { return rng_.uniform() < p; }

    float nasty() {
        static const float kValues[] = {
            std::numeric_limits<float>::quiet_NaN(),
            -std::numeric_limits<float>::quiet_NaN(),
            std::numeric_limits<float>::infinity(),
            -std::numeric_limits<float>::infinity(),
            std::numeric_limits<float>::max(),
            -std::numeric_limits<float>::max(),
            std::numeric_limits<float>::denorm_min(),
            -std::numeric_limits<float>::denorm_min(),
            std::numeric_limits<float>::min(),
            1.0e30f,
            -1.0e30f,
            1.0e19f,
            16777216.0f,
            -16777216.0f,
            16777215.0f,
            0.0f,
            -0.0f,
            -1.0f,
            2.0f,
            1.0000001f,
            -0.0000001f,
        };
        return kValues[rng_.below(sizeof kValues / sizeof kValues[0])];
    }
    // Usually a value from [lo, hi), sometimes a hostile one.
    float value(float lo, float hi, double hostile = 0.25) {
        if (chance(hostile)) return nasty();
        return static_cast<float>(rng_.uniform(lo, hi));
    }
    Vec2<float> point(const TileMap& map, double hostile = 0.25) {
        const float w = static_cast<float>(map.width() * map.tileSize());
        const float h = static_cast<float>(map.height() * map.tileSize());
        return {value(-16.0f, w + 16.0f, hostile), value(-16.0f, h + 16.0f, hostile)};
    }
    int integer() {
        static const int kValues[] = {0,
                                      -1,
                                      1,
                                      8,
                                      4096,
                                      4097,
                                      65536,
                                      65537,
                                      1 << 20,
                                      -(1 << 30),
                                      std::numeric_limits<int>::max(),
                                      std::numeric_limits<int>::min()};
        if (chance(0.5)) return static_cast<int>(rng_.uniform(-4, 300));
        return kValues[rng_.below(sizeof kValues / sizeof kValues[0])];
    }

private:
    Random rng_;
};

bool finite(float v) { return std::isfinite(v); }
bool finite(Vec2<float> v) { return finite(v.x) && finite(v.y); }

// Everything a rope holds that a call could change, read through the public API.
template <class R>
struct RopeState {
    std::vector<float> values;
    std::vector<int> flags;

    explicit RopeState(const R& r) {
        auto put = [&](Vec2<float> v) {
            values.push_back(v.x);
            values.push_back(v.y);
        };
        for (RopeEnd e : {RopeEnd::A, RopeEnd::B}) {
            put(r.end(e).position);
            put(r.end(e).previous);
            values.push_back(r.end(e).inverseMass);
            flags.push_back(r.end(e).held() ? 1 : 0);
        }
        for (std::size_t i = 0; i < r.bends().size(); ++i) {
            put(r.bends()[i].point);
            flags.push_back(r.bends()[i].side);
        }
        values.push_back(r.length());
        values.push_back(r.stiffness());
        values.push_back(r.friction());
        values.push_back(r.innerLength());
        flags.push_back(static_cast<int>(r.metric()));
        flags.push_back(static_cast<int>(r.mode()));
        flags.push_back(static_cast<int>(r.bends().size()));
    }
    // Bitwise equality (so -0 and 0 differ and NaN equals itself).
    bool operator==(const RopeState& o) const {
        return flags == o.flags && values.size() == o.values.size() &&
               std::memcmp(values.data(), o.values.data(), values.size() * sizeof(float)) == 0;
    }
    bool allFinite() const {
        for (float v : values)
            if (!std::isfinite(v)) return false;
        return true;
    }
};

struct Tally {
    std::uint64_t calls = 0;
    std::uint64_t refused = 0;
    std::uint64_t nonFinite = 0;        // a call let a non-finite value into the state
    std::uint64_t changedOnRefusal = 0; // a refused call changed the state
    std::uint64_t silentError = 0;      // an error value without a message
    std::uint64_t ropesMade = 0;
    std::uint64_t steps = 0;
    std::uint64_t snapshotLoads = 0;   // loadSnapshot of a rewritten, resealed snapshot
    std::uint64_t snapshotsLoaded = 0; // of those, the ones that loaded (and were stepped)
    std::string first;

    void problem(const std::string& what) {
        if (first.empty()) first = what;
    }
};

// hammer's first call on a fresh world: TileMap::create with hostile sizes, which must refuse
// them or make exactly the map asked for.
void hammerMapCreate(Hostile& h, Tally& t) {
    const int w = h.integer(), hh = h.integer(), ts = h.integer();
    auto bad = TileMap::create(w, hh, ts);
    ++t.calls;
    if (!bad) {
        ++t.refused;
        if (bad.error().message.empty()) ++t.silentError;
    } else if (bad.value().width() != w || bad.value().height() != hh || bad.value().tileSize() != ts) {
        t.problem("TileMap::create made a map of another size");
        ++t.changedOnRefusal;
    }
}

// A fresh world: a cave of random size, sometimes with hostile gravity (which must be refused).
// Leaves `world` empty when World::create refused it.
template <class W>
void hammerWorld(Hostile& h, Tally& t, std::optional<W>& world) {
    CaveDef cd;
    cd.width = 8 + static_cast<int>(h.rng().below(40));
    cd.height = 8 + static_cast<int>(h.rng().below(30));
    cd.tileSize = h.chance(0.8) ? 8 : 1 + static_cast<int>(h.rng().below(32));
    cd.density = h.rng().uniform(0.2, 0.45);
    cd.smoothing = static_cast<int>(h.rng().below(4));
    hammerMapCreate(h, t);
    auto cave = randomCave(h.rng().next(), cd);
    ASSERT_TRUE(cave.ok()) << cave.error().message;
    WorldDef<float> wd;
    if (h.chance(0.1)) wd.gravity = {h.value(-1, 1, 0.8), h.value(-1, 1, 0.8)};
    auto made = W::create(wd, cave.value());
    ++t.calls;
    if (!made) {
        ++t.refused;
        if (made.error().message.empty()) ++t.silentError;
        return;
    }
    world.emplace(std::move(made).value());
    if (!finite(world->gravity())) {
        ++t.nonFinite;
        t.problem("World::create accepted a non-finite gravity");
    }
}

// Convex corners of the map, for ropes made with valid bends.
std::vector<Vec2<float>> convexCorners(const TileMap& map) {
    std::vector<Vec2<float>> corners;
    for (int vy = 0; vy <= map.height(); ++vy)
        for (int vx = 0; vx <= map.width(); ++vx)
            if (map.isConvexCorner(vx, vy))
                corners.push_back({static_cast<float>(vx * map.tileSize()), static_cast<float>(vy * map.tileSize())});
    return corners;
}

// createRope with a random, often hostile, definition.
template <class W>
void hammerCreateRope(Hostile& h, W& world, const std::vector<Vec2<float>>& corners, std::size_t bendCapacity,
                      Tally& t) {
    using R = typename W::RopeType;
    const TileMap& map = *world.map();
    RopeDef<float> d;
    d.endA = h.point(map, 0.1);
    if (h.chance(0.5) && !corners.empty()) {
        // Through a few real corners, sometimes more than a ring holds.
        const std::size_t n = h.chance(0.2) ? bendCapacity + 1 + h.rng().below(4) : 1 + h.rng().below(3);
        for (std::size_t i = 0; i < n; ++i) d.bends.push_back(corners[h.rng().below(corners.size())]);
        if (h.chance(0.1)) d.bends[h.rng().below(d.bends.size())] = {h.nasty(), h.nasty()};
    }
    d.endB = h.point(map, 0.1);
    d.velocityA = {h.value(-8, 8, 0.05), h.value(-8, 8, 0.05)};
    d.velocityB = {h.value(-8, 8, 0.05), h.value(-8, 8, 0.05)};
    d.length = h.value(1, 200, 0.15);
    d.stiffness = h.value(0, 1, 0.1);
    d.friction = h.value(0.95f, 1, 0.05);
    d.inverseMassA = h.value(0.1f, 4, 0.05);
    d.inverseMassB = h.value(0.1f, 4, 0.05);
    d.metric = static_cast<Metric>(h.rng().below(h.chance(0.02) ? 8 : 3));
    d.mode = static_cast<RopeMode>(h.rng().below(h.chance(0.02) ? 8 : 2));
    d.divide = h.chance(0.5) ? Divide::Exact : Divide::Table;
    d.kindA = h.chance(0.6) ? EndKind::Hooked : EndKind::Free;
    d.kindB = h.chance(0.2) ? EndKind::Hooked : EndKind::Free;
    const std::size_t before = world.ropeCount();
    auto id = world.createRope(d);
    if (!id) {
        ++t.refused;
        if (id.error().message.empty()) ++t.silentError;
        if (world.ropeCount() != before) {
            ++t.changedOnRefusal;
            t.problem("a refused createRope added a rope");
        }
    } else {
        ++t.ropesMade;
        const RopeState<R> s(world.rope(id.value()));
        if (!s.allFinite()) {
            ++t.nonFinite;
            t.problem("createRope accepted a definition that gives a non-finite state");
        }
    }
}

// A whole-world step: every rope must stay finite.
template <class W>
void hammerStep(Hostile& h, W& world, Tally& t) {
    using R = typename W::RopeType;
    const int n = 1 + static_cast<int>(h.rng().below(8));
    world.step(n);
    t.steps += static_cast<std::uint64_t>(n);
    for (const auto& r : world.ropes()) {
        const RopeState<R> s(r);
        if (!s.allFinite()) {
            ++t.nonFinite;
            t.problem("step() made a non-finite state");
            break;
        }
    }
}

// loadSnapshot of this world with one 4-byte word rewritten (often to a hostile float) and the
// checksum made right, as a crafted file would be. It is refused, or it loads a world that steps
// and stays finite. False when it did not (hammer stops there).
template <class W>
bool hammerSnapshot(Hostile& h, const W& world, Tally& t) {
    using R = typename W::RopeType;
    using Store = std::remove_cvref_t<decltype(world.ropes().begin()->bends())>;
    std::vector<std::uint8_t> bytes = saveSnapshot(world).value();
    const std::size_t header = 25, payload = bytes.size() - header - 8;
    const std::size_t at = header + h.rng().below(payload - 3);
    const std::uint32_t bits = h.chance(0.7) ? scalarBits(h.nasty()) : static_cast<std::uint32_t>(h.rng().next());
    for (std::size_t i = 0; i < 4; ++i) bytes[at + i] = static_cast<std::uint8_t>(bits >> (8 * i));
    auto loaded = loadSnapshot<float, Store>(detail::sealSnapshot<float, Store>(bytes.data() + header, payload));
    ++t.snapshotLoads;
    if (!loaded) {
        ++t.refused;
        if (loaded.error().message.empty()) {
            ++t.silentError;
            t.problem("loadSnapshot refused without a message");
        }
        return true;
    }
    ++t.snapshotsLoaded;
    W& back = loaded.value();
    back.step(4);
    for (const auto& r : back.ropes())
        if (!RopeState<R>(r).allFinite()) {
            ++t.nonFinite;
            t.problem("a loaded snapshot stepped to a non-finite state");
            return false;
        }
    return true;
}

// Call `op` (4 to 15) on a random rope of the world, with random, often hostile, arguments; its
// name goes to `what`.
template <class R>
Status hammerRopeCall(Hostile& h, R& rope, const TileMap& map, const StepContext<float>& ctx, std::uint64_t op,
                      const char*& what, Tally& t) {
    const RopeEnd end = h.chance(0.5) ? RopeEnd::A : RopeEnd::B;
    switch (op) {
    case 4:
    case 5:
        what = "setLength";
        return rope.setLength(h.value(1, 300, 0.5));
    case 6:
        what = "reel";
        return rope.reel(h.value(-20, 20, 0.4), h.value(0.5f, 10, 0.3));
    case 7:
        what = "setStiffness";
        return rope.setStiffness(h.value(0, 1, 0.6));
    case 8:
    case 9:
        what = "setVelocity";
        return rope.setVelocity(end, {h.value(-30, 30, 0.4), h.value(-30, 30, 0.4)});
    case 10:
    case 11: {
        what = "driveEnd";
        const Vec2<float> p = rope.end(end).position;
        const Vec2<float> target =
            h.chance(0.5) ? Vec2<float>{p.x + h.value(-60, 60, 0.3), p.y + h.value(-60, 60, 0.3)} : h.point(map, 0.3);
        auto r = rope.driveEnd(end, target, &map);
        if (!r) return r.error();
        if (!finite(r.value())) {
            ++t.nonFinite;
            t.problem("driveEnd returned a non-finite position");
        }
        return {};
    }
    case 12:
        what = "setLocked";
        (void)rope.setKind(end, h.chance(0.5) ? EndKind::Hooked : EndKind::Free);
        return {};
    case 13:
        what = "step";
        rope.step(ctx);
        ++t.steps;
        return {};
    case 14:
        what = "solve";
        rope.solve(ctx);
        return {};
    default:
        what = "integrate";
        rope.integrate(ctx);
        return {};
    }
}

// One call on a random rope: a refusal must say why and leave the rope as it was, and the rope
// must stay finite. False once a non-finite value got in (hammer stops there).
template <class W>
bool hammerRope(Hostile& h, W& world, std::uint64_t op, Tally& t) {
    using R = typename W::RopeType;
    R& rope = world.rope(world.ropeIds()[h.rng().below(world.ropeCount())]);
    const RopeState<R> before(rope);
    const char* what = "";
    const Status st = hammerRopeCall(h, rope, *world.map(), world.context(), op, what, t);
    const RopeState<R> after(rope);
    if (!st) {
        ++t.refused;
        if (st.error().message.empty()) {
            ++t.silentError;
            t.problem(std::string(what) + " refused without a message");
        }
        if (!(after == before)) {
            ++t.changedOnRefusal;
            t.problem(std::string(what) + " refused (" + st.error().message + ") but changed the rope");
        }
    }
    if (!after.allFinite()) {
        ++t.nonFinite;
        t.problem(std::string(what) + " let a non-finite value into the rope");
    }
    return t.nonFinite == 0; // one is enough to report; the rest would cascade
}

// Runs `calls` random calls on worlds of rope type W (a float world with a deque or a ring).
template <class W>
void hammer(std::uint64_t seed, std::uint64_t calls, std::size_t bendCapacity, Tally& t) {
    Hostile h(seed);
    std::uint64_t done = 0;
    while (done < calls) {
        // A fresh world every few thousand calls.
        std::optional<W> made;
        hammerWorld(h, t, made);
        if (::testing::Test::HasFatalFailure()) return;
        done += 2; // TileMap::create and World::create
        if (!made) continue;
        W& world = *made;
        const std::vector<Vec2<float>> corners = convexCorners(*world.map());
        const std::uint64_t budget = std::min<std::uint64_t>(calls - done, 2000 + h.rng().below(4000));
        for (std::uint64_t k = 0; k < budget; ++k, ++done) {
            ++t.calls;
            const std::uint64_t op = h.rng().below(world.ropeCount() == 0 ? 1 : 16);
            if (op == 0 || (op == 1 && world.ropeCount() < 12))
                hammerCreateRope(h, world, corners, bendCapacity, t);
            else if (op <= 3)
                hammerStep(h, world, t);
            else if (op == 15 && h.chance(0.1)) {
                if (!hammerSnapshot(h, world, t)) return;
            } else if (!hammerRope(h, world, op, t))
                return;
        }
    }
}

RopeDef<float> plainDef() {
    RopeDef<float> d{.endA = {0, 0}, .endB = {0, 50}, .length = 50, .kindA = EndKind::Hooked};
    return d;
}

bool says(const Status& st, const char* what) { return !st && st.error().message.find(what) != std::string::npos; }
template <class V>
bool says(const Result<V>& r, const char* what) {
    return !r.ok() && r.error().message.find(what) != std::string::npos;
}

TEST(HostileApi, CreateRefusesWhatWouldOverflowLater) {
    const float inf = std::numeric_limits<float>::infinity();
    const float nan = std::numeric_limits<float>::quiet_NaN();
    auto with = [](auto change) {
        RopeDef<float> d = plainDef();
        change(d);
        return Rope::create(d);
    };
    EXPECT_TRUE(Rope::create(plainDef()).ok());
    EXPECT_TRUE(says(with([&](auto& d) { d.endA.x = nan; }), "end A position is not finite"));
    EXPECT_TRUE(says(with([&](auto& d) { d.endB.y = -inf; }), "end B position is not finite"));
    EXPECT_TRUE(says(with([](auto& d) { d.length = 0; }), "length"));
    EXPECT_TRUE(says(with([](auto& d) { d.length = -5; }), "length"));
    EXPECT_TRUE(says(with([](auto& d) { d.length = 1.0e30f; }), "over 16777216 px"));
    EXPECT_TRUE(says(with([](auto& d) { d.stiffness = 2; }), "stiffness"));
    EXPECT_TRUE(says(with([](auto& d) { d.stiffness = -0.0001f; }), "stiffness"));
    EXPECT_TRUE(says(with([](auto& d) { d.velocityB = {1.0e30f, 0}; }), "velocity is over"));
    EXPECT_TRUE(says(with([](auto& d) { d.bends = {{1.0e30f, 0}}; }), "bend is over"));
    EXPECT_TRUE(says(with([](auto& d) { d.inverseMassA = std::numeric_limits<float>::max(); }), "inverse masses"));
    EXPECT_TRUE(says(with([](auto& d) { d.metric = static_cast<Metric>(7); }), "metric"));
    EXPECT_TRUE(says(with([](auto& d) { d.mode = static_cast<RopeMode>(9); }), "mode"));
    EXPECT_TRUE(says(with([](auto& d) { d.divide = static_cast<Divide>(5); }), "divide"));
    EXPECT_TRUE(Rope::create([] {
                    RopeDef<float> d = plainDef();
                    d.stiffness = std::numeric_limits<float>::denorm_min();
                    return d;
                }())
                    .ok())
        << "a denormal stiffness is inside [0, 1]";
    // More bends than the ring holds.
    RopeDef<float> many = plainDef();
    for (std::size_t i = 0; i <= kRetroBends; ++i) many.bends.push_back({float(i), float(i % 2)});
    auto ring = RingRope::create(many);
    EXPECT_TRUE(says(ring, "increase the store's capacity")) << (ring.ok() ? "" : ring.error().message);
    WorldDef<float> wd;
    wd.gravity = {0, 1.0e30f};
    EXPECT_TRUE(says(World::create(wd), "gravity is over"));
    wd.gravity = {nan, 0};
    EXPECT_TRUE(says(World::create(wd), "gravity is not finite"));
}

TEST(HostileApi, SettersRefuseAndKeepTheRope) {
    Rope rope = Rope::create(plainDef()).value();
    const RopeState<Rope> before(rope);
    EXPECT_TRUE(says(rope.setLength(std::numeric_limits<float>::quiet_NaN()), "length"));
    EXPECT_TRUE(says(rope.setLength(-1), "length"));
    EXPECT_TRUE(says(rope.setLength(0), "length"));
    EXPECT_TRUE(says(rope.setLength(1.0e30f), "over 16777216 px"));
    EXPECT_TRUE(says(rope.setStiffness(2), "stiffness"));
    EXPECT_TRUE(says(rope.setStiffness(std::numeric_limits<float>::infinity()), "stiffness"));
    EXPECT_TRUE(says(rope.reel(-std::numeric_limits<float>::max(), 1), "longer than 16777216 px"));
    EXPECT_TRUE(says(rope.reel(1, 1.0e30f), "minimum length is over"));
    EXPECT_TRUE(says(rope.reel(1, 0), "minimum length must be above 0"));
    EXPECT_TRUE(says(rope.reel(std::numeric_limits<float>::quiet_NaN(), 1), "not finite"));
    EXPECT_TRUE(says(rope.setVelocity(RopeEnd::B, {1.0e30f, 0}), "velocity is over"));
    EXPECT_TRUE(says(rope.setVelocity(RopeEnd::B, {0, -std::numeric_limits<float>::infinity()}), "not finite"));
    EXPECT_TRUE(says(rope.driveEnd(RopeEnd::B, {std::numeric_limits<float>::quiet_NaN(), 0}, nullptr), "not finite"));
    EXPECT_TRUE(says(rope.driveEnd(RopeEnd::B, {0, 3.0e7f}, nullptr), "over 16777216 px"));
    EXPECT_TRUE(RopeState<Rope>(rope) == before) << "a refused call changed the rope";
    // A rope lengthened to the limit and pushed apart by a rigid rod stays finite.
    ASSERT_TRUE(rope.setLength(16777216.0f).ok());
    StepContext<float> ctx;
    for (int i = 0; i < 10; ++i) rope.step(ctx);
    EXPECT_TRUE(RopeState<Rope>(rope).allFinite());
}

TEST(HostileApi, RandomCallsNeverLetNonFiniteInAndRefusalsChangeNothing) {
    const std::uint64_t calls = kSanitized ? 200000 : 2000000;
    Tally deque, ring;
    hammer<World>(0x5eed0001, calls, 64, deque);
    hammer<BasicWorld<float, BendRing<Bend<float>, kRetroBends>>>(0x5eed0002, calls / 2, kRetroBends, ring);
    for (const Tally* t : {&deque, &ring}) {
        std::printf("hostile API: %llu calls (%llu refused, %llu ropes made, %llu rope steps, %llu snapshot "
                    "loads of which %llu loaded): "
                    "%llu non-finite, %llu changed on refusal, %llu errors without a message\n",
                    static_cast<unsigned long long>(t->calls), static_cast<unsigned long long>(t->refused),
                    static_cast<unsigned long long>(t->ropesMade), static_cast<unsigned long long>(t->steps),
                    static_cast<unsigned long long>(t->snapshotLoads),
                    static_cast<unsigned long long>(t->snapshotsLoaded), static_cast<unsigned long long>(t->nonFinite),
                    static_cast<unsigned long long>(t->changedOnRefusal),
                    static_cast<unsigned long long>(t->silentError));
        EXPECT_EQ(t->nonFinite, 0u) << t->first;
        EXPECT_EQ(t->changedOnRefusal, 0u) << t->first;
        EXPECT_EQ(t->silentError, 0u) << t->first;
        EXPECT_GT(t->refused, t->calls / 50) << "the hostile values should be refused often";
        EXPECT_GT(t->ropesMade, 100u);
        // About one call in 170 is a snapshot load, and about one load in 5 still loads; the
        // bounds scale with the calls (a tenth under the sanitizers).
        EXPECT_GT(t->snapshotLoads, t->calls / 400);
        EXPECT_GT(t->snapshotsLoaded, t->snapshotLoads / 20) << "a rewritten word that is still valid should load";
    }
    EXPECT_GE(deque.calls + ring.calls, calls + calls / 2);
}

} // namespace
} // namespace umirope
