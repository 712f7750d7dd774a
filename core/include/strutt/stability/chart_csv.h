#pragma once
// CSV text of a stability chart, shared by `strutt-cli chart` and the GUI's export so that both
// write the same bytes for the same chart. '.' decimal point, shortest round-trip numbers,
// independent of the locale.

#include <string>

#include "strutt/stability/chart.h"

namespace strutt {

/// "x,y,spectral_radius,floquet_exponent,stable", one row per cell, y outer and x inner;
/// an uncomputed cell is "x,y,nan,nan,"; stable is 0 for an unstable verdict, else 1.
/// Adaptive charts (chart.refine == ChartRefine::Auto) append "computed,sigma_min,sigma_max":
/// an evaluated cell is its dense row + ",1,sigma,sigma"; an inferred cell
/// "x,y,nan,nan,stable,0,sigma_min,sigma_max" (the verdict and the sigma range of the
/// evaluated cells of its block); an uncomputed cell "x,y,nan,nan,,0,nan,nan".
[[nodiscard]] std::string chartGridCsv(const StabilityChart& chart);
/// "curve,x,y": the boundary polylines, curve = index in chart.boundaries.
[[nodiscard]] std::string chartBoundaryCsv(const StabilityChart& chart);
/// Shortest round-trip text of a double ("nan", "inf", "-inf" for non-finite values).
[[nodiscard]] std::string chartCsvNumber(double v);

}  // namespace strutt
