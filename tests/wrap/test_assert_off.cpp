// UMIROPE_ASSERT when off (NDEBUG and no UMIROPE_ASSERTS, as in Release): the condition is not
// evaluated, so an assert costs nothing. This file turns them off whatever the build.
#include <gtest/gtest.h>

#undef UMIROPE_ASSERTS
#ifndef NDEBUG
#define NDEBUG 1
#endif
#include "umirope/detail/assert.hpp"

TEST(Assert, OffInReleaseNeitherEvaluatesNorAborts) {
    int evaluated = 0;
    UMIROPE_ASSERT(++evaluated == 5, "never evaluated");
    EXPECT_EQ(evaluated, 0);
    EXPECT_EQ(UMIROPE_ASSERTS_ON, 0);
}
