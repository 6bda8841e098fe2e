#pragma once
// The boxes' broad phase for the certificates (quiet_moves.hpp): a coarse uniform grid of where
// the boxes stand this frame, so that a certificate asks only the few cells its region covers
// whether a box meets it. Far from every box, a quiet move costs one comparison of generations
// (the answer is cached per certificate and generation).
//
// Only a filter: a cell lists every box whose closed extent meets it, and each listed box is then
// tested against the region with exact comparisons of stored coordinates. The cells come from a
// monotone map of doubles (exact for float and Q16.16), so two closed extents that meet share the
// cell of the greater of their low sides: the filter never misses a box.
//
// What moving boxes cost. A frame whose boxes moved takes their places in O(boxes) (a copy and
// their union); the cells are built only when a question reaches past the union, so boxes that
// move far from every rope never build them. And the boxes stay inside a frame (their union with
// a margin) over many generations, an epoch: a region that misses the frame stays clear of every
// box until the epoch ends, so its certificate need not ask again each frame the boxes move.

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <span>
#include <vector>

#include "umirope/box.hpp"
#include "umirope/detail/certificate_state.hpp" // kNoBoxGeneration
#include "umirope/scalar.hpp"
#include "umirope/vec2.hpp"

namespace umirope::detail {

/// The least box holding the closed boxes a and b, px (ties keep a's side, to the bit).
template <class T>
constexpr Box<T> unite(const Box<T>& a, const Box<T>& b) {
    return {{minOf(a.lo.x, b.lo.x), minOf(a.lo.y, b.lo.y)}, {maxOf(a.hi.x, b.hi.x), maxOf(a.hi.y, b.hi.y)}};
}

/// Cells a side at most: a world's boxes spread wider share coarser cells.
inline constexpr int kBoxGridCells = 64;
/// The least cell side, px: cells smaller than a certificate's region would only cost lookups.
inline constexpr double kBoxGridMinCell = 64.0;

// A new generation, unique over every grid of the process (copied worlds share their grid's, and
// a rope never meets another world's generation by chance).
inline std::uint64_t newBoxGeneration() {
    static std::atomic<std::uint64_t> next{1};
    return next.fetch_add(1, std::memory_order_relaxed);
}

/// The frame's margin round the boxes' union on each axis: a quarter of the union's side, at
/// least this, px (boxes moving less than that from where an epoch began keep it).
inline constexpr double kBoxFrameMinMargin = 32.0;

/// Where the boxes stand, as a grid of cells listing them.
template <class T>
class BoxGrid {
public:
    /// The generation of the boxes' places: it changes whenever one moves, appears or goes.
    std::uint64_t generation() const { return generation_; }
    /// The generation of the frame every box stays inside (never one generation() takes): while
    /// it stays, a region clearOfEpoch() passed meets no box. An empty grid's passes none.
    std::uint64_t epoch() const { return epoch_; }

    /// Takes the boxes' places for this frame: nothing when they are the ones it holds, else a
    /// copy and a new generation (and a new epoch when one leaves the frame). Never allocates
    /// once its vectors have grown to the world's count of boxes.
    void update(std::span<const Box<T>> boxes) {
        if (generation_ != kNoBoxGeneration && std::equal(boxes.begin(), boxes.end(), boxes_.begin(), boxes_.end()))
            return;
        Box<T> all{};
        if (!boxes.empty()) all = boxes.front();
        for (const Box<T>& b : boxes) all = unite(all, b);
        place(boxes, all);
    }

    /// Takes boxes' places known to differ from the ones it holds: a copy and a new generation
    /// (and a new epoch when one leaves the frame). all is their union, unite() from the first
    /// box on in order, px: the caller's own pass over them made it.
    void place(std::span<const Box<T>> boxes, const Box<T>& all) {
        const bool framed = generation_ != kNoBoxGeneration && !boxes_.empty();
        boxes_.assign(boxes.begin(), boxes.end());
        generation_ = newBoxGeneration();
        cells_.built = false;
        if (boxes_.empty()) return;
        all_ = all;
        if (!framed || !frameHolds(all_)) newFrame();
    }

    /// True when the grid holds no box.
    bool empty() const { return boxes_.empty(); }
    /// The union of the boxes' closed extents, px (when not empty()): clearOf's first test.
    const Box<T>& extent() const { return all_; }

    /// True when no box's closed extent meets the closed box [lo, hi], px.
    bool clearOf(Vec2<T> lo, Vec2<T> hi) const {
        if (boxes_.empty() || !meets(all_, lo, hi)) return true;
        if (!cells_.built) build();
        const int x0 = cellX(lo.x), x1 = cellX(hi.x), y0 = cellY(lo.y), y1 = cellY(hi.y);
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x)
                for (std::uint32_t k = cells_.start[cellIndex(x, y)]; k < cells_.start[cellIndex(x, y) + 1]; ++k)
                    if (meets(boxes_[cells_.items[k]], lo, hi)) return false;
        return true;
    }

    /// True when the closed box [lo, hi], px, misses the frame: no box meets it while epoch()
    /// stays (so clearOf is true all that while).
    bool clearOfEpoch(Vec2<T> lo, Vec2<T> hi) const {
        return !boxes_.empty() && (doubleOf(hi.x) < frameLo_.x || frameHi_.x < doubleOf(lo.x) ||
                                   doubleOf(hi.y) < frameLo_.y || frameHi_.y < doubleOf(lo.y));
    }

private:
    static bool meets(const Box<T>& b, Vec2<T> lo, Vec2<T> hi) {
        return !(b.hi.x < lo.x) && !(hi.x < b.lo.x) && !(b.hi.y < lo.y) && !(hi.y < b.lo.y);
    }
    static double doubleOf(T v) { return ScalarTraits<T>::toDouble(v); }
    static int cellOfDouble(double v, double origin, double perCell, int cells) {
        const double c = (v - origin) * perCell;
        if (!(c > 0.0)) return 0;
        return c >= cells - 1 ? cells - 1 : static_cast<int>(c);
    }
    int cellX(T v) const { return cellOfDouble(doubleOf(v), cells_.ox, cells_.perCell, cells_.nx); }
    int cellY(T v) const { return cellOfDouble(doubleOf(v), cells_.oy, cells_.perCell, cells_.ny); }
    std::size_t cellIndex(int x, int y) const {
        return static_cast<std::size_t>(y) * static_cast<std::size_t>(cells_.nx) + static_cast<std::size_t>(x);
    }

    // Whether the frame holds b, in doubles (exact for float and Q16.16; the margin may pass
    // the scalar's range).
    bool frameHolds(const Box<T>& b) const {
        return !(doubleOf(b.lo.x) < frameLo_.x) && !(frameHi_.x < doubleOf(b.hi.x)) &&
               !(doubleOf(b.lo.y) < frameLo_.y) && !(frameHi_.y < doubleOf(b.hi.y));
    }
    // A new epoch: the frame is the boxes' union and its margin.
    void newFrame() {
        const double x0 = doubleOf(all_.lo.x), y0 = doubleOf(all_.lo.y);
        const double x1 = doubleOf(all_.hi.x), y1 = doubleOf(all_.hi.y);
        const double mx = std::max(kBoxFrameMinMargin, (x1 - x0) / 4), my = std::max(kBoxFrameMinMargin, (y1 - y0) / 4);
        frameLo_ = {x0 - mx, y0 - my};
        frameHi_ = {x1 + mx, y1 + my};
        epoch_ = newBoxGeneration();
    }

    // The cells span the boxes' union; each lists the boxes meeting it (counted, then placed).
    // Built on the first question that needs them (clearOf, const): a world steps its ropes on
    // one thread.
    void build() const {
        Cells& c = cells_;
        c.built = true;
        c.items.clear();
        c.ox = doubleOf(all_.lo.x);
        c.oy = doubleOf(all_.lo.y);
        const double w = doubleOf(all_.hi.x) - c.ox, h = doubleOf(all_.hi.y) - c.oy;
        const double cell = std::max({kBoxGridMinCell, w / kBoxGridCells, h / kBoxGridCells});
        c.perCell = 1.0 / cell;
        c.nx = std::clamp(static_cast<int>(w * c.perCell) + 1, 1, kBoxGridCells);
        c.ny = std::clamp(static_cast<int>(h * c.perCell) + 1, 1, kBoxGridCells);
        c.start.assign(static_cast<std::size_t>(c.nx) * static_cast<std::size_t>(c.ny) + 1, 0);
        c.spans.resize(boxes_.size());
        for (std::size_t i = 0; i < boxes_.size(); ++i)
            c.spans[i] = {cellX(boxes_[i].lo.x), cellY(boxes_[i].lo.y), cellX(boxes_[i].hi.x), cellY(boxes_[i].hi.y)};
        auto each = [&](auto&& f) {
            for (std::size_t i = 0; i < boxes_.size(); ++i)
                for (int y = c.spans[i].y0; y <= c.spans[i].y1; ++y)
                    for (int x = c.spans[i].x0; x <= c.spans[i].x1; ++x) f(cellIndex(x, y), i);
        };
        each([&](std::size_t cell, std::size_t) { ++c.start[cell + 1]; });
        for (std::size_t k = 1; k < c.start.size(); ++k) c.start[k] += c.start[k - 1];
        c.items.resize(c.start.back());
        c.fill.assign(c.start.begin(), c.start.end() - 1);
        each([&](std::size_t cell, std::size_t i) { c.items[c.fill[cell]++] = static_cast<std::uint32_t>(i); });
    }

    struct CellSpan {
        int x0, y0, x1, y1; // the cells a box meets, inclusive
    };
    struct Cells {
        bool built = false; // for the boxes of this generation
        double ox = 0, oy = 0, perCell = 1;
        int nx = 1, ny = 1;
        std::vector<std::uint32_t> start{}; // cell k lists items[start[k], start[k + 1])
        std::vector<std::uint32_t> fill{};
        std::vector<CellSpan> spans{};
        std::vector<std::uint32_t> items{};
    };

    std::uint64_t generation_ = kNoBoxGeneration;
    std::uint64_t epoch_ = newBoxGeneration(); // a grid's own: no certificate holds it yet
    std::vector<Box<T>> boxes_{};
    Box<T> all_{};                       // the union of the boxes' extents
    Vec2<double> frameLo_{}, frameHi_{}; // px: every box lies inside while epoch_ stays
    mutable Cells cells_{};
};

} // namespace umirope::detail
