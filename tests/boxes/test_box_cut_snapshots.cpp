// Worlds the fair box stress (docs/cli.md, `umirope stress --fair`) saved just before a frame in
// which the box step cut a rope, in tests/data/box_cuts/ (named by seed, box speed, cave and
// frame). Every box there moves in a free lane, 1 px from every tile and every other lane, so no
// line can be trapped: the frame must cut nothing, and every rope must pass the exact checker.
// Each file is one scene the box step once got wrong (docs/wrapping.md, "Moving boxes"):
//   seed5_10pxf_cave3_frame6: a free end at a box's corner, met on both axes at once, pushed by
//     the face its line does not leave;
//   seed14_1pxf, seed31_1pxf, seed40_100pxf, seed55_100pxf: a free end the box's face pushes
//     and then slides off over the face's corner (the corner was judged against the chord of the
//     push, as if the end moved from the start, and caught the line it only touched);
//   seed22_100pxf, seed23_100pxf, seed88_100pxf_cave3: a free end a box's face pushes while
//     the face's corner slides past it within the finest split of the motion (the end went on
//     to the face's line beyond the corner; the part that traps the line is split again);
//   seed88_100pxf_cave7: a box rising under a hook on its top pushes the free end above onto the
//     hook's very point (two ends at one point were taken for a crushed line);
//   the others: a line lying along a tile's face, met by a box's face on the same line (the
//     sweep unwrapped the tile before the box's corner caught the line).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "checkers/exact_check.hpp"
#include "umirope/snapshot.hpp"
#include "umirope/world.hpp"

using namespace umirope;

namespace {

std::vector<std::filesystem::path> cutScenes() {
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(std::string(UMIROPE_SOURCE_DIR) + "/tests/data/box_cuts"))
        if (e.path().extension() == ".bin") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    return files;
}

} // namespace

TEST(BoxCutScenes, AFrameOfFreeLanesCutsNothingAndKeepsEveryRopeExact) {
    const auto files = cutScenes();
    ASSERT_EQ(files.size(), 16u);
    for (const auto& file : files) {
        auto loaded = loadSnapshotFile<float>(file.string());
        ASSERT_TRUE(loaded) << file << ": " << loaded.error().message;
        World w = std::move(loaded).value();
        const std::size_t ropes = w.ropeCount();
        w.step();
        for (const RopeCut<float>& c : w.cuts())
            ADD_FAILURE() << file.filename() << ": rope " << c.rope.index << " cut (" << describe(c.reason) << " at ("
                          << c.point.x << ", " << c.point.y << "))";
        EXPECT_EQ(w.ropeCount(), ropes) << file.filename();
        for (const RopeId id : w.ropeIds()) {
            const auto v = exact::checkRope(*w.map(), w.boxes(), w.rope(id));
            EXPECT_TRUE(v.empty()) << file.filename() << ", rope " << id.index << ": " << exact::describe(v);
        }
    }
}
