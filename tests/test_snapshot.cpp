#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "support/determinism_scene.hpp"
#include "umirope/snapshot.hpp"

using namespace umirope;

namespace {
template <class T, class B = std::deque<Bend<T>>>
void expectContinuesBitForBit(int before, int after) {
    auto uninterrupted = scene::makeWorld<T, B>();
    for (int f = 0; f < before; ++f) scene::stepScript(uninterrupted);
    const std::vector<std::uint8_t> bytes = saveSnapshot(uninterrupted);
    auto loaded = loadSnapshot<T, B>(bytes);
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    BasicWorld<T, B> resumed = std::move(loaded).value();
    EXPECT_EQ(stateHash(resumed), stateHash(uninterrupted));
    EXPECT_EQ(saveSnapshot(resumed), bytes); // nothing lost: it saves to the same bytes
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
    const std::vector<std::uint8_t> good = saveSnapshot(w);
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
// Payload offsets in the determinism scene's float snapshot (see snapshot.hpp's format): a
// 25-byte header; frame u64, gravity, map flag, map 40×30 header and tiles, slot count; slot 0's
// generation and live flag; then
// rope 0: end A position (x, y), previous, inverse mass, lock; end B likewise; length,
// stiffness, friction.
constexpr std::size_t kHeader = 25;
constexpr std::size_t kGravityY = kHeader + 8 + 4;
constexpr std::size_t kRope0 = kHeader + 8 + 8 + 1 + 12 + 40 * 30 + 4 + 5;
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
    const std::vector<std::uint8_t> good = saveSnapshot(w);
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
    const std::vector<std::uint8_t> good = saveSnapshot(w);
    const std::size_t endAX = kHeader + 8 + 8 + 1 + 12 + 10 * 10 + 4 + 5; // slot count, slot 0's generation and flag
    ASSERT_EQ(loadError(withFloat(good, endAX, 25.0f)), "(loaded)");
    // End A moved to x = 60 px: in open space, but the rope to B now runs through the wall.
    const std::string e = loadError(withFloat(good, endAX, 60.0f));
    EXPECT_NE(e.find("snapshot rope 0: "), std::string::npos) << e;
    EXPECT_NE(e, "(loaded)");
}
