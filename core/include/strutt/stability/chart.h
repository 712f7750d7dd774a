#pragma once
// Strutt-type stability charts: spectral radius and Floquet exponent over two axes (fm and/or
// numeric scene paths), with instability boundaries as polylines refined by bisection.
//
// Deterministic: every cell and every boundary crossing is computed independently from shared
// const inputs into preallocated slots, so the output is identical for any executor, thread
// count or cell order. Cancellable through RunControl::stop; a cancelled chart returns the cells
// it finished (computed = true) and Status::Cancelled.

#include <functional>
#include <limits>
#include <optional>
#include <stop_token>
#include <string>
#include <string_view>
#include <vector>

#include "strutt/floquet/floquet.h"
#include "strutt/run/run_control.h"
#include "strutt/scene/scene.h"

namespace strutt {

struct ChartAxis {
    std::string name = "fm";  ///< "fm" or a numeric scene path (scene_paths.h)
    double min = 0.0;
    double max = 1.0;
    int count = 2;
    [[nodiscard]] bool isFm() const { return name == "fm"; }
    [[nodiscard]] double value(int i) const {
        return count <= 1 ? min : min + (max - min) * i / (count - 1);
    }
};

/// Parses "NAME:MIN:MAX:COUNT" (locale-independent). Throws std::invalid_argument whose message
/// names the part that is wrong and the expected form.
[[nodiscard]] ChartAxis parseChartAxis(std::string_view text);

/// How the grid is evaluated (issue #15 item 3; docs/model.md "Adaptive charts").
enum class ChartRefine {
    Off,   ///< every cell evaluated (the dense reference)
    Auto,  ///< a coarse grid refined where the verdict or the theory says it must be
};
[[nodiscard]] std::string_view refineName(ChartRefine refine);  ///< "off", "auto"
[[nodiscard]] std::optional<ChartRefine> parseRefine(std::string_view name);

struct ChartSpec {
    ChartAxis x;
    ChartAxis y;
    double fm = 0.0;  ///< mesh frequency when neither axis is fm (gear pairs)
    FloquetSettings settings;
    bool boundaries = true;
    /// Boundary crossings are located to this fraction of the axis span (the final bracket of
    /// a crossing is at most this wide along its edge), by a superlinear bracketing search
    /// (Illinois on the margin ln r + ln(1 - err/r), secant on its square for conservative
    /// systems, bisection as the safeguard; stability/crossing.h). 1e-14 .. 0.1.
    double boundaryTolerance = 1e-9;
    /// Progressive preview: a first pass on every coarseStride-th line and cell (1: off).
    int coarseStride = 4;
    /// Label each connected unstable region (gear pairs) from its most unstable cell.
    bool identifyTongues = true;
    /// Tongues narrower than a cell must not vanish: on every line along fm, evaluate at the
    /// backbone of each tongue the multiple-scales theory predicts (mean-corrected, s <= 6)
    /// where the grid shows none, and bisect its edges (ChartSpec boundaries; gear pairs with an
    /// fm axis only).
    bool probeNarrowTongues = true;
    /// Off: every cell is evaluated. Auto (gear pairs with an fm axis; other charts are
    /// evaluated in full): a coarse grid (stride <= 16 cells, at least 8 blocks per axis) and
    /// seeds where the multiple-scales theory predicts narrow or near-existing tongues; blocks
    /// split where their evaluated cells or seeds disagree in verdict, where a corner is not ok
    /// or within 100 error estimates of r = 1, or where sigma changes fast; the cells of the
    /// other blocks are inferred (ChartCell::inferred). Equal verdict maps are tested on the
    /// presets and on random scenes; what it can miss: docs/model.md, "Adaptive charts".
    ChartRefine refine = ChartRefine::Off;
    /// Optional processing order of the parallel work units (a permutation); results do not
    /// depend on it. For tests.
    std::vector<int> workOrder;

    /// Memory bound: a grid of more cells is refused up front (each cell holds its result, its
    /// two edges' boundary points and a region id: ~100 bytes, so ~1.7 GB at the limit).
    static constexpr long long kMaxCells = 1LL << 24;

    /// One message per bad field of the spec against the scene (axis paths, ranges, counts, the
    /// scene's validity at the axis corners, settings).
    [[nodiscard]] std::vector<FieldError> validate(const Scene& scene) const;
};

struct ChartCell {
    /// The cell has a result: evaluated, or (adaptive charts) inferred.
    bool computed = false;
    /// Adaptive charts: not evaluated; the verdict is that of the enclosing block, whose
    /// evaluated cells (corners and any on its edges) all have this verdict, and
    /// [sigmaMin, sigmaMax] is their range of Floquet exponents. logSpectralRadius and
    /// floquetExponent then hold the bilinear interpolation of the block's corners for display
    /// only; the CSV never writes them (chart_csv.h).
    bool inferred = false;
    double sigmaMin = std::numeric_limits<double>::quiet_NaN();
    double sigmaMax = std::numeric_limits<double>::quiet_NaN();
    double logSpectralRadius = 0.0;
    double floquetExponent = 0.0;
    double errorEstimate = 0.0;  ///< absolute, on r (relative when r overflows)
    /// FloquetSummary::pairIndicator: the boundary search's smooth interpolant (not in the CSV).
    double pairIndicator = std::numeric_limits<double>::quiet_NaN();
    Verdict verdict = Verdict::Marginal;
    Status status = Status::Ok;
};

struct Polyline {
    std::vector<double> x;
    std::vector<double> y;
    bool closed = false;
};

/// A connected unstable region of the grid with the tongue label at its most unstable cell.
struct ChartRegion {
    std::string label;  ///< "2f3, s=1"; empty for Hill scenes
    std::string type;   ///< "single", "sum", "difference" (empty for Hill scenes)
    int p = 0, q = 0, s = 0;
    double x = 0.0, y = 0.0;  ///< the most unstable cell
    double floquetExponent = 0.0;
    int cells = 0;
    /// The multiple-scales theory (mean-corrected, s <= 6) predicts a tongue with this label
    /// whose interval holds the peak (within one cell along fm).
    bool predicted = false;
    double predictedFmLow = 0.0, predictedFmHigh = 0.0;
};

/// An unstable interval along fm found between grid cells from a predicted tongue.
struct NarrowTongue {
    std::string label;
    double fmLow = 0.0, fmHigh = 0.0;  ///< bisected edges
    double other = 0.0;                ///< the other axis' value of the line
};

struct StabilityChart {
    ChartAxis x;
    ChartAxis y;
    std::vector<ChartCell> cells;  ///< index iy * x.count + ix
    std::vector<Polyline> boundaries;
    std::vector<ChartRegion> regions;  ///< largest first
    std::vector<NarrowTongue> narrowTongues;
    Status status = Status::Ok;
    std::string message;
    ChartRefine refine = ChartRefine::Off;  ///< how the cells were obtained (the CSV's columns)
    int computedCells = 0;                  ///< cells evaluated (grid passes)
    int inferredCells = 0;                  ///< adaptive charts: cells inferred, not evaluated
    double seconds = 0.0;          ///< grid passes
    double boundarySeconds = 0.0;  ///< boundary refinement, reported separately
    long long boundaryEvaluations = 0;  ///< extra evaluations of the grid crossings
    int boundaryPoints = 0;              ///< grid crossings located (edges with a verdict change)
    long long narrowEvaluations = 0;     ///< extra evaluations of the narrow-tongue probe
    /// Lines along fm (an fm axis on a gear pair): the lines prepared (GearPairModel and
    /// PeriodFamily, docs/model.md "Chart lines along fm"), their preparation time summed over
    /// the threads, and the evaluations on lines (grid, refinement, boundary search along fm,
    /// probe) that the line's family answered or left to the per-cell path.
    int familyLines = 0;
    double familySeconds = 0.0;
    long long familyEvaluations = 0;
    long long familyFallbacks = 0;

    [[nodiscard]] const ChartCell& at(int ix, int iy) const {
        return cells[static_cast<std::size_t>(iy * x.count + ix)];
    }
};

/// Run control of a chart: cancel, executor and progress, plus the progressive results.
struct ChartRunControl : RunControl {
    /// Progressive results (after the coarse pass), called on the calling thread.
    std::function<void(const StabilityChart&)> partial;
};

/// The scene with every field the Floquet analysis never reads reset to its default: name,
/// description, load torque and backlash, the tooth surface deviations g_i, the contact-loss
/// switch (stability is that of the linear Eq. 13 with all Gamma_i = 1, where g_i only adds a
/// forcing term). Scenes with equal projections give identical charts for the same spec, so a
/// GUI can skip the rerun after an edit of those fields.
[[nodiscard]] Scene stabilityInputs(const Scene& scene);

/// One chart cell: the Floquet result of the system makeSystem() builds, computed = true; an
/// exception there or in computeFloquet gives Status::Failed with NaN exponents. The chart's
/// grid, its boundary search and the design studies all evaluate cells through this function.
[[nodiscard]] ChartCell evaluateCell(const std::function<PeriodicSystem()>& makeSystem,
                                     const FloquetSettings& settings);

/// Throws std::invalid_argument listing spec.validate(scene) errors.
[[nodiscard]] StabilityChart computeStabilityChart(const Scene& scene, const ChartSpec& spec,
                                                   const ChartRunControl& control = {});

}  // namespace strutt
