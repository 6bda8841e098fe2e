#pragma once
/// @file world.hpp
/// A fixed-step world: a tile map (optional), gravity, and the ropes stepped in it at 60 Hz.
///
/// Sections: WorldDef · RopeCut · BasicWorld (create, ropes by id, the operations a game needs,
/// moving boxes, stepping, iteration) · World.
///
/// The world owns its scenery and its ropes; a game names a rope by the RopeId createRope gave
/// and never passes the map by hand. An id carries its entry in the world's id table (one for
/// ropes and boxes), a generation and its world's tag: once its rope is destroyed, or in another
/// world, the id is refused with a message (findRope gives nullptr), and it never names the rope
/// that later takes its entry. A copy of a world, and
/// a world loaded from its snapshot, keep its tag: the ids the game held name the same ropes and
/// boxes there.

#include <cstddef>
#include <cstdint>
#include <deque>
#include <iterator>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "umirope/box.hpp"
#include "umirope/detail/box_grid.hpp"
#include "umirope/detail/box_state.hpp"
#include "umirope/detail/slot_pool.hpp"
#include "umirope/detail/stable_vector.hpp"
#include "umirope/drive.hpp"
#include "umirope/events.hpp"
#include "umirope/ids.hpp"
#include "umirope/limits.hpp"
#include "umirope/pull.hpp"
#include "umirope/result.hpp"
#include "umirope/rope.hpp"
#include "umirope/tilemap.hpp"

namespace umirope {

/// The world's settings. Time is counted in frames of a fixed 1/60 s.
template <class T>
struct WorldDef {
    Vec2<T> gravity{ScalarTraits<T>::fromInt(0), ScalarTraits<T>::fromFloat(kUmiharaGravity)};
    ///< px/frame², y down; the default is Umihara Kawase's 18/64
};

/// A rope a moving box cut, and why (docs/wrapping.md, "Traps").
template <class T>
struct RopeCut {
    RopeId rope{};                        ///< the rope, destroyed by the cut: its id is refused now
    CutReason reason = CutReason::Unheld; ///< what trapped it
    BoxId box{};                          ///< the box whose step trapped it (a null id: none alone)
    Vec2<T> point{};                      ///< where the trap is, px
};

namespace detail {
/// A tag no other world made in this process has (never 0), unless a snapshot brought it back
/// (claimWorldTag). A copy of a world keeps its tag, so its ids name the same ropes in the copy;
/// so does a world loaded from a snapshot of version 3 or later (snapshot.hpp), the saved
/// world's tag; one loaded from an older snapshot gets a new tag.
std::uint32_t newWorldTag();
/// Marks `tag` as in use again (a loaded snapshot's): newWorldTag hands out only tags above it
/// from now on, so no world made later in this process takes it (until the 2^32 tags wrap).
void claimWorldTag(std::uint32_t tag);
/// "rope id {index 3, generation 2}" for messages.
std::string describe(RopeId id);
} // namespace detail

/// Owns the scenery and the ropes and steps them with one fixed step per frame, in cell order:
/// creation order until a rope is destroyed (a new rope takes the lowest free cell). Ropes do not
/// touch each other, so the order changes no rope's motion; it fixes the order of iteration and
/// of hashes. The hot path never allocates once the ropes exist, except when a std::deque of
/// bends grows past what it had, or the events list (events()) past the most a frame made.
template <class T, class BendStore = std::deque<Bend<T>>>
class BasicWorld {
public:
    using RopeType = BasicRope<T, BendStore>;

    /// Frames per second of the fixed step.
    static constexpr int kFramesPerSecond = 60;

    /// An empty world without scenery, with WorldDef's default gravity: what create(WorldDef<T>{})
    /// gives, for a World held as a plain member. Assign a created world to it to give it a map.
    BasicWorld() : gravity_(WorldDef<T>{}.gravity), tag_(detail::newWorldTag()) {}
    /// A world without scenery. Refuses a non-finite gravity or one over kMaxGravity.
    [[nodiscard]] static Result<BasicWorld> create(const WorldDef<T>& def);
    /// A world with scenery.
    [[nodiscard]] static Result<BasicWorld> create(const WorldDef<T>& def, TileMap map);

    // --- Ropes by id -------------------------------------------------------------------------

    /// Adds a rope; the definition is validated against the map (see BasicRope::create) and
    /// refused when a segment or an end meets a moving box's interior.
    [[nodiscard]] Result<RopeId> createRope(const RopeDef<T>& def);
    /// Removes the rope; its id and every copy of it are refused from now on.
    [[nodiscard]] Status destroyRope(RopeId id);
    /// Removes every rope (their ids are refused from now on); the map and frame count stay.
    void destroyAllRopes();
    /// Whether id names a live rope of this world.
    [[nodiscard]] bool contains(RopeId id) const { return findRope(id) != nullptr; }
    /// The rope with this id, or nullptr when id is stale, destroyed, foreign or null.
    [[nodiscard]] RopeType* findRope(RopeId id);
    [[nodiscard]] const RopeType* findRope(RopeId id) const;
    /// The rope with this id. An id that names no live rope here throws std::out_of_range
    /// saying so (a programming error, like a bad std::vector::at index); findRope asks
    /// without throwing, and the operations below return the refusal as an Error.
    ///
    /// A reference (or findRope's pointer) stays valid while that rope lives: making other
    /// ropes never moves it, nor does destroying them. It dangles once the rope is gone:
    /// destroyRope, destroyAllRopes, a cut (step() and destroyBox list theirs in cutRopes()), or
    /// the world being assigned over or destroyed. A new rope may then take the same cell, so a
    /// reference kept past its rope's end may name the new one: keep the RopeId across frames,
    /// and look the rope up again (contains() says whether it still lives).
    [[nodiscard]] RopeType& rope(RopeId id);
    [[nodiscard]] const RopeType& rope(RopeId id) const;

    // --- What a game does to a rope --------------------------------------------------------

    /// Moves an end to target through the world's map and boxes (see BasicRope::driveEnd).
    /// Reports where the end stopped, px, whether a face stopped or turned it, the face's normal,
    /// and whose face it was: a tile (its cell and shape) or a box (drive.hpp).
    [[nodiscard]] Result<DriveReport<T>> driveEnd(RopeId id, RopeEnd end, Vec2<T> target);
    /// Shortens (positive) or lengthens (negative) the set length by delta px, never below
    /// minLength px (see BasicRope::reel).
    [[nodiscard]] Status reel(RopeId id, T delta, T minLength);
    /// Sets the set length, px.
    [[nodiscard]] Status setLength(RopeId id, T length);
    /// Sets the stiffness, in [0, 1].
    [[nodiscard]] Status setStiffness(RopeId id, T stiffness);
    /// Makes an end free, hooked or driven (particle.hpp's EndKind); an end made free starts at
    /// rest. Refuses an end that is not A or B and an unknown kind.
    [[nodiscard]] Status setEndKind(RopeId id, RopeEnd end, EndKind kind);
    /// Sets the rope's user value (RopeDef::userData; read it with rope(id).userData()).
    [[nodiscard]] Status setUserData(RopeId id, std::uint64_t value);
    /// Sets the velocity of an end, px/frame.
    [[nodiscard]] Status setVelocity(RopeId id, RopeEnd end, Vec2<T> velocity);
    /// The line's pull at an end (pull.hpp): its pivot, direction, stretch, and the elastic pull
    /// for `spring` px/frame² per px of stretch, for a game that moves that end itself.
    [[nodiscard]] Result<RopePull<T>> pull(RopeId id, RopeEnd end, T spring) const;

    // --- Changing tiles ---------------------------------------------------------------------

    /// Gives tile (cx, cy) of the world's map a new shape (a belt on it goes; tilemap.hpp). Each
    /// rope then follows, exactly: a bend whose corner is gone, or no longer turns round solid,
    /// lets go and the line tightens onto whatever it meets (Unwrapped and Wrapped events, cause
    /// TileEdit); a rope the new solid lies across (a segment or an end in it) is cut with
    /// CutReason::TilePlaced, and listed by cutRopes(), cuts() and events() until the next step.
    /// A hooked end on a face that is gone stays where it is (the game decides: setEndKind).
    /// Refuses a world without a map, a cell outside it, and an unknown shape.
    [[nodiscard]] Status setTile(int cx, int cy, TileShape shape);
    /// Makes tile (cx, cy) a belt moving at speed px/frame (a full tile; speed 0: a full tile
    /// without a belt), the ropes following as setTile says. Refuses what TileMap::setBelt does.
    [[nodiscard]] Status setBelt(int cx, int cy, float speed);

    // --- Moving boxes (box.hpp; docs/wrapping.md, "Moving boxes") --------------------------

    /// Adds a moving box at def.position. Needs a map (the world's scenery). Refuses non-finite
    /// values, a size not over 0 or past kCoordinateLimit, a box reaching past it, and a box
    /// whose interior meets a rope (a segment or an end). It may overlap tiles.
    [[nodiscard]] Result<BoxId> createBox(const BoxDef<T>& def);
    /// Removes the box; its id is refused from now on. The ropes let go of its corners and
    /// tighten onto whatever they meet (a rope that would wind past the wrap budget is cut, and
    /// listed by cutRopes() and cuts() until the next step()).
    [[nodiscard]] Status destroyBox(BoxId id);
    /// Sets where the box's top-left corner is to be after the next step(), px. step() moves it
    /// there in a straight line, at any speed: ropes wrap round its corners and unwrap off them,
    /// a bend on a corner moves with the box, ends in its way are pushed, a free end on its top
    /// face and a hooked end on any face are carried; a driven end is pushed out of its way, never
    /// carried. A box is kinematic: nothing stops it, and
    /// it may pass through tiles (a rope it would trap is cut: cutRopes()).
    /// That target wins over the box's velocity for that step.
    [[nodiscard]] Status moveBox(BoxId id, Vec2<T> position);
    /// Sets the box's velocity, px/frame: each step() moves it by that much (a kinematic body,
    /// as in Box2D), as moveBox to its place plus the velocity would, until set again. A platform
    /// on a path sets it where the path turns, not every frame. A step whose move would take the
    /// box past kCoordinateLimit leaves it where it is and sets its velocity to 0. stepBoxes()
    /// moves only to moveBox targets. Refuses values that are not finite or over
    /// kCoordinateLimit.
    [[nodiscard]] Status setBoxVelocity(BoxId id, Vec2<T> velocity);
    /// The box's velocity, px/frame (BoxDef::velocity, or what setBoxVelocity last set).
    [[nodiscard]] Result<Vec2<T>> boxVelocity(BoxId id) const;
    /// The box's extent now, px, or an Error for an id that names no live box of this world.
    [[nodiscard]] Result<Box<T>> box(BoxId id) const;
    /// The live boxes' extents now, px, in creation order (the order step() moves them).
    [[nodiscard]] std::span<const Box<T>> boxes() const { return boxes_; }
    /// The live boxes' ids, in the order of boxes() (allocates: not for the hot path).
    [[nodiscard]] std::vector<BoxId> boxIds() const;
    /// The box's user value (BoxDef::userData, or what setBoxUserData last set).
    [[nodiscard]] Result<std::uint64_t> boxUserData(BoxId id) const;
    /// Sets the box's user value.
    [[nodiscard]] Status setBoxUserData(BoxId id, std::uint64_t value);
    /// The ropes the last step() cut because a moving box trapped them, after the box's move or
    /// the rope's own step. A box traps a rope when it would
    /// 1. carry the line into a wall, another box, or itself, or
    /// 2. pin the line or an end against a wall (in the seam between a box's face and another
    ///    solid, inside their union).
    /// A cut rope is destroyed, like destroyRope: its id is refused from then on. The game decides
    /// what a cut means (Umihara Kawase's line snaps back to the lure).
    [[nodiscard]] const std::vector<RopeId>& cutRopes() const { return cut_; }
    /// The same cuts with their reasons and places, in the same order.
    [[nodiscard]] const std::vector<RopeCut<T>>& cuts() const { return cuts_; }

    // --- Events (events.hpp) -------------------------------------------------------------------

    /// What happened to the ropes, in order: the events of the calls made between the last two
    /// steps (driveEnd, destroyBox), then those of the last step() (or stepBoxes()); before the
    /// first step, those of the calls so far. Read after each step(), every event is seen once. Each count a rope's
    /// stats() makes comes with its event here (wraps: Wrapped, unwraps: Unwrapped, endBlocks: EndBlocked); a box's
    /// carrying and pushing is one event per end and box a frame, where the end is after it. Valid until the next call
    /// that changes the world.
    [[nodiscard]] const std::vector<RopeEvent<T>>& events() const { return log_.events; }

    // --- Stepping ----------------------------------------------------------------------------

    /// Advances every rope by one frame, in three phases:
    /// 1. Each moving box goes to where moveBox put it (a box not moved stays), carrying and
    ///    wrapping the ropes (stepBoxes()).
    /// 2. Each rope's hooked ends resting on a conveyor belt's open top face (belt.hpp) are driven
    ///    (driveEnd) to carryOnBelt's point, so the rope wraps and unwraps on the way; an end
    ///    carried to the belt's end stays there. A free end is not carried (it has no friction);
    ///    maps without belts skip this phase.
    /// 3. Each rope steps.
    void step();
    /// The first phase of step() alone: each box goes to where moveBox put it, carrying, pushing
    /// and wrapping the ropes as step() does, but the ropes do not step and frame() does not
    /// count. cutRopes() then lists the ropes it cut (until the next stepBoxes() or step()). For
    /// tools that split a box's move into sub-steps (moveBox to points on the way, stepBoxes()
    /// after each, step() after the last): the fair stress's reference (umirope_tools/stress.hpp).
    void stepBoxes();
    /// Advances by n frames.
    void step(int frames) {
        for (int i = 0; i < frames; ++i) step();
    }

    // --- Iteration and state -----------------------------------------------------------------

    /// Live ropes, in cell order: `for (const Rope& r : world.ropes())`.
    template <bool Const>
    class RopeRange;
    [[nodiscard]] RopeRange<false> ropes() { return RopeRange<false>{&slots_}; }
    [[nodiscard]] RopeRange<true> ropes() const { return RopeRange<true>{&slots_}; }
    /// The ids of the live ropes, in cell order (allocates: not for the hot path).
    [[nodiscard]] std::vector<RopeId> ropeIds() const;
    /// Number of live ropes.
    [[nodiscard]] std::size_t ropeCount() const { return live_; }
    /// Number of rope cells, live or free (a rope takes the lowest free one; ids come from one
    /// table shared with the boxes, so a RopeId's index is not its cell).
    [[nodiscard]] std::size_t slotCount() const { return slots_.size(); }
    /// Makes room for n rope cells: creating that many ropes allocates no more of them (a rope
    /// never moves in any case).
    void reserveRopes(std::size_t n) { slots_.reserve(n); }

    [[nodiscard]] const TileMap* map() const { return map_ ? &*map_ : nullptr; }
    [[nodiscard]] Vec2<T> gravity() const { return gravity_; }
    /// Frames stepped so far.
    [[nodiscard]] std::uint64_t frame() const { return frame_; }
    /// What a rope's step() needs.
    [[nodiscard]] StepContext<T> context() const { return StepContext<T>{gravity_, map(), boxes_}; }

private:
    /// A rope cell: the rope, and its id's entry in ids_ and generation (copied, so that a step
    /// names the rope without reading ids_).
    struct Slot {
        std::optional<RopeType> rope;
        std::uint32_t id = 0;
        std::uint32_t generation = 0;
    };
    struct Untagged {}; // create() takes its tag itself
    /// The events' frame: step() and stepBoxes() drop the events of the frame before (those of
    /// the calls made since it ended stay), and mark where the next frame's begin.
    void beginFrame();
    void endFrame();
    /// Makes rope `r` (slot s) write its events to log_, with this cause, until unlisten.
    void listen(RopeType& r, std::size_t s, EventCause cause);
    static void unlisten(RopeType& r) { r.log_ = nullptr; }
    /// Gives the events since log_.firstPending their boxes' ids (the ropes name boxes by index).
    void resolveEventBoxes();
    /// Of the EndCarried and EndPushed events from `from` on, keeps each end and box's last: a
    /// box step split into parts carries an end once a part.
    void keepLastEndEvents(std::size_t from);
    /// The id of the box at index i of boxes_.
    BoxId boxIdAt(std::size_t i) const { return BoxId{boxSlotIndex_[i], ids_.generation(boxSlotIndex_[i]), tag_}; }
    /// The id of the rope in cell s of slots_.
    RopeId ropeIdAt(std::size_t s) const { return RopeId{slots_[s].id, slots_[s].generation, tag_}; }
    /// All of stepBoxes(): the boxes move (step() does the same rope by rope).
    void boxPhase();
    /// After tile (cx, cy) changed: every rope follows (BoxMotion::afterTileEdit), or is cut.
    void followTileEdit(int cx, int cy);
    explicit BasicWorld(Untagged) {}
    /// Drives the rope's hooked ends that rest on a belt by one frame of the belt.
    void carryEndsOnBelts(RopeType& rope);
    /// The live rope cell id names, or an Error saying why there is none.
    Result<Slot*> slotOf(RopeId id);

    /// Moves every box to its target, after listing in ropesNearBoxes_ the ropes some box's swept
    /// extent reaches this frame: the only ones carryRope is asked about.
    void moveBoxes();
    /// Puts every box (at least one) at its target, boxesFrom_ keeping where they stood, and
    /// the moved ones in boxGrid_. False when none moves (boxes_ then stands as it stood);
    /// else `swept` is the union of the moved boxes' swept extents, px (its bits may differ in
    /// the sign of a 0: it is only compared).
    bool takeBoxTargets(Box<T>& swept);
    /// swept_ and sweptGrid_ from this frame's moved boxes: made only for a rope that reaches
    /// their union.
    void gridSweptBoxes();
    /// True when some box's swept extent this frame (`all` is their union) meets the rope's
    /// bounds: the rope carryRope is asked about. Grids the swept boxes on the first such rope.
    bool reachedBySweep(RopeType& rope, const Box<T>& all, bool& gridded);
    /// Puts the frame's box-step events (from index `from` on) before the ropes' own, each kind
    /// in its order: step() runs the two phases rope by rope.
    void boxEventsFirst(std::size_t from);
    /// Carries the rope in slot s through this frame's box motion (boxesFrom_ to boxes_), or
    /// cuts it when even the finest split of the motion traps it (see kMaxBoxParts).
    void carryRope(std::uint32_t s);
    /// The frame's box motion split into `parts` equal moves, each box in turn within each part.
    /// At the finest split a part that traps the rope is split again (carryPartFiner). False
    /// when one traps the rope: `trap` says why, `box` which box moved.
    bool carryInParts(RopeType& rope, int parts, detail::Trap<T>& trap, std::size_t& box);
    /// One move of every box from `now` to `next` (updated in place), each box in turn, carrying
    /// the rope. False when one traps it.
    bool carryStep(RopeType& rope, std::vector<Box<T>>& now, const std::vector<Box<T>>& next, detail::Trap<T>& trap,
                   std::size_t& box);
    /// Part k of the finest split (its end in partNext_, the rope at its start in partRope_)
    /// split again into up to kMaxBoxParts equal moves: false when even that traps the rope.
    bool carryPartFiner(RopeType& rope, int k);
    /// Where every box stands k/parts of the way from `start` to `end` (each one itself at 0 and
    /// at `parts`, to the bit).
    void partPoints(const std::vector<Box<T>>& start, const std::vector<Box<T>>& end, int k, int parts,
                    std::vector<Box<T>>& at) const;
    /// After the ropes' step: cuts each rope that now breaks the invariants beside a box
    /// (BoxMotion::stillHolds), asking only those of ropesBesideBoxes_ whose bounds meet a box
    /// in the grid.
    void cutRopesBrokenByBoxes();
    /// The box's index in boxes_ for a live box id, or an Error saying why there is none.
    Result<std::size_t> boxSlotOf(BoxId id) const;
    /// boxSlotOf's answer without the Error: the box's index in boxes_, or SIZE_MAX.
    std::size_t liveBoxIndex(BoxId id) const;

    std::optional<TileMap> map_;
    std::vector<Box<T>> boxes_;               // live boxes, dense, in creation order
    std::vector<Vec2<T>> boxTargets_;         // top-left each box goes to at the next step, px
    std::vector<std::uint32_t> boxSlotIndex_; // boxes_[i]'s entry in ids_
    std::vector<Vec2<T>> boxSizes_;           // boxes_[i]'s width and height, px, as created
    std::vector<std::uint64_t> boxUserData_;  // boxes_[i]'s user value
    std::vector<Vec2<T>> boxVelocities_;      // boxes_[i]'s velocity, px/frame
    std::vector<std::uint8_t> boxTargeted_;   // 1: moveBox set boxes_[i]'s target since the last step
    std::size_t movingBoxes_ = 0;             // boxes whose velocity is not 0
    /// Turns each moving box's velocity into its target for this step (one moveBox did not set).
    void takeBoxVelocities();
    /// 1 for a velocity that moves a box, else 0: what movingBoxes_ counts.
    static std::size_t moves(Vec2<T> velocity) { return velocity == Vec2<T>{} ? 0 : 1; }
    /// values[i] for the box id names, or an Error starting with the call's name.
    template <class V>
    Result<V> boxValue(BoxId id, const std::vector<V>& values, const char* call) const;
    // Every box stands at its target and the grid holds them as they stand: the box step and
    // the grid's update have nothing to do. Set by step(); moveBox, createBox, destroyBox clear it.
    bool boxesSettled_ = false;
    bool boxesMoved_ = false; // some box moved in this frame's box step (the grid holds them)
    std::vector<RopeId> cut_;
    std::vector<RopeCut<T>> cuts_;
    detail::EventLog<T> log_;
    std::size_t frameEvents_ = 0; // log_.events from here on are the last frame's and after
    /// Cuts the rope in slot s for the trap, by box i (or none: SIZE_MAX), with the cause.
    void cutRope(std::size_t s, const detail::Trap<T>& trap, std::size_t box, EventCause cause = EventCause::Box);
    /// The first box whose closed extent holds p, or SIZE_MAX.
    [[nodiscard]] std::size_t boxAt(Vec2<T> p) const;
    std::vector<detail::PolyNode<T>> scratch_;       // a rope's polyline while a box moves it
    std::vector<detail::PolyNode<T>> scratchBefore_; // and as it was before
    // The boxes' broad phase (box_grid.hpp): where they stand for the ropes' step (the
    // certificates ask it), and where they sweep in the box step, with the ropes that reach there.
    detail::BoxGrid<T> boxGrid_;
    detail::BoxGrid<T> sweptGrid_;
    std::vector<Box<T>> swept_;                   // this frame's swept extents of the boxes that move
    std::vector<std::uint32_t> ropesNearBoxes_;   // slots whose rope one of them reaches, in slot order
    std::vector<RopeEvent<T>> laterEvents_;       // boxEventsFirst's buffer
    std::vector<std::uint32_t> ropesBesideBoxes_; // slots whose rope, stepped, meets the boxes' union
    std::vector<Box<T>> boxesFrom_;               // where the boxes stood before this frame's box step
    std::vector<Box<T>> boxesPart_;               // where they stand part-way through it
    std::optional<RopeType> ropeBefore_;          // the rope carryRope works on, as it was
    // A part of the finest split, split again: where the boxes start and end it, where they
    // stand part-way through it and next, and the rope as it was at its start.
    std::vector<Box<T>> partStart_, partNext_, subPart_, subNext_;
    std::optional<RopeType> partRope_;
    std::size_t partEvents_ = 0; // log_'s size when partRope_ was taken
    Vec2<T> gravity_{};
    detail::StableVector<Slot> slots_; // the rope cells: making a rope never moves another (references stay)
    detail::SlotPool ids_;             // the ids of ropes and boxes alike (slot_pool.hpp)
    std::size_t live_ = 0;
    std::uint32_t tag_ = 0;
    std::uint64_t frame_ = 0;

    template <class, class>
    friend struct WorldSnapshotAccess; // snapshot.hpp: saves and restores the private state
};

template <class T, class B>
template <bool Const>
class BasicWorld<T, B>::RopeRange {
    using Slots = std::conditional_t<Const, const detail::StableVector<Slot>, detail::StableVector<Slot>>;
    using Rope = std::conditional_t<Const, const RopeType, RopeType>;

public:
    class iterator {
    public:
        using iterator_category = std::forward_iterator_tag;
        using value_type = RopeType;
        using difference_type = std::ptrdiff_t;
        using pointer = Rope*;
        using reference = Rope&;
        iterator() = default;
        iterator(Slots* slots, std::size_t at) : slots_(slots), at_(at) { skip(); }
        reference operator*() const { return *(*slots_)[at_].rope; }
        pointer operator->() const { return &*(*slots_)[at_].rope; }
        iterator& operator++() {
            ++at_;
            skip();
            return *this;
        }
        iterator operator++(int) {
            iterator before = *this;
            ++*this;
            return before;
        }
        friend bool operator==(const iterator& a, const iterator& b) { return a.at_ == b.at_; }

    private:
        void skip() {
            while (at_ < slots_->size() && !(*slots_)[at_].rope) ++at_;
        }
        Slots* slots_ = nullptr;
        std::size_t at_ = 0;
    };
    explicit RopeRange(Slots* slots) : slots_(slots) {}
    iterator begin() const { return iterator(slots_, 0); }
    iterator end() const { return iterator(slots_, slots_->size()); }

private:
    Slots* slots_;
};

/// The float world most games want.
using World = BasicWorld<float>;

} // namespace umirope
