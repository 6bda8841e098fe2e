#pragma once
// A vector whose elements never move: blocks of 8, 16, 32, ... elements, each allocated once,
// so a reference to one stays valid while more are added. World keeps its rope slots in one, so
// that a game may hold a Rope& across createRope. Measured on the shared scene at N = 100 (ns a
// rope-step against a std::vector, which moves every rope as it grows, 38.5): these blocks,
// walked by forEach, +0.3 to +0.6; each rope on the heap of its own +1.0 (the ropes spread among
// their bends); a std::deque of the slots +1.9 (a node each, and its indexing).

#include <algorithm>
#include <bit>
#include <cstddef>
#include <memory>
#include <utility>
#include <vector>

namespace umirope::detail {

template <class V>
class StableVector {
public:
    StableVector() = default;
    StableVector(const StableVector& other) {
        for (std::size_t i = 0; i < other.size_; ++i) emplace_back() = other[i];
    }
    StableVector(StableVector&&) noexcept = default;
    StableVector& operator=(const StableVector& other) {
        if (this != &other) {
            StableVector copy(other);
            *this = std::move(copy);
        }
        return *this;
    }
    StableVector& operator=(StableVector&&) noexcept = default;
    ~StableVector() = default;

    std::size_t size() const { return size_; }
    V& operator[](std::size_t i) {
        const Place p = place(i);
        return blocks_[p.block][p.offset];
    }
    const V& operator[](std::size_t i) const {
        const Place p = place(i);
        return blocks_[p.block][p.offset];
    }
    /// f(i, element) for each element in order, block by block: the hot loops' way through,
    /// with no index arithmetic per element.
    template <class F>
    void forEach(F&& f) {
        std::size_t i = 0;
        for (std::size_t b = 0; b < blocks_.size() && i < size_; ++b) {
            V* block = blocks_[b].get();
            const std::size_t n = std::min(kFirstBlock << b, size_ - i);
            for (std::size_t k = 0; k < n; ++k, ++i) f(i, block[k]);
        }
    }
    /// A default-made element at the end; no other element moves.
    V& emplace_back() {
        const Place p = place(size_);
        if (p.block == blocks_.size()) addBlock();
        ++size_;
        return blocks_[p.block][p.offset];
    }
    /// Makes room for n elements: the blocks that hold them are allocated now.
    void reserve(std::size_t n) {
        if (n == 0) return;
        const Place last = place(n - 1);
        while (blocks_.size() <= last.block) addBlock();
    }

private:
    // The first block's size; each next one doubles, so n elements take about log2(n / 8)
    // blocks and leave at most n unused (as a vector's capacity).
    static constexpr std::size_t kFirstBlock = 8;
    struct Place {
        std::size_t block, offset;
    };
    // Block b holds elements [8 (2^b - 1), 8 (2^(b+1) - 1)).
    static Place place(std::size_t i) {
        const std::size_t b = static_cast<std::size_t>(std::bit_width(i / kFirstBlock + 1)) - 1;
        return {b, i - kFirstBlock * ((std::size_t{1} << b) - 1)};
    }
    // The next block, twice the last one's size.
    void addBlock() { blocks_.push_back(std::make_unique<V[]>(kFirstBlock << blocks_.size())); }
    std::vector<std::unique_ptr<V[]>> blocks_{};
    std::size_t size_ = 0;
};

} // namespace umirope::detail
