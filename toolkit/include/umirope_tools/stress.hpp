#pragma once
/// @file stress.hpp
/// The stress run behind `umirope stress`: random caves and dynamic ropes (swinging, reeling,
/// both ends free, ends driven faster than a tile per frame), every rope checked every frame by
/// the independent checker (check.hpp). With boxes, each cave also holds kinematic boxes moved
/// every frame along random paths (World::moveBox), and every rope is checked against the tiles
/// and the boxes; ropes the trap rule cuts (World::cutRopes) are counted apart, not as broken.
/// With fair boxes (StressDef::fairBoxes), each box goes back and forth or round a triangle in a
/// lane of free space that keeps 1 px from every tile and every other lane, so no cut is a real
/// trap; each cave is run twice from the same start, as asked and as a reference with every box
/// move split into kReferenceSubSteps (World::stepBoxes), and a cut the reference does not make
/// by the same frame is counted as spurious.

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "umirope/box.hpp"
#include "umirope/fixed.hpp"
#include "umirope/result.hpp"
#include "umirope/rope.hpp"

namespace umirope {

/// What to run.
struct StressDef {
    std::uint64_t seed = 1;  ///< picks the caves and the ropes
    int ropes = 64;          ///< ropes in all, > 0
    int frames = 600;        ///< frames of 1/60 s each rope is stepped, >= 0
    float speedMax = 40.0f;  ///< px/frame, fastest drive of a driven end and fastest throw, > 0
    int ropesPerMap = 8;     ///< ropes sharing one random cave
    int mapWidth = 64;       ///< tiles
    int mapHeight = 48;      ///< tiles
    double slopes = 0.0;     ///< chance a surface tile of a cave becomes a 45° slope (CaveDef::slopes), [0, 1]
    int boxes = 0;           ///< moving boxes per cave, [0, 64]; 0: the run as before boxes existed
    float boxSpeed = 100.0f; ///< px/frame, fastest a box moves, (0, 100000]; each leg of a box's path
                             ///< gets a speed up to it (fairBoxes: every box goes at it)
    bool fixedPoint = false; ///< with boxes: the world in Q16.16 (BasicWorld<Fixed>) instead of float
    int tileEdits = 0;       ///< tile edits tried a frame per cave (World::setTile), [0, 64], each with
                             ///< chance 1/8, next to a point of a live rope: a solid cell made empty, an
                             ///< empty one (one time in 16) a random shape; goes the moving-box
                             ///< way (a World), with its own random stream
    /// The boxes (boxes > 0 needed) go only through free space, in lanes 1 px clear of every tile
    /// and every other lane, each at exactly boxSpeed px/frame, and every cave is also run as the
    /// reference (kReferenceSubSteps); the ropes are those of the boxed run, the boxes differ.
    bool fairBoxes = false;
    /// A second judge of the boxed run (tests hang the exact checker here), called on every live
    /// rope after every frame with the map and the boxes; returns the problems it finds in words
    /// (empty: none), each counted in StressReport::judged. Unset: none.
    std::function<std::vector<std::string>(const TileMap&, std::span<const Box<float>>, const Rope&)> judgeFloat;
    std::function<std::vector<std::string>(const TileMap&, std::span<const Box<Fixed>>, const BasicRope<Fixed>&)>
        judgeFixed; ///< the same for a Q16.16 run
};

/// What happened.
struct StressReport {
    std::uint64_t ropeFrames = 0;               ///< rope-frames checked
    std::uint64_t wraps = 0;                    ///< bends pushed
    std::uint64_t unwraps = 0;                  ///< bends popped
    std::uint64_t endBlocks = 0;                ///< ends stopped by a tile face
    std::uint64_t maxBends = 0;                 ///< most bends any rope had at once
    std::uint64_t violations[4] = {0, 0, 0, 0}; ///< [1..3]: per invariant; [0]: non-finite state
    std::uint64_t endsInSolid = 0;              ///< frames in which an end was inside a solid tile
    std::vector<std::string> firstProblems;     ///< up to 10, for people
    int maps = 0;                               ///< caves made
    std::uint64_t boxes = 0;                    ///< boxes placed (a cave may have no room for one)
    std::uint64_t cut = 0;                      ///< ropes the trap rule cut (World::cutRopes): not broken
    std::uint64_t tileEdits = 0;                ///< tiles changed (StressDef::tileEdits)
    std::uint64_t tileCuts = 0;                 ///< of the cuts, ropes a placed tile lay across
    std::uint64_t judged = 0;                   ///< problems StressDef's judge found
    /// Fair boxes: rope-frames the reference checked (its broken checks are in the counts above,
    /// its problems marked "reference: "), ropes it cut, and the run's cuts it did not make on the
    /// same frame or earlier (spurious), with up to 10 of those in words.
    std::uint64_t referenceRopeFrames = 0;
    std::uint64_t referenceCut = 0;         ///< ropes the reference cut
    std::uint64_t spurious = 0;             ///< the run's cuts the reference does not make by that frame
    std::vector<std::string> firstSpurious; ///< up to 10, for people
    /// Total broken checks.
    std::uint64_t broken() const {
        return violations[0] + violations[1] + violations[2] + violations[3] + endsInSolid + judged;
    }
};

/// Equal parts the fair stress's reference splits every box move into (StressDef::fairBoxes).
inline constexpr int kReferenceSubSteps = 64;

/// Whether the settings are in range: runStress's own first check, for a caller that prints
/// something before the run (the command's header).
Status checkStressDef(const StressDef& def);

/// Runs the stress test. Refuses out-of-range settings.
Result<StressReport> runStress(const StressDef& def);

} // namespace umirope
