#pragma once
/// @file rope.hpp
/// The stiff rope of Umihara Kawase: two Verlet ends and the bends between them.
///
/// Sections: RopeMode · Bend · RopeDef · StepContext · BasicRope · aliases.
///
/// The rope is straight between consecutive points (A, bends..., B). It is solved as one
/// constraint on its total length (the seed's cheap Verlet solver): only the two ends move, each
/// along its direction to its neighbouring point. With a TileMap in the StepContext the ends
/// collide with tiles at any speed, and the rope wraps around convex tile corners and unwraps
/// when it straightens again (see wrap.hpp); without one the bends are fixed pulleys.

#include <cstdint>
#include <deque>
#include <limits>
#include <span>
#include <type_traits>
#include <vector>

#include "umirope/box.hpp"
#include "umirope/detail/quiet_moves_state.hpp"
#include "umirope/events.hpp"
#include "umirope/metric.hpp"
#include "umirope/particle.hpp"
#include "umirope/reciprocal.hpp"
#include "umirope/result.hpp"
#include "umirope/tilemap.hpp"
#include "umirope/vec2.hpp"

namespace umirope {

template <class T, class B>
class BasicWorld;

namespace detail {
// The algorithms' types the rope names in its declarations; rope_impl.hpp includes them.
template <class T>
class BoxGrid;
template <class T>
struct BoxSet;
template <class T>
struct ClippedMotion;
struct Blocks;
template <class T, class B>
struct BoxMotion;
template <class T, class B>
struct RopeBounds;
} // namespace detail

/// What the length constraint corrects.
enum class RopeMode : std::uint8_t {
    Rod,  ///< stretch and compression (the seed's solver): the rope is a rigid rod
    Rope, ///< stretch only: a rope shorter than its set length is slack and not corrected
};

/// A point where the rope bends, px, and the way it turns there.
template <class T>
struct Bend {
    Vec2<T> point{};      ///< px; on a tile corner when made by wrapping
    std::int8_t side = 0; ///< sign of cross(in, out) walking from A to B: +1 or −1; 0 only for a
                          ///< pulley given in RopeDef in line with its neighbours (no map)
};

/// Everything needed to make a rope. Plain data with defaults; validated by BasicRope::create.
template <class T>
struct RopeDef {
    Vec2<T> endA{};                               ///< px, start of end A
    Vec2<T> endB{};                               ///< px, start of end B
    Vec2<T> velocityA{};                          ///< px/frame, initial velocity of end A
    Vec2<T> velocityB{};                          ///< px/frame, initial velocity of end B
    std::vector<Vec2<T>> bends{};                 ///< px, initial bends from A to B (pulleys when no map)
    T length = ScalarTraits<T>::fromInt(0);       ///< px, set length; must be > 0
    T stiffness = ScalarTraits<T>::fromInt(1);    ///< share of the length error fixed each frame, in
                                                  ///< [0, 1]: 1 the seed's rigid, 0.2 its bouncy
    Metric metric = Metric::Magnitude;            ///< how lengths and directions are measured
    RopeMode mode = RopeMode::Rod;                ///< rod (push and pull) or rope (pull only)
    EndKind kindA = EndKind::Free;                ///< what moves end A: free, hooked or driven (particle.hpp)
    EndKind kindB = EndKind::Free;                ///< what moves end B
    T inverseMassA = ScalarTraits<T>::fromInt(1); ///< 1/mass of end A, > 0; shares corrections
    T inverseMassB = ScalarTraits<T>::fromInt(1); ///< 1/mass of end B, > 0
    T friction = ScalarTraits<T>::fromInt(1);     ///< velocity kept per frame, in [0, 1]
    Divide divide = Divide::Exact;                ///< how solve() normalises: a true division, or the reciprocal
                                   ///< table (then a free end costs 4 multiplications with equal masses, 5
                                   ///< with others, no division)
    bool certificates = true;   ///< skip the exact sweep on moves proven to have no event (docs/wrapping.md,
                                ///< "Quiet moves"): the rope ends in the same state, bit for bit, only
                                ///< sooner. Off, every move runs the exact sweep (for comparing the two).
                                ///< Not saved in snapshots: a loaded rope has them on.
    std::uint64_t userData = 0; ///< the game's own value (an entity id, a pointer's bits): kept,
                                ///< saved in snapshots, never read by the library
};

/// What a step needs from the world around the rope.
template <class T>
struct StepContext {
    Vec2<T> gravity{};                           ///< px/frame², added to each free end every frame
    const TileMap* map = nullptr;                ///< scenery to collide with and wrap around; null: none
    std::span<const Box<T>> boxes{};             ///< moving boxes where they stand this frame (box.hpp): solid
                                                 ///< like tiles, wrapped around; used only with a map
    const detail::BoxGrid<T>* boxGrid = nullptr; ///< the boxes' broad phase, holding `boxes` as they
                                                 ///< stand (World::step sets it); null: every move
                                                 ///< among boxes takes the exact path
};

/// Counts of what the geometry did, for HUDs, tests and benchmarks.
struct RopeStats {
    std::uint64_t wraps = 0;         ///< bends pushed by wrapping
    std::uint64_t unwraps = 0;       ///< bends popped by straightening
    std::uint64_t endBlocks = 0;     ///< times an end was stopped by a tile face
    std::uint64_t bendOverflows = 0; ///< wraps refused because the bend store was full: the end
                                     ///< was held back where it was, its velocity dropped
};

/// A rope between two Verlet ends with bends in between (bends stored in a deque-like store:
/// std::deque by default; any type with the deque's push/pop_front/back, front(), back(),
/// size(), clear() and operator[] works, such as a fixed-capacity ring).
template <class T, class BendStore = std::deque<Bend<T>>>
class BasicRope {
public:
    using Scalar = T;
    using BendType = Bend<T>;

    /// Makes a rope from def. Refuses non-finite values, length <= 0, stiffness or friction
    /// outside [0, 1], inverse masses <= 0 or > 65536, positions and lengths over 16777216 px (and
    /// velocities over 16777216 px/frame), lengths over ScalarTraits<T>::maxLength (8192 px in
    /// Q16.16, limits.hpp's kFixedMaxLength), unknown enum values, and more bends than the bend
    /// store holds. With a map, also refuses ends inside solid tiles, a starting rope that
    /// passes through a solid tile, and a bend that breaks invariant 3: not on a convex corner,
    /// not turning, or turning with no solid inside the turn (held on air); each message names
    /// the bend, its index and point. With boxes (a world's moving boxes, px), the solid is the
    /// union of the tiles and the boxes: an end or a segment in a box's interior is refused, and
    /// a bend may lie on a box's corner.
    [[nodiscard]] static Result<BasicRope> create(const RopeDef<T>& def, const TileMap* map = nullptr,
                                                  std::span<const Box<T>> boxes = {});
    /// What create checks, without making a rope: the one validator, used by create, by
    /// World::createRope and by loadSnapshot (which describes each loaded rope as a RopeDef).
    [[nodiscard]] static Status validate(const RopeDef<T>& def, const TileMap* map = nullptr,
                                         std::span<const Box<T>> boxes = {});

    /// One frame: Verlet-integrate the free ends (colliding when ctx.map is set), then solve.
    void step(const StepContext<T>& ctx);
    /// Only the Verlet part of step().
    void integrate(const StepContext<T>& ctx);
    /// Only the length constraint of step(): moves the free ends toward their neighbours.
    void solve(const StepContext<T>& ctx);

    /// Moves an end to target as a continuous straight motion, whatever its kind (a hook that
    /// is carried, a player who walks): with a map the end collides and the rope wraps on the
    /// way. The Verlet velocity is kept (previous moves by the same amount). Returns where the
    /// end stopped, px. Refuses an end that is not A or B and a non-finite target, leaving the
    /// rope unchanged. Moving boxes
    /// (with a map) collide and are wrapped around too.
    [[nodiscard]] Result<Vec2<T>> driveEnd(RopeEnd end, Vec2<T> target, const TileMap* map,
                                           std::span<const Box<T>> boxes = {});
    /// driveEnd, also saying which faces took part of the motion (World::driveEnd's report).
    [[nodiscard]] Result<Vec2<T>> driveEnd(RopeEnd end, Vec2<T> target, const TileMap* map,
                                           std::span<const Box<T>> boxes, detail::Blocks& blocked);

    /// Sets the set length, px (> 0, at most ScalarTraits<T>::maxLength: 16777216, Q16.16 8192).
    [[nodiscard]] Status setLength(T length);
    /// Shortens (positive) or lengthens (negative) the set length by delta px; the length
    /// never drops below minLength px (> 0); a reel that would pass maxLength is refused.
    [[nodiscard]] Status reel(T delta, T minLength);
    /// Sets the stiffness, in [0, 1].
    [[nodiscard]] Status setStiffness(T stiffness);
    /// Makes an end free, hooked or driven (particle.hpp's EndKind). An end that becomes free
    /// starts at rest. Refuses an end that is not A or B and an unknown kind.
    [[nodiscard]] Status setKind(RopeEnd end, EndKind kind);
    /// Sets the game's own value (RopeDef::userData).
    void setUserData(std::uint64_t value) { userData_ = value; }
    /// The game's own value, as given in RopeDef::userData or setUserData.
    std::uint64_t userData() const { return userData_; }
    /// Sets the velocity of an end, px/frame (finite, each component under kCoordinateLimit).
    /// Refuses an end that is not A or B.
    [[nodiscard]] Status setVelocity(RopeEnd end, Vec2<T> velocity);

    const Particle<T>& end(RopeEnd e) const { return e == RopeEnd::A ? a_ : b_; }
    const Particle<T>& endA() const { return a_; }
    const Particle<T>& endB() const { return b_; }
    const BendStore& bends() const { return bends_; }
    T length() const { return length_; } ///< px, the set length (setLength() writes it)
    T stiffness() const { return stiffness_; }
    Metric metric() const { return metric_; }
    Divide divide() const { return divide_; }
    RopeMode mode() const { return mode_; }
    T friction() const { return friction_; }
    const RopeStats& stats() const { return stats_; }
    /// Moves of the ends that a certificate proved quiet, so the exact sweep was skipped (not
    /// saved in snapshots; for benchmarks and HUDs).
    std::uint64_t quietMoves() const { return quietMoves_; }

    /// The rope's length now under its own metric, px: what the solver compares with
    /// length(). Costs the same for any number of bends (the inner part is cached).
    T currentLength() const;
    /// The cached length of the part between the first and the last bend, px (rope's metric).
    T innerLength() const { return inner_; }
    /// The Euclidean length of the polyline, px (sums every segment: O(bends)).
    T trueLength() const;
    /// The polyline from A through the bends to B, px, appended to out (cleared first).
    void points(std::vector<Vec2<T>>& out) const;
    /// Number of points of the polyline: bends + 2.
    std::size_t pointCount() const { return bends_.size() + 2; }

private:
    BasicRope() = default;
    /// validate()'s two halves: the values and ranges, and the shape against the map and the
    /// boxes. `sides` empty: each bend's side is the turn, as create stores it; else bend i's
    /// stored side (a loaded rope's), which must be the turn.
    static Status validateValues(const RopeDef<T>& def);
    static Status validateShape(const RopeDef<T>& def, const TileMap* map, std::span<const Box<T>> boxes,
                                std::span<const std::int8_t> sides = {});
    /// Invariant 3 at bend `index` (point p between a and b), against the tiles and the boxes
    /// (without a map, a pulley: only its turn); `stored` is its stored side, or null.
    static Status validateBend(std::size_t index, Vec2<T> a, Vec2<T> p, Vec2<T> b, const std::int8_t* stored,
                               const TileMap* map, const detail::BoxSet<T>& boxes);
    /// Moves one end from where it is to target through the map (when set): clipped at tile
    /// faces, sliding along them, the rope wrapping on each leg. The faces that stopped it go
    /// to *blocked (when set), for the velocity the end keeps. The boxes of the set collide and
    /// are wrapped around like tiles. It returns nothing: no caller needs the motion, and its
    /// subtractions would be paid on every move (docs/retro.md, "What the numbers say").
    void moveEnd(RopeEnd e, Vec2<T> target, const TileMap* map, detail::Blocks* blocked,
                 const detail::BoxSet<T>& boxes);
    /// moveEnd's exact path: every move the quiet moves (quiet_moves.hpp) do not answer.
    void moveExactly(RopeEnd e, Vec2<T> target, const TileMap* map, detail::Blocks* blocked,
                     const detail::BoxSet<T>& boxes);
    /// The boxes the sweep of a motion clipped from the end's place must see: none when no box
    /// meets the bounding box of the rope's points and the motion's legs (the grid tells).
    detail::BoxSet<T> boxesNearSweep(const detail::ClippedMotion<T>& motion, const detail::BoxSet<T>& boxes) const;
    /// The boxes of a step, with the world's broad phase when it has one.
    static detail::BoxSet<T> boxesOf(const StepContext<T>& ctx);
    /// The event of a bend pushed (Wrapped) or about to be popped (Unwrapped) at `corner`, by the
    /// motion of end e, into log_ (set: the world is listening).
    void logBend(EventKind kind, RopeEnd e, Vec2<T> corner);
    /// The event of end e's motion toward target stopped on a face at `stopped` (blocks from the
    /// clip), with the face's normal and owner, into log_.
    void logBlock(RopeEnd e, Vec2<T> stopped, Vec2<T> target, const detail::Blocks& blocks, const TileMap* map,
                  const detail::BoxSet<T>& boxes);
    /// False (and a bendOverflows count) when the bend store is full.
    bool pushBend(RopeEnd e, Vec2<T> corner, int side);
    void popBend(RopeEnd e);
    Vec2<T> neighbour(RopeEnd e) const;
    /// The rope's chain as an end's certificate sees it (detail::QuietMoves' Key).
    struct EndKey;
    /// The chain of bends as one end sees it, for the wrap (detail/wrap.hpp).
    struct EndChain;
    /// A bend store with at most this much room left is copied before each leg of a motion, so
    /// that a leg whose wrap finds it full can be undone (a deque never fills; a ring is small).
    static constexpr std::size_t kUndoableStore = 4096;
    /// Above every coordinate (ScalarTraits::highest): the empty quick box's corners are it and
    /// its negation.
    static T far() { return ScalarTraits<T>::highest(); }
    /// Grows the quick box by a pushed bend's point.
    void growQuick(Vec2<T> p) {
        quickLo_ = {minOf(quickLo_.x, p.x), minOf(quickLo_.y, p.y)};
        quickHi_ = {maxOf(quickHi_.x, p.x), maxOf(quickHi_.y, p.y)};
    }
    /// Makes the quick box afresh from the bends (after the chain is written whole).
    void resetQuick() {
        quickLo_ = {far(), far()};
        quickHi_ = {-far(), -far()};
        for (std::size_t i = 0; i < bends_.size(); ++i) growQuick(bends_[i].point);
    }

    Particle<T> a_{};
    Particle<T> b_{};
    // A box holding every bend, px, beside the ends: the broad phase's test against the boxes
    // (rope_bounds.hpp) reads these lines alone, which the step has in cache. Pushes grow it,
    // pops leave it (still holding the rest), a chain written afresh remakes it (resetQuick).
    // With no bends it is empty: min and max with any point give the point.
    Vec2<T> quickLo_{far(), far()};
    Vec2<T> quickHi_{-far(), -far()};
    BendStore bends_{};
    T length_{};
    T stiffness_{};
    T friction_{};
    T inner_{};
    Metric metric_ = Metric::Magnitude;
    RopeMode mode_ = RopeMode::Rod;
    Divide divide_ = Divide::Exact;
    T massShareA_{}; // inverseMassA / (inverseMassA + inverseMassB), set once by create()
    T massShareB_{};
    int shareExpA_ = kNotAPowerOfTwo; // shareExponent(massShareA_): derived, never saved
    int shareExpB_ = kNotAPowerOfTwo;
    // Sets the mass shares and what is derived from them (create(), and a snapshot's load).
    void setMassShares(T a, T b) {
        massShareA_ = a;
        massShareB_ = b;
        shareExpA_ = shareExponent(a);
        shareExpB_ = shareExponent(b);
    }
    // The fields a rope keeps from its definition, each pair named once for both directions:
    // create() copies def into the rope, a snapshot's load copies a loaded rope into a def to
    // validate it (snapshot.hpp). copy(defField, ropeField) is called for each pair.
    template <class D, class R, class Copy>
    static void eachDefField(D& def, R& r, Copy copy) {
        copy(def.endA, r.a_.position);
        copy(def.endB, r.b_.position);
        copy(def.kindA, r.a_.kind);
        copy(def.kindB, r.b_.kind);
        copy(def.inverseMassA, r.a_.inverseMass);
        copy(def.inverseMassB, r.b_.inverseMass);
        copy(def.length, r.length_);
        copy(def.stiffness, r.stiffness_);
        copy(def.friction, r.friction_);
        copy(def.metric, r.metric_);
        copy(def.mode, r.mode_);
        copy(def.divide, r.divide_);
        copy(def.certificates, r.certify_);
        copy(def.userData, r.userData_);
    }
    RopeStats stats_{};
    std::uint64_t userData_ = 0;
    // Where events go while the world works on this rope (null otherwise: a rope alone, or
    // between the world's calls). Every count in stats_ comes with its event there.
    detail::EventLog<T>* log_ = nullptr;

    bool certify_ = true;
    std::uint64_t chainGen_ = 0; // counts pushes and pops: a certificate holds for one chain
    // The bends' bounding box, px, while boundsChain_ == chainGen_ (box_motion.hpp's bounds):
    // derived, never saved; no chain has the generation it starts with.
    std::uint64_t boundsChain_ = ~std::uint64_t{0};
    Vec2<T> bendsLo_{};
    Vec2<T> bendsHi_{};
    std::uint64_t quietMoves_ = 0;
    detail::QuietMoves<T> quiet_{}; // the ends' certificates: the quiet-move decision

    template <class, class>
    friend struct RopeSnapshotAccess; // snapshot.hpp: saves and restores the private state
    template <class, class>
    friend struct detail::BoxMotion; // box_motion.hpp: moves the bends and ends a moving box carries
    template <class, class>
    friend struct detail::RopeBounds; // rope_bounds.hpp: reads the ends and the bends' cached box
    template <class, class>
    friend class BasicWorld; // world.hpp: hands the rope its event log for each call
};

/// The float rope with a std::deque of bends: what most games want.
using Rope = BasicRope<float>;

} // namespace umirope
