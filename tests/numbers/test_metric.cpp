#include <gtest/gtest.h>

#include <cmath>

#include "umirope/metric.hpp"

using namespace umirope;

TEST(Metric, ManhattanEqualsMagnitudeOnAxes) {
    for (Vec2<float> v : {Vec2<float>{10, 0}, Vec2<float>{0, -4}, Vec2<float>{-7.5f, 0}, Vec2<float>{0, 123}}) {
        EXPECT_FLOAT_EQ(length(v, Metric::Manhattan), length(v, Metric::Magnitude));
        EXPECT_FLOAT_EQ(length(v, Metric::Octagonal), length(v, Metric::Magnitude));
    }
}

TEST(Metric, ManhattanIsSqrt2TimesMagnitudeAt45Degrees) {
    const Vec2<float> v{5, 5};
    EXPECT_NEAR(length(v, Metric::Manhattan) / length(v, Metric::Magnitude), std::sqrt(2.0f), 1e-6f);
}

TEST(Metric, OctagonalStaysInsideItsBoundAndBeatsManhattan) {
    float worst = 0;
    for (int i = 0; i <= 36000; ++i) {
        const double a = i * (2.0 * M_PI / 36000.0);
        const Vec2<float> v{static_cast<float>(100.0 * std::cos(a)), static_cast<float>(100.0 * std::sin(a))};
        const float mag = length(v, Metric::Magnitude);
        const float oct = length(v, Metric::Octagonal);
        const float man = length(v, Metric::Manhattan);
        const float errOct = std::fabs(oct / mag - 1.0f);
        const float errMan = std::fabs(man / mag - 1.0f);
        worst = std::max(worst, errOct);
        EXPECT_LE(errOct, kOctagonalMaxError) << "angle index " << i;
        EXPECT_LE(errOct, errMan + 1e-6f) << "angle index " << i;
    }
    EXPECT_GT(worst, 0.02f); // the documented bound is tight, not a loose guess
}

TEST(Metric, NormalizedHasUnitLengthUnderItsMetric) {
    for (Metric m : {Metric::Magnitude, Metric::Manhattan, Metric::Octagonal}) {
        const Vec2<float> d = normalizedOrZero(Vec2<float>{3, -4}, m);
        EXPECT_NEAR(length(d, m), 1.0f, 1e-6f) << metricName(m);
    }
    EXPECT_EQ(normalizedOrZero(Vec2<float>{0, 0}, Metric::Magnitude), (Vec2<float>{0, 0}));
}
