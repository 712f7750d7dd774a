// Stability charts of the Sec. 5 preset with friction at tol 1e-8: grid time vs cells and
// threads, and the boundary refinement on its own (its evaluations per located crossing at the
// default --boundary-tol 1e-9 of the axis span); the adaptive grid (ChartRefine::Auto) against
// the dense one (chartRefine: arg 3 = 1 adaptive, 0 dense) with its evaluated-cell count.
#include <benchmark/benchmark.h>

#include <string>

#include "strutt/stability/chart.h"
#include "strutt/scene/scene_io.h"

namespace {

using namespace strutt;

ChartSpec spec(int nx, int ny, bool boundaries) {
    ChartSpec s;
    s.x = parseChartAxis("fm:1:13:" + std::to_string(nx));
    s.y = parseChartAxis("mesh.epsilon:0:0.3:" + std::to_string(ny));
    s.settings.tol = 1e-8;
    s.boundaries = boundaries;
    s.coarseStride = 1;
    return s;
}

/// args: nx, ny, threads
void chartGrid(benchmark::State& state) {
    static const Scene scene = presetScene("liu-parker-sec5");
    const auto nx = static_cast<int>(state.range(0)), ny = static_cast<int>(state.range(1));
    ThreadPoolExecutor pool(static_cast<int>(state.range(2)));
    ChartRunControl control;
    control.executor = &pool;
    const ChartSpec s = spec(nx, ny, false);
    for (auto _ : state) {
        const StabilityChart c = computeStabilityChart(scene, s, control);
        benchmark::DoNotOptimize(c.cells.data());
    }
    state.counters["cells"] = nx * ny;
    state.counters["us_per_cell"] = benchmark::Counter(nx * ny * 1e-6, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

/// Boundary refinement alone (reported separately): grid + boundaries minus grid.
void chartBoundaries(benchmark::State& state) {
    static const Scene scene = presetScene("liu-parker-sec5");
    ThreadPoolExecutor pool(static_cast<int>(state.range(2)));
    ChartRunControl control;
    control.executor = &pool;
    const ChartSpec s = spec(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), true);
    double boundarySeconds = 0, evaluations = 0, points = 0, narrow = 0;
    for (auto _ : state) {
        const StabilityChart c = computeStabilityChart(scene, s, control);
        boundarySeconds = c.boundarySeconds;
        evaluations = static_cast<double>(c.boundaryEvaluations);
        points = c.boundaryPoints;
        narrow = static_cast<double>(c.narrowEvaluations);
    }
    state.counters["boundary_seconds"] = boundarySeconds;
    state.counters["boundary_evaluations"] = evaluations;
    state.counters["boundary_points"] = points;
    state.counters["evaluations_per_point"] = points > 0 ? evaluations / points : 0.0;
    state.counters["narrow_tongue_evaluations"] = narrow;
}

/// args: nx, ny, threads, adaptive (grid only, as chartGrid)
void chartRefine(benchmark::State& state) {
    static const Scene scene = presetScene("liu-parker-sec5");
    const auto nx = static_cast<int>(state.range(0)), ny = static_cast<int>(state.range(1));
    ThreadPoolExecutor pool(static_cast<int>(state.range(2)));
    ChartRunControl control;
    control.executor = &pool;
    ChartSpec s = spec(nx, ny, false);
    s.identifyTongues = false;
    s.refine = state.range(3) != 0 ? ChartRefine::Auto : ChartRefine::Off;
    double evaluated = 0;
    for (auto _ : state) {
        const StabilityChart c = computeStabilityChart(scene, s, control);
        evaluated = c.computedCells;
        benchmark::DoNotOptimize(c.cells.data());
    }
    state.counters["cells"] = static_cast<double>(nx) * ny;
    state.counters["evaluated_cells"] = evaluated;
    state.counters["evaluated_fraction"] = evaluated / (static_cast<double>(nx) * ny);
}

}  // namespace

BENCHMARK(chartRefine)->Args({400, 200, 2, 1})->Args({400, 200, 2, 0})->Args({1600, 800, 2, 1})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(chartRefine)->Args({1600, 800, 2, 0})->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK(chartGrid)->Args({100, 50, 1})->Args({100, 50, 2})->Args({200, 100, 2})->Args({400, 200, 1})->Args({400, 200, 2})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(chartBoundaries)->Args({400, 200, 2})->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK_MAIN();
