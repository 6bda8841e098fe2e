#pragma once
// The boxes' broad phase for the certificates (quiet_moves.hpp): a coarse uniform grid of where
// the boxes stand this frame, rebuilt in O(boxes) when one moved, so that a certificate asks only
// the few cells its region covers whether a box meets it. Far from every box, a quiet move costs
// one comparison of generations (the answer is cached per certificate and generation).
//
// Only a filter: a cell lists every box whose closed extent meets it, and each listed box is then
// tested against the region with exact comparisons of stored coordinates. The cells come from a
// monotone map of doubles (exact for float and Q16.16), so two closed extents that meet share the
// cell of the greater of their low sides: the filter never misses a box.

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <span>
#include <vector>

#include "umirope/box.hpp"
#include "umirope/scalar.hpp"
#include "umirope/vec2.hpp"

namespace umirope::detail {

/// Cells a side at most: a world's boxes spread wider share coarser cells.
inline constexpr int kBoxGridCells = 64;
/// The least cell side, px: cells smaller than a certificate's region would only cost lookups.
inline constexpr double kBoxGridMinCell = 64.0;

/// A generation no grid ever has: a certificate's cache holding it is empty.
inline constexpr std::uint64_t kNoBoxGeneration = 0;

// A new generation, unique over every grid of the process (copied worlds share their grid's, and
// a rope never meets another world's generation by chance).
inline std::uint64_t newBoxGeneration() {
    static std::atomic<std::uint64_t> next{1};
    return next.fetch_add(1, std::memory_order_relaxed);
}

/// Where the boxes stand, as a grid of cells listing them.
template <class T>
class BoxGrid {
public:
    /// The generation of the boxes' places: it changes whenever one moves, appears or goes.
    std::uint64_t generation() const { return generation_; }

    /// Takes the boxes' places for this frame: nothing when they are the ones it holds, else a
    /// rebuild in O(boxes + cells they cover) and a new generation. Never allocates once its
    /// vectors have grown to the world's count of boxes.
    void update(std::span<const Box<T>> boxes) {
        if (generation_ != kNoBoxGeneration && std::equal(boxes.begin(), boxes.end(), boxes_.begin(), boxes_.end()))
            return;
        boxes_.assign(boxes.begin(), boxes.end());
        generation_ = newBoxGeneration();
        rebuild();
    }

    /// True when no box's closed extent meets the closed box [lo, hi], px.
    bool clearOf(Vec2<T> lo, Vec2<T> hi) const {
        if (boxes_.empty() || !meets(all_, lo, hi)) return true;
        const int x0 = cellX(lo.x), x1 = cellX(hi.x), y0 = cellY(lo.y), y1 = cellY(hi.y);
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x)
                for (std::uint32_t k = start_[cellIndex(x, y)]; k < start_[cellIndex(x, y) + 1]; ++k)
                    if (meets(boxes_[items_[k]], lo, hi)) return false;
        return true;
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
    int cellX(T v) const { return cellOfDouble(doubleOf(v), ox_, perCell_, nx_); }
    int cellY(T v) const { return cellOfDouble(doubleOf(v), oy_, perCell_, ny_); }
    std::size_t cellIndex(int x, int y) const {
        return static_cast<std::size_t>(y) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(x);
    }

    // The cells span the boxes' union; each lists the boxes meeting it (counted, then placed).
    void rebuild() {
        items_.clear();
        if (boxes_.empty()) return;
        all_ = boxes_.front();
        for (const Box<T>& b : boxes_)
            all_ = {{minOf(all_.lo.x, b.lo.x), minOf(all_.lo.y, b.lo.y)},
                    {maxOf(all_.hi.x, b.hi.x), maxOf(all_.hi.y, b.hi.y)}};
        ox_ = doubleOf(all_.lo.x);
        oy_ = doubleOf(all_.lo.y);
        const double w = doubleOf(all_.hi.x) - ox_, h = doubleOf(all_.hi.y) - oy_;
        const double cell = std::max({kBoxGridMinCell, w / kBoxGridCells, h / kBoxGridCells});
        perCell_ = 1.0 / cell;
        nx_ = std::clamp(static_cast<int>(w * perCell_) + 1, 1, kBoxGridCells);
        ny_ = std::clamp(static_cast<int>(h * perCell_) + 1, 1, kBoxGridCells);
        start_.assign(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_) + 1, 0);
        cells_.resize(boxes_.size());
        for (std::size_t i = 0; i < boxes_.size(); ++i)
            cells_[i] = {cellX(boxes_[i].lo.x), cellY(boxes_[i].lo.y), cellX(boxes_[i].hi.x), cellY(boxes_[i].hi.y)};
        auto each = [&](auto&& f) {
            for (std::size_t i = 0; i < boxes_.size(); ++i)
                for (int y = cells_[i].y0; y <= cells_[i].y1; ++y)
                    for (int x = cells_[i].x0; x <= cells_[i].x1; ++x) f(cellIndex(x, y), i);
        };
        each([&](std::size_t cell, std::size_t) { ++start_[cell + 1]; });
        for (std::size_t k = 1; k < start_.size(); ++k) start_[k] += start_[k - 1];
        items_.resize(start_.back());
        fill_.assign(start_.begin(), start_.end() - 1);
        each([&](std::size_t cell, std::size_t i) { items_[fill_[cell]++] = static_cast<std::uint32_t>(i); });
    }

    std::uint64_t generation_ = kNoBoxGeneration;
    std::vector<Box<T>> boxes_{};
    Box<T> all_{}; // the union of the boxes' extents
    double ox_ = 0, oy_ = 0, perCell_ = 1;
    int nx_ = 1, ny_ = 1;
    std::vector<std::uint32_t> start_{}; // cell k lists items_[start_[k], start_[k + 1])
    std::vector<std::uint32_t> fill_{};
    struct CellSpan {
        int x0, y0, x1, y1; // the cells a box meets, inclusive
    };
    std::vector<CellSpan> cells_{};
    std::vector<std::uint32_t> items_{};
};

} // namespace umirope::detail
