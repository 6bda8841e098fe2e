#pragma once
/// @file experiment.hpp
/// The seed's experiment: the same rope simulated with different metrics and end locks, side by
/// side, fed exactly the same data. Used by `umirope compare`, the demo window's first scene and
/// the tests.
///
/// Sections: CompareScene · CompareDef · VariantStats · CompareExperiment.
///
/// Every variant is a rope in one shared World without a map, so the given bends are fixed
/// pulleys (the seed's hard-coded points). The variants differ only in their metric and in
/// whether end A is locked. Ropes do not interact, so they share the same coordinates.

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "umirope/metric.hpp"
#include "umirope/result.hpp"
#include "umirope/rope.hpp"
#include "umirope/vec2.hpp"
#include "umirope/world.hpp"

namespace umirope {

/// The data every variant starts from. The default is a rope over three pulleys in a V whose
/// inner segments are diagonal (so the metrics disagree), ends starting displaced and moving.
struct CompareScene {
    Vec2<float> size{340.0f, 270.0f};   ///< px, the box the scene is drawn in (origin top-left)
    Vec2<float> endA{50.0f, 180.0f};    ///< px, start of end A
    Vec2<float> endB{310.0f, 220.0f};   ///< px, start of end B
    Vec2<float> velocityA{1.5f, -1.0f}; ///< px/frame, initial velocity of end A
    Vec2<float> velocityB{-2.0f, 0.5f}; ///< px/frame, initial velocity of end B
    std::vector<Vec2<float>> bends{{90.0f, 110.0f}, {170.0f, 170.0f}, {250.0f, 110.0f}}; ///< px, pulleys A to B
    float friction = 0.98f;                     ///< velocity kept per frame, in [0, 1] (the seed's hack)
    Vec2<float> gravity{0.0f, kUmiharaGravity}; ///< px/frame², y down (Umihara Kawase's)
    float restThreshold = 1.0e-4f;              ///< px²/frame²: the rope is at rest while the kinetic
                                                ///< energy of its free ends (Σ|velocity|²) stays below

    /// The set length every variant gets, px: the Euclidean length of the starting polyline
    /// A → bends → B, so the Magnitude rope starts exactly at its set length.
    float length() const;
};

/// Which end of a variant is locked.
enum class CompareEnds : std::uint8_t {
    Free,   ///< both ends move
    Locked, ///< end A never moves
};

/// Lower-case name, as used by the CLI and JSON ("free", "locked").
constexpr std::string_view compareEndsName(CompareEnds e) { return e == CompareEnds::Free ? "free" : "locked"; }

/// What to compare.
struct CompareDef {
    CompareScene scene{};    ///< the shared starting data
    float stiffness = 1.0f;  ///< in [0, 1]: 1 the seed's rigid, 0.2 its bouncy
    bool allMetrics = false; ///< false: Magnitude and Manhattan; true: also Octagonal
};

/// One variant's numbers, updated every frame by CompareExperiment::step().
struct VariantStats {
    Metric metric = Metric::Magnitude;      ///< how this rope measures lengths
    CompareEnds ends = CompareEnds::Free;   ///< whether end A is locked
    float setLength = 0.0f;                 ///< px, the length the solver aims at (its own metric)
    float trueLength = 0.0f;                ///< px, Euclidean length now (at rest: the rest length)
    float maxStretch = 0.0f;                ///< trueLength/setLength − 1 of largest magnitude seen
                                            ///< after any frame's solve, sign kept (negative: shorter)
    float kineticEnergy = 0.0f;             ///< px²/frame², Σ|velocity|² of the free ends now
    std::optional<std::uint64_t> restFrame; ///< first frame since which kineticEnergy stayed below
                                            ///< the scene's threshold; empty while it is not
    Vec2<float> endA{};                     ///< px, end A now
    Vec2<float> endB{};                     ///< px, end B now
};

/// The experiment: a World with one rope per variant, stepped together at 60 Hz. Variants are
/// ordered row by row: Free with each metric (Magnitude, Manhattan[, Octagonal]), then Locked.
class CompareExperiment {
public:
    /// Builds the variants. Refuses a stiffness outside [0, 1] or a scene the rope refuses (no
    /// bends, non-finite values, friction outside [0, 1], a threshold that is not above 0).
    static Result<CompareExperiment> create(const CompareDef& def);

    /// Advances every variant by one frame and updates its stats.
    void step();
    /// Advances by n frames (n <= 0: nothing).
    void step(int frames) {
        for (int i = 0; i < frames; ++i) step();
    }

    /// The metrics along a row, left to right.
    const std::vector<Metric>& metrics() const { return metrics_; }
    /// Number of variants: metrics × 2 rows.
    std::size_t variantCount() const { return stats_.size(); }
    /// Stats of variant i (row-major: row × metrics().size() + column).
    const VariantStats& stats(std::size_t i) const { return stats_[i]; }
    const std::vector<VariantStats>& stats() const { return stats_; }
    /// The rope of variant i.
    const Rope& rope(std::size_t i) const { return world_.rope(ids_[i]); }
    /// Frames stepped so far.
    std::uint64_t frame() const { return world_.frame(); }
    /// Where end e of variant i was after each of the last kTrailFrames frames (oldest first,
    /// starting with the starting position), px; out is cleared first.
    void trail(std::size_t i, RopeEnd e, std::vector<Vec2<float>>& out) const;
    /// Number of positions kept per end for trail().
    static constexpr std::size_t kTrailFrames = 1200;
    const CompareDef& def() const { return def_; }
    const World& world() const { return world_; }

private:
    CompareExperiment(CompareDef def, World world) : def_(std::move(def)), world_(std::move(world)) {}
    void measure();

    CompareDef def_;
    World world_;
    std::vector<RopeId> ids_; ///< variant i's rope
    std::vector<Metric> metrics_;
    std::vector<VariantStats> stats_;
    // Per variant and end (index 2·i + end): a ring of the last kTrailFrames positions.
    std::vector<std::vector<Vec2<float>>> trails_;
    std::size_t trailHead_ = 0;  // next slot to write
    std::size_t trailCount_ = 0; // slots filled
};

/// Runs a fresh experiment for frames frames (the `umirope compare` run). frames < 0 is refused.
Result<CompareExperiment> runCompare(const CompareDef& def, int frames);

} // namespace umirope
