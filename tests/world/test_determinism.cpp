#include <gtest/gtest.h>

#include <cstdio>

#include "support/determinism_scene.hpp"
#include "umirope/bend_ring.hpp"
#include "umirope_tools/check.hpp"

using namespace umirope;

namespace {
std::string hex(std::uint64_t v) {
    char buf[24];
    std::snprintf(buf, sizeof buf, "0x%016llx", static_cast<unsigned long long>(v));
    return buf;
}
const char* kUpdateHint =
    "the scene's state after 10000 frames changed; if the rope code changed on purpose, update the "
    "hash in tests/support/determinism_scene.hpp in the same commit and say why";
} // namespace

TEST(Determinism, FloatRunMatchesCommittedHash) {
    const std::uint64_t h = scene::runHash<float>(scene::kFrames);
    EXPECT_EQ(h, scene::kFloatHash) << "got " << hex(h) << ": " << kUpdateHint;
}

TEST(Determinism, FixedRunMatchesCommittedHash) {
    resetFixedOverflowCount();
    const std::uint64_t h = scene::runHash<Fixed>(scene::kFrames);
    EXPECT_EQ(h, scene::kFixedHash) << "got " << hex(h) << ": " << kUpdateHint;
    EXPECT_EQ(fixedOverflowCount(), 0u);
}

TEST(Determinism, SceneWrapsUnwrapsAndKeepsItsInvariants) {
    // The committed hashes only mean something if the scene exercises the wrap code.
    auto check = [](auto zero) {
        using T = decltype(zero);
        auto w = scene::makeWorld<T>();
        std::size_t violations = 0;
        for (int f = 0; f < scene::kFrames; ++f) {
            scene::stepScript(w);
            if (f % 10 == 0)
                for (const auto& r : w.ropes()) violations += checkRope(*w.map(), r).size();
        }
        for (const auto& r : w.ropes()) {
            EXPECT_GT(r.stats().wraps, 0u) << ScalarTraits<T>::name;
            EXPECT_GT(r.stats().unwraps, 0u) << ScalarTraits<T>::name;
        }
        EXPECT_EQ(violations, 0u) << ScalarTraits<T>::name;
    };
    check(0.0f);
    check(Fixed{});
}

TEST(Determinism, FloatRunTwiceIsIdenticalEveryFrame) {
    auto a = scene::makeWorld<float>();
    auto b = scene::makeWorld<float>();
    for (int f = 0; f < scene::kFrames; ++f) {
        scene::stepScript(a);
        scene::stepScript(b);
        ASSERT_EQ(stateHash(a), stateHash(b)) << "frame " << f;
    }
}

TEST(Determinism, RingStoreRunsTheSameAsDeque) {
    // A 16-bend ring that never fills changes nothing: same bits as std::deque.
    EXPECT_EQ((scene::runHash<Fixed, BendRing<Bend<Fixed>, kRetroBends>>(2000)), scene::runHash<Fixed>(2000));
    EXPECT_EQ((scene::runHash<float, BendRing<Bend<float>, kRetroBends>>(2000)), scene::runHash<float>(2000));
}

TEST(StateHash, SeesEveryBitOfTheState) {
    auto w = scene::makeWorld<Fixed>();
    const std::uint64_t h0 = stateHash(w);
    EXPECT_EQ(stateHash(scene::makeWorld<Fixed>()), h0);
    const RopeId over = w.ropeIds()[1];
    (void)w.setLength(over, Fixed::fromRaw(w.rope(over).length().raw() + 1));
    EXPECT_NE(stateHash(w), h0); // one unit of 1/65536 px
}
