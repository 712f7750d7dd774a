#pragma once
// The adaptive grid pass of a stability chart (ChartRefine::Auto, issue #15 item 3): a coarse
// grid, refined block by block down to the requested resolution where the cells disagree or the
// multiple-scales theory predicts a tongue narrower than a block; the cells of the other blocks
// are inferred. Private to stability/ (computeStabilityChart runs it); the design and what it
// can miss are in docs/model.md, "Adaptive charts". Not installed.

#include <functional>

#include "stability/chart_evaluator.h"
#include "strutt/run/executor.h"
#include "strutt/stability/chart.h"

namespace strutt::detail {

/// Coarse stride of an axis of `count` values: the largest power of two <= 16 that leaves at
/// least 8 blocks along the axis (1: that axis is evaluated densely).
[[nodiscard]] int adaptiveStride(int count);

/// Fills chart.cells (sized x.count * y.count, all uncomputed): evaluated cells as the dense
/// grid gives them (bit-identical: the same ChartEvaluator calls), inferred cells with
/// ChartCell::inferred. Sets chart.computedCells (evaluated) and chart.inferredCells.
/// coarseDone() is called once after the coarse grid (for ChartRunControl::partial). On
/// cancellation returns with the evaluated cells only (no cell inferred).
/// Precondition: eval.fmLines() (the predicted tongues live on lines along fm).
void computeAdaptiveCells(StabilityChart& chart, const ChartEvaluator& eval, Executor& exec,
                          const RunControl& control, const std::function<void()>& coarseDone);

}  // namespace strutt::detail
