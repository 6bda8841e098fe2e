#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <random>

#include "umirope/bend_ring.hpp"
#include "umirope/detail/rope_impl.hpp" // instantiates the rope for a 2-bend ring
#include "umirope_tools/check.hpp"

using namespace umirope;

TEST(BendRing, BehavesLikeADequeUnderRandomOperations) {
    BendRing<int, 5> ring;
    std::deque<int> ref;
    std::mt19937 rng(7);
    for (int i = 0; i < 20000; ++i) {
        const int op = static_cast<int>(rng() % 5);
        if (op == 0) {
            const bool ok = ring.push_back(i);
            EXPECT_EQ(ok, ref.size() < 5);
            if (ok) ref.push_back(i);
        } else if (op == 1) {
            const bool ok = ring.push_front(i);
            EXPECT_EQ(ok, ref.size() < 5);
            if (ok) ref.push_front(i);
        } else if (op == 2 && !ref.empty()) {
            ring.pop_back();
            ref.pop_back();
        } else if (op == 3 && !ref.empty()) {
            ring.pop_front();
            ref.pop_front();
        } else if (op == 4 && rng() % 50 == 0) {
            ring.clear();
            ref.clear();
        }
        ASSERT_EQ(ring.size(), ref.size());
        for (std::size_t k = 0; k < ref.size(); ++k) ASSERT_EQ(ring[k], ref[k]);
        if (!ref.empty()) {
            EXPECT_EQ(ring.front(), ref.front());
            EXPECT_EQ(ring.back(), ref.back());
        }
    }
}

TEST(BendRing, RefusesPushWhenFullAndStaysUnchanged) {
    BendRing<int, 3> ring;
    EXPECT_TRUE(ring.push_back(1));
    EXPECT_TRUE(ring.push_front(0));
    EXPECT_TRUE(ring.push_back(2));
    EXPECT_TRUE(ring.full());
    EXPECT_FALSE(ring.push_back(3));
    EXPECT_FALSE(ring.push_front(-1));
    ASSERT_EQ(ring.size(), 3u);
    EXPECT_EQ(ring[0], 0);
    EXPECT_EQ(ring[1], 1);
    EXPECT_EQ(ring[2], 2);
    EXPECT_EQ(ring.max_size(), 3u);
}

TEST(BendRing, HoldsItsBendsInlineWithoutHeap) {
    // The whole store is the object itself: capacity × bend plus two indices.
    using Ring = BendRing<Bend<Fixed>, kRetroBends>;
    static_assert(std::is_trivially_copyable_v<Ring>);
    EXPECT_LE(sizeof(Ring), kRetroBends * sizeof(Bend<Fixed>) + 2 * sizeof(std::size_t));
}

TEST(BendRing, FullRingHoldsTheEndBackInsteadOfPassingThroughAWall) {
    // End B is carried round and round a one-tile post; each turn needs four more bends. With a
    // ring of two, the third wrap is refused: the end stops where it was, the rope stays valid.
    TileMap map = TileMap::create(20, 20, 8).value();
    map.setSolid(10, 10, true); // px 80..88
    using SmallRope = BasicRope<float, BendRing<Bend<float>, 2>>;
    RopeDef<float> def{.endA = {84, 40}, .endB = {84, 60}, .length = 20, .kindA = EndKind::Hooked};
    auto rope = SmallRope::create(def, &map).value();
    std::size_t violations = 0;
    bool wasHeld = false;
    for (int i = 1; i <= 720; ++i) {
        const double a = -1.5707963267948966 + i * (3.141592653589793 / 90.0);
        const Vec2<float> target{84.0f + 20.0f * static_cast<float>(std::cos(a)),
                                 84.0f + 20.0f * static_cast<float>(std::sin(a))};
        const std::uint64_t before = rope.stats().bendOverflows;
        const Vec2<float> at = rope.driveEnd(RopeEnd::B, target, &map).value();
        if (rope.stats().bendOverflows > before) {
            EXPECT_FALSE(at == target); // held back, not moved on through the post
            wasHeld = true;
        }
        violations += checkRope(map, rope).size();
        ASSERT_LE(rope.bends().size(), 2u);
    }
    EXPECT_GT(rope.stats().bendOverflows, 0u);
    EXPECT_EQ(rope.bends().size(), 2u); // full, and never more
    EXPECT_EQ(violations, 0u);
    EXPECT_TRUE(wasHeld);
    // The same motion with a 16-bend ring wraps on (two turns: 8 bends) and never overflows.
    auto big = BasicRope<float, BendRing<Bend<float>, kRetroBends>>::create(def, &map).value();
    for (int i = 1; i <= 720; ++i) {
        const double a = -1.5707963267948966 + i * (3.141592653589793 / 90.0);
        (void)big.driveEnd(
            RopeEnd::B,
            {84.0f + 20.0f * static_cast<float>(std::cos(a)), 84.0f + 20.0f * static_cast<float>(std::sin(a))}, &map);
    }
    EXPECT_EQ(big.stats().bendOverflows, 0u);
    EXPECT_GE(big.bends().size(), 8u);
}

TEST(BendRing, RopeRefusesMoreStartingBendsThanItsRingHolds) {
    RopeDef<float> def{.endA = {0, 0}, .endB = {40, 0}, .bends = {{10, 5}, {20, -5}, {30, 5}}, .length = 60};
    auto r = BasicRope<float, BendRing<Bend<float>, 2>>::create(def);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("increase"), std::string::npos) << r.error().message;
}
