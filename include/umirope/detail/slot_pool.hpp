#pragma once
// The one table of ids a world hands out, ropes and boxes alike (ids.hpp): a RopeId and a BoxId
// index the same entries, so no index names a rope and a box at once, and the rules of an id
// (a generation per entry, the lowest free entry taken first, an entry retired when its
// generation can grow no more) are written once. An entry holds what its id names: the rope's
// cell in the world's rope store, or the box's place in the dense box arrays.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "umirope/result.hpp"

namespace umirope::detail {

/// What an entry of the slot pool names.
enum class SlotKind : std::uint8_t { Free = 0, Rope = 1, Box = 2 };

/// One entry: its generation (that of its live id, or of the last one), what it names, and
/// where that lives (a rope cell, or a box's dense index).
struct PoolEntry {
    std::uint32_t generation = 0;
    SlotKind kind = SlotKind::Free;
    std::uint32_t at = 0;
};

/// The world's ids: entries taken by acquire, given back by release.
class SlotPool {
public:
    /// An entry used this many times is retired: its generation cannot grow.
    static constexpr std::uint32_t kRetired = 0xffffffffu;

    /// Takes the lowest free entry that is not retired, for `kind` living at `at`; its index, or
    /// an Error when 2^32 - 1 entries are taken.
    Result<std::uint32_t> acquire(SlotKind kind, std::uint32_t at) {
        std::size_t i = 0;
        while (i < entries_.size() && (entries_[i].kind != SlotKind::Free || entries_[i].generation == kRetired)) ++i;
        if (i == entries_.size() && entries_.size() >= kRetired) return Error{"too many ropes and boxes in one world"};
        if (i == entries_.size()) entries_.emplace_back();
        PoolEntry& e = entries_[i];
        ++e.generation;
        e.kind = kind;
        e.at = at;
        return static_cast<std::uint32_t>(i);
    }
    /// Gives entry i back: its id names nothing from now on.
    void release(std::uint32_t i) { entries_[i].kind = SlotKind::Free; }

    /// Where the thing (index, generation) names lives, when it is a live one of `kind`; else
    /// an Error saying why not, in words for `noun` ("rope", "box"): `who` starts the message.
    Result<std::uint32_t> find(std::uint32_t index, std::uint32_t generation, SlotKind kind, const std::string& who,
                               const char* noun) const {
        if (index >= entries_.size() || generation == 0 || generation > entries_[index].generation)
            return Error{who + " was never made by this world"};
        const PoolEntry& e = entries_[index];
        if (e.generation != generation || e.kind == SlotKind::Free)
            return Error{who + " names a " + noun + " that was destroyed"};
        if (e.kind != kind)
            return Error{who + " names a " + (kind == SlotKind::Rope ? "box" : "rope") + ", not a " + noun};
        return e.at;
    }
    /// find() without the message, for the hot path: SIZE_MAX when not a live one of `kind`.
    std::size_t live(std::uint32_t index, std::uint32_t generation, SlotKind kind) const {
        if (index >= entries_.size()) return static_cast<std::size_t>(-1);
        const PoolEntry& e = entries_[index];
        if (e.kind != kind || generation == 0 || e.generation != generation) return static_cast<std::size_t>(-1);
        return e.at;
    }

    std::uint32_t generation(std::uint32_t i) const { return entries_[i].generation; }
    void setAt(std::uint32_t i, std::uint32_t at) { entries_[i].at = at; }
    std::size_t size() const { return entries_.size(); }
    const PoolEntry& operator[](std::size_t i) const { return entries_[i]; }
    /// The entries, for a snapshot's load (which checks them against the ropes and boxes).
    std::vector<PoolEntry>& entries() { return entries_; }

private:
    std::vector<PoolEntry> entries_{};
};

} // namespace umirope::detail
