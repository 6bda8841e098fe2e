#pragma once
/// @file world.hpp
/// A fixed-step world: a tile map (optional), gravity, and the ropes stepped in it at 60 Hz.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "umirope/result.hpp"
#include "umirope/rope.hpp"
#include "umirope/tilemap.hpp"

namespace umirope {

/// The world's settings. Time is counted in frames of a fixed 1/60 s.
template <class T>
struct WorldDef {
    Vec2<T> gravity{ScalarTraits<T>::fromInt(0), ScalarTraits<T>::fromFloat(18.0f / 64.0f)};
    ///< px/frame², y down; the default is Umihara Kawase's 18/64
};

/// Index of a rope in its world; stays valid for the world's life (ropes are never removed).
struct RopeId {
    std::uint32_t index = 0;
};

/// Owns the ropes and steps them with one fixed step per frame, in creation order (so a run is
/// deterministic). The hot path never allocates once the ropes exist, except when a std::deque
/// of bends grows past what it had.
template <class T, class BendStore = std::deque<Bend<T>>>
class BasicWorld {
public:
    using RopeType = BasicRope<T, BendStore>;

    /// Frames per second of the fixed step.
    static constexpr int kFramesPerSecond = 60;

    /// A world without scenery. Refuses a non-finite gravity or one over 4096 px/frame².
    static Result<BasicWorld> create(const WorldDef<T>& def);
    /// A world with scenery.
    static Result<BasicWorld> create(const WorldDef<T>& def, TileMap map);

    /// Adds a rope; the definition is validated against the map. Returns its id.
    Result<RopeId> createRope(const RopeDef<T>& def);

    /// Advances every rope by one frame.
    void step();
    /// Advances by n frames.
    void step(int frames) {
        for (int i = 0; i < frames; ++i) step();
    }

    std::size_t ropeCount() const { return ropes_.size(); }
    /// The rope with this id. An id this world never returned throws std::out_of_range (a
    /// programming error, like a bad std::vector::at index); findRope asks without throwing.
    RopeType& rope(RopeId id) { return ropes_.at(id.index); }
    const RopeType& rope(RopeId id) const { return ropes_.at(id.index); }
    /// The rope with this id, or nullptr when this world never returned it.
    RopeType* findRope(RopeId id) { return id.index < ropes_.size() ? &ropes_[id.index] : nullptr; }
    const RopeType* findRope(RopeId id) const { return id.index < ropes_.size() ? &ropes_[id.index] : nullptr; }
    const std::vector<RopeType>& ropes() const { return ropes_; }
    std::vector<RopeType>& ropes() { return ropes_; }
    const TileMap* map() const { return map_ ? &*map_ : nullptr; }
    Vec2<T> gravity() const { return gravity_; }
    /// Frames stepped so far.
    std::uint64_t frame() const { return frame_; }
    /// What a rope's step() needs.
    StepContext<T> context() const { return StepContext<T>{gravity_, map()}; }

private:
    BasicWorld() = default;
    std::optional<TileMap> map_;
    Vec2<T> gravity_{};
    std::vector<RopeType> ropes_;
    std::uint64_t frame_ = 0;

    template <class, class>
    friend struct WorldSnapshotAccess; // snapshot.hpp: saves and restores the private state
};

/// The float world most games want.
using World = BasicWorld<float>;

} // namespace umirope
