#pragma once
/// @file compare_view.hpp
/// The picture of the seed's experiment: one cell per variant of a CompareExperiment, columns
/// by metric and rows Free / Locked, each with its rope, pulleys, ends, labels and live numbers.
/// Drawn by `umirope compare --png` and by the demo window's first scene.

#include "umirope_tools/experiment.hpp"
#include "umirope/vec2.hpp"
#include "umirope_render/canvas.hpp"

namespace umirope::render {

/// Size of the picture drawCompareGrid draws for ex at a whole-number scale (>= 1), px.
Vec2<int> compareGridSize(const CompareExperiment& ex, int scale = 1);

/// Where variant i's scene lands in the grid at scale: scene px → canvas px.
View compareCellView(const CompareExperiment& ex, std::size_t i, int scale = 1);

/// Draws the grid for ex's current frame with its top-left at canvas px (0, 0), every scene
/// px and font pixel a scale × scale block. The canvas should be compareGridSize(ex, scale).
void drawCompareGrid(Canvas& canvas, const CompareExperiment& ex, int scale = 1);

} // namespace umirope::render
