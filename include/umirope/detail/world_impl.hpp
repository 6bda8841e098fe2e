#pragma once
// The world's implementation. Implementation, not API: include it only to instantiate the world
// for a new scalar or bend store (`template class BasicWorld<T, MyStore>;`), as rope_impl.hpp.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "umirope/belt.hpp"
#include "umirope/detail/box_motion.hpp"
#include "umirope/detail/rope_bounds.hpp"
#include "umirope/detail/stop_face.hpp"
#include "umirope/world.hpp"

namespace umirope {

template <class T, class B>
Result<BasicWorld<T, B>> BasicWorld<T, B>::create(const WorldDef<T>& def) {
    using S = ScalarTraits<T>;
    if (!S::isFinite(def.gravity.x) || !S::isFinite(def.gravity.y)) return Error{"world gravity is not finite"};
    if (!(std::abs(S::toFloat(def.gravity.x)) <= kMaxGravity) || !(std::abs(S::toFloat(def.gravity.y)) <= kMaxGravity))
        return Error{"world gravity is over 4096 px/frame² (Umihara Kawase's is 0.28)"};
    BasicWorld w{Untagged{}};
    w.gravity_ = def.gravity;
    w.tag_ = detail::newWorldTag();
    return w;
}

template <class T, class B>
Result<BasicWorld<T, B>> BasicWorld<T, B>::create(const WorldDef<T>& def, TileMap map) {
    auto made = create(def);
    if (!made) return made;
    BasicWorld w = std::move(made).value();
    w.map_ = std::move(map);
    return w;
}

template <class T, class B>
Result<RopeId> BasicWorld<T, B>::createRope(const RopeDef<T>& def) {
    // The lowest free cell; the id from the table shared with the boxes.
    std::size_t at = 0;
    while (at < slots_.size() && slots_[at].rope) ++at;
    if (at >= 0xffffffffu) return Error{"too many ropes in one world"};
    // The solid is the union of the tiles and the boxes: a bend may lie on a box's corner.
    auto made = RopeType::create(def, map(), boxes_);
    if (!made) return made.error();
    auto id = ids_.acquire(detail::SlotKind::Rope, static_cast<std::uint32_t>(at));
    if (!id) return id.error();
    if (at == slots_.size()) slots_.emplace_back();
    Slot& slot = slots_[at];
    slot.rope.emplace(std::move(made).value());
    slot.id = id.value();
    slot.generation = ids_.generation(id.value());
    ++live_;
    return ropeIdAt(at);
}

template <class T, class B>
Result<typename BasicWorld<T, B>::Slot*> BasicWorld<T, B>::slotOf(RopeId id) {
    if (id.world != tag_) {
        if (id.generation == 0 || id.world == 0) return Error{detail::describe(id) + " is null: it names no rope"};
        return Error{detail::describe(id) + " belongs to another world"};
    }
    auto at = ids_.find(id.index, id.generation, detail::SlotKind::Rope, detail::describe(id), "rope");
    if (!at) return at.error();
    return &slots_[at.value()];
}

template <class T, class B>
Status BasicWorld<T, B>::destroyRope(RopeId id) {
    auto slot = slotOf(id);
    if (!slot) return Error{"destroyRope: " + slot.error().message};
    slot.value()->rope.reset();
    ids_.release(id.index);
    --live_;
    return {};
}

template <class T, class B>
void BasicWorld<T, B>::destroyAllRopes() {
    for (std::size_t i = 0; i < slots_.size(); ++i) {
        if (slots_[i].rope) ids_.release(slots_[i].id);
        slots_[i].rope.reset();
    }
    live_ = 0;
}

template <class T, class B>
typename BasicWorld<T, B>::RopeType* BasicWorld<T, B>::findRope(RopeId id) {
    auto slot = slotOf(id);
    return slot ? &*slot.value()->rope : nullptr;
}

template <class T, class B>
const typename BasicWorld<T, B>::RopeType* BasicWorld<T, B>::findRope(RopeId id) const {
    return const_cast<BasicWorld*>(this)->findRope(id);
}

template <class T, class B>
typename BasicWorld<T, B>::RopeType& BasicWorld<T, B>::rope(RopeId id) {
    auto slot = slotOf(id);
    if (!slot) throw std::out_of_range(slot.error().message);
    return *slot.value()->rope;
}

template <class T, class B>
const typename BasicWorld<T, B>::RopeType& BasicWorld<T, B>::rope(RopeId id) const {
    return const_cast<BasicWorld*>(this)->rope(id);
}

template <class T, class B>
Result<DriveReport<T>> BasicWorld<T, B>::driveEnd(RopeId id, RopeEnd end, Vec2<T> target) {
    auto slot = slotOf(id);
    if (!slot) return Error{"driveEnd: " + slot.error().message};
    detail::Blocks blocks{};
    RopeType& rope = *slot.value()->rope;
    listen(rope, id.index, EventCause::EndMove);
    auto stopped = rope.driveEnd(end, target, map(), boxes_, blocks);
    unlisten(rope);
    resolveEventBoxes();
    if (!stopped) return Error{"driveEnd: " + stopped.error().message};
    DriveReport<T> report;
    report.stopped = stopped.value();
    report.blocked = blocks.x || blocks.y || blocks.diagX != 0;
    if (!report.blocked) return report;
    const detail::StopFace<T> face =
        detail::stopFace<T>(map(), boxes_, static_cast<std::size_t>(-1), report.stopped, target, blocks);
    report.normal = face.normal;
    report.hit = face.hit;
    report.tileX = face.tileX;
    report.tileY = face.tileY;
    report.shape = face.shape;
    if (face.hit == DriveHit::Box) report.box = boxIdAt(face.box);
    return report;
}

template <class T, class B>
Status BasicWorld<T, B>::reel(RopeId id, T delta, T minLength) {
    auto slot = slotOf(id);
    if (!slot) return Error{"reel: " + slot.error().message};
    return slot.value()->rope->reel(delta, minLength);
}

template <class T, class B>
Status BasicWorld<T, B>::setLength(RopeId id, T length) {
    auto slot = slotOf(id);
    if (!slot) return Error{"setLength: " + slot.error().message};
    return slot.value()->rope->setLength(length);
}

template <class T, class B>
Status BasicWorld<T, B>::setStiffness(RopeId id, T stiffness) {
    auto slot = slotOf(id);
    if (!slot) return Error{"setStiffness: " + slot.error().message};
    return slot.value()->rope->setStiffness(stiffness);
}

template <class T, class B>
Status BasicWorld<T, B>::setEndKind(RopeId id, RopeEnd end, EndKind kind) {
    auto slot = slotOf(id);
    if (!slot) return Error{"setEndKind: " + slot.error().message};
    if (auto set = slot.value()->rope->setKind(end, kind); !set) return Error{"setEndKind: " + set.error().message};
    return {};
}

template <class T, class B>
Status BasicWorld<T, B>::setUserData(RopeId id, std::uint64_t value) {
    auto slot = slotOf(id);
    if (!slot) return Error{"setUserData: " + slot.error().message};
    slot.value()->rope->setUserData(value);
    return {};
}

template <class T, class B>
Status BasicWorld<T, B>::setVelocity(RopeId id, RopeEnd end, Vec2<T> velocity) {
    auto slot = slotOf(id);
    if (!slot) return Error{"setVelocity: " + slot.error().message};
    if (auto set = slot.value()->rope->setVelocity(end, velocity); !set)
        return Error{"setVelocity: " + set.error().message};
    return {};
}

template <class T, class B>
Result<RopePull<T>> BasicWorld<T, B>::pull(RopeId id, RopeEnd end, T spring) const {
    const RopeType* r = findRope(id);
    if (!r) return Error{"pull: " + const_cast<BasicWorld*>(this)->slotOf(id).error().message};
    return pullAt(*r, end, spring);
}

template <class T, class B>
std::vector<RopeId> BasicWorld<T, B>::ropeIds() const {
    std::vector<RopeId> ids;
    ids.reserve(live_);
    for (std::size_t i = 0; i < slots_.size(); ++i)
        if (slots_[i].rope) ids.push_back(ropeIdAt(i));
    return ids;
}

template <class T, class B>
std::vector<BoxId> BasicWorld<T, B>::boxIds() const {
    std::vector<BoxId> ids;
    ids.reserve(boxSlotIndex_.size());
    for (std::size_t i = 0; i < boxSlotIndex_.size(); ++i) ids.push_back(boxIdAt(i));
    return ids;
}

template <class T, class B>
Status BasicWorld<T, B>::setTile(int cx, int cy, TileShape shape) {
    if (!map_) return Error{"setTile: the world has no map"};
    if (cx < 0 || cy < 0 || cx >= map_->width() || cy >= map_->height())
        return Error{"setTile: tile (" + std::to_string(cx) + ", " + std::to_string(cy) + ") is outside the " +
                     std::to_string(map_->width()) + " x " + std::to_string(map_->height()) + " map"};
    if (static_cast<int>(shape) >= kTileShapeCount) return Error{"setTile: the shape is not a TileShape"};
    const std::uint64_t before = map_->stamp();
    map_->setShape(cx, cy, shape);
    if (map_->stamp() != before) followTileEdit(cx, cy);
    return {};
}

template <class T, class B>
Status BasicWorld<T, B>::setBelt(int cx, int cy, float speed) {
    if (!map_) return Error{"setBelt: the world has no map"};
    const TileShape was = map_->shape(cx, cy); // Empty outside the map, which setBelt refuses
    if (Status set = map_->setBelt(cx, cy, speed); !set) return Error{"setBelt: " + set.error().message};
    if (was != TileShape::Full) followTileEdit(cx, cy);
    return {};
}

template <class T, class B>
void BasicWorld<T, B>::followTileEdit(int cx, int cy) {
    using S = ScalarTraits<T>;
    const int ts = map_->tileSize();
    const Box<T> cell{{S::fromInt(cx * ts), S::fromInt(cy * ts)},
                      {S::fromInt((cx + 1) * ts), S::fromInt((cy + 1) * ts)}};
    for (std::size_t s = 0; s < slots_.size(); ++s) {
        if (!slots_[s].rope) continue;
        RopeType& rope = *slots_[s].rope;
        listen(rope, s, EventCause::TileEdit);
        const std::size_t events = log_.events.size();
        detail::Trap<T> trap;
        const bool held = detail::BoxMotion<T, B>::afterTileEdit(rope, *map_, boxes_, cell, scratch_, trap);
        unlisten(rope);
        if (held) continue;
        log_.events.resize(events); // cut: what the edit did to the line on the way is undone
        cutRope(s, trap, static_cast<std::size_t>(-1), EventCause::TileEdit);
    }
}

template <class T, class B>
Result<std::uint64_t> BasicWorld<T, B>::boxUserData(BoxId id) const {
    return boxValue(id, boxUserData_, "boxUserData");
}

template <class T, class B>
Status BasicWorld<T, B>::setBoxUserData(BoxId id, std::uint64_t value) {
    auto at = boxSlotOf(id);
    if (!at) return Error{"setBoxUserData: " + at.error().message};
    boxUserData_[at.value()] = value;
    return {};
}

template <class T, class B>
Result<std::size_t> BasicWorld<T, B>::boxSlotOf(BoxId id) const {
    if (id.world != tag_) {
        if (id.generation == 0 || id.world == 0) return Error{"box id is null: it names no box"};
        return Error{"box id belongs to another world"};
    }
    auto at = ids_.find(id.index, id.generation, detail::SlotKind::Box, "box id", "box");
    if (!at) return at.error();
    return static_cast<std::size_t>(at.value());
}

template <class T, class B>
Result<BoxId> BasicWorld<T, B>::createBox(const BoxDef<T>& def) {
    if (!map_) return Error{"createBox: the world has no map (moving boxes live in its scenery)"};
    if (auto ok = detail::checkBoxPlace(def.position, def.size, "createBox"); !ok) return ok.error();
    const Box<T> box{def.position, def.position + def.size};
    if (!(box.lo.x < box.hi.x) || !(box.lo.y < box.hi.y)) return Error{"createBox: the size rounds to 0 px there"};
    if (auto ok = detail::checkBoxVelocity(def.velocity, "createBox"); !ok) return ok.error();
    std::vector<Vec2<T>> pts;
    for (std::size_t i = 0; i < slots_.size(); ++i) {
        const Slot& s = slots_[i];
        if (!s.rope) continue;
        s.rope->points(pts);
        for (std::size_t k = 0; k < pts.size(); ++k)
            if (detail::segmentMeetsOpenBox(pts[k], pts[k + 1 < pts.size() ? k + 1 : k], box))
                return Error{"createBox: the box would stand over a rope"};
    }
    auto id = ids_.acquire(detail::SlotKind::Box, static_cast<std::uint32_t>(boxes_.size()));
    if (!id) return Error{"createBox: " + id.error().message};
    boxes_.push_back(box);
    boxesSettled_ = false;
    boxTargets_.push_back(def.position);
    boxSizes_.push_back(def.size);
    boxUserData_.push_back(def.userData);
    boxVelocities_.push_back(def.velocity);
    boxTargeted_.push_back(0);
    movingBoxes_ += moves(def.velocity);
    boxSlotIndex_.push_back(id.value());
    return boxIdAt(boxes_.size() - 1);
}

template <class T, class B>
Status BasicWorld<T, B>::destroyBox(BoxId id) {
    auto at = boxSlotOf(id);
    if (!at) return Error{"destroyBox: " + at.error().message};
    const std::size_t i = at.value();
    const Box<T> gone = boxes_[i];
    const BoxId goneId = boxIdAt(i);
    boxes_.erase(boxes_.begin() + static_cast<std::ptrdiff_t>(i));
    boxesSettled_ = false;
    boxTargets_.erase(boxTargets_.begin() + static_cast<std::ptrdiff_t>(i));
    boxSizes_.erase(boxSizes_.begin() + static_cast<std::ptrdiff_t>(i));
    boxUserData_.erase(boxUserData_.begin() + static_cast<std::ptrdiff_t>(i));
    movingBoxes_ -= moves(boxVelocities_[i]);
    boxVelocities_.erase(boxVelocities_.begin() + static_cast<std::ptrdiff_t>(i));
    boxTargeted_.erase(boxTargeted_.begin() + static_cast<std::ptrdiff_t>(i));
    boxSlotIndex_.erase(boxSlotIndex_.begin() + static_cast<std::ptrdiff_t>(i));
    ids_.release(id.index);
    for (std::size_t k = i; k < boxSlotIndex_.size(); ++k) ids_.setAt(boxSlotIndex_[k], static_cast<std::uint32_t>(k));
    // The line lets go of the corners that are gone.
    for (std::size_t s = 0; s < slots_.size(); ++s) {
        if (!slots_[s].rope) continue;
        RopeType& rope = *slots_[s].rope;
        listen(rope, s, EventCause::Box);
        const bool held = detail::BoxMotion<T, B>::letGo(rope, *map_, boxes_, gone, scratch_);
        unlisten(rope);
        if (held) continue;
        cutRope(s, detail::Trap<T>{CutReason::Wound, gone.lo}, static_cast<std::size_t>(-1));
        cuts_.back().box = goneId;
        log_.events.back().box = goneId;
    }
    resolveEventBoxes();
    return {};
}

template <class T, class B>
std::size_t BasicWorld<T, B>::liveBoxIndex(BoxId id) const {
    if (id.world != tag_) return static_cast<std::size_t>(-1);
    return ids_.live(id.index, id.generation, detail::SlotKind::Box);
}

template <class T, class B>
Status BasicWorld<T, B>::moveBox(BoxId id, Vec2<T> position) {
    // The checks of boxSlotOf and checkBoxPlace, with the messages made only for a refusal.
    const std::size_t at = liveBoxIndex(id);
    if (at == static_cast<std::size_t>(-1)) return Error{"moveBox: " + boxSlotOf(id).error().message};
    const Vec2<T> size = boxSizes_[at]; // checked when the box was made
    if (!detail::boxMoveFits(position, size)) return detail::checkBoxPlace(position, size, "moveBox");
    const Box<T> to{position, position + size};
    if (!(to.lo.x < to.hi.x) || !(to.lo.y < to.hi.y)) return Error{"moveBox: the box's size rounds to 0 px there"};
    boxTargets_[at] = position;
    boxTargeted_[at] = 1;
    boxesSettled_ = false;
    return {};
}

template <class T, class B>
Status BasicWorld<T, B>::setBoxVelocity(BoxId id, Vec2<T> velocity) {
    auto at = boxSlotOf(id);
    if (!at) return Error{"setBoxVelocity: " + at.error().message};
    if (auto ok = detail::checkBoxVelocity(velocity, "setBoxVelocity"); !ok) return ok;
    Vec2<T>& v = boxVelocities_[at.value()];
    movingBoxes_ = movingBoxes_ - moves(v) + moves(velocity);
    v = velocity;
    boxesSettled_ = false;
    return {};
}

template <class T, class B>
Result<Vec2<T>> BasicWorld<T, B>::boxVelocity(BoxId id) const {
    return boxValue(id, boxVelocities_, "boxVelocity");
}

template <class T, class B>
void BasicWorld<T, B>::takeBoxVelocities() {
    // A box not moved by moveBox stands at its target: the velocity goes on from there. The
    // arrays by pointer: stores to targets cannot then make the compiler read the vectors again.
    const std::size_t n = boxes_.size();
    Vec2<T>* targets = boxTargets_.data();
    Vec2<T>* velocities = boxVelocities_.data();
    const Vec2<T>* sizes = boxSizes_.data();
    const std::uint8_t* targeted = boxTargeted_.data();
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2<T> v = velocities[i];
        if (targeted[i] || v == Vec2<T>{}) continue;
        const Vec2<T> to = targets[i] + v, size = sizes[i];
        const Vec2<T> far = to + size;
        if (detail::boxMoveFits(to, size) && to.x < far.x && to.y < far.y) {
            targets[i] = to;
            continue;
        }
        velocities[i] = Vec2<T>{}; // the edge of the accepted range: the box stops there
        --movingBoxes_;
    }
}

template <class T, class B>
Result<Box<T>> BasicWorld<T, B>::box(BoxId id) const {
    return boxValue(id, boxes_, "box");
}

template <class T, class B>
template <class V>
Result<V> BasicWorld<T, B>::boxValue(BoxId id, const std::vector<V>& values, const char* call) const {
    auto at = boxSlotOf(id);
    if (!at) return Error{std::string(call) + ": " + at.error().message};
    return values[at.value()];
}

template <class T, class B>
std::size_t BasicWorld<T, B>::boxAt(Vec2<T> p) const {
    for (std::size_t i = 0; i < boxes_.size(); ++i)
        if (!(p.x < boxes_[i].lo.x || boxes_[i].hi.x < p.x || p.y < boxes_[i].lo.y || boxes_[i].hi.y < p.y)) return i;
    return static_cast<std::size_t>(-1);
}

template <class T, class B>
void BasicWorld<T, B>::cutRope(std::size_t s, const detail::Trap<T>& trap, std::size_t box, EventCause cause) {
    Slot& slot = slots_[s];
    const RopeId id = ropeIdAt(s);
    const BoxId boxId = box < boxes_.size() ? boxIdAt(box) : BoxId{};
    cut_.push_back(id);
    cuts_.push_back(RopeCut<T>{id, trap.reason, boxId, trap.point});
    RopeEvent<T> ev;
    ev.kind = EventKind::Cut;
    ev.point = trap.point;
    ev.box = boxId;
    ev.reason = trap.reason;
    log_.rope = id;
    log_.cause = cause;
    log_.add(ev);
    slot.rope.reset();
    ids_.release(slot.id);
    --live_;
}

template <class T, class B>
void BasicWorld<T, B>::listen(RopeType& r, std::size_t s, EventCause cause) {
    log_.rope = ropeIdAt(s);
    log_.cause = cause;
    r.log_ = &log_;
}

template <class T, class B>
void BasicWorld<T, B>::resolveEventBoxes() {
    for (std::size_t k = log_.firstPending; k < log_.events.size(); ++k) {
        BoxId& b = log_.events[k].box;
        if (b.world == 0 && (log_.events[k].hit == DriveHit::Box || log_.events[k].kind == EventKind::EndCarried ||
                             log_.events[k].kind == EventKind::EndPushed))
            b = b.index < boxes_.size() ? boxIdAt(b.index) : BoxId{};
    }
    log_.firstPending = log_.events.size();
}

template <class T, class B>
void BasicWorld<T, B>::keepLastEndEvents(std::size_t from) {
    auto& ev = log_.events;
    auto isEnd = [](const RopeEvent<T>& e) {
        return e.kind == EventKind::EndCarried || e.kind == EventKind::EndPushed;
    };
    std::size_t out = from;
    for (std::size_t k = from; k < ev.size(); ++k) {
        bool later = false;
        for (std::size_t j = k + 1; j < ev.size() && isEnd(ev[k]) && !later; ++j)
            later = isEnd(ev[j]) && ev[j].end == ev[k].end && ev[j].box == ev[k].box;
        if (!later) ev[out++] = ev[k];
    }
    ev.resize(out);
}

template <class T, class B>
void BasicWorld<T, B>::beginFrame() {
    // The last frame's events go; those of the calls made since it ended stay, first.
    log_.events.erase(log_.events.begin(), log_.events.begin() + static_cast<std::ptrdiff_t>(frameEvents_));
    log_.firstPending = log_.events.size();
    frameEvents_ = 0;
}

template <class T, class B>
void BasicWorld<T, B>::endFrame() {
    resolveEventBoxes();
    frameEvents_ = log_.events.size();
}

template <class T, class B>
void BasicWorld<T, B>::carryEndsOnBelts(RopeType& rope) {
    for (const RopeEnd end : {RopeEnd::A, RopeEnd::B}) {
        const Particle<T>& p = end == RopeEnd::A ? rope.endA() : rope.endB(); // rope listens (step())
        if (p.kind != EndKind::Hooked) continue; // a driven end goes where the game puts it
        const Vec2<T> to = carryOnBelt(*map_, p.position);
        if (!(to == p.position)) (void)rope.driveEnd(end, to, map(), boxes_); // a finite target: never refused
    }
}

template <class T, class B>
bool BasicWorld<T, B>::takeBoxTargets(Box<T>& swept) {
    // Passes a compiler can vectorize: where each box stood and goes, the union of where they
    // go (the grid's extent), and that of the moved boxes' places before.
    const std::size_t n = boxes_.size();
    boxesFrom_.assign(boxes_.begin(), boxes_.end());
    Box<T>* now = boxes_.data();
    const Box<T>* from = boxesFrom_.data();
    const Vec2<T>* targets = boxTargets_.data();
    const Vec2<T>* sizes = boxSizes_.data();
    for (std::size_t i = 0; i < n; ++i) now[i] = Box<T>{targets[i], targets[i] + sizes[i]};
    Box<T> placed = now[0], left{};
    for (std::size_t i = 1; i < n; ++i) placed = detail::unite(placed, now[i]);
    std::size_t moved = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (now[i] == from[i]) continue;
        left = moved++ != 0 ? detail::unite(left, from[i]) : from[i];
    }
    if (moved == 0) {
        boxes_ = boxesFrom_; // as they stood, to the bit (a target of −0 where +0 stands)
        return false;        // no box moves: moveBoxNow would leave every rope as it is
    }
    // The moved boxes' places after: all of them, most often (every platform moves each frame).
    Box<T> reached = placed;
    if (moved != n) {
        bool first = true;
        for (std::size_t i = 0; i < n; ++i) {
            if (boxes_[i] == boxesFrom_[i]) continue;
            reached = first ? boxes_[i] : detail::unite(reached, boxes_[i]);
            first = false;
        }
    }
    swept = detail::unite(left, reached);
    // The certificates ask the grid which boxes stand near them (quiet_moves.hpp).
    boxGrid_.place(boxes_, placed);
    return true;
}

template <class T, class B>
void BasicWorld<T, B>::moveBoxes() {
    ropesNearBoxes_.clear();
    Box<T> all{};
    boxesMoved_ = takeBoxTargets(all);
    if (!boxesMoved_) return;
    bool gridded = false;
    slots_.forEach([&](std::size_t s, Slot& slot) {
        if (slot.rope && reachedBySweep(*slot.rope, all, gridded))
            ropesNearBoxes_.push_back(static_cast<std::uint32_t>(s));
    });
    for (const std::uint32_t s : ropesNearBoxes_) carryRope(s);
}

template <class T, class B>
bool BasicWorld<T, B>::reachedBySweep(RopeType& rope, const Box<T>& all, bool& gridded) {
    // A rope no swept box reaches is never touched by one, so its bounds hold for the whole box
    // step: BoxMotion::apply would leave it at its first test. The swept boxes' grid is made only
    // for a rope that reaches their union (its own first test).
    if (detail::RopeBounds<T, B>::misses(rope, all)) return false;
    Vec2<T> lo, hi;
    detail::BoxMotion<T, B>::bounds(rope, lo, hi);
    if (hi.x < all.lo.x || all.hi.x < lo.x || hi.y < all.lo.y || all.hi.y < lo.y) return false;
    if (!gridded) gridSweptBoxes();
    gridded = true;
    return !sweptGrid_.clearOf(lo, hi);
}

template <class T, class B>
void BasicWorld<T, B>::boxEventsFirst(std::size_t from) {
    // Stable, in a buffer kept between frames: a frame whose boxes carry ropes allocates nothing.
    auto& ev = log_.events;
    laterEvents_.clear();
    std::size_t out = from;
    for (std::size_t k = from; k < ev.size(); ++k) {
        if (ev[k].cause == EventCause::Box)
            ev[out++] = ev[k];
        else
            laterEvents_.push_back(ev[k]);
    }
    std::copy(laterEvents_.begin(), laterEvents_.end(), ev.begin() + static_cast<std::ptrdiff_t>(out));
}

template <class T, class B>
void BasicWorld<T, B>::gridSweptBoxes() {
    swept_.clear();
    for (std::size_t i = 0; i < boxes_.size(); ++i)
        if (!(boxes_[i] == boxesFrom_[i])) swept_.push_back(detail::unite(boxesFrom_[i], boxes_[i]));
    sweptGrid_.update(swept_);
}

namespace detail {
// Where box i met another box, for a crushed line's report: p moved into the nearest contact
// (both closed extents) of box i with another box; p itself when box i touches none.
template <class T>
Vec2<T> meetingPoint(Vec2<T> p, std::size_t i, const std::vector<Box<T>>& boxes) {
    Vec2<T> best = p;
    double bestGap = -1.0;
    for (std::size_t j = 0; j < boxes.size(); ++j) {
        const Box<T>& a = boxes[i];
        const Box<T>& b = boxes[j];
        const Box<T> both{{maxOf(a.lo.x, b.lo.x), maxOf(a.lo.y, b.lo.y)},
                          {minOf(a.hi.x, b.hi.x), minOf(a.hi.y, b.hi.y)}};
        if (j == i || both.hi.x < both.lo.x || both.hi.y < both.lo.y) continue;
        const Vec2<T> q{minOf(maxOf(p.x, both.lo.x), both.hi.x), minOf(maxOf(p.y, both.lo.y), both.hi.y)};
        const Vec2<double> at = doublesOf(p);
        const double gap = distance2(at.x, at.y, q);
        if (bestGap < 0.0 || gap < bestGap) {
            bestGap = gap;
            best = q;
        }
    }
    return best;
}
} // namespace detail

template <class T, class B>
void BasicWorld<T, B>::carryRope(std::uint32_t s) {
    RopeType& rope = *slots_[s].rope;
    listen(rope, s, EventCause::Box);
    ropeBefore_ = rope;
    const std::size_t events = log_.events.size(); // a split tried again starts from here
    // The cut names the whole motion's trap: the boxes where they end the frame.
    detail::Trap<T> trap, finer;
    std::size_t box = 0, finerBox = 0;
    bool held = carryInParts(rope, 1, trap, box);
    for (int parts = 2; parts <= detail::kMaxBoxParts && !held; parts *= 2) {
        rope = *ropeBefore_;
        log_.events.resize(events);
        held = carryInParts(rope, parts, finer, finerBox);
    }
    unlisten(rope);
    if (held) {
        keepLastEndEvents(events);
        return;
    }
    log_.events.resize(events); // the rope is cut: what the box did to it on the way is undone
    if (trap.reason == CutReason::LineCrushed || trap.reason == CutReason::InSeam)
        trap.point = detail::meetingPoint(trap.point, box, boxes_);
    cutRope(s, trap, box);
}

template <class T, class B>
void BasicWorld<T, B>::partPoints(const std::vector<Box<T>>& start, const std::vector<Box<T>>& end, int k, int parts,
                                  std::vector<Box<T>>& at) const {
    at.resize(start.size());
    for (std::size_t i = 0; i < start.size(); ++i)
        at[i] = k == parts ? end[i]
                : k == 0   ? start[i]
                           : detail::partWay(start[i].lo, end[i].lo, boxSizes_[i], k, parts);
}

template <class T, class B>
bool BasicWorld<T, B>::carryInParts(RopeType& rope, int parts, detail::Trap<T>& trap, std::size_t& box) {
    // Where a part of the finest split still traps the rope, a free end the box pushes may be
    // leaving its face in it (a corner slid past the end): that part alone is split again.
    const bool finest = parts == detail::kMaxBoxParts;
    boxesPart_ = boxesFrom_;
    for (int k = 1; k <= parts; ++k) {
        partPoints(boxesFrom_, boxes_, k, parts, partNext_);
        if (finest) {
            partRope_ = rope;
            partEvents_ = log_.events.size();
        }
        if (carryStep(rope, boxesPart_, partNext_, trap, box)) continue;
        if (!finest || !carryPartFiner(rope, k)) return false;
        boxesPart_ = partNext_;
    }
    return true;
}

template <class T, class B>
bool BasicWorld<T, B>::carryStep(RopeType& rope, std::vector<Box<T>>& now, const std::vector<Box<T>>& next,
                                 detail::Trap<T>& trap, std::size_t& box) {
    for (std::size_t i = 0; i < now.size(); ++i) {
        const Box<T> from = now[i];
        now[i] = next[i];
        if (now[i] == from) continue;
        const Vec2<T> velocity = boxes_[i].lo - boxesFrom_[i].lo;
        if (detail::BoxMotion<T, B>::apply(rope, *map_, now, i, from, velocity, scratch_, scratchBefore_, trap))
            continue;
        box = i;
        return false;
    }
    return true;
}

template <class T, class B>
bool BasicWorld<T, B>::carryPartFiner(RopeType& rope, int k) {
    detail::Trap<T> trap;
    std::size_t box = 0;
    partPoints(boxesFrom_, boxes_, k - 1, detail::kMaxBoxParts, partStart_);
    for (int parts = 2; parts <= detail::kMaxBoxParts; parts *= 2) {
        rope = *partRope_;
        log_.events.resize(partEvents_);
        subPart_ = partStart_;
        bool held = true;
        for (int j = 1; j <= parts && held; ++j) {
            partPoints(partStart_, partNext_, j, parts, subNext_);
            held = carryStep(rope, subPart_, subNext_, trap, box);
        }
        if (held) return true;
    }
    return false;
}

template <class T, class B>
void BasicWorld<T, B>::boxPhase() {
    cut_.clear();
    cuts_.clear();
    boxesMoved_ = false;
    if (!boxes_.empty() && !boxesSettled_) moveBoxes();
}

template <class T, class B>
void BasicWorld<T, B>::stepBoxes() {
    beginFrame();
    boxPhase();
    endFrame();
}

template <class T, class B>
void BasicWorld<T, B>::cutRopesBrokenByBoxes() {
    Vec2<T> lo, hi;
    for (const std::uint32_t i : ropesBesideBoxes_) {
        Slot& s = slots_[i];
        // stillHolds' own first test, through the grid: no box near, nothing to check.
        if (!s.rope) continue;
        detail::BoxMotion<T, B>::bounds(*s.rope, lo, hi);
        if (boxGrid_.clearOf(lo, hi)) continue;
        detail::Trap<T> trap;
        if (!detail::BoxMotion<T, B>::stillHolds(*s.rope, *map_, boxes_, scratch_, trap))
            cutRope(i, trap, boxAt(trap.point));
    }
}

template <class T, class B>
void BasicWorld<T, B>::step() {
    // Settled boxes stand at their targets and in the grid: no box moves.
    if (movingBoxes_ != 0) {
        takeBoxVelocities();
        boxesSettled_ = false;
    }
    const bool settled = boxesSettled_;
    std::fill(boxTargeted_.begin(), boxTargeted_.end(), std::uint8_t{0});
    beginFrame();
    cut_.clear();
    cuts_.clear();
    Box<T> swept{};
    boxesMoved_ = !boxes_.empty() && !settled && takeBoxTargets(swept);
    if (!settled && !boxesMoved_) {
        // A box made or destroyed, or targets where the boxes stand (moved boxes are in the grid
        // already). None will move until moveBox, createBox or destroyBox.
        boxGrid_.update(boxes_);
        boxesSettled_ = true;
    }
    StepContext<T> ctx = context();
    ctx.boxGrid = &boxGrid_;
    const bool belts = map_ && map_->beltCount() != 0;
    // stillHolds' first test, against the boxes' union, while each rope's points are in cache
    // after its step: the ropes it passes are the only ones cutRopesBrokenByBoxes looks at.
    const bool boxed = !boxGrid_.empty();
    const Box<T> extent = boxed ? boxGrid_.extent() : Box<T>{};
    ropesBesideBoxes_.clear();
    // Each rope's box step, then its own (the two phases of step(), rope by rope: no rope's box
    // step reads another rope, and the box step reads the boxes alone). The box steps' events
    // are then put before the ropes' own, as the phases would have listed them.
    const std::size_t frameStart = log_.events.size();
    bool gridded = false, carried = false;
    slots_.forEach([&](std::size_t i, Slot& s) {
        if (!s.rope) return;
        if (boxesMoved_ && reachedBySweep(*s.rope, swept, gridded)) {
            carryRope(static_cast<std::uint32_t>(i));
            carried = true;
            if (!s.rope) return; // cut
        }
        RopeType& rope = *s.rope;
        log_.rope = RopeId{s.id, s.generation, tag_}; // listen(), with the slot at hand
        log_.cause = EventCause::EndMove;
        rope.log_ = &log_;
        if (belts) carryEndsOnBelts(rope);
        rope.step(ctx);
        unlisten(rope);
        if (boxed && !detail::RopeBounds<T, B>::misses(*s.rope, extent))
            ropesBesideBoxes_.push_back(static_cast<std::uint32_t>(i));
    });
    if (carried) boxEventsFirst(frameStart);
    // The grid's tests in a pass of their own (no rope's step reads another rope, nor a cut),
    // which keeps the grid in cache.
    if (!ropesBesideBoxes_.empty()) cutRopesBrokenByBoxes();
    endFrame();
    ++frame_;
}

} // namespace umirope
