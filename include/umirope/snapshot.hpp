#pragma once
/// @file snapshot.hpp
/// Saving a world's full state and loading it back bit for bit, so that a run continued from a
/// snapshot is the uninterrupted run.
///
/// Format (little-endian): magic "UMIRSNAP" (8 bytes) · version u32 (kSnapshotVersion) · scalar
/// u8 (0 float, 1 fixed) · bend capacity u32 (0 for std::deque) · payload size u64 · payload ·
/// FNV-1a 64 of the payload u64. The payload holds the world's tag u32, the frame count,
/// gravity, the tile map (a TileShape byte a tile, or 6 and the speed's float bits for a belt),
/// the id table, the moving boxes and the rope cells.
/// - The id table, shared by ropes and boxes (detail/slot_pool.hpp): its entry count u32 and,
///   per entry, its generation u32 and what it names, u8: 0 nothing, 1 a rope, 2 a box.
/// - The boxes: the live box count u32 and, per box in creation order, its id entry u32, its
///   extent lo, hi, its size as created and the top-left moveBox set for the next step, its
///   user value u64, its velocity, and a u8 that is 1 when moveBox set its target since the last
///   step.
/// - The rope cells: the cell count u32 and, per cell, a live flag u8 and, when live, its id
///   entry u32 and the rope's private state (ends, bends with their stored sides, lengths,
///   settings, mass shares, stats, user value). Each end's kind is a byte: 0 free, 1 hooked,
///   2 driven.
/// Every live entry is named by exactly one box or cell. Every scalar is its exact bits
/// (encode.hpp's scalarBits).
/// Older versions (read, not written) kept a table of rope slots and one of box slots: the rope
/// slot count and, per slot, its generation, a live flag and the rope; before it the box slot
/// count and, per slot, its generation, a live flag and, when live, its index in creation
/// order, then the boxes without their id. Loaded, the rope slots are the id table's first
/// entries and the box slots follow (a box id's index grows by the rope slot count). Version 4
/// had no box velocities (read as 0, and no moveBox flag); version 3 had no user values, and its
/// end byte was a lock flag (0 free, 1 locked: read as hooked, what a locked end was); version 2
/// had no tag and no boxes; version 1 had, instead of the slots, a rope count and the live ropes
/// alone.
///
/// Ids: a world loaded from a version 5 snapshot has the saved world's tag and id table, as a
/// copy of it would, so every RopeId and BoxId the game held when it saved names the same rope
/// and box after the load (versions 3 and 4 keep the tag and the rope ids; their box ids move
/// up as said above), in a rollback and in a later run that kept its ids in the save. The cost:
/// two worlds built alike save the same bytes but for the tag (stateHash compares states), and
/// a snapshot loaded in a later process may carry the tag of a world made there before it (tags
/// count from 1 in each process): ids of those two are not told apart. Worlds made after the
/// load never take the tag (claimWorldTag). A world loaded from version 1 or 2 gets a new tag.
///
/// A snapshot loads only into the same scalar and bend store type; anything damaged,
/// truncated or inconsistent is refused with an Error saying what, checksum or not: a box that
/// is not finite, not over 0 px, past kCoordinateLimit, whose hi is not lo + size, or whose slot
/// table is not a permutation of the live boxes; and a rope BasicRope::create would refuse in
/// this world (BasicRope::validate, the same validator, against the tiles and the boxes: a value
/// out of its range, an end inside a solid, a segment through one, a bend that breaks invariant
/// 3), or whose stored bend side is not the way it turns.

#include <bit>
#include <cmath>
#include <cstdint>
#include <deque>
#include <new>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "umirope/bend_ring.hpp"
#include "umirope/detail/boxes.hpp"
#include "umirope/detail/encode.hpp"
#include "umirope/limits.hpp"
#include "umirope/result.hpp"
#include "umirope/rope.hpp"
#include "umirope/world.hpp"

namespace umirope {

/// Version of the snapshot format written by saveSnapshot: 4 adds driven ends and the ropes' and
/// boxes' user values (3 added the world's tag and its moving boxes, 2 the rope slots, a
/// generation and a live flag each).
inline constexpr std::uint32_t kSnapshotVersion = 5;
/// The oldest version loadSnapshot reads (version 1: every slot live, generation 1).
inline constexpr std::uint32_t kOldestSnapshotVersion = 1;

namespace detail {

/// Appends little-endian values.
struct SnapshotWriter : LittleEndianEncoder<SnapshotWriter> {
    std::vector<std::uint8_t> out;
    void byte(std::uint8_t v) { out.push_back(v); }
};

/// Reads little-endian values; after the first failure every read returns 0 and ok is false.
struct SnapshotReader {
    const std::uint8_t* p = nullptr;
    std::size_t size = 0;
    std::size_t at = 0;
    bool ok = true;
    bool take(std::size_t n) {
        if (!ok || size - at < n) return ok = false;
        return true;
    }
    std::uint8_t u8() {
        if (!take(1)) return 0;
        return p[at++];
    }
    std::uint32_t u32() {
        if (!take(4)) return 0;
        std::uint32_t v = 0;
        for (int i = 0; i < 4; ++i) v |= std::uint32_t{p[at++]} << (8 * i);
        return v;
    }
    std::uint64_t u64() {
        if (!take(8)) return 0;
        std::uint64_t v = 0;
        for (int i = 0; i < 8; ++i) v |= std::uint64_t{p[at++]} << (8 * i);
        return v;
    }
    template <class T>
    T scalar() {
        return scalarFromBits<T>(u32());
    }
    template <class T>
    Vec2<T> vec() {
        const T x = scalar<T>();
        return {x, scalar<T>()};
    }
};

std::uint64_t snapshotChecksum(const std::uint8_t* p, std::size_t n);

template <class T>
constexpr std::uint8_t snapshotScalarTag();
template <>
constexpr std::uint8_t snapshotScalarTag<float>() {
    return 0;
}
template <>
constexpr std::uint8_t snapshotScalarTag<Fixed>() {
    return 1;
}

template <class B>
struct StoreCapacity {
    static constexpr std::uint32_t value = 0; // std::deque and other growing stores
};
template <class V, std::size_t N>
struct StoreCapacity<BendRing<V, N>> {
    static constexpr std::uint32_t value = static_cast<std::uint32_t>(N);
};

/// A whole snapshot from a payload: the header for world type <T, B> and `version`, the payload,
/// its checksum. saveSnapshot uses it; the fuzzer and the tests use it to reach the payload
/// checks with crafted payloads (of older versions too).
template <class T, class B>
std::vector<std::uint8_t> sealSnapshot(const std::uint8_t* payload, std::size_t size,
                                       std::uint32_t version = kSnapshotVersion) {
    SnapshotWriter out;
    for (char c : std::string("UMIRSNAP")) out.u8(static_cast<std::uint8_t>(c));
    out.u32(version);
    out.u8(snapshotScalarTag<T>());
    out.u32(StoreCapacity<B>::value);
    out.u64(size);
    out.bytes(payload, size);
    out.u64(snapshotChecksum(payload, size));
    return std::move(out.out);
}

} // namespace detail

/// Saves and restores a rope's private state (a friend of BasicRope).
template <class T, class B>
struct RopeSnapshotAccess {
    static void save(detail::SnapshotWriter& w, const BasicRope<T, B>& r) {
        for (const Particle<T>* p : {&r.a_, &r.b_}) {
            w.vec(p->position);
            w.vec(p->previous);
            w.scalar(p->inverseMass);
            w.u8(static_cast<std::uint8_t>(p->kind));
        }
        w.scalar(r.length_);
        w.scalar(r.stiffness_);
        w.scalar(r.friction_);
        w.scalar(r.inner_);
        w.scalar(r.massShareA_);
        w.scalar(r.massShareB_);
        w.u8(static_cast<std::uint8_t>(r.metric_));
        w.u8(static_cast<std::uint8_t>(r.mode_));
        w.u8(static_cast<std::uint8_t>(r.divide_));
        w.u64(r.stats_.wraps);
        w.u64(r.stats_.unwraps);
        w.u64(r.stats_.endBlocks);
        w.u64(r.stats_.bendOverflows);
        w.u64(r.userData_);
        w.u32(static_cast<std::uint32_t>(r.bends_.size()));
        for (std::size_t i = 0; i < r.bends_.size(); ++i) {
            w.vec(r.bends_[i].point);
            w.u8(static_cast<std::uint8_t>(r.bends_[i].side));
        }
    }

    // A loaded rope, checked as create() would check its definition, and then what only a saved
    // state has.
    static Status validateLoaded(const BasicRope<T, B>& r, const std::string& where, const TileMap* map,
                                 std::span<const Box<T>> boxes) {
        using S = ScalarTraits<T>;
        const std::size_t n = r.bends_.size();
        // What World::createRope would refuse (a value out of its range, an end inside a solid,
        // a segment through one, a bend that breaks invariant 3) is refused by the same
        // validator, on the rope described as a definition, with the sides it stores.
        RopeDef<T> def;
        BasicRope<T, B>::eachDefField(def, r, [](auto& to, const auto& from) { to = from; });
        def.velocityA = r.a_.position - r.a_.previous;
        def.velocityB = r.b_.position - r.b_.previous;
        for (std::size_t i = 0; i < r.bends_.size(); ++i) def.bends.push_back(r.bends_[i].point);
        std::vector<std::int8_t> sides;
        for (std::size_t i = 0; i < n; ++i) sides.push_back(r.bends_[i].side);
        if (Status valid = BasicRope<T, B>::validateValues(def); !valid) return Error{where + valid.error().message};
        if (Status valid = BasicRope<T, B>::validateShape(def, map, boxes, sides); !valid)
            return Error{where + valid.error().message};
        // What only a saved state has: previous positions, the mass shares and the cached inner
        // length, each within what a running rope reaches.
        const T zero = S::fromInt(0), one = S::fromInt(1);
        for (const Particle<T>* p : {&r.a_, &r.b_}) {
            const float x = S::toFloat(p->previous.x), y = S::toFloat(p->previous.y);
            if (!(std::abs(x) < 2.0f * kCoordinateLimit) || !(std::abs(y) < 2.0f * kCoordinateLimit))
                return Error{where + "end velocity is over " + coordinateLimitText() + " px/frame"};
        }
        if (r.massShareA_ < zero || one < r.massShareA_ || r.massShareB_ < zero || one < r.massShareB_)
            return Error{where + "mass share is not in [0, 1]"};
        const float innerLimit = 4.0f * kCoordinateLimit * static_cast<float>(n + 1);
        if (r.inner_ < zero || !(S::toFloat(r.inner_) <= innerLimit))
            return Error{where + "inner length is negative or longer than its bends allow"};
        return {};
    }

    static Result<BasicRope<T, B>> load(detail::SnapshotReader& in, std::uint32_t version, std::size_t index,
                                        const TileMap* map, std::span<const Box<T>> boxes) {
        using S = ScalarTraits<T>;
        const std::string where = "snapshot rope " + std::to_string(index) + ": ";
        BasicRope<T, B> r;
        for (Particle<T>* p : {&r.a_, &r.b_}) {
            p->position = in.vec<T>();
            p->previous = in.vec<T>();
            p->inverseMass = in.scalar<T>();
            // Before version 4 the byte was a lock flag, and a locked end was what a hooked one is.
            const std::uint8_t kind = in.u8();
            if (version < 4 && kind > 1)
                return Error{where + "lock flag is " + std::to_string(kind) + ", expected 0 or 1"};
            if (kind > static_cast<std::uint8_t>(EndKind::Driven))
                return Error{where + "end kind is " + std::to_string(kind) +
                             ", expected 0 (free), 1 (hooked) or 2 (driven)"};
            p->kind = static_cast<EndKind>(kind);
        }
        r.length_ = in.scalar<T>();
        r.stiffness_ = in.scalar<T>();
        r.friction_ = in.scalar<T>();
        r.inner_ = in.scalar<T>();
        const T shareA = in.scalar<T>();
        const T shareB = in.scalar<T>();
        r.setMassShares(shareA, shareB);
        const std::uint8_t metric = in.u8(), mode = in.u8(), divide = in.u8();
        if (metric > static_cast<std::uint8_t>(Metric::Octagonal)) return Error{where + "unknown metric"};
        if (mode > static_cast<std::uint8_t>(RopeMode::Rope)) return Error{where + "unknown rope mode"};
        if (divide > static_cast<std::uint8_t>(Divide::Table)) return Error{where + "unknown divide"};
        r.metric_ = static_cast<Metric>(metric);
        r.mode_ = static_cast<RopeMode>(mode);
        r.divide_ = static_cast<Divide>(divide);
        r.stats_.wraps = in.u64();
        r.stats_.unwraps = in.u64();
        r.stats_.endBlocks = in.u64();
        r.stats_.bendOverflows = in.u64();
        if (version >= 4) r.userData_ = in.u64();
        const std::uint32_t n = in.u32();
        if (!in.ok) return Error{where + "truncated"};
        if (n > r.bends_.max_size() || n > (in.size - in.at) / 9)
            return Error{where + "claims " + std::to_string(n) + " bends, more than its store or the data holds"};
        for (std::uint32_t i = 0; i < n; ++i) {
            Bend<T> b;
            b.point = in.vec<T>();
            b.side = static_cast<std::int8_t>(in.u8());
            if (b.side < -1 || b.side > 1) return Error{where + "bend side is not -1, 0 or +1"};
            if (!S::isFinite(b.point.x) || !S::isFinite(b.point.y)) return Error{where + "bend is not finite"};
            r.bends_.push_back(b);
        }
        r.resetQuick();
        if (!in.ok) return Error{where + "truncated"};
        for (const T v : {r.a_.position.x, r.a_.position.y, r.a_.previous.x, r.a_.previous.y, r.b_.position.x,
                          r.b_.position.y, r.b_.previous.x, r.b_.previous.y, r.length_, r.stiffness_, r.friction_,
                          r.inner_, r.a_.inverseMass, r.b_.inverseMass, r.massShareA_, r.massShareB_})
            if (!S::isFinite(v)) return Error{where + "holds a value that is not finite"};
        if (Status valid = validateLoaded(r, where, map, boxes); !valid) return valid.error();
        return r;
    }
};

/// Saves and restores a world's private state (a friend of BasicWorld).
template <class T, class B>
struct WorldSnapshotAccess {
    static std::vector<std::uint8_t> save(const BasicWorld<T, B>& world) {
        detail::SnapshotWriter p;
        p.u32(world.tag_);
        p.u64(world.frame_);
        p.vec(world.gravity_);
        p.u8(world.map_ ? 1 : 0);
        if (world.map_) {
            const TileMap& m = *world.map_;
            p.u32(static_cast<std::uint32_t>(m.width()));
            p.u32(static_cast<std::uint32_t>(m.height()));
            p.u32(static_cast<std::uint32_t>(m.tileSize()));
            for (int y = 0; y < m.height(); ++y)
                for (int x = 0; x < m.width(); ++x) {
                    const float belt = m.beltSpeed(x, y);
                    p.u8(belt != 0.0f ? kBeltTileByte : static_cast<std::uint8_t>(m.shape(x, y)));
                    if (belt != 0.0f) p.u32(std::bit_cast<std::uint32_t>(belt));
                }
        }
        p.u32(static_cast<std::uint32_t>(world.ids_.size()));
        for (std::size_t i = 0; i < world.ids_.size(); ++i) {
            p.u32(world.ids_[i].generation);
            p.u8(static_cast<std::uint8_t>(world.ids_[i].kind));
        }
        saveBoxes(p, world);
        p.u32(static_cast<std::uint32_t>(world.slots_.size()));
        for (std::size_t i = 0; i < world.slots_.size(); ++i) {
            const auto& slot = world.slots_[i];
            p.u8(slot.rope ? 1 : 0);
            if (!slot.rope) continue;
            p.u32(slot.id);
            RopeSnapshotAccess<T, B>::save(p, *slot.rope);
        }

        return detail::sealSnapshot<T, B>(p.out.data(), p.out.size());
    }

    // The header and the checksum: which version, and where the checked payload lies.
    static Status readHeader(const std::uint8_t* data, std::size_t size, std::uint32_t& version,
                             const std::uint8_t*& body, std::size_t& bodyBytes) {
        using S = ScalarTraits<T>;
        detail::SnapshotReader h{data, size};
        std::string magic;
        for (int i = 0; i < 8; ++i) magic.push_back(static_cast<char>(h.u8()));
        if (!h.ok) return Error{"snapshot is " + std::to_string(size) + " bytes, too short for its header"};
        if (magic != "UMIRSNAP") return Error{"not a umirope snapshot (bad magic)"};
        version = h.u32();
        const std::uint8_t scalar = h.u8();
        const std::uint32_t capacity = h.u32();
        const std::uint64_t payload = h.u64();
        if (!h.ok) return Error{"snapshot header is truncated"};
        if (version < kOldestSnapshotVersion || version > kSnapshotVersion)
            return Error{"snapshot version " + std::to_string(version) + " is not supported (this build reads " +
                         std::to_string(kOldestSnapshotVersion) + " to " + std::to_string(kSnapshotVersion) + ")"};
        if (scalar != detail::snapshotScalarTag<T>())
            return Error{std::string("snapshot holds ") +
                         (scalar == 0   ? "float"
                          : scalar == 1 ? "fixed"
                                        : "unknown") +
                         " scalars; it cannot load into a " + S::name + " world"};
        if (capacity != detail::StoreCapacity<B>::value)
            return Error{"snapshot's bend store holds " + std::to_string(capacity) +
                         " bends (0: a deque); the world to load into holds " +
                         std::to_string(detail::StoreCapacity<B>::value)};
        const std::size_t rest = size - h.at;
        if (rest < 8 || payload != rest - 8)
            return Error{"snapshot is truncated or has trailing bytes: header says " + std::to_string(payload) +
                         " payload bytes, file has " + std::to_string(rest < 8 ? 0 : rest - 8)};
        // Equal to rest - 8 above, so it fits a size_t (also where size_t has 32 bits).
        bodyBytes = static_cast<std::size_t>(payload);
        body = data + h.at;
        detail::SnapshotReader sum{data + h.at + bodyBytes, 8};
        if (sum.u64() != detail::snapshotChecksum(body, bodyBytes))
            return Error{"snapshot checksum does not match: the file is damaged"};

        return {};
    }

    // A tile byte: a TileShape, or this for a belt (a full tile), followed by its speed as the
    // bits of a float, px/frame. Maps of full and empty tiles keep the bytes they always had.
    static constexpr std::uint8_t kBeltTileByte = kTileShapeCount;

    // The map, when the world has one: its size, then a byte a tile (and a belt's speed).
    static Status readMap(detail::SnapshotReader& in, BasicWorld<T, B>& world) {
        const std::uint8_t hasMap = in.u8();
        if (hasMap > 1) return Error{"snapshot map flag is " + std::to_string(hasMap) + ", expected 0 or 1"};
        if (hasMap) {
            const std::uint32_t w = in.u32(), hgt = in.u32(), ts = in.u32();
            if (!in.ok) return Error{"snapshot map header is truncated"};
            if (w > TileMap::kMaxSide || hgt > TileMap::kMaxSide || ts > TileMap::kMaxTileSize)
                return Error{"snapshot map size is out of range"};
            auto m = TileMap::create(static_cast<int>(w), static_cast<int>(hgt), static_cast<int>(ts));
            if (!m) return Error{"snapshot map: " + m.error().message};
            if (std::uint64_t{w} * hgt > in.size - in.at) return Error{"snapshot map tiles are truncated"};
            TileMap map = std::move(m).value();
            for (std::uint32_t y = 0; y < hgt; ++y)
                for (std::uint32_t x = 0; x < w; ++x) {
                    const std::uint8_t t = in.u8();
                    if (t > kBeltTileByte)
                        return Error{"snapshot tile is " + std::to_string(t) + ", expected 0 to " +
                                     std::to_string(kBeltTileByte)};
                    const int cx = static_cast<int>(x), cy = static_cast<int>(y);
                    if (t < kBeltTileByte) {
                        map.setShape(cx, cy, static_cast<TileShape>(t));
                        continue;
                    }
                    const float speed = std::bit_cast<float>(in.u32());
                    if (!in.ok) return Error{"snapshot map tiles are truncated"};
                    if (speed == 0.0f) return Error{"snapshot belt tile has speed 0"};
                    if (Status b = map.setBelt(cx, cy, speed); !b) return Error{"snapshot " + b.error().message};
                }
            world.map_ = std::move(map);
        }
        return {};
    }

    // The live boxes in creation order: each one's id entry, extent, size as created, target,
    // user value, velocity and pending-moveBox flag.
    static void saveBoxes(detail::SnapshotWriter& p, const BasicWorld<T, B>& world) {
        p.u32(static_cast<std::uint32_t>(world.boxes_.size()));
        for (std::size_t i = 0; i < world.boxes_.size(); ++i) {
            p.u32(world.boxSlotIndex_[i]);
            p.vec(world.boxes_[i].lo);
            p.vec(world.boxes_[i].hi);
            p.vec(world.boxSizes_[i]);
            p.vec(world.boxTargets_[i]);
            p.u64(world.boxUserData_[i]);
            p.vec(world.boxVelocities_[i]);
            p.u8(world.boxTargeted_[i]);
        }
    }

    // Version 5's id table: a generation and what the entry names (0 free, 1 rope, 2 box).
    static Status readIds(detail::SnapshotReader& in, BasicWorld<T, B>& world) {
        const std::uint32_t n = in.u32();
        if (!in.ok) return Error{"snapshot is truncated before its ids"};
        if (n > (in.size - in.at) / 5)
            return Error{"snapshot claims " + std::to_string(n) + " ids, more than the data holds"};
        auto& entries = world.ids_.entries();
        for (std::uint32_t i = 0; i < n; ++i) {
            detail::PoolEntry e;
            e.generation = in.u32();
            const std::uint8_t kind = in.u8();
            const std::string where = "snapshot id " + std::to_string(i);
            if (!in.ok) return Error{where + " is truncated"};
            if (kind > 2) return Error{where + " kind is " + std::to_string(kind) + ", expected 0, 1 or 2"};
            e.kind = static_cast<detail::SlotKind>(kind);
            if (e.kind != detail::SlotKind::Free && e.generation == 0)
                return Error{where + " names a " + (kind == 1 ? "rope" : "box") + " of generation 0"};
            e.at = 0xffffffffu; // claimed by the box or rope cell that names it
            entries.push_back(e);
        }
        return {};
    }

    // The entry a saved box or rope cell names: a live one of `kind` no other claimed.
    static Status claimId(BasicWorld<T, B>& world, std::uint32_t id, detail::SlotKind kind, std::uint32_t at,
                          const std::string& where) {
        auto& entries = world.ids_.entries();
        const char* noun = kind == detail::SlotKind::Rope ? "rope" : "box";
        if (id >= entries.size() || entries[id].kind != kind)
            return Error{where + " names id " + std::to_string(id) + ", which is no " + noun + " in the id table"};
        if (entries[id].at != 0xffffffffu)
            return Error{where + " names id " + std::to_string(id) + ", which another " + noun + " names too"};
        entries[id].at = at;
        return {};
    }

    // Versions 3 and 4: the box slots (a generation, a live flag and, when live, the box's index
    // in creation order); they become id entries after the rope slots' (readLegacyIds).
    static Status readBoxSlots(detail::SnapshotReader& in, BasicWorld<T, B>& world,
                               std::vector<detail::PoolEntry>& slotsRead) {
        const std::uint32_t slots = in.u32();
        if (!in.ok) return Error{"snapshot is truncated before its boxes"};
        if (slots > (in.size - in.at) / 5)
            return Error{"snapshot claims " + std::to_string(slots) + " box slots, more than the data holds"};
        if (slots != 0 && !world.map_) return Error{"snapshot has box slots but no map (boxes live in its scenery)"};
        std::size_t live = 0;
        for (std::uint32_t i = 0; i < slots; ++i) {
            const std::string where = "snapshot box slot " + std::to_string(i);
            detail::PoolEntry& slot = slotsRead.emplace_back();
            slot.generation = in.u32();
            const std::uint8_t flag = in.u8();
            if (flag == 1) slot.at = in.u32();
            if (!in.ok) return Error{where + " is truncated"};
            if (flag > 1) return Error{where + " live flag is " + std::to_string(flag) + ", expected 0 or 1"};
            if (flag == 1 && slot.generation == 0) return Error{where + " holds a box of generation 0"};
            slot.kind = flag == 1 ? detail::SlotKind::Box : detail::SlotKind::Free;
            live += flag;
        }
        world.boxSlotIndex_.assign(live, 0xffffffffu);
        for (std::uint32_t i = 0; i < slots; ++i) {
            if (slotsRead[i].kind != detail::SlotKind::Box) continue;
            const std::uint32_t d = slotsRead[i].at;
            const std::string where = "snapshot box slot " + std::to_string(i) + " has index " + std::to_string(d);
            if (d >= live) return Error{where + ", out of range for " + std::to_string(live) + " live boxes"};
            std::uint32_t& owner = world.boxSlotIndex_[d];
            if (owner != 0xffffffffu) return Error{where + ", which slot " + std::to_string(owner) + " has too"};
            owner = i;
        }
        return {};
    }

    // The live boxes in creation order, each checked as createBox and moveBox check theirs.
    // Version 5 names each box's id entry; versions 3 and 4 took it from their slot table.
    static Status readBoxes(detail::SnapshotReader& in, std::uint32_t version, BasicWorld<T, B>& world,
                            std::vector<detail::PoolEntry>& slotsRead) {
        std::size_t live = 0;
        if (version >= 5) {
            const std::uint32_t n = in.u32();
            if (!in.ok) return Error{"snapshot is truncated before its boxes"};
            if (n != 0 && !world.map_) return Error{"snapshot has boxes but no map (boxes live in its scenery)"};
            live = n;
        } else {
            if (Status slots = readBoxSlots(in, world, slotsRead); !slots) return slots;
            live = world.boxSlotIndex_.size();
        }
        // Four vectors of two floats, the user value (4 on), the id, velocity and flag (5 on).
        const std::size_t boxBytes = version >= 5 ? 53 : version >= 4 ? 40 : 32;
        if (live > (in.size - in.at) / boxBytes)
            return Error{"snapshot claims " + std::to_string(live) + " boxes, more than the data holds"};
        for (std::size_t i = 0; i < live; ++i) {
            std::string where = "snapshot box " + std::to_string(i);
            if (version >= 5) {
                const std::uint32_t id = in.u32();
                if (!in.ok) return Error{where + " is truncated"};
                if (Status c = claimId(world, id, detail::SlotKind::Box, static_cast<std::uint32_t>(i), where); !c)
                    return c;
                world.boxSlotIndex_.push_back(id);
                where += " (id " + std::to_string(id) + ")";
            } else {
                where += " (slot " + std::to_string(world.boxSlotIndex_[i]) + ")";
            }
            Box<T> b;
            b.lo = in.vec<T>();
            b.hi = in.vec<T>();
            const Vec2<T> size = in.vec<T>(), target = in.vec<T>();
            const std::uint64_t user = version >= 4 ? in.u64() : 0;
            const Vec2<T> velocity = version >= 5 ? in.vec<T>() : Vec2<T>{};
            const std::uint8_t targeted = version >= 5 ? in.u8() : 0;
            if (!in.ok) return Error{where + " is truncated"};
            if (Status ok = detail::checkBoxPlace(b.lo, size, (where + " extent").c_str()); !ok) return ok;
            if (!(b.hi == b.lo + size)) return Error{where + " extent: its hi is not lo plus its size"};
            if (!(b.lo.x < b.hi.x) || !(b.lo.y < b.hi.y)) return Error{where + " extent: its size rounds to 0 px"};
            if (Status ok = detail::checkBoxPlace(target, size, (where + " target").c_str()); !ok) return ok;
            const Box<T> to{target, target + size};
            if (!(to.lo.x < to.hi.x) || !(to.lo.y < to.hi.y)) return Error{where + " target: its size rounds to 0 px"};
            if (Status ok = detail::checkBoxVelocity(velocity, where.c_str()); !ok) return ok;
            if (targeted > 1)
                return Error{where + " moveBox flag is " + std::to_string(targeted) + ", expected 0 or 1"};
            world.boxes_.push_back(b);
            world.boxSizes_.push_back(size);
            world.boxTargets_.push_back(target);
            world.boxUserData_.push_back(user);
            world.boxVelocities_.push_back(velocity);
            world.boxTargeted_.push_back(targeted);
            world.movingBoxes_ += BasicWorld<T, B>::moves(velocity);
        }
        return {};
    }

    // The rope cells. Version 5: a live flag and, when live, the id entry and the rope. Versions
    // 2 to 4: each slot's generation, a live flag and, when live, the rope (the slots become id
    // entries: readLegacyIds). Version 1 holds the live ropes alone (no slot was ever freed).
    static Status readSlots(detail::SnapshotReader& in, std::uint32_t version, BasicWorld<T, B>& world,
                            std::vector<detail::PoolEntry>& ropeSlots) {
        const std::uint32_t slots = in.u32();
        if (!in.ok) return Error{"snapshot is truncated before its ropes"};
        const TileMap* map = world.map_ ? &*world.map_ : nullptr;
        for (std::uint32_t i = 0; i < slots; ++i) {
            const std::string where = "snapshot slot " + std::to_string(i);
            std::uint32_t generation = 1, id = 0;
            bool live = true;
            if (version >= 2) {
                if (version < 5) generation = in.u32();
                const std::uint8_t flag = in.u8();
                if (!in.ok) return Error{where + " is truncated"};
                if (flag > 1) return Error{where + " live flag is " + std::to_string(flag) + ", expected 0 or 1"};
                live = flag == 1;
                if (version < 5 && live && generation == 0) return Error{where + " holds a rope of generation 0"};
            }
            if (version >= 5 && live) {
                id = in.u32();
                if (!in.ok) return Error{where + " is truncated"};
                if (Status c = claimId(world, id, detail::SlotKind::Rope, i, where); !c) return c;
                generation = world.ids_[id].generation;
            }
            if (version < 5)
                ropeSlots.push_back(
                    detail::PoolEntry{generation, live ? detail::SlotKind::Rope : detail::SlotKind::Free, i});
            auto& slot = world.slots_.emplace_back();
            slot.id = version >= 5 ? id : i;
            slot.generation = generation;
            if (!live) continue;
            auto r = RopeSnapshotAccess<T, B>::load(in, version, i, map, world.boxes_);
            if (!r) return r.error();
            slot.rope.emplace(std::move(r).value());
            ++world.live_;
        }
        return {};
    }

    // Versions 1 to 4 kept a table for the ropes and one for the boxes: the id table is the rope
    // slots', then the box slots' (a box's id index moves up by the rope slots' count).
    static void readLegacyIds(BasicWorld<T, B>& world, const std::vector<detail::PoolEntry>& ropeSlots,
                              const std::vector<detail::PoolEntry>& boxSlots) {
        auto& entries = world.ids_.entries();
        entries = ropeSlots;
        const auto shift = static_cast<std::uint32_t>(ropeSlots.size());
        for (const detail::PoolEntry& e : boxSlots) entries.push_back(e);
        for (std::uint32_t& id : world.boxSlotIndex_) id += shift;
    }

    // Every id entry that names a rope or a box is named by one (claimId saw to "at most one").
    static Status checkIdsClaimed(BasicWorld<T, B>& world) {
        for (std::size_t i = 0; i < world.ids_.size(); ++i)
            if (world.ids_[i].kind != detail::SlotKind::Free && world.ids_[i].at == 0xffffffffu)
                return Error{"snapshot id " + std::to_string(i) + " names a " +
                             (world.ids_[i].kind == detail::SlotKind::Rope ? "rope" : "box") + " the snapshot lacks"};
        return {};
    }

    static Result<BasicWorld<T, B>> load(const std::uint8_t* data, std::size_t size) {
        using S = ScalarTraits<T>;
        std::uint32_t version = 0;
        const std::uint8_t* body = nullptr;
        std::size_t bodyBytes = 0;
        if (Status header = readHeader(data, size, version, body, bodyBytes); !header) return header.error();
        detail::SnapshotReader in{body, bodyBytes};
        BasicWorld<T, B> world;
        if (version >= 3) {
            world.tag_ = in.u32(); // the saved world's: the ids the game held stay valid
            if (!in.ok) return Error{"snapshot is truncated before its world tag"};
            if (world.tag_ == 0) return Error{"snapshot world tag is 0, which names no world"};
            detail::claimWorldTag(world.tag_);
        } else {
            world.tag_ = detail::newWorldTag(); // no tag saved: a new world, its ids from ropeIds()
        }
        world.frame_ = in.u64();
        world.gravity_ = in.vec<T>();
        if (!S::isFinite(world.gravity_.x) || !S::isFinite(world.gravity_.y))
            return Error{"snapshot gravity is not finite"};
        if (!(std::abs(S::toFloat(world.gravity_.x)) <= kMaxGravity) ||
            !(std::abs(S::toFloat(world.gravity_.y)) <= kMaxGravity))
            return Error{"snapshot gravity is over 4096 px/frame²"};
        if (Status m = readMap(in, world); !m) return m.error();
        if (version >= 5)
            if (Status ids = readIds(in, world); !ids) return ids.error();
        std::vector<detail::PoolEntry> ropeSlots, boxSlots;
        if (version >= 3)
            if (Status b = readBoxes(in, version, world, boxSlots); !b) return b.error();
        if (Status r = readSlots(in, version, world, ropeSlots); !r) return r.error();
        if (version < 5) readLegacyIds(world, ropeSlots, boxSlots);
        if (Status ids = checkIdsClaimed(world); !ids) return ids.error();
        if (in.at != in.size) return Error{"snapshot has " + std::to_string(in.size - in.at) + " unread payload bytes"};
        return world;
    }
};

/// The world's full state as bytes (see the file comment for the format), its moving boxes
/// included. An Error when the bytes cannot be had (no memory for them).
template <class T, class B>
Result<std::vector<std::uint8_t>> saveSnapshot(const BasicWorld<T, B>& world) {
    try {
        return WorldSnapshotAccess<T, B>::save(world);
    } catch (const std::bad_alloc&) {
        return Error{"saveSnapshot: no memory for the snapshot's bytes"};
    } catch (const std::length_error&) {
        return Error{"saveSnapshot: the snapshot is larger than a byte vector holds"};
    }
}

/// A world from bytes made by saveSnapshot with the same T and B; refuses anything else.
template <class T, class B = std::deque<Bend<T>>>
Result<BasicWorld<T, B>> loadSnapshot(const std::vector<std::uint8_t>& bytes) {
    return WorldSnapshotAccess<T, B>::load(bytes.data(), bytes.size());
}

/// Writes bytes to path (replacing it). The error names the file.
Status writeSnapshotFile(const std::string& path, const std::vector<std::uint8_t>& bytes);
/// Reads a whole file (up to 256 MiB). The error names the file.
Result<std::vector<std::uint8_t>> readSnapshotFile(const std::string& path);

/// Saves world to the file at path. The error names the file.
template <class T, class B>
Status saveSnapshotFile(const BasicWorld<T, B>& world, const std::string& path) {
    auto bytes = saveSnapshot(world);
    if (!bytes) return Error{path + ": " + bytes.error().message};
    return writeSnapshotFile(path, bytes.value());
}

/// Loads a world from the file at path; errors start with the path.
template <class T, class B = std::deque<Bend<T>>>
Result<BasicWorld<T, B>> loadSnapshotFile(const std::string& path) {
    auto bytes = readSnapshotFile(path);
    if (!bytes) return bytes.error();
    auto world = loadSnapshot<T, B>(bytes.value());
    if (!world) return Error{path + ": " + world.error().message};
    return world;
}

} // namespace umirope
