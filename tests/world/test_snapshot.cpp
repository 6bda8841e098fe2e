#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <iterator>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

#include "checkers/exact_check.hpp"
#include "support/determinism_scene.hpp"
#include "support/scenes.hpp"
#include "umirope/snapshot.hpp"

using namespace umirope;
using umirope::testing::at;

namespace {
template <class T, class B = std::deque<Bend<T>>>
void expectContinuesBitForBit(int before, int after) {
    auto uninterrupted = scene::makeWorld<T, B>();
    for (int f = 0; f < before; ++f) scene::stepScript(uninterrupted);
    const std::vector<std::uint8_t> bytes = saveSnapshot(uninterrupted).value();
    auto loaded = loadSnapshot<T, B>(bytes);
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    BasicWorld<T, B> resumed = std::move(loaded).value();
    EXPECT_EQ(stateHash(resumed), stateHash(uninterrupted));
    EXPECT_EQ(saveSnapshot(resumed).value(), bytes); // nothing lost: it saves to the same bytes
    for (int f = 0; f < after; ++f) {
        scene::stepScript(uninterrupted);
        scene::stepScript(resumed);
        ASSERT_EQ(stateHash(resumed), stateHash(uninterrupted)) << "frame " << before + f;
    }
    EXPECT_EQ(resumed.frame(), uninterrupted.frame());
}

std::string loadError(const std::vector<std::uint8_t>& bytes) {
    auto r = loadSnapshot<float>(bytes);
    return r.ok() ? std::string("(loaded)") : r.error().message;
}
} // namespace

TEST(Snapshot, ContinuedRunMatchesUninterruptedRunBitForBit) {
    expectContinuesBitForBit<float>(3000, 3000);
    expectContinuesBitForBit<Fixed>(3000, 3000);
    expectContinuesBitForBit<Fixed, BendRing<Bend<Fixed>, kRetroBends>>(1500, 1500);
}

TEST(Snapshot, RoundTripsThroughAFile) {
    auto w = scene::makeWorld<Fixed>();
    for (int f = 0; f < 777; ++f) scene::stepScript(w);
    const std::string path = (std::filesystem::temp_directory_path() / "umirope_test_snapshot.bin").string();
    ASSERT_TRUE(saveSnapshotFile(w, path).ok());
    auto back = loadSnapshotFile<Fixed>(path);
    ASSERT_TRUE(back.ok()) << back.error().message;
    EXPECT_EQ(stateHash(back.value()), stateHash(w));
    EXPECT_EQ(back.value().frame(), 777u);
    std::remove(path.c_str());
    auto missing = loadSnapshotFile<Fixed>(path);
    ASSERT_FALSE(missing.ok());
    EXPECT_NE(missing.error().message.find(path), std::string::npos);
}

TEST(Snapshot, RefusesDamagedOrTruncatedData) {
    auto w = scene::makeWorld<float>();
    for (int f = 0; f < 100; ++f) scene::stepScript(w);
    const std::vector<std::uint8_t> good = saveSnapshot(w).value();
    ASSERT_EQ(loadError(good), "(loaded)");

    auto flipped = good;
    flipped[good.size() / 2] ^= 0x10;
    EXPECT_NE(loadError(flipped).find("checksum"), std::string::npos) << loadError(flipped);

    for (std::size_t keep : {std::size_t{0}, std::size_t{5}, std::size_t{20}, good.size() / 2, good.size() - 1}) {
        const std::vector<std::uint8_t> cut(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(keep));
        const std::string e = loadError(cut);
        EXPECT_TRUE(e.find("truncated") != std::string::npos || e.find("too short") != std::string::npos)
            << keep << ": " << e;
    }

    auto magic = good;
    magic[0] = 'X';
    EXPECT_NE(loadError(magic).find("magic"), std::string::npos);

    auto version = good;
    version[8] = 99;
    EXPECT_NE(loadError(version).find("version 99"), std::string::npos);

    auto longer = good;
    longer.push_back(0);
    EXPECT_NE(loadError(longer).find("trailing"), std::string::npos);

    // The right bytes into the wrong kind of world.
    auto asFixed = loadSnapshot<Fixed>(good);
    ASSERT_FALSE(asFixed.ok());
    EXPECT_NE(asFixed.error().message.find("float"), std::string::npos);
    auto asRing = loadSnapshot<float, BendRing<Bend<float>, kRetroBends>>(good);
    ASSERT_FALSE(asRing.ok());
    EXPECT_NE(asRing.error().message.find("bend store"), std::string::npos);
}

namespace {
// Payload offsets in a float snapshot of a world without boxes (see snapshot.hpp's format): a
// 25-byte header; tag u32, frame u64, gravity, map flag, map header and tiles, the id table
// (its count, then 5 bytes an entry: one a rope here), box count (0), rope cell count; cell 0's
// live flag and id entry; then rope 0: end A position (x, y), previous, inverse mass, kind; end
// B likewise; length, stiffness, friction.
constexpr std::size_t kHeader = 25;
constexpr std::size_t kGravityY = kHeader + 4 + 8 + 4;
constexpr std::size_t ropeZeroAt(std::size_t tiles, std::size_t ropes) {
    return kHeader + 4 + 8 + 8 + 1 + 12 + tiles + 4 + 5 * ropes + 4 + 4 + 5;
}
// The determinism scene: a 40 × 30 map and three ropes.
constexpr std::size_t kRope0 = ropeZeroAt(40 * 30, 3);
constexpr std::size_t kRope0EndAX = kRope0;
constexpr std::size_t kRope0PreviousBX = kRope0 + 21 + 8;
constexpr std::size_t kRope0Length = kRope0 + 42;
constexpr std::size_t kRope0Stiffness = kRope0Length + 4;
constexpr std::size_t kRope0Friction = kRope0Length + 8;

// The bytes with one float replaced and the checksum made right again, as a crafted file would be.
std::vector<std::uint8_t> withFloat(std::vector<std::uint8_t> bytes, std::size_t at, float v) {
    const std::uint32_t bits = scalarBits(v);
    for (int i = 0; i < 4; ++i) bytes[at + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(bits >> (8 * i));
    return detail::sealSnapshot<float, std::deque<Bend<float>>>(bytes.data() + kHeader, bytes.size() - kHeader - 8);
}
} // namespace

TEST(Snapshot, RefusesRopesThatCreateWouldRefuseEvenWithAValidChecksum) {
    auto w = scene::makeWorld<float>();
    for (int f = 0; f < 100; ++f) scene::stepScript(w);
    const std::vector<std::uint8_t> good = saveSnapshot(w).value();
    ASSERT_EQ(loadError(good), "(loaded)");
    // The offsets are right: rewriting the stored stiffness with its own value still loads.
    ASSERT_EQ(loadError(withFloat(good, kRope0Stiffness, w.ropes().begin()->stiffness())), "(loaded)");
    ASSERT_EQ(loadError(withFloat(good, kRope0Length, w.ropes().begin()->length())), "(loaded)");

    EXPECT_NE(loadError(withFloat(good, kRope0Stiffness, 5.0f)).find("stiffness must be in [0, 1]"), std::string::npos);
    EXPECT_NE(loadError(withFloat(good, kRope0Stiffness, -0.5f)).find("stiffness"), std::string::npos);
    EXPECT_NE(loadError(withFloat(good, kRope0Friction, 1.5f)).find("friction"), std::string::npos);
    EXPECT_NE(loadError(withFloat(good, kRope0Length, 1e30f)).find("length"), std::string::npos);
    EXPECT_NE(loadError(withFloat(good, kRope0Length, 0.0f)).find("length"), std::string::npos);
    EXPECT_NE(loadError(withFloat(good, kRope0EndAX, 1e30f)).find("16777216"), std::string::npos);
    // A previous position 1e32 px away (an end moving 1e32 px/frame): the crash the snapshot
    // fuzzer found (tests/data/regress_snapshot_table_divide_of_inf) had one.
    EXPECT_NE(loadError(withFloat(good, kRope0PreviousBX, -1e32f)).find("velocity"), std::string::npos);
    EXPECT_NE(loadError(withFloat(good, kGravityY, 1e30f)).find("gravity"), std::string::npos);
    // End A of rope 0 is the hook at (100, 100); x = 4 px puts it inside the left wall (column 0).
    EXPECT_NE(loadError(withFloat(good, kRope0EndAX, 4.0f)).find("inside a solid tile"), std::string::npos)
        << loadError(withFloat(good, kRope0EndAX, 4.0f));
}

TEST(Snapshot, RefusesARopeThroughAWall) {
    TileMap map = TileMap::create(10, 10, 8).value();
    for (int y = 0; y < 10; ++y) map.setSolid(5, y, true); // a wall at x 40 to 48 px
    World w = World::create(WorldDef<float>{{0.0f, 0.0f}}, map).value();
    RopeDef<float> def;
    def.endA = {20, 20};
    def.endB = {30, 20};
    def.length = 10;
    ASSERT_TRUE(w.createRope(def).ok());
    const std::vector<std::uint8_t> good = saveSnapshot(w).value();
    const std::size_t endAX = ropeZeroAt(10 * 10, 1);
    ASSERT_EQ(loadError(withFloat(good, endAX, 25.0f)), "(loaded)");
    // End A moved to x = 60 px: in open space, but the rope to B now runs through the wall.
    const std::string e = loadError(withFloat(good, endAX, 60.0f));
    EXPECT_NE(e.find("snapshot rope 0: "), std::string::npos) << e;
    EXPECT_NE(e, "(loaded)");
}

// ---------------------------------------------------------------------------------------------
// Worlds with moving boxes (version 3), and the old versions.

namespace {

// A 40×30 map of 8 px tiles with a floor and a pillar; a lift (32×16 px) with a rope draped over
// it, its end B free and swinging under the lift's bottom-right corner as the lift goes back and
// forth; a hook rope wrapped on the pillar, reeled in and out; a box moving up and down far from
// both and one standing still. A box made first and destroyed leaves slot 0 free, which the
// still box takes later: creation order (lift, far, still) is not slot order (1, 2, 0).
template <class T>
struct BoxScene {
    BasicWorld<T> world;
    BoxId lift, far, still, gone;
    RopeId draped, hook;

    BoxScene() : world(makeWorld()) {
        gone = world.createBox({at<T>(16, 16), at<T>(8, 8)}).value();
        lift = world.createBox({at<T>(120, 80), at<T>(32, 16)}).value();
        far = world.createBox({at<T>(40, 180), at<T>(16, 8)}).value();
        EXPECT_TRUE(world.destroyBox(gone).ok());
        still = world.createBox({at<T>(200, 40), at<T>(8, 8)}).value();
        RopeDef<T> d; // A left of the lift, bent on its two top corners, B to its right
        d.endA = at<T>(100, 100);
        d.kindA = EndKind::Hooked;
        d.bends = {at<T>(120, 80), at<T>(152, 80)};
        d.endB = at<T>(180, 110);
        d.length = ScalarTraits<T>::fromFloat(101.28f);
        draped = world.createRope(d).value();
        RopeDef<T> h; // hung from a hook right of the pillar, falls onto its top
        h.endA = at<T>(290, 130);
        h.kindA = EndKind::Hooked;
        h.endB = at<T>(230, 110);
        h.length = ScalarTraits<T>::fromInt(60);
        h.metric = Metric::Octagonal;
        hook = world.createRope(h).value();
    }

    static BasicWorld<T> makeWorld() {
        TileMap m = TileMap::create(40, 30, 8).value();
        for (int x = 0; x < 40; ++x) m.setSolid(x, 29, true);
        for (int y = 15; y < 19; ++y) m.setSolid(30, y, true);
        return BasicWorld<T>::create(WorldDef<T>{}, m).value();
    }

    // One frame of the script, by the ids the game made (in whichever world they are given to):
    // the lift 1 px/frame back and forth over 10 px, the far box likewise over 30 px, the hook
    // reeled.
    static void frame(BasicWorld<T>& w, BoxId lift, BoxId far, RopeId hook) {
        const std::uint64_t f = w.frame();
        const int t = static_cast<int>(f % 20), u = static_cast<int>(f % 60);
        EXPECT_TRUE(w.moveBox(lift, at<T>(120.0f + static_cast<float>(t < 10 ? t : 20 - t), 80)).ok());
        EXPECT_TRUE(w.moveBox(far, at<T>(40, 180.0f + static_cast<float>(u < 30 ? u : 60 - u))).ok());
        const T delta = ScalarTraits<T>::fromFloat((f % 120) < 60 ? 0.25f : -0.25f);
        EXPECT_TRUE(w.reel(hook, delta, ScalarTraits<T>::fromInt(20)).ok());
        w.step();
    }
    void frame() { frame(world, lift, far, hook); }
};

// Is p a corner of b?
template <class T>
bool cornerOf(const Box<T>& b, Vec2<T> p) {
    return (p.x == b.lo.x || p.x == b.hi.x) && (p.y == b.lo.y || p.y == b.hi.y);
}

template <class T>
std::string loadMessage(const std::vector<std::uint8_t>& bytes) {
    auto r = loadSnapshot<T>(bytes);
    return r.ok() ? std::string("(loaded)") : r.error().message;
}

// Where the fields of a version 5 snapshot lie (file offsets), found by walking its payload: a
// reader of the format written from its description in snapshot.hpp, not the product's.
struct Layout {
    std::size_t ids = 0;                  // the id table's entry count
    std::vector<std::size_t> idRecords;   // each entry's generation (its kind byte follows)
    std::size_t boxCount = 0;             // the live box count
    std::vector<std::size_t> boxIds;      // each live box's id entry (u32)
    std::vector<std::size_t> boxRecords;  // each live box's lo.x (lo.y, hi, size, target, user follow)
    std::vector<std::size_t> bendRecords; // each bend's point.x (point.y, side byte follow)
    std::vector<std::size_t> ropeIds;     // each live rope cell's id entry (u32)
    std::vector<std::size_t> ropeRecords; // each live rope's end A position.x
    std::vector<std::size_t> userValues;  // each live rope's user value (u64)
};
constexpr std::size_t kBoxRecord = 32 + 8 + 8 + 1; // four vectors, the user value, velocity, moveBox flag

Layout layoutOf(const std::vector<std::uint8_t>& b) {
    auto u32 = [&](std::size_t at) {
        std::uint32_t v = 0;
        for (std::size_t i = 0; i < 4; ++i) v |= std::uint32_t{b[at + i]} << (8 * i);
        return v;
    };
    Layout l;
    std::size_t at = 25 + 4 + 8 + 8; // header, tag, frame, gravity
    if (b[at++] == 1) {
        const std::uint32_t w = u32(at), h = u32(at + 4);
        at += 12;
        for (std::uint32_t i = 0; i < w * h; ++i) at += b[at] == kTileShapeCount ? 5 : 1;
    }
    l.ids = at;
    const std::uint32_t ids = u32(at);
    at += 4;
    for (std::uint32_t i = 0; i < ids; ++i, at += 5) l.idRecords.push_back(at);
    l.boxCount = at;
    const std::uint32_t live = u32(at);
    at += 4;
    for (std::size_t i = 0; i < live; ++i, at += kBoxRecord) {
        l.boxIds.push_back(at);
        at += 4;
        l.boxRecords.push_back(at);
    }
    const std::uint32_t cells = u32(at);
    at += 4;
    for (std::uint32_t i = 0; i < cells; ++i) {
        const bool isLive = b[at] == 1;
        at += 1;
        if (!isLive) continue;
        l.ropeIds.push_back(at);
        at += 4;
        l.ropeRecords.push_back(at);
        at += 2 * 21 + 6 * 4 + 3 + 4 * 8; // ends, scalars, enums, stats
        l.userValues.push_back(at);
        at += 8;
        const std::uint32_t n = u32(at);
        at += 4;
        for (std::uint32_t k = 0; k < n; ++k, at += 9) l.bendRecords.push_back(at);
    }
    EXPECT_EQ(at, b.size() - 8) << "the test's reading of the format is off";
    return l;
}

void put32(std::vector<std::uint8_t>& b, std::size_t at, std::uint32_t v) {
    for (std::size_t i = 0; i < 4; ++i) b[at + i] = static_cast<std::uint8_t>(v >> (8 * i));
}

template <class T>
void putScalar(std::vector<std::uint8_t>& b, std::size_t at, T v) {
    put32(b, at, scalarBits(v));
}

// The bytes sealed again (checksum made right) as `version`, as an edited file would be.
template <class T, class B = std::deque<Bend<T>>>
std::vector<std::uint8_t> resealed(const std::vector<std::uint8_t>& b, std::uint32_t version = kSnapshotVersion) {
    return detail::sealSnapshot<T, B>(b.data() + 25, b.size() - 25 - 8, version);
}

template <class T>
class SnapshotWithBoxes : public ::testing::Test {};
using Scalars = ::testing::Types<float, Fixed>;
TYPED_TEST_SUITE(SnapshotWithBoxes, Scalars);

} // namespace

TYPED_TEST(SnapshotWithBoxes, SavedMidWrapContinuesAsTheWorldNeverSaved) {
    using T = TypeParam;
    BoxScene<T> s;
    for (int f = 0; f < 37; ++f) s.frame();
    // Mid-wrap: the draped rope bends on the lift's corners as it moves.
    const Box<T> lift = s.world.box(s.lift).value();
    const auto& bends = s.world.rope(s.draped).bends();
    ASSERT_GE(bends.size(), 2u);
    EXPECT_TRUE(cornerOf(lift, bends[0].point) && cornerOf(lift, bends[1].point));
    const std::vector<std::uint8_t> bytes = saveSnapshot(s.world).value();
    auto loaded = loadSnapshot<T>(bytes);
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    BasicWorld<T> back = std::move(loaded).value();
    ASSERT_EQ(saveSnapshot(back).value(), bytes);
    int bentOnLift = 0;
    for (int f = 0; f < 600; ++f) {
        s.frame();
        BoxScene<T>::frame(back, s.lift, s.far, s.hook); // the ids made before the save
        const std::vector<std::uint8_t> now = saveSnapshot(s.world).value();
        ASSERT_EQ(saveSnapshot(back).value(), now) << "frame " << s.world.frame();
        // Every state the world reaches passes the load's validation.
        const auto again = loadSnapshot<T>(now);
        ASSERT_TRUE(again.ok()) << "frame " << s.world.frame() << ": " << again.error().message;
        ASSERT_TRUE(s.world.cutRopes().empty()) << "frame " << s.world.frame();
        const Box<T> b = s.world.box(s.lift).value();
        for (const auto& bend : s.world.rope(s.draped).bends()) bentOnLift += cornerOf(b, bend.point) ? 1 : 0;
    }
    EXPECT_GT(bentOnLift, 600); // the line stays on the lift's corners all along
}

TYPED_TEST(SnapshotWithBoxes, IdsFromBeforeTheSaveNameTheSameBoxesAndRopes) {
    using T = TypeParam;
    BoxScene<T> s;
    for (int f = 0; f < 50; ++f) s.frame();
    BasicWorld<T> back = loadSnapshot<T>(saveSnapshot(s.world).value()).value();
    ASSERT_EQ(back.boxes().size(), 3u);
    for (const BoxId id : {s.lift, s.far, s.still}) {
        ASSERT_TRUE(back.box(id).ok()) << back.box(id).error().message;
        EXPECT_EQ(back.box(id).value(), s.world.box(id).value());
    }
    // Creation order (the order step moves them) is kept, not slot order.
    for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(back.boxes()[i], s.world.boxes()[i]);
    EXPECT_EQ(s.still.index, s.gone.index); // the still box took the destroyed box's slot
    EXPECT_FALSE(back.box(s.gone).ok());    // and the destroyed box's id is still refused
    for (const RopeId id : {s.draped, s.hook}) {
        ASSERT_NE(back.findRope(id), nullptr);
        EXPECT_EQ(stateHash(back.rope(id)), stateHash(s.world.rope(id)));
    }
    EXPECT_EQ(back.ropeIds(), s.world.ropeIds());
    // Both make the next box and rope alike: same slot, generation and tag.
    const BoxId nextW = s.world.createBox({at<T>(8, 8), at<T>(8, 8)}).value();
    const BoxId nextB = back.createBox({at<T>(8, 8), at<T>(8, 8)}).value();
    EXPECT_EQ(nextB, nextW);
    EXPECT_EQ(nextW.index, 5u); // after the three boxes' and two ropes' ids: one table for both
    // A world made after the load never takes the loaded tag.
    BasicWorld<T> other = BoxScene<T>::makeWorld();
    EXPECT_FALSE(other.box(s.lift).ok());
    EXPECT_EQ(other.findRope(s.draped), nullptr);
}

TYPED_TEST(SnapshotWithBoxes, EditedBoxFieldsAreRefusedWithAReason) {
    using T = TypeParam;
    BoxScene<T> s;
    for (int f = 0; f < 20; ++f) s.frame();
    const std::vector<std::uint8_t> good = saveSnapshot(s.world).value();
    const Layout l = layoutOf(good);
    // Ids: 0 the still box (made last), 1 the lift, 2 the far box, 3 and 4 the ropes; boxes in
    // creation order.
    ASSERT_EQ(l.idRecords.size(), 5u);
    ASSERT_EQ(l.boxRecords.size(), 3u);
    ASSERT_EQ(loadMessage<T>(resealed<T>(good)), "(loaded)");
    const std::size_t lift = l.boxRecords[0], still = l.boxRecords[2];
    auto edited = [&](auto edit) {
        std::vector<std::uint8_t> b = good;
        edit(b);
        return loadMessage<T>(resealed<T>(b));
    };
    auto expectRefused = [&](const std::string& message, const std::string& says) {
        EXPECT_NE(message.find(says), std::string::npos) << "wanted \"" << says << "\", got: " << message;
    };
    const std::uint32_t notFinite = std::is_same_v<T, float> ? 0x7fc00000u : 0x7fffffffu;
    expectRefused(edited([&](auto& b) { put32(b, lift, notFinite); }),
                  "snapshot box 0 (id 1) extent: the position is not finite");
    expectRefused(edited([&](auto& b) { put32(b, lift + 20, notFinite); }), "extent: the size is not finite");
    expectRefused(edited([&](auto& b) { putScalar(b, lift + 16, ScalarTraits<T>::fromInt(0)); }), "not over 0 px");
    expectRefused(edited([&](auto& b) { putScalar(b, lift + 20, ScalarTraits<T>::fromInt(-16)); }), "not over 0 px");
    const Box<T> liftBox = s.world.box(s.lift).value();
    expectRefused(edited([&](auto& b) { putScalar(b, lift + 8, liftBox.hi.x + ScalarTraits<T>::fromInt(1)); }),
                  "its hi is not lo plus its size");
    expectRefused(edited([&](auto& b) { put32(b, lift + 28, notFinite); }),
                  "snapshot box 0 (id 1) target: the position");
    if constexpr (std::is_same_v<T, float>) { // Q16.16 cannot hold a coordinate that far out
        expectRefused(edited([&](auto& b) { putScalar(b, lift + 24, 2.0e7f); }),
                      "target: the box reaches past 16777216 px");
        expectRefused(edited([&](auto& b) {
                          putScalar(b, lift, 3.0e7f);
                          putScalar(b, lift + 8, 3.0e7f + 32.0f);
                      }),
                      "extent: the box reaches past 16777216 px");
    }
    expectRefused(edited([&](auto& b) { put32(b, l.boxIds[1], 7); }),
                  "snapshot box 1 names id 7, which is no box in the id table");
    expectRefused(edited([&](auto& b) { put32(b, l.boxIds[1], 3); }),
                  "snapshot box 1 names id 3, which is no box in the id table"); // a rope's
    expectRefused(edited([&](auto& b) { put32(b, l.boxIds[2], 1); }),
                  "snapshot box 2 names id 1, which another box names too");
    expectRefused(edited([&](auto& b) { put32(b, l.ropeIds[1], 0); }),
                  "snapshot slot 1 names id 0, which is no rope in the id table");
    expectRefused(edited([&](auto& b) { put32(b, l.idRecords[1], 0); }), "snapshot id 1 names a box of generation 0");
    expectRefused(edited([&](auto& b) { b[l.idRecords[1] + 4] = 3; }), "snapshot id 1 kind is 3, expected 0, 1 or 2");
    expectRefused(edited([&](auto& b) { put32(b, l.ids, 0x7fffffffu); }), "more than the data holds");
    expectRefused(edited([&](auto& b) { put32(b, l.boxCount, 0x7fffffffu); }), "more than the data holds");
    // The still box moved (size kept) onto the draped rope's end A, at (100, 100).
    expectRefused(edited([&](auto& b) {
                      putScalar(b, still, ScalarTraits<T>::fromInt(96));
                      putScalar(b, still + 4, ScalarTraits<T>::fromInt(96));
                      putScalar(b, still + 8, ScalarTraits<T>::fromInt(104));
                      putScalar(b, still + 12, ScalarTraits<T>::fromInt(104));
                  }),
                  "snapshot rope 0: rope end A starts inside moving box 2");
    // The lift raised by 4 px: the draped rope's segment along its top now runs through it.
    expectRefused(edited([&](auto& b) {
                      putScalar(b, lift + 4, liftBox.lo.y - ScalarTraits<T>::fromInt(4));
                      putScalar(b, lift + 12, liftBox.hi.y - ScalarTraits<T>::fromInt(4));
                  }),
                  "snapshot rope 0: the starting rope runs through moving box 0 (segment 1)");
    // Cut inside the boxes and sealed again: too short for the slots, or for the boxes they list.
    auto cutAt = [&](std::size_t keep) {
        const std::vector<std::uint8_t> cut(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(keep));
        return loadMessage<T>(detail::sealSnapshot<T, std::deque<Bend<T>>>(cut.data() + 25, cut.size() - 25));
    };
    expectRefused(cutAt(l.ids + 2), "snapshot is truncated before its ids");
    expectRefused(cutAt(l.idRecords[1] + 3), "snapshot claims 5 ids, more than the data holds");
    expectRefused(cutAt(l.boxCount + 2), "snapshot is truncated before its boxes");
    expectRefused(cutAt(still + 9), "snapshot claims 3 boxes, more than the data holds");
}

TEST(Snapshot, OldVersionFilesStillLoad) {
    // tests/data/snapshot_v2_*_500.bin: the determinism scene at frame 500, saved as version 2
    // by the library before boxes were saved (tests/data/make_snapshot_v2.cpp says how).
    auto check = [](auto scalar, const char* file) {
        using T = decltype(scalar);
        const std::string path = std::string(UMIROPE_SOURCE_DIR) + "/tests/data/" + file;
        const auto bytes = readSnapshotFile(path);
        ASSERT_TRUE(bytes.ok()) << bytes.error().message;
        ASSERT_EQ(bytes.value()[8], 2u) << "not a version 2 file";
        auto loaded = loadSnapshot<T>(bytes.value());
        ASSERT_TRUE(loaded.ok()) << loaded.error().message;
        BasicWorld<T> back = std::move(loaded).value();
        auto uninterrupted = scene::makeWorld<T>();
        for (int f = 0; f < 500; ++f) scene::stepScript(uninterrupted);
        EXPECT_EQ(stateHash(back), stateHash(uninterrupted));
        EXPECT_TRUE(back.boxes().empty());
        // No tag was saved: a new world, with the same slots and generations.
        EXPECT_EQ(back.findRope(uninterrupted.ropeIds()[0]), nullptr);
        ASSERT_EQ(back.ropeIds().size(), 3u);
        EXPECT_EQ(back.ropeIds()[2].generation, uninterrupted.ropeIds()[2].generation);
        for (int f = 0; f < 200; ++f) {
            scene::stepScript(back);
            scene::stepScript(uninterrupted);
        }
        EXPECT_EQ(stateHash(back), stateHash(uninterrupted));
        // It saves as the current version, which loads back to the same bytes.
        const std::vector<std::uint8_t> v3 = saveSnapshot(back).value();
        EXPECT_EQ(v3[8], kSnapshotVersion);
        EXPECT_EQ(saveSnapshot(loadSnapshot<T>(v3).value()).value(), v3);
    };
    check(0.0f, "snapshot_v2_float_500.bin");
    check(Fixed{}, "snapshot_v2_fixed_500.bin");
}

// The snapshot without the bytes at `cuts` (offset and length each, in ascending order).
std::vector<std::uint8_t> without(const std::vector<std::uint8_t>& b,
                                  const std::vector<std::pair<std::size_t, std::size_t>>& cuts) {
    std::vector<std::uint8_t> out;
    std::size_t from = 0;
    for (const auto& [at, n] : cuts) {
        out.insert(out.end(), b.begin() + static_cast<std::ptrdiff_t>(from),
                   b.begin() + static_cast<std::ptrdiff_t>(at));
        from = at + n;
    }
    out.insert(out.end(), b.begin() + static_cast<std::ptrdiff_t>(from), b.end());
    return out;
}

// A version 5 snapshot of a world whose rope cells are all live, written as `version` (2 to
// 4) from the format's description: one table of rope slots and one of box slots instead of
// the shared ids, a box slot per live box in creation order; version 3 without the user values
// (0 here) and version 2 without the tag and the boxes; none with the velocities and moveBox
// flags (0 here). Sealed as that version.
std::vector<std::uint8_t> legacy(const std::vector<std::uint8_t>& v5, std::uint32_t version) {
    const Layout l = layoutOf(v5);
    auto bytes = [&](std::size_t from, std::size_t n) {
        return std::vector<std::uint8_t>(v5.begin() + static_cast<std::ptrdiff_t>(from),
                                         v5.begin() + static_cast<std::ptrdiff_t>(from + n));
    };
    auto u32at = [&](std::size_t at) {
        std::uint32_t v = 0;
        for (std::size_t i = 0; i < 4; ++i) v |= std::uint32_t{v5[at + i]} << (8 * i);
        return v;
    };
    std::vector<std::uint8_t> out(v5.begin(), v5.begin() + 25); // the header, rewritten by the seal
    auto put = [&](const std::vector<std::uint8_t>& b) { out.insert(out.end(), b.begin(), b.end()); };
    auto putU32 = [&](std::uint32_t v) {
        for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
    };
    auto generationOf = [&](std::size_t idAt) { return u32at(l.idRecords[u32at(idAt)]); };
    const std::size_t from = version >= 3 ? 25 : 29;
    put(bytes(from, l.ids - from)); // tag, frame, gravity, map
    if (version >= 3) {
        putU32(static_cast<std::uint32_t>(l.boxRecords.size()));
        for (std::size_t k = 0; k < l.boxRecords.size(); ++k) {
            putU32(generationOf(l.boxIds[k]));
            out.push_back(1);
            putU32(static_cast<std::uint32_t>(k));
        }
        for (const std::size_t b : l.boxRecords) put(bytes(b, version >= 4 ? 40 : 32));
    }
    putU32(static_cast<std::uint32_t>(l.ropeRecords.size()));
    for (std::size_t k = 0; k < l.ropeRecords.size(); ++k) {
        putU32(generationOf(l.ropeIds[k]));
        out.push_back(1);
        const std::size_t end = k + 1 < l.ropeRecords.size() ? l.ropeIds[k + 1] - 1 : v5.size() - 8;
        if (version >= 4) {
            put(bytes(l.ropeRecords[k], end - l.ropeRecords[k]));
        } else {
            put(bytes(l.ropeRecords[k], l.userValues[k] - l.ropeRecords[k]));
            put(bytes(l.userValues[k] + 8, end - l.userValues[k] - 8));
        }
    }
    out.insert(out.end(), 8, 0); // where the checksum goes
    return resealed<float>(out, version);
}

// Two worlds whose ropes and boxes are the same, ids aside: same frame, ropes, boxes.
void expectSameButIds(const World& a, const World& b) {
    EXPECT_EQ(stateHash(a), stateHash(b));
    ASSERT_EQ(a.boxes().size(), b.boxes().size());
    for (std::size_t i = 0; i < a.boxes().size(); ++i) EXPECT_EQ(a.boxes()[i], b.boxes()[i]);
}

TEST(Snapshot, CraftedVersion2PayloadLoadsWithNoBoxes) {
    auto w = scene::makeWorld<float>();
    for (int f = 0; f < 300; ++f) scene::stepScript(w);
    const std::vector<std::uint8_t> v2 = legacy(saveSnapshot(w).value(), 2);
    auto back = loadSnapshot<float>(v2);
    ASSERT_TRUE(back.ok()) << back.error().message;
    EXPECT_EQ(stateHash(back.value()), stateHash(w));
    EXPECT_EQ(back.value().ropeIds().size(), 3u);
    // The same payload read as version 3 is refused, not misread.
    EXPECT_NE(loadMessage<float>(resealed<float>(v2, 3)), "(loaded)");
}

// A world with a box, a rope hooked at A and driven at B, and user values on both.
World kindsAndUserValues(std::uint64_t ropeUser, std::uint64_t boxUser) {
    World w = World::create(WorldDef<float>{{0.0f, 0.25f}}, umirope::testing::mapOf("..........\n"
                                                                                    "..........\n"
                                                                                    "..........\n"
                                                                                    "##########\n"))
                  .value();
    const BoxId box = w.createBox(BoxDef<float>{{40.0f, 8.0f}, {8.0f, 8.0f}, boxUser}).value();
    RopeDef<float> d{.endA = {4.0f, 4.0f}, .endB = {30.0f, 20.0f}, .length = 40.0f};
    d.kindA = EndKind::Hooked;
    d.kindB = EndKind::Driven;
    d.userData = ropeUser;
    (void)w.createRope(d).value();
    EXPECT_TRUE(w.moveBox(box, {44.0f, 8.0f}).ok());
    w.step(3);
    return w;
}

TEST(Snapshot, KeepsEndKindsAndUserValues) {
    const World w = kindsAndUserValues(0xfeedface12345678ull, 77);
    auto back = loadSnapshot<float>(saveSnapshot(w).value());
    ASSERT_TRUE(back.ok()) << back.error().message;
    const Rope& r = *back.value().ropes().begin();
    EXPECT_EQ(r.endA().kind, EndKind::Hooked);
    EXPECT_EQ(r.endB().kind, EndKind::Driven);
    EXPECT_EQ(r.userData(), 0xfeedface12345678ull);
    EXPECT_EQ(back.value().boxUserData(back.value().boxIds()[0]).value(), 77u);
    EXPECT_EQ(saveSnapshot(back.value()).value(), saveSnapshot(w).value());
}

TEST(Snapshot, RefusesAnUnknownEndKind) {
    std::vector<std::uint8_t> b = saveSnapshot(kindsAndUserValues(1, 2)).value();
    const Layout l = layoutOf(b);
    b[l.ropeRecords[0] + 20] = 3; // end A's kind byte, after position, previous and inverse mass
    EXPECT_NE(loadMessage<float>(resealed<float>(b)).find("end kind is 3"), std::string::npos)
        << loadMessage<float>(resealed<float>(b));
}

TEST(Snapshot, CraftedVersion3PayloadLoadsAsHookedEndsWithNoUserValues) {
    // Version 3 wrote a lock flag where version 4 writes the kind (1 then meant what hooked means
    // now), and no user values: a world whose user values are 0 and whose held ends are hooked.
    World w = kindsAndUserValues(0, 0);
    ASSERT_TRUE(w.setEndKind(w.ropeIds()[0], RopeEnd::B, EndKind::Hooked).ok());
    const std::vector<std::uint8_t> v5 = saveSnapshot(w).value();
    auto back = loadSnapshot<float>(legacy(v5, 3));
    ASSERT_TRUE(back.ok()) << back.error().message;
    expectSameButIds(back.value(), w);
    // The rope slots come first in the loaded id table, the box slots after them.
    EXPECT_EQ(back.value().ropeIds()[0].index, 0u);
    EXPECT_EQ(back.value().boxIds()[0].index, 1u);
    // A kind of 2 (driven) is no lock flag: version 3 refuses it.
    std::vector<std::uint8_t> driven = v5;
    driven[layoutOf(v5).ropeRecords[0] + 21 + 20] = 2;
    EXPECT_NE(loadMessage<float>(legacy(resealed<float>(driven), 3)).find("lock flag is 2"), std::string::npos);
}

TEST(Snapshot, CraftedVersion4PayloadLoadsWithBoxesThatHaveNoVelocity) {
    // Version 4 kept two tables of slots and wrote no box velocity and no moveBox flag.
    const World w = kindsAndUserValues(5, 6);
    const std::vector<std::uint8_t> v5 = saveSnapshot(w).value();
    auto back = loadSnapshot<float>(legacy(v5, 4));
    ASSERT_TRUE(back.ok()) << back.error().message;
    expectSameButIds(back.value(), w);
    const BoxId box = back.value().boxIds()[0];
    EXPECT_EQ(back.value().boxVelocity(box).value(), (Vec2<float>{0.0f, 0.0f}));
    EXPECT_EQ(back.value().boxUserData(box).value(), 6u);
    EXPECT_EQ(back.value().rope(back.value().ropeIds()[0]).userData(), 5u);
    // A moveBox flag of 2 is refused, naming the box.
    const Layout l = layoutOf(v5);
    ASSERT_EQ(l.boxRecords.size(), 1u);
    std::vector<std::uint8_t> bad = v5;
    bad[l.boxRecords[0] + 48] = 2;
    EXPECT_NE(loadMessage<float>(resealed<float>(bad)).find("snapshot box 0 (id 0) moveBox flag is 2"),
              std::string::npos)
        << loadMessage<float>(resealed<float>(bad));
    // An id entry no box or rope names, though it says it holds one.
    std::vector<std::uint8_t> orphan = v5;
    const std::vector<std::uint8_t> entry{1, 0, 0, 0, 2}; // generation 1, a box
    orphan.insert(orphan.begin() + static_cast<std::ptrdiff_t>(l.boxCount), entry.begin(), entry.end());
    orphan[l.ids] = 3;
    EXPECT_NE(loadMessage<float>(resealed<float>(orphan)).find("snapshot id 2 names a box the snapshot lacks"),
              std::string::npos)
        << loadMessage<float>(resealed<float>(orphan));
}

TEST(Snapshot, RefusesABendWhoseStoredSideIsNotItsTurn) {
    auto w = scene::makeWorld<float>();
    for (int f = 0; f < 100; ++f) scene::stepScript(w);
    const std::vector<std::uint8_t> good = saveSnapshot(w).value();
    const Layout l = layoutOf(good);
    // The first rope with a bend, and where its first bend lies among the saved bends.
    std::size_t rope = 0;
    for (const Rope& r : w.ropes()) {
        if (!r.bends().empty()) break;
        ++rope;
    }
    ASSERT_LT(rope, 3u);
    const Rope& bent = *std::next(w.ropes().begin(), static_cast<long>(rope));
    std::size_t before = 0;
    for (const Rope& r : w.ropes()) {
        if (&r == &bent) break;
        before += r.bends().size();
    }
    const Bend<float> b = bent.bends()[0];
    const std::size_t side = l.bendRecords[before] + 8;
    ASSERT_EQ(static_cast<std::int8_t>(good[side]), b.side);
    char where[96];
    std::snprintf(where, sizeof where, "snapshot rope %zu: rope bend 0 at (%.9g, %.9g) stores side ", rope,
                  double{b.point.x}, double{b.point.y});
    const std::string turn = b.side > 0 ? "+1" : "-1";
    auto withSide = [&](int v) {
        std::vector<std::uint8_t> e = good;
        e[side] = static_cast<std::uint8_t>(v);
        return loadError(resealed<float>(e));
    };
    EXPECT_EQ(withSide(-b.side),
              std::string(where) + (b.side > 0 ? "-1" : "+1") + " but the rope turns " + turn + " there");
    EXPECT_EQ(withSide(0), std::string(where) + "0 but the rope turns " + turn + " there");
    EXPECT_EQ(withSide(b.side), "(loaded)");
}

namespace {

// A small deterministic generator (splitmix64) for the edits.
struct Edits {
    std::uint64_t state;
    std::uint64_t next() {
        std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        return z ^ (z >> 31);
    }
    int below(int n) { return static_cast<int>(next() % static_cast<std::uint64_t>(n)); }
};

struct EditTally {
    int worldsWithBends = 0, edits = 0, loaded = 0, refused = 0;
    int refusedAtBend = 0; // refused by invariant 3's checks, with a message naming the bend
};

// One saved world edited `count` times, each a bend's side byte or coordinates rewritten and the
// checksum made right; every edit that loads must keep every invariant, as the exact checker
// (tests/exact_check.hpp, GMP rationals; not the product's validator) judges it.
template <class T>
void editBends(const BasicWorld<T>& world, std::uint64_t seed, int count, EditTally& tally) {
    using S = ScalarTraits<T>;
    const std::vector<std::uint8_t> good = saveSnapshot(world).value();
    const Layout l = layoutOf(good);
    if (l.bendRecords.empty()) return;
    ++tally.worldsWithBends;
    Edits rng{seed};
    auto scalarAt = [&](const std::vector<std::uint8_t>& b, std::size_t at) {
        std::uint32_t v = 0;
        for (std::size_t i = 0; i < 4; ++i) v |= std::uint32_t{b[at + i]} << (8 * i);
        return scalarFromBits<T>(v);
    };
    for (int e = 0; e < count; ++e) {
        std::vector<std::uint8_t> b = good;
        const std::size_t at =
            l.bendRecords[static_cast<std::size_t>(rng.below(static_cast<int>(l.bendRecords.size())))];
        const int kind = rng.below(4);
        const T step = S::fromInt(rng.below(2) == 0 ? 8 : 16);
        if (kind == 0 || kind == 3) b[at + 8] = static_cast<std::uint8_t>(rng.below(3) - 1); // a side of -1, 0, +1
        if (kind >= 1) {                    // to a nearby grid vertex (or, once in four, half a tile or an ulp off it)
            const int which = rng.below(3); // x, y or both
            const int sign = rng.below(2) == 0 ? 1 : -1;
            const int fine = rng.below(4);
            for (std::size_t axis = 0; axis < 2; ++axis) {
                if (which != 2 && static_cast<int>(axis) != which) continue;
                const T v = scalarAt(b, at + 4 * axis);
                const T moved = fine == 0 ? S::stepUlp(v, sign) : (sign > 0 ? v + step : v - step);
                putScalar(b, at + 4 * axis, fine == 1 ? moved - S::fromInt(4) : moved);
            }
        }
        ++tally.edits;
        auto loaded = loadSnapshot<T>(resealed<T>(b));
        if (!loaded) {
            ++tally.refused;
            if (loaded.error().message.find(": rope bend ") != std::string::npos) ++tally.refusedAtBend;
            continue;
        }
        ++tally.loaded;
        const BasicWorld<T>& back = loaded.value();
        for (const auto& rope : back.ropes()) {
            const auto v = exact::checkRope(*back.map(), std::span<const Box<T>>(back.boxes()), rope);
            ASSERT_TRUE(v.empty()) << "world " << seed << " edit " << e << ": " << exact::describe(v) << " in "
                                   << exact::ropeText(rope);
        }
    }
}

} // namespace

TEST(Snapshot, EditedBendsThatLoadKeepEveryInvariant) {
    // 30 worlds: the determinism scene (float and Q16.16) and the box scene at various frames,
    // 300 edits each.
    EditTally tally;
    for (int i = 0; i < 30; ++i) {
        const std::uint64_t seed = 1000 + static_cast<std::uint64_t>(i);
        const int frames = 40 + 97 * (i % 10);
        if (i < 10) {
            auto w = scene::makeWorld<float>();
            for (int f = 0; f < frames; ++f) scene::stepScript(w);
            editBends(w, seed, 300, tally);
        } else if (i < 20) {
            auto w = scene::makeWorld<Fixed>();
            for (int f = 0; f < frames; ++f) scene::stepScript(w);
            editBends(w, seed, 300, tally);
        } else if (i < 25) {
            BoxScene<float> s;
            for (int f = 0; f < frames; ++f) s.frame();
            editBends(s.world, seed, 300, tally);
        } else {
            BoxScene<Fixed> s;
            for (int f = 0; f < frames; ++f) s.frame();
            editBends(s.world, seed, 300, tally);
        }
        if (::testing::Test::HasFatalFailure()) return;
    }
    EXPECT_GE(tally.worldsWithBends, 25);
    EXPECT_EQ(tally.edits, tally.worldsWithBends * 300);
    // Not vacuous: the edits that keep the bytes (a side rewritten with its own value) load and
    // are judged; most are refused, many of them by invariant 3's own checks.
    EXPECT_GT(tally.loaded, 0);
    EXPECT_GT(tally.refused, tally.edits / 2);
    EXPECT_GT(tally.refusedAtBend, tally.edits / 4);
}
