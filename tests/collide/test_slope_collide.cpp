// Ends against 45° slopes (detail/collide.hpp): an end never enters a slope's solid half at any
// speed, stops on the diagonal face or outside it, and slides along it. Judged by an independent
// exact checker written here (GMP rationals, no product code): a point is inside the solid when
// infinitesimal probes in all eight 22.5° directions around it fall inside a tile's polygon, and
// a segment is free when no point of it is inside (tested at each crossing of a grid or diagonal
// line and between consecutive crossings). Float and Q16.16.
#include <gmpxx.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "support/sanitizer.hpp"
#include "support/seeds.hpp"
#include "umirope/detail/clip.hpp"
#include "umirope/umirope.hpp"
#include "umirope_tools/cave.hpp"
#include "umirope_tools/chain.hpp"

using namespace umirope;

namespace {

// ---- The independent checker ----------------------------------------------------------------

mpq_class exact(float v) { return mpq_class(static_cast<double>(v)); }
mpq_class exact(Fixed v) { return mpq_class(static_cast<long>(v.raw())) / 65536; }

struct QPoint {
    mpq_class x, y;
};

template <class T>
QPoint exact(Vec2<T> p) {
    return {exact(p.x), exact(p.y)};
}

mpz_class floorOf(const mpq_class& q) {
    mpz_class out;
    mpz_fdiv_q(out.get_mpz_t(), q.get_num_mpz_t(), q.get_den_mpz_t());
    return out;
}

// The cell holding p + ε·(dx, dy) for an infinitesimal ε > 0 (dx, dy nonzero).
mpz_class probeCell(const mpq_class& v, int d, int ts) {
    const mpq_class u = v / ts;
    mpz_class c = floorOf(u);
    if (u == mpq_class(c) && d < 0) c -= 1;
    return c;
}

// True when p + ε·(dx, dy) lies inside the polygon of the tile it falls in.
bool probeInside(const TileMap& map, const QPoint& p, int dx, int dy) {
    const int ts = map.tileSize();
    const mpz_class cx = probeCell(p.x, dx, ts), cy = probeCell(p.y, dy, ts);
    if (cx < 0 || cy < 0 || cx >= map.width() || cy >= map.height()) return false;
    const int ix = static_cast<int>(cx.get_si()), iy = static_cast<int>(cy.get_si());
    const TileShape s = map.shape(ix, iy);
    if (s == TileShape::Empty) return false;
    if (s == TileShape::Full) return true;
    // Relative to the cell's top-left corner, in tile units: u, v in [0, 1].
    const mpq_class u = p.x / ts - ix, v = p.y / ts - iy;
    // The solid side as g(u, v) > 0, g linear, and the probe's rate of change of g.
    mpq_class g;
    int rate = 0;
    switch (s) {
    case TileShape::SlopeBR:
        g = u + v - 1, rate = dx + dy;
        break; // ◢: below-right of u + v = 1
    case TileShape::SlopeTL:
        g = 1 - u - v, rate = -dx - dy;
        break;
    case TileShape::SlopeBL:
        g = v - u, rate = dy - dx;
        break; // ◣: below-left of v = u
    case TileShape::SlopeTR:
        g = u - v, rate = dx - dy;
        break;
    default:
        break;
    }
    return sgn(g) > 0 || (sgn(g) == 0 && rate > 0);
}

// Interior of the solid region: every direction around p leads into solid.
bool checkerInside(const TileMap& map, const QPoint& p) {
    static const int kProbes[8][2] = {{2, 1}, {1, 2}, {-1, 2}, {-2, 1}, {-2, -1}, {-1, -2}, {1, -2}, {2, -1}};
    for (const auto& d : kProbes)
        if (!probeInside(map, p, d[0], d[1])) return false;
    return true;
}

template <class T>
bool checkerInside(const TileMap& map, Vec2<T> p) {
    return checkerInside(map, exact(p));
}

// Signed side of p against the diagonal of slope tile (cx, cy): > 0 in its solid half.
template <class T>
int checkerSide(const TileMap& map, int cx, int cy, Vec2<T> p) {
    const int ts = map.tileSize();
    const QPoint q = exact(p);
    const mpq_class u = q.x / ts - cx, v = q.y / ts - cy;
    switch (map.shape(cx, cy)) {
    case TileShape::SlopeBR:
        return sgn(u + v - 1);
    case TileShape::SlopeTL:
        return sgn(1 - u - v);
    case TileShape::SlopeBL:
        return sgn(v - u);
    case TileShape::SlopeTR:
        return sgn(u - v);
    default:
        return 0;
    }
}

// True when no point of the segment a→b (a excluded when it is inside: a leg that starts in the
// solid is the start's fault, not the leg's) lies in the solid's interior. The segment is cut at
// every crossing of the lines x = kT, y = kT, x + y = kT, x − y = kT within the map; between
// two crossings it lies in one open triangle of that arrangement (or along one of its lines),
// so a point there stands for the whole piece.
template <class T>
bool checkerSegmentFree(const TileMap& map, Vec2<T> a, Vec2<T> b) {
    const QPoint s = exact(a), e = exact(b);
    const int ts = map.tileSize();
    const mpq_class W = map.width() * ts, H = map.height() * ts;
    std::vector<mpq_class> ts_{0, 1};
    auto addFamily = [&](const mpq_class& g0, const mpq_class& g1, const mpq_class& lo, const mpq_class& hi) {
        if (g0 == g1) return;
        const mpq_class gmin = std::max(std::min(g0, g1), lo), gmax = std::min(std::max(g0, g1), hi);
        if (gmax < gmin) return;
        for (mpz_class k = floorOf(gmin / ts); k * ts <= gmax; ++k) {
            const mpq_class t = (mpq_class(k * ts) - g0) / (g1 - g0);
            if (t > 0 && t < 1) ts_.push_back(t);
        }
    };
    addFamily(s.x, e.x, 0, W);
    addFamily(s.y, e.y, 0, H);
    addFamily(s.x + s.y, e.x + e.y, 0, W + H);
    addFamily(s.x - s.y, e.x - e.y, -H, W);
    std::sort(ts_.begin(), ts_.end());
    ts_.erase(std::unique(ts_.begin(), ts_.end()), ts_.end());
    auto at = [&](const mpq_class& t) { return QPoint{s.x + (e.x - s.x) * t, s.y + (e.y - s.y) * t}; };
    for (std::size_t i = 0; i + 1 < ts_.size(); ++i) {
        if (checkerInside(map, at((ts_[i] + ts_[i + 1]) / 2))) return false;
        if (checkerInside(map, at(ts_[i + 1]))) return false;
    }
    return true;
}

// ---- Helpers -------------------------------------------------------------------------------

template <class T>
Vec2<T> vec(double x, double y) {
    return {ScalarTraits<T>::fromFloat(static_cast<float>(x)), ScalarTraits<T>::fromFloat(static_cast<float>(y))};
}

template <class T>
Vec2<T> finalOf(const detail::ClippedMotion<T>& m, Vec2<T> from) {
    return m.legs > 0 ? m.legEnd[m.legs - 1] : from;
}

// clipMotion from → to, with every leg and the final point judged by the checker.
template <class T>
::testing::AssertionResult clipIsFree(const TileMap& map, Vec2<T> from, Vec2<T> to, Vec2<T>* end = nullptr) {
    const detail::ClippedMotion<T> m = detail::clipMotion(map, from, to);
    Vec2<T> p = from;
    for (int i = 0; i < m.legs; ++i) {
        if (!checkerSegmentFree(map, p, m.legEnd[i]))
            return ::testing::AssertionFailure()
                   << "leg " << i << " from (" << ScalarTraits<T>::toFloat(p.x) << ", " << ScalarTraits<T>::toFloat(p.y)
                   << ") to (" << ScalarTraits<T>::toFloat(m.legEnd[i].x) << ", "
                   << ScalarTraits<T>::toFloat(m.legEnd[i].y) << ") enters the solid";
        p = m.legEnd[i];
    }
    if (checkerInside(map, p))
        return ::testing::AssertionFailure()
               << "ends inside at (" << ScalarTraits<T>::toFloat(p.x) << ", " << ScalarTraits<T>::toFloat(p.y) << ")";
    if (end) *end = p;
    return ::testing::AssertionSuccess();
}

const char* const kShapes[4] = {"/", "\\", "7", "r"};

// A 5 × 5 map of 8 px tiles with one slope at (2, 2).
TileMap oneSlope(int which) {
    std::string text = ".....\n.....\n..";
    text += kShapes[which];
    text += "..\n.....\n.....\n";
    return TileMap::fromAscii(text).value();
}

template <class T>
void thrownEndNeverEnters() {
    using S = ScalarTraits<T>;
    const double speeds[] = {1.0, 10.0, 100.0, 1e3, 1e4, 1e5, 1e6};
    // Q16.16 holds ±32767 px: from 1e5 px/frame on its motion is the longest the range holds
    // (30000 px), and 1e6 would repeat it.
    const bool fixed = std::is_same_v<T, Fixed>;
    std::int64_t motions = 0, diagonalStops = 0;
    for (int which = 0; which < 4; ++which) {
        const TileMap map = oneSlope(which);
        // Aims: the triangle's tips and right angle, the diagonal's middle, the triangle's
        // centroid, the empty half's middle.
        std::vector<Vec2<double>> aims{{16, 16}, {24, 16}, {16, 24}, {24, 24}, {20, 20}};
        const Vec2<double> corners[4] = {{16, 16}, {24, 16}, {16, 24}, {24, 24}};
        for (const Vec2<double> c : corners) aims.push_back({(2 * c.x + 20) / 3, (2 * c.y + 20) / 3});
        std::vector<Vec2<double>> dirs;
        // Every 4th of the 240 directions under ASan/UBSan (sanitizer.hpp), all in `make test`.
        for (int k = 0; k < 240; k += umirope::testing::kSanitizerScale) {
            const double a = (k + 0.37) * 3.14159265358979323846 / 120.0;
            dirs.push_back({std::cos(a), std::sin(a)});
        }
        for (int sx : {-1, 1})
            for (int sy : {-1, 1}) dirs.push_back({sx * 0.70710678118654752, sy * 0.70710678118654752});
        for (const double speed : speeds) {
            if (fixed && speed > 1e5) continue;
            const double half = fixed ? std::min(speed * 0.5, 15000.0) : speed * 0.5;
            for (const Vec2<double> aim : aims) {
                for (const Vec2<double> d : dirs) {
                    Vec2<T> from = vec<T>(aim.x - d.x * half, aim.y - d.y * half);
                    Vec2<T> to = vec<T>(aim.x + d.x * half, aim.y + d.y * half);
                    // Exactly along a diagonal: the offsets rounded as one value.
                    if (std::fabs(std::fabs(d.x) - std::fabs(d.y)) < 1e-12) {
                        const T h = ScalarTraits<T>::fromFloat(static_cast<float>(half));
                        const Vec2<T> c = vec<T>(aim.x, aim.y);
                        const int dx = d.x > 0 ? 1 : -1, dy = d.y > 0 ? 1 : -1;
                        from = {dx > 0 ? c.x - h : c.x + h, dy > 0 ? c.y - h : c.y + h};
                        to = {dx > 0 ? c.x + h : c.x - h, dy > 0 ? c.y + h : c.y - h};
                    }
                    for (int perturb = 0; perturb < 3; ++perturb) {
                        Vec2<T> f = from;
                        if (perturb == 1) f.x = detail::stepUlp(f.x, 1);
                        if (perturb == 2) f.y = detail::stepUlp(f.y, -1);
                        if (checkerInside(map, f)) continue;
                        ++motions;
                        Vec2<T> end{};
                        ASSERT_TRUE(clipIsFree(map, f, to, &end))
                            << kShapes[which] << " speed " << speed << " aim " << aim.x << "," << aim.y;
                        const detail::ClippedMotion<T> m = detail::clipMotion(map, f, to);
                        if (m.blockedDiag) {
                            ++diagonalStops;
                            // The end slides on the face's line: on it, or a few ulps outside.
                            EXPECT_LE(checkerSide(map, 2, 2, end), 0)
                                << kShapes[which] << " speed " << speed << " from " << S::toFloat(f.x) << ","
                                << S::toFloat(f.y) << " to " << S::toFloat(to.x) << "," << S::toFloat(to.y) << " end "
                                << S::toFloat(end.x) << "," << S::toFloat(end.y) << " legs " << m.legs << " bx "
                                << m.blockedX << m.blockedY;
                        }
                    }
                }
            }
        }
    }
    EXPECT_GT(motions, umirope::testing::sanitizerScaled(50000));
    EXPECT_GT(diagonalStops, umirope::testing::sanitizerScaled(5000));
}

// The typed tests below run once for float (SlopeCollision/0) and once for Q16.16 (/1).
template <class T>
class SlopeCollision : public ::testing::Test {};
using Scalars = ::testing::Types<float, Fixed>;
TYPED_TEST_SUITE(SlopeCollision, Scalars);

} // namespace

TYPED_TEST(SlopeCollision, ThrownEndNeverEntersAnySlope) { thrownEndNeverEnters<TypeParam>(); }

namespace {

template <class T>
void pointsOnAndInsideTheDiagonal() {
    for (int which = 0; which < 4; ++which) {
        const TileMap map = oneSlope(which);
        // Points along the diagonal of tile (2, 2): on it (exact), and an ulp to each side.
        for (int k = 0; k <= 64; ++k) {
            const double u = k / 64.0;
            const bool rising = which == 0 || which == 3; // '/' and 'r' share the rising diagonal
            const Vec2<T> on = vec<T>(16 + 8 * u, rising ? 24 - 8 * u : 16 + 8 * u);
            ASSERT_EQ(checkerSide(map, 2, 2, on), 0);
            EXPECT_FALSE(detail::insideSolid(map, on)) << kShapes[which] << " u " << u;
            EXPECT_FALSE(checkerInside(map, on));
            for (int axis = 0; axis < 2; ++axis)
                for (int dir : {-1, 1}) {
                    Vec2<T> off = on;
                    if (axis == 0) {
                        off.x = detail::stepUlp(off.x, dir);
                    } else {
                        off.y = detail::stepUlp(off.y, dir);
                    }
                    const bool inSolidHalf = checkerSide(map, 2, 2, off) > 0;
                    EXPECT_EQ(detail::insideSolid(map, off), checkerInside(map, off))
                        << kShapes[which] << " u " << u << " axis " << axis << " dir " << dir;
                    if (k > 0 && k < 64) {
                        EXPECT_EQ(detail::insideSolid(map, off), inSolidHalf);
                    }
                }
        }
    }
}

} // namespace

TEST(SlopeCollision, APointOnTheDiagonalIsFreeAndAnUlpInsideIsNot) {
    pointsOnAndInsideTheDiagonal<float>();
    pointsOnAndInsideTheDiagonal<Fixed>();
}

TEST(SlopeCollision, InsideSolidAgreesWithTheCheckerOnRandomMaps) {
    Random rng(7);
    const char shapes[] = "./\\7r#";
    for (int trial = 0; trial < 20; ++trial) {
        std::string text;
        for (int y = 0; y < 6; ++y) {
            for (int x = 0; x < 6; ++x) text += shapes[rng.below(6)];
            text += '\n';
        }
        const TileMap map = TileMap::fromAscii(text).value();
        // Every grid vertex, edge midpoint and quarter point, and random points.
        for (int i = 0; i <= 6 * 4; ++i)
            for (int j = 0; j <= 6 * 4; ++j) {
                const Vec2<float> p{i * 2.0f, j * 2.0f};
                ASSERT_EQ(detail::insideSolid(map, p), checkerInside(map, p)) << text << p.x << "," << p.y;
                const Vec2<Fixed> q{Fixed{i * 2}, Fixed{j * 2}};
                ASSERT_EQ(detail::insideSolid(map, q), checkerInside(map, q)) << text << i * 2 << "," << j * 2;
            }
        for (int k = 0; k < 2000; ++k) {
            const Vec2<float> p{static_cast<float>(rng.uniform(0, 48)), static_cast<float>(rng.uniform(0, 48))};
            ASSERT_EQ(detail::insideSolid(map, p), checkerInside(map, p));
        }
    }
}

TEST(SlopeCollision, CreateRefusesAnEndInASlopesSolidHalf) {
    const TileMap map = TileMap::fromAscii("....\n./..\n....\n").value(); // ◢ at (1, 1): 8..16 px
    RopeDef<float> def;
    def.endA = {4.0f, 4.0f};
    def.length = 20.0f;
    def.endB = {14.0f, 14.0f}; // below-right of x + y = 24: solid
    EXPECT_FALSE(Rope::create(def, &map).ok());
    def.endB = {10.0f, 10.0f}; // the empty half of the same tile
    EXPECT_TRUE(Rope::create(def, &map).ok());
    def.endB = {12.0f, 12.0f}; // on the diagonal
    EXPECT_TRUE(Rope::create(def, &map).ok());
    def.endB = {12.0f, std::nextafter(12.0f, 13.0f)}; // an ulp inside
    EXPECT_FALSE(Rope::create(def, &map).ok());
}

namespace {

template <class T>
void grazingAndTipMotions() {
    using S = ScalarTraits<T>;
    const TileMap map = oneSlope(0); // ◢ at (2, 2): diagonal from (16, 24) to (24, 16)
    // Exactly along the diagonal, through both tips and beyond: free, untouched.
    {
        const Vec2<T> from = vec<T>(10, 30), to = vec<T>(30, 10);
        const detail::ClippedMotion<T> m = detail::clipMotion(map, from, to);
        ASSERT_EQ(m.legs, 1);
        EXPECT_EQ(m.legEnd[0], to);
        EXPECT_FALSE(m.blockedDiag);
        EXPECT_TRUE(clipIsFree(map, from, to));
    }
    // An ulp on the free side of the diagonal: free. An ulp on the solid side: stopped at once
    // (it starts an ulp from the face) and never inside.
    for (int side : {-1, 1}) {
        Vec2<T> from = vec<T>(12, 28), to = vec<T>(28, 12);
        from.y = detail::stepUlp(from.y, side);
        to.y = detail::stepUlp(to.y, side);
        Vec2<T> end{};
        EXPECT_TRUE(clipIsFree(map, from, to, &end));
        const detail::ClippedMotion<T> m = detail::clipMotion(map, from, to);
        if (side < 0) {
            EXPECT_FALSE(m.blockedDiag);
            EXPECT_EQ(end, to);
        } else {
            EXPECT_TRUE(m.blockedX || m.blockedY || m.blockedDiag);
        }
    }
    // Through the top tip (24, 16) from above-left into the empty cell beyond: free (the
    // motion touches the triangle at a vertex only).
    for (const auto& [from, to] :
         {std::pair{vec<T>(20, 12), vec<T>(28, 20)}, std::pair{vec<T>(24, 8), vec<T>(24, 30)},
          std::pair{vec<T>(16, 8), vec<T>(32, 24)}, std::pair{vec<T>(18, 17), vec<T>(30, 15)}}) {
        Vec2<T> end{};
        EXPECT_TRUE(clipIsFree(map, from, to, &end));
    }
    // Into the tip between the straight face and the diagonal: stopped at the tip (exactly),
    // then the rest (−2, 6) slides out along the face that keeps most of it: down the right face.
    {
        const Vec2<T> from = vec<T>(26, 10), to = vec<T>(22, 22);
        Vec2<T> end{};
        EXPECT_TRUE(clipIsFree(map, from, to, &end));
        const detail::ClippedMotion<T> m = detail::clipMotion(map, from, to);
        ASSERT_EQ(m.legs, 2);
        EXPECT_EQ(m.legEnd[0], vec<T>(24, 16));
        EXPECT_EQ(end, vec<T>(24, 22));
        EXPECT_TRUE(m.blockedX);
        EXPECT_FALSE(m.blockedY);
    }
    // Straight down onto the tip: the rest slides down the same face.
    {
        const Vec2<T> from = vec<T>(24, 4), to = vec<T>(24, 20);
        Vec2<T> end{};
        EXPECT_TRUE(clipIsFree(map, from, to, &end));
        EXPECT_EQ(end, to); // along the grid line x = 24: the face, not a crack
    }
    // Onto the middle of the face, straight down from above: stops on the face, slides left.
    {
        const Vec2<T> from = vec<T>(20, 10), to = vec<T>(20, 22);
        const detail::ClippedMotion<T> m = detail::clipMotion(map, from, to);
        EXPECT_TRUE(m.blockedDiag);
        EXPECT_EQ(m.diagX, 1);
        EXPECT_EQ(m.diagY, 1);
        ASSERT_GE(m.legs, 2);
        // On the face (x + y = 40), where the motion meets it (Q16.16's quotient is truncated).
        EXPECT_EQ(checkerSide(map, 2, 2, m.legEnd[0]), 0);
        EXPECT_NEAR(S::toFloat(m.legEnd[0].y), 20.0f, 1e-3f);
        const Vec2<T> end = finalOf(m, from);
        // 2 px left past the stop into the solid: half of it goes along the face.
        EXPECT_NEAR(S::toFloat(end.x), 19.0f, 1e-4f);
        EXPECT_NEAR(S::toFloat(end.y), 21.0f, 1e-4f);
        EXPECT_TRUE(clipIsFree(map, from, to));
    }
    // A motion straight into a straight face of the triangle (the right face, from the right):
    // a full tile's stop.
    {
        const Vec2<T> from = vec<T>(30, 21), to = vec<T>(20, 21);
        const detail::ClippedMotion<T> m = detail::clipMotion(map, from, to);
        EXPECT_TRUE(m.blockedX);
        EXPECT_FALSE(m.blockedDiag);
        EXPECT_EQ(finalOf(m, from), vec<T>(24, 21));
    }
    // Through the cell's empty half without touching the diagonal.
    {
        const Vec2<T> from = vec<T>(17, 8), to = vec<T>(17, 22.5);
        Vec2<T> end{};
        EXPECT_TRUE(clipIsFree(map, from, to, &end));
        EXPECT_EQ(end, to);
    }
}

} // namespace

TEST(SlopeCollision, GrazingTipsAndUlpsAreDecidedExactly) {
    grazingAndTipMotions<float>();
    grazingAndTipMotions<Fixed>();
}

namespace {

// A long ramp '/' (rising to the right), each tile with a full tile below it so the face is one
// straight line: the face is x + y = 160 px (tiles of 8 px, ramp from (4, 15) to (15, 4)).
TileMap ramp() {
    std::string text;
    for (int y = 0; y < 20; ++y) {
        for (int x = 0; x < 20; ++x) {
            const int r = 19 - x; // ramp tile row for column x
            text += (x >= 4 && x <= 15 && y == r) ? '/' : (x >= 4 && x <= 15 && y > r) ? '#' : '.';
        }
        text += '\n';
    }
    return TileMap::fromAscii(text).value();
}

template <class T>
void frictionlessSlide() {
    using S = ScalarTraits<T>;
    const TileMap map = ramp();
    // Start on the face (x + y = 160) and push by a constant (dx, dy) each frame: per frame the
    // end moves by ((dx − dy)/2, (dy − dx)/2) along the face.
    for (const auto& [dx, dy] :
         {std::pair{0.0, 2.0}, std::pair{1.0, 3.0}, std::pair{-0.5, 1.5}, std::pair{3.0, 0.25}}) {
        Vec2<T> p = vec<T>(100, 60);
        for (int frame = 0; frame < 20; ++frame) {
            const Vec2<T> to = {p.x + S::fromFloat(static_cast<float>(dx)), p.y + S::fromFloat(static_cast<float>(dy))};
            Vec2<T> end{};
            ASSERT_TRUE(clipIsFree(map, p, to, &end));
            const double along = (dx - dy) / 2;
            EXPECT_NEAR(S::toFloat(end.x) - S::toFloat(p.x), along, 1e-3) << dx << "," << dy << " frame " << frame;
            EXPECT_NEAR(S::toFloat(end.y) - S::toFloat(p.y), -along, 1e-3);
            EXPECT_NEAR(S::toFloat(end.x) + S::toFloat(end.y), 160.0, 1e-3);
            p = end;
        }
    }
}

template <class T>
void fallsAndSlidesUnderGravity() {
    using S = ScalarTraits<T>;
    const TileMap map = ramp();
    RopeDef<T> def;
    def.endA = vec<T>(120, 4);
    def.endB = vec<T>(100, 20); // above the ramp (face at y = 60 for x = 100)
    def.kindA = EndKind::Hooked;
    def.mode = RopeMode::Rope;
    def.length = S::fromInt(1000); // slack: only gravity and the ramp act on end B
    auto made = BasicRope<T>::create(def, &map);
    ASSERT_TRUE(made.ok()) << made.error().message;
    BasicRope<T> rope = std::move(made).value();
    const StepContext<T> ctx{vec<T>(0, 0.25), &map};
    float lastX = 100.0f, lastVx = 0.0f;
    bool landed = false;
    int downhill = 0;
    for (int frame = 0; frame < 120; ++frame) {
        const Vec2<T> before = rope.endB().position;
        rope.integrate(ctx);
        const Vec2<T> now = rope.endB().position;
        ASSERT_FALSE(checkerInside(map, now)) << "frame " << frame;
        ASSERT_TRUE(checkerSegmentFree(map, before, now)) << "frame " << frame;
        const float x = S::toFloat(now.x), y = S::toFloat(now.y);
        const float vx = S::toFloat(rope.endB().velocity().x);
        if (landed) {
            EXPECT_NEAR(x + y, 160.0f, 1e-2f) << "frame " << frame; // stays on the face
            EXPECT_LE(x, lastX) << "frame " << frame;               // x only goes downhill
            if (x < lastX) ++downhill;
            // Frictionless on 45°: gravity's part along the face, (−g/2, g/2) a frame, is kept
            // whole, and its part into the face is dropped.
            EXPECT_NEAR(vx - lastVx, -0.125f, 1e-3f) << "frame " << frame;
        }
        if (!landed && x + y > 159.9f) landed = true;
        lastX = x;
        lastVx = vx;
        if (x < 40.0f) break; // the ramp's foot
    }
    EXPECT_TRUE(landed);
    EXPECT_GT(downhill, 10);
    // It sped up along the face: the last frame's motion beats a frame's gravity.
    EXPECT_GT(S::toFloat(rope.endB().velocity().x) * -1.0f, 0.25f);
}

} // namespace

TEST(SlopeCollision, ConstantPushSlidesByHalfTheDifferenceAlongTheFace) {
    frictionlessSlide<float>();
    frictionlessSlide<Fixed>();
}

TEST(SlopeCollision, FallingEndSlidesDownTheRampAndNeverEnters) {
    fallsAndSlidesUnderGravity<float>();
    fallsAndSlidesUnderGravity<Fixed>();
}

TEST(SlopeCollision, CracksBetweenStraightFacesOfSlopesAreSolid) {
    // ◢ then ◣ side by side: their right and left faces meet in a full crack at x = 16.
    const TileMap map = TileMap::fromAscii("....\n./\\.\n....\n").value();
    EXPECT_TRUE(detail::insideSolid(map, Vec2<float>{16.0f, 12.0f}));
    EXPECT_TRUE(checkerInside(map, Vec2<float>{16.0f, 12.0f}));
    // Down the crack from the peak (16, 8): stopped at once.
    const detail::ClippedMotion<float> m = detail::clipMotion(map, Vec2<float>{16.0f, 2.0f}, Vec2<float>{16.0f, 14.0f});
    EXPECT_EQ(finalOf(m, Vec2<float>{16.0f, 2.0f}), (Vec2<float>{16.0f, 8.0f}));
    // ◢ then ◢: the face between them is open (the right one touches it at its foot only).
    const TileMap saw = TileMap::fromAscii("....\n.//.\n....\n").value();
    EXPECT_FALSE(detail::insideSolid(saw, Vec2<float>{16.0f, 12.0f}));
    EXPECT_TRUE(clipIsFree(saw, Vec2<float>{16.0f, 2.0f}, Vec2<float>{16.0f, 14.0f}));
}

namespace {

template <class T>
void randomSlopeMaps(std::uint64_t seed, int trials, int motions) {
    using S = ScalarTraits<T>;
    Random rng(seed);
    const char shapes[] = "....../\\7r#";
    for (int trial = 0; trial < trials; ++trial) {
        std::string text;
        const int side = 10;
        for (int y = 0; y < side; ++y) {
            for (int x = 0; x < side; ++x) text += shapes[rng.below(sizeof(shapes) - 1)];
            text += '\n';
        }
        const TileMap map = TileMap::fromAscii(text).value();
        Vec2<T> p = vec<T>(rng.uniform(0, 80), rng.uniform(0, 80));
        while (checkerInside(map, p)) p = vec<T>(rng.uniform(0, 80), rng.uniform(0, 80));
        for (int k = 0; k < motions; ++k) {
            const double reach = std::pow(10.0, rng.uniform(-1, 3));
            const double a = rng.uniform(0, 6.283185307179586);
            Vec2<T> to = {p.x + S::fromFloat(static_cast<float>(reach * std::cos(a))),
                          p.y + S::fromFloat(static_cast<float>(reach * std::sin(a)))};
            if (k % 5 == 0) {
                // Exactly diagonal motions, the kind that run along faces and through tips.
                const T h = S::fromFloat(static_cast<float>(reach));
                to = {rng.below(2) ? p.x + h : p.x - h, rng.below(2) ? p.y + h : p.y - h};
            }
            if (k % 7 == 0) {
                // Aim at a grid vertex (a tip) exactly.
                to = vec<T>(8.0 * static_cast<double>(rng.below(11)), 8.0 * static_cast<double>(rng.below(11)));
            }
            Vec2<T> end{};
            ASSERT_TRUE(clipIsFree(map, p, to, &end)) << "trial " << trial << " motion " << k << "\n" << text;
            p = end;
        }
    }
}

} // namespace

// Float draws its maps from seed 11, Q16.16 from seed 12.
TYPED_TEST(SlopeCollision, LongMotionsAcrossRandomSlopesStayFree) {
    using umirope::testing::perScalar;
    randomSlopeMaps<TypeParam>(perScalar<TypeParam>(11, 12), umirope::testing::sanitizerScaled(100), 300);
}

namespace {

template <class T>
void settlesInAValley() {
    using S = ScalarTraits<T>;
    // ◣ then ◢ over a floor: a V whose bottom is the vertex (16, 24).
    const TileMap map = TileMap::fromAscii("....\n....\n.\\/.\n####\n").value();
    RopeDef<T> def{.endA = vec<T>(16, 1),
                   .endB = vec<T>(11.5, 4),
                   .length = S::fromInt(1000),
                   .mode = RopeMode::Rope,
                   .kindA = EndKind::Hooked};
    auto made = BasicRope<T>::create(def, &map);
    ASSERT_TRUE(made.ok()) << made.error().message;
    BasicRope<T> rope = std::move(made).value();
    const StepContext<T> ctx{vec<T>(0, 0.2), &map};
    for (int frame = 0; frame < 300; ++frame) {
        const Vec2<T> before = rope.endB().position;
        rope.integrate(ctx);
        ASSERT_FALSE(checkerInside(map, rope.endB().position)) << "frame " << frame;
        ASSERT_TRUE(checkerSegmentFree(map, before, rope.endB().position)) << "frame " << frame;
    }
    EXPECT_NEAR(S::toFloat(rope.endB().position.x), 16.0f, 0.5f);
    EXPECT_NEAR(S::toFloat(rope.endB().position.y), 24.0f, 0.5f);
}

} // namespace

TEST(SlopeCollision, AnEndDroppedInAValleySettlesAtItsBottom) {
    settlesInAValley<float>();
    settlesInAValley<Fixed>();
}

TEST(SlopeCollision, DrivenAndSwingingRopesOverSlopesStayOutOfTheSolid) {
    // The whole rope, not only its ends: driven (end B carried in random steps of up to 40 px)
    // and swinging under gravity, over random maps of slopes and full tiles, every segment
    // free and both ends outside after every frame (the wrap's part is wrap.hpp's; this
    // checks that the legs it is given keep it out of the solid).
    Random rng(99);
    const char shapes[] = "......./\\7r#";
    int ropes = 0;
    const int trials = umirope::testing::sanitizerScaled(60); // a quarter under ASan/UBSan (sanitizer.hpp)
    for (int trial = 0; trial < trials; ++trial) {
        std::string text;
        for (int y = 0; y < 12; ++y) {
            for (int x = 0; x < 12; ++x) text += shapes[rng.below(sizeof(shapes) - 1)];
            text += '\n';
        }
        const TileMap map = TileMap::fromAscii(text).value();
        Vec2<float> a{}, b{};
        do {
            a = {static_cast<float>(rng.uniform(0, 96)), static_cast<float>(rng.uniform(0, 96))};
        } while (checkerInside(map, a));
        do {
            b = {static_cast<float>(rng.uniform(0, 96)), static_cast<float>(rng.uniform(0, 96))};
        } while (checkerInside(map, b) || !checkerSegmentFree(map, a, b));
        const bool swing = trial % 2 == 1;
        RopeDef<float> def{.endA = a,
                           .endB = b,
                           .length = swing ? length(b - a, Metric::Magnitude) + 1.0f : 1000.0f,
                           .kindA = EndKind::Hooked,
                           .kindB = !swing ? EndKind::Hooked : EndKind::Free};
        auto made = Rope::create(def, &map);
        ASSERT_TRUE(made.ok()) << made.error().message;
        Rope rope = std::move(made).value();
        ++ropes;
        std::vector<Vec2<float>> pts;
        for (int k = 0; k < 300; ++k) {
            if (swing) {
                if (k % 50 == 0) {
                    ASSERT_TRUE(rope.setVelocity(RopeEnd::B, {static_cast<float>(rng.uniform(-30, 30)),
                                                              static_cast<float>(rng.uniform(-30, 30))})
                                    .ok());
                }
                rope.step(StepContext<float>{{0.0f, 0.3f}, &map});
            } else {
                const Vec2<float> t = rope.endB().position + Vec2<float>{static_cast<float>(rng.uniform(-40, 40)),
                                                                         static_cast<float>(rng.uniform(-40, 40))};
                ASSERT_TRUE(rope.driveEnd(RopeEnd::B, t, &map).ok());
            }
            rope.points(pts);
            ASSERT_FALSE(checkerInside(map, pts.back())) << "trial " << trial << " frame " << k << "\n" << text;
            for (std::size_t i = 0; i + 1 < pts.size(); ++i)
                ASSERT_TRUE(checkerSegmentFree(map, pts[i], pts[i + 1]))
                    << "trial " << trial << " frame " << k << " segment " << i << "\n"
                    << text;
        }
    }
    EXPECT_EQ(ropes, trials);
}

TEST(SlopeCollision, AChainLaidOnARampSlidesDownItAndStaysOut) {
    // The toolkit's Verlet chain (the twin the benchmarks compare with) uses the same clip:
    // a slack chain dropped on the ramp x + y = 160 px slides down along it, every particle out.
    const TileMap map = ramp();
    ChainDef def;
    def.endA = {110.0f, 30.0f};
    def.endB = {126.0f, 30.0f};
    def.length = 16.0f;
    def.segments = 4;
    def.lockedA = false;
    auto made = Chain::create(def, &map);
    ASSERT_TRUE(made.ok()) << made.error().message;
    Chain chain = std::move(made).value();
    for (int frame = 0; frame < 90; ++frame) {
        chain.step({0.0f, 0.25f}, &map);
        for (const Particle<float>& p : chain.particles())
            ASSERT_FALSE(checkerInside(map, p.position)) << "frame " << frame;
    }
    // Down the ramp (to the left of where it fell), resting on or near the face.
    EXPECT_LT(chain.endA().position.x, 100.0f);
    EXPECT_GT(chain.stats().blocks, 0u);
}
