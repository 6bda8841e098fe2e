// Fuzzes the wrap's geometry (issue 12): from the input bytes a small map (at most 16 x 16 tiles,
// pinches stamped in; in half of the inputs 45° slopes and straight ramps), a float rope with a
// valid start (anywhere free, a slope's empty half too), and a sequence of driveEnd / step /
// solve / reel operations whose targets are mostly snapped onto grid lines, vertices, 45°
// diagonals, lines through two corners or the rope's own bends, or nudged a few ulps off them.
// After every operation the exact checker (tests/checkers/exact_check.hpp: GMP rationals, no tolerance,
// no product code) judges the stored rope; any violation prints the case and aborts.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "checkers/exact_check.hpp"
#include "support/exact_harness.hpp"

namespace {

using namespace umirope;

// Choices read from the fuzzer's bytes; 0 once they run out (so every input is a finite case).
class ByteSource {
public:
    ByteSource(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
    bool empty() const { return pos_ >= size_; }
    std::uint64_t below(std::uint64_t n) {
        if (n <= 1) return 0;
        std::uint64_t v = byte();
        if (n > 256) v = (v << 8) | byte();
        if (n > 65536) v = (v << 16) | (std::uint64_t{byte()} << 8) | byte();
        return v % n;
    }
    double uniform(double lo, double hi) {
        const std::uint32_t v = (std::uint32_t{byte()} << 16) | (std::uint32_t{byte()} << 8) | byte();
        return lo + (hi - lo) * (static_cast<double>(v) / 16777216.0);
    }

private:
    std::uint8_t byte() { return pos_ < size_ ? data_[pos_++] : 0; }
    const std::uint8_t* data_;
    std::size_t size_;
    std::size_t pos_ = 0;
};

[[noreturn]] void fail(const TileMap& map, const std::string& what) {
    std::fprintf(stderr, "fuzz_geometry: %s\nmap:\n%s", what.c_str(), map.toAscii().c_str());
    std::abort();
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace umirope::testing;
    ByteSource src(data, size);
    const int w = 1 + static_cast<int>(src.below(16)), h = 1 + static_cast<int>(src.below(16));
    const double density = src.uniform(0.0, 0.5);
    const int pinches = static_cast<int>(src.below(4));
    // Slopes: half of the inputs turn solid tiles into 45° slopes (a chance read from the bytes)
    // and stamp up to two straight ramps in; the ends start anywhere free, a slope's empty half too.
    const bool sloped = src.below(2) == 0;
    const double slopes = sloped ? src.uniform(0.0, 1.0) : 0.0;
    const int ramps = sloped ? static_cast<int>(src.below(3)) : 0;
    const TileMap map = hardMap(src, w, h, density, pinches, 8, slopes, ramps);
    const auto corners = convexCorners(map);
    const Vec2<float> centre{4.0f * static_cast<float>(w), 4.0f * static_cast<float>(h)};
    const Vec2<float> a = hardTarget(src, map, corners, centre, centre);
    const Vec2<float> b = hardTarget(src, map, corners, a, a);
    if (a == b || !freePoint(map, a) || !freePoint(map, b) || !freeSegment(map, a, b)) return 0;

    RopeDef<float> def;
    def.endA = a;
    def.endB = b;
    def.length = std::fmax(length(b - a, Metric::Magnitude) * static_cast<float>(src.uniform(0.5, 1.2)), 1.0f);
    def.kindA = src.below(2) == 0 ? EndKind::Hooked : EndKind::Free;
    def.kindB = src.below(4) == 0 ? EndKind::Hooked : EndKind::Free;
    def.metric = static_cast<Metric>(src.below(3));
    def.mode = src.below(2) ? RopeMode::Rod : RopeMode::Rope;
    def.stiffness = src.below(2) ? 1.0f : 0.2f;
    auto made = Rope::create(def, &map);
    if (!made) fail(map, "create() refused a start the exact checker finds free: " + made.error().message);
    Rope rope = std::move(made).value();
    std::string problem = exactProblem(map, rope, "start");
    if (!problem.empty()) fail(map, problem);

    StepContext<float> ctx{};
    ctx.map = &map;
    ctx.gravity = {0.0f, src.below(2) ? 0.28125f : 0.0f};
    for (int op = 0; op < 48 && !src.empty(); ++op) {
        const RopeEnd end = src.below(2) ? RopeEnd::B : RopeEnd::A;
        std::vector<Vec2<float>> pts;
        rope.points(pts);
        const Vec2<float> at = end == RopeEnd::A ? pts.front() : pts.back();
        const Vec2<float> pivot = end == RopeEnd::A ? pts[1] : pts[pts.size() - 2];
        std::string what;
        switch (src.below(8)) {
        case 0:
        case 1:
        case 2: { // one motion straight to a hard target
            const Vec2<float> t = hardTarget(src, map, corners, at, pivot);
            what = "driveEnd to (" + std::to_string(t.x) + ", " + std::to_string(t.y) + ")";
            if (!rope.driveEnd(end, t, &map)) fail(map, what + " refused a finite target");
            break;
        }
        case 3: { // the same in steps at a hard speed
            const Vec2<float> t = hardTarget(src, map, corners, at, pivot);
            problem = driveChecked(rope, map, end, t, hardSpeed(src), 16);
            if (!problem.empty()) fail(map, problem);
            what = "stepped drive";
            break;
        }
        case 4:
            rope.step(ctx);
            what = "step";
            break;
        case 5:
            rope.solve(ctx);
            what = "solve";
            break;
        case 6:
            (void)rope.reel(static_cast<float>(src.uniform(-8.0, 16.0)), 1.0f);
            rope.step(ctx);
            what = "reel and step";
            break;
        default:
            (void)rope.setKind(end, src.below(2) == 0 ? EndKind::Hooked : EndKind::Free);
            what = "lock or free an end";
            break;
        }
        problem = exactProblem(map, rope, "op " + std::to_string(op) + " (" + what + ")");
        if (!problem.empty()) fail(map, problem);
    }
    return 0;
}
