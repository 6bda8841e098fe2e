// UMIROPE_ASSERT when on: this file turns the asserts on whatever the build, before anything
// includes assert.hpp (test_assert_off.cpp checks them off).
#ifndef UMIROPE_ASSERTS
#define UMIROPE_ASSERTS 1
#endif
#include "umirope/detail/assert.hpp"

#include <gtest/gtest.h>

TEST(Assert, FailurePrintsConditionFileLineAndMessageThenAborts) {
    EXPECT_DEATH(UMIROPE_ASSERT(1 + 1 == 3, "sums hold"),
                 "test_assert\\.cpp:[0-9]+: UMIROPE_ASSERT\\(1 \\+ 1 == 3\\) failed: sums hold");
}

TEST(Assert, HoldingConditionIsEvaluatedOnceAndPasses) {
    int evaluated = 0;
    UMIROPE_ASSERT(++evaluated == 1, "evaluated once");
    EXPECT_EQ(evaluated, 1);
    EXPECT_EQ(UMIROPE_ASSERTS_ON, 1);
}
