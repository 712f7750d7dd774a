// Adaptive stability charts (ChartRefine::Auto, issue #15 item 3) against the dense reference
// (ChartRefine::Off): the same verdict in every cell on the presets and on 50 seeded random
// scenes, evaluated cells bit-identical to the dense ones, identical boundaries, and an
// evaluated-cell count that grows with the boundary length (exponent ~1), not with the area.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <stop_token>
#include <string>

#include "stability/adaptive_chart.h"
#include "strutt/model/model.h"
#include "strutt/scene/scene_io.h"
#include "strutt/stability/chart.h"
#include "strutt/stability/chart_csv.h"

namespace strutt {
namespace {

/// The GUI's default axes (ui chart_defaults): fm up to 2.3 x the highest rotational natural
/// frequency (the principal tongue 2 f_max inside), epsilon 0 .. 0.3; Hill scenes a x q.
ChartSpec defaultSpec(const Scene& scene, int nx, int ny) {
    ChartSpec spec;
    if (scene.model == ModelKind::Hill) {
        spec.x = {"hill.a", -1.0, 10.0, nx};
        spec.y = {"hill.q", 0.0, 5.0, ny};
    } else {
        const ModalData modes = modalAnalysis(scene);
        double highest = 0.0;
        for (std::size_t i = 0; i < modes.frequency.size(); ++i)
            if (modes.rotational[i]) highest = std::max(highest, modes.frequency[i]);
        spec.x = {"fm", 2.3 * highest / 13.0, 2.3 * highest, nx};
        spec.y = {"mesh.epsilon", 0.0, 0.3, ny};
    }
    spec.settings.tol = 1e-8;
    return spec;
}

struct Comparison {
    int cells = 0, evaluated = 0, inferred = 0, mismatches = 0;
};

/// Verdict by verdict; evaluated cells bit-identical; the first five CSV columns of every
/// evaluated row are the dense row.
Comparison compare(const StabilityChart& dense, const StabilityChart& adaptive,
                   const std::string& what) {
    Comparison out;
    EXPECT_EQ(adaptive.status, dense.status) << what;
    EXPECT_EQ(adaptive.cells.size(), dense.cells.size()) << what;
    if (adaptive.cells.size() != dense.cells.size()) return out;
    for (std::size_t k = 0; k < dense.cells.size(); ++k) {
        const ChartCell &d = dense.cells[k], &a = adaptive.cells[k];
        ++out.cells;
        EXPECT_TRUE(a.computed) << what << " cell " << k;
        if (a.verdict != d.verdict) {
            ++out.mismatches;
            if (out.mismatches <= 5)
                ADD_FAILURE() << what << ": cell (" << k % dense.x.count << ", "
                              << k / dense.x.count << ") at ("
                              << dense.x.value(static_cast<int>(k) % dense.x.count) << ", "
                              << dense.y.value(static_cast<int>(k) / dense.x.count) << "): dense "
                              << static_cast<int>(d.verdict) << " sigma " << d.floquetExponent
                              << ", adaptive " << static_cast<int>(a.verdict)
                              << (a.inferred ? " inferred" : " evaluated");
        }
        if (a.inferred) {
            ++out.inferred;
            EXPECT_LE(a.sigmaMin, a.sigmaMax);
        } else {
            ++out.evaluated;
            EXPECT_EQ(a.logSpectralRadius, d.logSpectralRadius) << what << " cell " << k;
            EXPECT_EQ(a.floquetExponent, d.floquetExponent) << what << " cell " << k;
        }
    }
    EXPECT_EQ(adaptive.computedCells, out.evaluated) << what;
    EXPECT_EQ(adaptive.inferredCells, out.inferred) << what;
    return out;
}

StabilityChart chart(const Scene& scene, ChartSpec spec, ChartRefine refine, Executor& exec) {
    spec.refine = refine;
    ChartRunControl control;
    control.executor = &exec;
    return computeStabilityChart(scene, spec, control);
}

TEST(AdaptiveChart, StrideLeavesEightBlocksPerAxisUpTo16) {
    EXPECT_EQ(detail::adaptiveStride(2), 1);
    EXPECT_EQ(detail::adaptiveStride(16), 1);
    EXPECT_EQ(detail::adaptiveStride(17), 2);
    EXPECT_EQ(detail::adaptiveStride(65), 8);
    EXPECT_EQ(detail::adaptiveStride(129), 16);
    EXPECT_EQ(detail::adaptiveStride(1600), 16);
}

// Every preset at the GUI's default axes, 49 x 25 cells for Sec. 5 (coarse stride 4 x 2), 33 x 17
// for the other gear pairs (4 x 2), 17 x 9 for the Hill scenes: the verdict map equals the dense
// one in every cell, and the boundaries (bisected on the refined cells, and the narrow-tongue
// probe's) are the dense chart's, point for point.
TEST(AdaptiveChart, PresetsGiveTheDenseVerdictMapAndBoundaries) {
    ThreadPoolExecutor two(2);
    for (const std::string& name : presetNames()) {
        const Scene scene = presetScene(name);
        const bool gear = scene.model == ModelKind::GearPair;
        ChartSpec spec = name == "liu-parker-sec5" ? defaultSpec(scene, 49, 25)
                         : gear                    ? defaultSpec(scene, 33, 17)
                                                   : defaultSpec(scene, 17, 9);
        spec.identifyTongues = false;
        spec.boundaryTolerance = 1e-3;  // identity holds at any tolerance; fewer evaluations
        ASSERT_TRUE(spec.validate(scene).empty())
            << name << ": " << formatErrors(spec.validate(scene));
        const StabilityChart dense = chart(scene, spec, ChartRefine::Off, two);
        const StabilityChart adaptive = chart(scene, spec, ChartRefine::Auto, two);
        const Comparison c = compare(dense, adaptive, name);
        EXPECT_EQ(c.mismatches, 0) << name;
        ASSERT_EQ(adaptive.boundaries.size(), dense.boundaries.size()) << name;
        for (std::size_t k = 0; k < dense.boundaries.size(); ++k) {
            EXPECT_EQ(adaptive.boundaries[k].x, dense.boundaries[k].x) << name;
            EXPECT_EQ(adaptive.boundaries[k].y, dense.boundaries[k].y) << name;
        }
        if (gear) {
            EXPECT_GT(c.inferred, 0) << name;  // adaptive where the theory seeds the narrow tongues
        } else {
            EXPECT_EQ(c.inferred, 0) << name;  // Hill scenes: no prediction, every cell evaluated
        }
        std::printf(
            "%-18s %5d cells: %5d evaluated (%.0f %%), %d boundary points; dense %.3f + %.3f s, "
            "adaptive %.3f + %.3f s\n",
            name.c_str(), c.cells, c.evaluated, 100.0 * c.evaluated / c.cells, dense.boundaryPoints,
            dense.seconds, dense.boundarySeconds, adaptive.seconds, adaptive.boundarySeconds);
    }
}

/// A random variation of the Sec. 5 pair: friction, bending, damping (0 in one of five: the
/// conservative case, whose stable side is marginal), contact ratio, load share, phase; fm over
/// a random part of the default range, epsilon or mu on y.
Scene randomScene(std::mt19937& random, ChartSpec& spec, int nx, int ny) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    Scene s = presetScene("liu-parker-sec5");
    s.friction.mu = 0.2 * u(random);
    s.friction.beta = s.friction.mu * u(random);
    s.damping.zeta = u(random) < 0.2 ? 0.0 : std::pow(10.0, -3.0 + 1.5 * u(random));
    s.mesh.contactRatio = 1.1 + 0.8 * u(random);
    s.mesh.alpha = 0.3 + 0.5 * u(random);
    s.mesh.gamma = 0.1 + 0.4 * u(random);
    s.mesh.epsilon = 0.3 * u(random);
    spec = defaultSpec(s, nx, ny);
    const double lo = spec.x.min + u(random) * 0.5 * (spec.x.max - spec.x.min);
    spec.x.min = lo;
    if (u(random) < 0.3) spec.y = {"friction.mu", 0.0, 0.25, ny};
    spec.identifyTongues = false;
    spec.boundaries = false;  // the verdict map only (boundaries: the presets' test)
    return s;
}

// 50 seeded random scenes at 33 x 17 cells (coarse stride 4 x 2): the verdict map equals the
// dense one in every cell.
TEST(AdaptiveChart, FiftyRandomScenesGiveTheDenseVerdictMap) {
    std::mt19937 random(20261217);
    ThreadPoolExecutor two(2);
    long long cells = 0, evaluated = 0;
    for (int k = 0; k < 50; ++k) {
        ChartSpec spec;
        const Scene scene = randomScene(random, spec, 33, 17);
        ASSERT_TRUE(spec.validate(scene).empty())
            << k << ": " << formatErrors(spec.validate(scene));
        const StabilityChart dense = chart(scene, spec, ChartRefine::Off, two);
        const StabilityChart adaptive = chart(scene, spec, ChartRefine::Auto, two);
        const Comparison c = compare(dense, adaptive, "random scene " + std::to_string(k));
        EXPECT_EQ(c.mismatches, 0)
            << "scene " << k << ": mu " << scene.friction.mu << " zeta " << scene.damping.zeta
            << " c " << scene.mesh.contactRatio << " y " << spec.y.name;
        if (c.mismatches > 0 && std::getenv("STRUTT_DUMP_SCENE"))
            std::printf("%s\nx %s:%.17g:%.17g:%d y %s:%.17g:%.17g:%d\n",
                        sceneToJsonText(scene).c_str(), spec.x.name.c_str(), spec.x.min, spec.x.max,
                        spec.x.count, spec.y.name.c_str(), spec.y.min, spec.y.max, spec.y.count);
        cells += c.cells;
        evaluated += c.evaluated;
    }
    std::printf("50 random scenes: %lld of %lld cells evaluated (%.0f %%)\n", evaluated, cells,
                100.0 * static_cast<double>(evaluated) / static_cast<double>(cells));
}

// fm on y (lines along fm are the columns) and damping on x: the same verdict map as dense.
TEST(AdaptiveChart, FmOnTheYAxisGivesTheDenseVerdictMap) {
    const Scene scene = presetScene("liu-parker-sec5");
    ChartSpec spec;
    spec.x = parseChartAxis("damping.zeta:0:0.02:17");
    spec.y = parseChartAxis("fm:1:13:65");
    spec.settings.tol = 1e-8;
    spec.boundaries = false;
    spec.identifyTongues = false;
    ThreadPoolExecutor two(2);
    const Comparison c = compare(chart(scene, spec, ChartRefine::Off, two),
                                 chart(scene, spec, ChartRefine::Auto, two), "fm on y");
    EXPECT_EQ(c.mismatches, 0);
    EXPECT_GT(c.inferred, 0);
    std::printf("fm on y: %d of %d cells evaluated\n", c.evaluated, c.cells);
}

/// Edges of the grid between cells of different verdict: the boundary length in cells.
int verdictChanges(const StabilityChart& c) {
    int n = 0;
    for (int iy = 0; iy < c.y.count; ++iy)
        for (int ix = 0; ix < c.x.count; ++ix) {
            if (ix + 1 < c.x.count) n += c.at(ix, iy).verdict != c.at(ix + 1, iy).verdict;
            if (iy + 1 < c.y.count) n += c.at(ix, iy).verdict != c.at(ix, iy + 1).verdict;
        }
    return n;
}

double slope(const std::vector<double>& x, const std::vector<double>& y) {
    double mx = 0, my = 0;
    for (std::size_t i = 0; i < x.size(); ++i) mx += x[i] / x.size(), my += y[i] / y.size();
    double sxy = 0, sxx = 0;
    for (std::size_t i = 0; i < x.size(); ++i)
        sxy += (x[i] - mx) * (y[i] - my), sxx += (x[i] - mx) * (x[i] - mx);
    return sxy / sxx;
}

// The evaluated-cell count follows the boundary length: on the Sec. 5 chart at n x n/2 cells
// (n = 51, 101, 201) the evaluated cells per verdict change of the map stay bounded, so the count
// grows with n as the boundary length in cells does (here faster than n: finer grids resolve
// more of the narrow tongues below fm = 3), not as the area (n^2). The benchmark
// (chartAdaptive) and docs/PERFORMANCE.md give it up to 1601 x 801.
TEST(AdaptiveChart, EvaluatedCellsGrowAsTheBoundaryLength) {
    const Scene scene = presetScene("liu-parker-sec5");
    ThreadPoolExecutor two(2);
    std::vector<double> logN, logCount, logChanges;
    for (int n : {51, 101, 201}) {
        ChartSpec spec = defaultSpec(scene, n, (n - 1) / 2 + 1);
        spec.boundaries = false;
        spec.identifyTongues = false;
        const StabilityChart c = chart(scene, spec, ChartRefine::Auto, two);
        ASSERT_EQ(c.status, Status::Ok);
        const int changes = verdictChanges(c);
        logN.push_back(std::log(static_cast<double>(n)));
        logCount.push_back(std::log(static_cast<double>(c.computedCells)));
        logChanges.push_back(std::log(static_cast<double>(changes)));
        std::printf(
            "%d x %d: %d of %zu cells evaluated, %d verdict changes, %.2f evaluated per change\n",
            n, (n - 1) / 2 + 1, c.computedCells, c.cells.size(), changes,
            static_cast<double>(c.computedCells) / changes);
        EXPECT_LT(c.computedCells, 8 * changes);
        if (n == 201) {
            EXPECT_LT(c.computedCells, 0.4 * static_cast<double>(c.cells.size()));
        }
    }
    const double p = slope(logN, logCount), q = slope(logN, logChanges);
    std::printf("evaluated cells ~ n^%.3f, verdict changes ~ n^%.3f\n", p, q);
    EXPECT_LT(p, q + 0.25);
    EXPECT_LT(p, 1.6);
}

TEST(AdaptiveChart, IdenticalForThreadCountsWithOnePartialAndCsvColumns) {
    const Scene scene = presetScene("liu-parker-sec5");
    ChartSpec spec = defaultSpec(scene, 33, 17);
    spec.refine = ChartRefine::Auto;
    spec.identifyTongues = false;
    int partials = 0, partialCells = 0;
    ChartRunControl serialControl;
    serialControl.partial = [&](const StabilityChart& c) {
        ++partials;
        partialCells = c.computedCells;
    };
    const StabilityChart serial = computeStabilityChart(scene, spec, serialControl);
    EXPECT_EQ(partials, 1);
    // The coarse grid (stride 4 x 2: 9 x 9 cells) and the theory's seeds.
    EXPECT_GE(partialCells, 9 * 9);
    EXPECT_LT(partialCells, serial.computedCells);
    for (int iy = 0; iy < 17; iy += 2)
        for (int ix = 0; ix < 33; ix += 4) EXPECT_FALSE(serial.at(ix, iy).inferred);
    ThreadPoolExecutor two(2);
    const StabilityChart parallel = chart(scene, spec, ChartRefine::Auto, two);
    EXPECT_EQ(chartGridCsv(serial), chartGridCsv(parallel));
    EXPECT_EQ(chartBoundaryCsv(serial), chartBoundaryCsv(parallel));
    const std::string csv = chartGridCsv(serial);
    EXPECT_EQ(csv.substr(0, csv.find('\n')),
              "x,y,spectral_radius,floquet_exponent,stable,computed,sigma_min,sigma_max");
    // Inferred rows write nan for r and sigma, never an interpolated value.
    EXPECT_NE(csv.find(",nan,nan,1,0,"), std::string::npos);
}

TEST(AdaptiveChart, CancelReturnsEvaluatedCellsOnly) {
    const Scene scene = presetScene("liu-parker-sec5");
    ChartSpec spec = defaultSpec(scene, 33, 17);
    spec.refine = ChartRefine::Auto;
    std::stop_source source;
    ChartRunControl control;
    control.stop = source.get_token();
    int coarse = 0;
    control.partial = [&](const StabilityChart& c) {
        coarse = c.computedCells;
        source.request_stop();
    };
    const StabilityChart part = computeStabilityChart(scene, spec, control);
    EXPECT_EQ(part.status, Status::Cancelled);
    EXPECT_GE(coarse, 9 * 9);
    EXPECT_EQ(part.computedCells, coarse);
    for (const ChartCell& c : part.cells) EXPECT_FALSE(c.inferred);
    EXPECT_TRUE(part.boundaries.empty());
}

}  // namespace
}  // namespace strutt
