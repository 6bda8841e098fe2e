// Slope and belt tiles in the TileMap: their sectors, which vertices are convex corners, the
// ASCII format and snapshots.
#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "support/scenes.hpp"
#include "umirope/umirope.hpp"
#include "umirope_tools/cave.hpp"

using namespace umirope;
using umirope::testing::mapOf;

TEST(TileShape, FullTilesKeepTheirConvexCorners) {
    // One full tile: its four corners are convex; two side by side share a flat top midpoint.
    const TileMap m = mapOf("....\n.##.\n....\n");
    EXPECT_TRUE(m.isConvexCorner(1, 1));
    EXPECT_TRUE(m.isConvexCorner(3, 1));
    EXPECT_FALSE(m.isConvexCorner(2, 1)); // a flat face: 180°
    EXPECT_TRUE(m.isConvexCorner(1, 2));
    EXPECT_EQ(m.sectorMask(1, 1), 0x03); // the tile lies down-right of its top-left corner
}

TEST(TileShape, SlopeTipsAreConvexAndItsEmptyCornerIsNot) {
    // ◢ at (1, 1): solid corners at top-right (2, 1), bottom-right (2, 2), bottom-left (1, 2).
    const TileMap m = mapOf("....\n./..\n....\n");
    EXPECT_EQ(m.shape(1, 1), TileShape::SlopeBR);
    EXPECT_TRUE(m.isConvexCorner(2, 1));  // a 45° tip
    EXPECT_TRUE(m.isConvexCorner(1, 2));  // the other tip
    EXPECT_TRUE(m.isConvexCorner(2, 2));  // the right angle
    EXPECT_FALSE(m.isConvexCorner(1, 1)); // the cut-off corner is empty
    EXPECT_EQ(m.sectorMask(2, 1), 0x04);  // between straight down and down-left
    EXPECT_EQ(m.sectorMask(1, 2), 0x80);  // between up-right and right
}

TEST(TileShape, EachSlopeHasOneEmptyCorner) {
    const struct {
        const char* row;
        TileShape shape;
        int emptyVx, emptyVy;
    } cases[] = {{"/", TileShape::SlopeBR, 0, 0},
                 {"\\", TileShape::SlopeBL, 1, 0},
                 {"7", TileShape::SlopeTR, 0, 1},
                 {"r", TileShape::SlopeTL, 1, 1}};
    for (const auto& c : cases) {
        const TileMap m = mapOf(c.row);
        EXPECT_EQ(m.shape(0, 0), c.shape) << c.row;
        for (int vy = 0; vy <= 1; ++vy)
            for (int vx = 0; vx <= 1; ++vx)
                EXPECT_EQ(m.isConvexCorner(vx, vy), !(vx == c.emptyVx && vy == c.emptyVy))
                    << c.row << " vertex " << vx << "," << vy;
    }
}

TEST(TileShape, AStraightRampHasNoCornerWhereItsTilesMeet) {
    // A ramp rising to the right, filled below: the joints along the diagonal are flat (180°).
    const TileMap m = mapOf("...../\n..../#\n.../##\n..####\n");
    EXPECT_FALSE(m.isConvexCorner(4, 2));
    EXPECT_FALSE(m.isConvexCorner(5, 1));
    EXPECT_TRUE(m.isConvexCorner(6, 0)); // the ramp's top tip
}

TEST(TileShape, TopOfARampMeetingAFlatTopIsConvex) {
    // ◢ then a full tile: at the ramp's top the solid spans 135°.
    const TileMap m = mapOf("....\n./#.\n.###\n");
    EXPECT_EQ(m.sectorMask(2, 1), 0x04 | 0x03);
    EXPECT_TRUE(TileMap::convexSectors(m.sectorMask(2, 1)));
    EXPECT_TRUE(m.isConvexCorner(2, 1));
    EXPECT_TRUE(TileMap::convexSectors(0x07));
    EXPECT_FALSE(TileMap::convexSectors(0x0F)); // 180°: flat
    EXPECT_FALSE(TileMap::convexSectors(0x00));
    EXPECT_FALSE(TileMap::convexSectors(0xFF));
    EXPECT_TRUE(TileMap::convexSectors(0x33)); // two diagonal full tiles: a pinch
}

TEST(TileShape, AsciiRoundTripKeepsShapesAndBelts) {
    const char* text = "r..7\n\\../\n@belt 2.5\n>>.<\n";
    const TileMap m = mapOf(text);
    EXPECT_EQ(m.shape(0, 0), TileShape::SlopeTL);
    EXPECT_EQ(m.shape(3, 0), TileShape::SlopeTR);
    EXPECT_EQ(m.shape(0, 1), TileShape::SlopeBL);
    EXPECT_EQ(m.shape(3, 1), TileShape::SlopeBR);
    EXPECT_EQ(m.beltSpeed(0, 2), 2.5f);
    EXPECT_EQ(m.beltSpeed(3, 2), -2.5f);
    EXPECT_EQ(m.beltSpeed(2, 2), 0.0f);
    EXPECT_TRUE(m.full(0, 2));
    EXPECT_EQ(m.slopeCount(), 4);
    EXPECT_EQ(m.beltCount(), 3u);
    EXPECT_EQ(m.toAscii(), "r..7\n\\../\n@belt 2.5\n>>.<\n");
    const TileMap plain = mapOf("<>\n");
    EXPECT_EQ(plain.beltSpeed(0, 0), -TileMap::kDefaultBeltSpeed);
    EXPECT_EQ(plain.toAscii(), "<>\n");
}

TEST(TileShape, BadBeltDirectivesNameLineAndValue) {
    for (const char* bad : {"@belt\n#\n", "@belt fast\n#\n", "@belt -1\n#\n", "@belt 0\n#\n", "@belt nan\n#\n",
                            "@belt 1e9\n#\n", "@belt 2 px\n#\n"}) {
        auto r = TileMap::fromAscii(bad, 8, "belts.txt");
        ASSERT_FALSE(r.ok()) << bad;
        EXPECT_NE(r.error().message.find("belts.txt:1"), std::string::npos) << r.error().message;
    }
}

TEST(TileShape, SetBeltRefusesBadSpeedsAndTilesOffTheMap) {
    TileMap m = TileMap::create(4, 4).value();
    EXPECT_FALSE(m.setBelt(4, 0, 1.0f).ok());
    EXPECT_FALSE(m.setBelt(0, 0, std::numeric_limits<float>::infinity()).ok());
    EXPECT_FALSE(m.setBelt(0, 0, std::numeric_limits<float>::quiet_NaN()).ok());
    EXPECT_FALSE(m.setBelt(0, 0, 1.0e6f).ok());
    EXPECT_EQ(m.beltCount(), 0u);
    EXPECT_FALSE(m.solid(0, 0)); // a refused call changes nothing
    const auto before = m.stamp();
    ASSERT_TRUE(m.setBelt(1, 1, -3.0f).ok());
    EXPECT_NE(m.stamp(), before);
    EXPECT_TRUE(m.full(1, 1));
    m.setShape(1, 1, TileShape::SlopeBL); // reshaping a belt tile ends the belt
    EXPECT_EQ(m.beltSpeed(1, 1), 0.0f);
    EXPECT_EQ(m.beltCount(), 0u);
}

TEST(TileShape, SnapshotsKeepShapesAndBeltsAndOldMapsKeepTheirBytes) {
    const World plain = World::create({}, mapOf("#.\n.#\n")).value();
    const auto plainBytes = saveSnapshot(plain).value();
    // Full and empty tiles are still the bytes 1 and 0.
    const World again = loadSnapshot<float>(plainBytes).value();
    EXPECT_EQ(saveSnapshot(again).value(), plainBytes);

    const World shaped = World::create({}, mapOf("/\\7r\n@belt 0.75\n<>#.\n")).value();
    const auto bytes = saveSnapshot(shaped).value();
    const World loaded = loadSnapshot<float>(bytes).value();
    ASSERT_NE(loaded.map(), nullptr);
    EXPECT_EQ(loaded.map()->toAscii(), shaped.map()->toAscii());
    EXPECT_EQ(loaded.map()->beltSpeed(1, 1), 0.75f);
    EXPECT_EQ(saveSnapshot(loaded).value(), bytes);
}

// emptyRect reads bit rows and columns kept by setShape; a tile-by-tile read is the reference.
TEST(TileMap, EmptyRectAgreesWithEveryTileAfterEdits) {
    auto made = TileMap::create(150, 70, 8); // rows and columns that cross 64-bit words
    ASSERT_TRUE(made);
    TileMap map = made.value();
    std::uint64_t seed = 12345;
    auto next = [&](int n) {
        seed = seed * 6364136223846793005ull + 1442695040888963407ull;
        return static_cast<int>((seed >> 33) % static_cast<std::uint64_t>(n));
    };
    auto reference = [&](int x0, int y0, int x1, int y1) {
        for (int y = y0; y < y1; ++y)
            for (int x = x0; x < x1; ++x)
                if (map.solid(x, y)) return false;
        return true;
    };
    int empty = 0, solid = 0;
    for (int round = 0; round < 4000; ++round) {
        // Sparse edits, some back to empty, every shape, so both answers come up often.
        if (round % 4 == 0)
            map.setShape(next(150), next(70), static_cast<TileShape>(next(2) == 0 ? 0 : 1 + next(kTileShapeCount - 1)));
        const int x0 = next(170) - 10, y0 = next(90) - 10;
        const int x1 = x0 + next(80) - 5, y1 = y0 + next(40) - 5;
        const bool expected = reference(x0, y0, x1, y1);
        ASSERT_EQ(map.emptyRect(x0, y0, x1, y1), expected) << x0 << "," << y0 << " to " << x1 << "," << y1;
        (expected ? empty : solid) += 1;
    }
    EXPECT_GT(empty, 400);
    EXPECT_GT(solid, 400);
    // Off the map everything is empty, however far.
    EXPECT_TRUE(map.emptyRect(-1000000, -5, -1, 80));
    EXPECT_TRUE(map.emptyRect(150, 0, 1 << 30, 70));
}

TEST(TileMap, AnyConvexCornerInRowAgreesWithEveryVertexAfterEdits) {
    // The cone builds (detail/certificate.hpp) skip a row on this answer: a corner it missed
    // would be a corner the certificate never saw.
    auto made = TileMap::create(150, 40, 8); // vertex rows of 151 cross two 64-bit words
    ASSERT_TRUE(made);
    TileMap map = made.value();
    Random rng(777);
    auto next = [&](int n) { return static_cast<int>(rng.below(static_cast<std::uint64_t>(n))); };
    int some = 0, none = 0;
    for (int round = 0; round < 4000; ++round) {
        if (round % 3 == 0)
            map.setShape(next(150), next(40), static_cast<TileShape>(next(3) == 0 ? 1 + next(kTileShapeCount - 1) : 0));
        const int vy = next(41), vx0 = next(151);
        const int vx1 = std::min(150, vx0 + next(90));
        bool expected = false;
        for (int vx = vx0; vx <= vx1; ++vx) expected = expected || map.isConvexCorner(vx, vy);
        ASSERT_EQ(map.anyConvexCornerInRow(vy, vx0, vx1), expected) << "row " << vy << " from " << vx0 << " to " << vx1;
        (expected ? some : none) += 1;
    }
    EXPECT_GT(some, 400);
    EXPECT_GT(none, 400);
}
