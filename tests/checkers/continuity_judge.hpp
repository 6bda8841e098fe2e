#pragma once
/// @file continuity_judge.hpp
/// The continuity judge (issue 32): a test tool that knows a line's way round every solid (its
/// homotopy class) and checks, motion by motion, that the motion of the solids and of the ends
/// carries the class before to the class after. A wrap or an unwrap is a homotopy, so it leaves
/// the class as it is; a line that jumps through a solid between two observations changes it.
///
/// Sections: the class (punctures, words) · Judge (the exact core) · LineJudge (a world's rope).
///
/// It shares no code with the product: it reads the rope's points, the world's boxes and the
/// map's tile shapes through the public API and computes in GMP rationals, zero tolerance.
///
/// The class. Every solid holds a puncture, a point in its open interior: one per 4-connected
/// component of solid tiles (a slope too), in its first tile in row-major order; one per box,
/// moving with it. A polyline from A to B in the plane minus the punctures has, as its class
/// rel its ends, the freely reduced word of its signed crossings with the rays cast straight up
/// (−y) from every puncture: letter +k (−k) when it crosses puncture k's ray going right (left).
/// The plane minus the rays is simply connected, so the word is a complete invariant of the
/// class rel ends in the plane minus the punctures. Free space lies in that plane, so a motion
/// through free space keeps it (no false flag, whatever the punctures); a line that passes
/// through a solid sweeps over its puncture or its ray and changes it (merged components are
/// coarser: a line slipping between two tiles of one component is not seen, nor a line passing
/// through a corner of a solid without sweeping its puncture).
/// The punctures' x are off every dyadic rational (offsets over 1009 and 1013), so no vertex of a
/// float or Q16.16 line lies on a ray; a degenerate case left is reported, never guessed.
///
/// The motion. Between two observations every box and every end moves in a straight line at
/// constant speed, all at once (the box's step is one motion; a driven end goes straight). The
/// word changes only at events, found exactly in time order: a puncture crossing another's ray
/// (Q goes right over P's ray: Q ↦ P Q P⁻¹; left: Q ↦ P⁻¹ Q P) and a ray sweeping over an end
/// (B goes right over P's ray: append P; A: prepend P⁻¹; left: the inverses). A box destroyed
/// forgets its letters; a box created starts where it is (createBox refuses one over a rope).
/// What it cannot see: a free end's path inside a frame is taken straight (an end that slides
/// round a tile's corner between two observations could be misjudged: the scenes lock their
/// ends); the order in which the product moves boxes and then ropes is not the reference, the
/// simultaneous straight motion is.

#include <gmpxx.h>

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "umirope/box.hpp"
#include "umirope/fixed.hpp"
#include "umirope/tilemap.hpp"
#include "umirope/vec2.hpp"
#include "umirope/world.hpp"

namespace umirope::continuity {

// ---------------------------------------------------------------------------------------------
// The class

/// A point with rational coordinates, px (y down).
struct QPoint {
    mpq_class x;
    mpq_class y;
};

/// A solid's puncture at one instant: id names the solid for good (tiles 0..n−1, then boxes).
struct Puncture {
    int id = 0;
    QPoint at;
};

/// A class: letters ±(id + 1), freely reduced.
using Word = std::vector<int>;

/// What the judge sees of one rope and the boxes at one instant.
struct Observation {
    bool alive = false;          ///< false once the rope is cut or destroyed
    std::vector<QPoint> line;    ///< A, bends..., B, px
    std::vector<Puncture> boxes; ///< the tracked live boxes' punctures
};

/// The word as text: "P3 P5^-1 ..." (ids), "(empty)" for the trivial class.
std::string wordText(const Word& w);

QPoint exact(Vec2<float> v);
QPoint exact(Vec2<Fixed> v);

// ---------------------------------------------------------------------------------------------
// Judge

/// The exact core: the tiles' punctures and the two verdicts.
class Judge {
public:
    /// Punctures for the map's solid components; first box id is tiles().size().
    explicit Judge(const TileMap& map);
    /// The punctures of the tiles (static).
    [[nodiscard]] const std::vector<Puncture>& tiles() const { return tiles_; }
    /// The puncture of tracked box number key (0, 1, ...) with extent (lo, hi): inside it, at
    /// fractions of its size off every dyadic rational and distinct for each key.
    [[nodiscard]] Puncture boxPuncture(int key, const QPoint& lo, const QPoint& hi) const;
    /// The word of the polyline among the punctures; problem names a segment through a puncture
    /// or a degenerate crossing (then the word is meaningless).
    [[nodiscard]] Word word(const std::vector<QPoint>& line, const std::vector<Puncture>& punctures,
                            std::string& problem) const;
    /// "" when the motion from before to after carries the class (or after is not alive);
    /// else what changed, with both words and lines.
    [[nodiscard]] std::string compare(const Observation& before, const Observation& after) const;
    /// The class before carried by the motion (see the file comment); problem as for word().
    [[nodiscard]] Word carry(const Observation& before, const Observation& after, std::string& problem) const;

private:
    std::vector<Puncture> tiles_;
};

// ---------------------------------------------------------------------------------------------
// LineJudge

/// One rope of a world, judged at every check() against the last observation.
template <class T, class B>
class LineJudge {
public:
    /// Observes the world now; boxes are the ids whose boxes the judge tracks (the others are
    /// not seen: track every box near the line).
    LineJudge(const BasicWorld<T, B>& world, RopeId rope, std::vector<BoxId> boxes = {})
        : world_(&world), rope_(rope), boxes_(std::move(boxes)), judge_(*world.map()), last_(observe()) {}
    /// Tracks one more box from now on (a box just created).
    void track(BoxId box) {
        boxes_.push_back(box);
        last_ = observe();
    }
    /// Compares the world now with the last observation and keeps the new one: "" when the class
    /// is carried (or the rope is gone), else what broke.
    [[nodiscard]] std::string check() {
        Observation now = observe();
        std::string out = judge_.compare(last_, now);
        last_ = std::move(now);
        return out;
    }
    /// The class now.
    [[nodiscard]] Word word() const {
        std::string problem;
        std::vector<Puncture> all = judge_.tiles();
        all.insert(all.end(), last_.boxes.begin(), last_.boxes.end());
        return judge_.word(last_.line, all, problem);
    }
    [[nodiscard]] const Judge& judge() const { return judge_; }

private:
    Observation observe() const {
        Observation o;
        const auto* r = world_->findRope(rope_);
        o.alive = r != nullptr;
        if (r) {
            std::vector<Vec2<T>> pts;
            r->points(pts);
            for (const auto& p : pts) o.line.push_back(exact(p));
        }
        for (std::size_t k = 0; k < boxes_.size(); ++k) {
            const auto b = world_->box(boxes_[k]);
            if (!b) continue; // destroyed: its letters are forgotten
            o.boxes.push_back(judge_.boxPuncture(static_cast<int>(k), exact(b.value().lo), exact(b.value().hi)));
        }
        return o;
    }
    const BasicWorld<T, B>* world_;
    RopeId rope_;
    std::vector<BoxId> boxes_;
    Judge judge_;
    Observation last_;
};

} // namespace umirope::continuity
