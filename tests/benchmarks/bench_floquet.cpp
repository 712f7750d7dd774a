// One monodromy of the Sec. 5 preset (6-state rotational block, friction on) per method and
// accuracy; plus the 6x6 matrix exponential that bounds the constant-segment path.
#include <benchmark/benchmark.h>

#include <unsupported/Eigen/MatrixFunctions>

#include "strutt/floquet/floquet.h"
#include "strutt/floquet/period_family.h"
#include "strutt/model/model.h"
#include "strutt/scene/scene_io.h"
#include "strutt/stability/chart.h"

namespace {

using namespace strutt;

const GearPairModel& sec5Model() {
    static const GearPairModel model(presetScene("liu-parker-sec5"));
    return model;
}

const GearPairModel& sec5Frictionless() {
    static const GearPairModel model([] {
        Scene s = presetScene("liu-parker-sec5");
        s.friction.mu = 0;
        s.friction.beta = 0;
        return s;
    }());
    return model;
}

constexpr double kFm = 11.4;

void monodromy(benchmark::State& state, Method method, double tol, bool friction) {
    const auto& model = friction ? sec5Model() : sec5Frictionless();
    const PeriodicSystem sys = model.periodicSystem(kFm, Block::Rotational);
    FloquetSettings st;
    st.method = method;
    st.tol = tol;
    double err = 0;
    for (auto _ : state) {
        const Monodromy m = computeMonodromy(sys, st);
        benchmark::DoNotOptimize(m.phi.data());
        err = m.errorEstimate;
    }
    state.counters["monodromy_error"] = err;
}

/// Per-cell work of a chart: assemble the system at fm, monodromy, multipliers.
void floquetCell(benchmark::State& state, double tol) {
    const auto& model = sec5Model();
    FloquetSettings st;
    st.tol = tol;
    double fm = 11.0;
    for (auto _ : state) {
        const FloquetResult r = computeFloquet(model.periodicSystem(fm, Block::Rotational), st);
        benchmark::DoNotOptimize(r.logSpectralRadius);
        fm = fm < 12.0 ? fm + 1e-3 : 11.0;
    }
}

/// One cell of a chart line along fm exactly as the chart evaluates it: evaluateCell with the
/// line's GearPairModel (built once per line), fm stepping through 1 .. 13 in 400 cells.
void chartCell(benchmark::State& state, double tol) {
    const auto& model = sec5Model();
    FloquetSettings st;
    st.tol = tol;
    int i = 0;
    double err = 0;
    for (auto _ : state) {
        const double fm = 1.0 + 12.0 * i / 399.0;
        const ChartCell c = evaluateCell([&] { return model.periodicSystem(fm, model.defaultBlock()); }, st);
        benchmark::DoNotOptimize(c.logSpectralRadius);
        err = std::max(err, c.errorEstimate);
        i = (i + 1) % 400;
    }
    state.counters["max_error_estimate"] = err;
}

/// A whole chart line per iteration (the same 400 cells as chartCell), so that callgrind's
/// count per evaluateCell call is the line's exact average (chartCell stops mid-line).
void chartLine(benchmark::State& state, double tol) {
    const auto& model = sec5Model();
    FloquetSettings st;
    st.tol = tol;
    for (auto _ : state) {
        for (int i = 0; i < 400; ++i) {
            const double fm = 1.0 + 12.0 * i / 399.0;
            const ChartCell c = evaluateCell([&] { return model.periodicSystem(fm, model.defaultBlock()); }, st);
            benchmark::DoNotOptimize(c.logSpectralRadius);
        }
    }
    state.counters["us_per_cell"] = benchmark::Counter(400 * 1e-6, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

/// The same 400 cells as a chart line computes them (stability/chart_evaluator.h): the line's
/// PeriodFamily prepared once per iteration (its cost included), then one series sum per piece
/// and cell; a cell it does not answer goes through evaluateCell as in the chart.
void chartLineFamily(benchmark::State& state, double tol) {
    const auto& model = sec5Model();
    FloquetSettings st;
    st.tol = tol;
    int answered = 0;
    for (auto _ : state) {
        const PeriodFamily family(model.periodicSystem(1.0, model.defaultBlock()), 1.0, st);
        answered = 0;
        for (int i = 0; i < 400; ++i) {
            const double fm = 1.0 + 12.0 * i / 399.0;
            if (const auto r = family.summary(1.0 / fm)) {
                benchmark::DoNotOptimize(r->logSpectralRadius);
                ++answered;
            } else {
                const ChartCell c = evaluateCell([&] { return model.periodicSystem(fm, model.defaultBlock()); }, st);
                benchmark::DoNotOptimize(c.logSpectralRadius);
            }
        }
    }
    state.counters["us_per_cell"] = benchmark::Counter(400 * 1e-6, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
    state.counters["answered"] = answered;
}

/// Preparing a line's family alone (Sec. 5, fm >= 1).
void lineFamilyBuild(benchmark::State& state, double tol) {
    const auto& model = sec5Model();
    FloquetSettings st;
    st.tol = tol;
    const PeriodicSystem unit = model.periodicSystem(1.0, model.defaultBlock());
    int pieces = 0;
    for (auto _ : state) {
        const PeriodFamily family(unit, 1.0, st);
        pieces = family.pieces();
        benchmark::DoNotOptimize(pieces);
    }
    state.counters["pieces"] = pieces;
}

void expm6(benchmark::State& state) {
    Eigen::Matrix<double, 6, 6> g = Eigen::Matrix<double, 6, 6>::Random() * 0.5;
    for (auto _ : state) {
        Eigen::Matrix<double, 6, 6> e = g.exp();
        benchmark::DoNotOptimize(e.data());
    }
}

}  // namespace

BENCHMARK_CAPTURE(monodromy, expm_1e-10_friction, Method::Expm, 1e-10, true);
BENCHMARK_CAPTURE(monodromy, expm_1e-6_friction, Method::Expm, 1e-6, true);
BENCHMARK_CAPTURE(monodromy, expm_1e-13_friction, Method::Expm, 1e-13, true);
BENCHMARK_CAPTURE(monodromy, expm_1e-10_frictionless, Method::Expm, 1e-10, false);
BENCHMARK_CAPTURE(monodromy, peano_baker_1e-10_friction, Method::PeanoBaker, 1e-10, true);
BENCHMARK_CAPTURE(monodromy, peano_baker_1e-6_friction, Method::PeanoBaker, 1e-6, true);
BENCHMARK_CAPTURE(monodromy, hsu_1e-6_friction, Method::Hsu, 1e-6, true);
BENCHMARK_CAPTURE(monodromy, hsu_1e-4_friction, Method::Hsu, 1e-4, true);
BENCHMARK_CAPTURE(monodromy, reference_1e-10_friction, Method::Reference, 1e-10, true);
BENCHMARK_CAPTURE(floquetCell, auto_1e-10, 1e-10);
BENCHMARK_CAPTURE(chartCell, tol_1e-8, 1e-8);
BENCHMARK_CAPTURE(chartCell, tol_1e-10, 1e-10);
BENCHMARK_CAPTURE(chartLine, tol_1e-8, 1e-8)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(chartLine, tol_1e-10, 1e-10)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(chartLineFamily, tol_1e-8, 1e-8)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(chartLineFamily, tol_1e-10, 1e-10)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(lineFamilyBuild, tol_1e-8, 1e-8)->Unit(benchmark::kMicrosecond);
BENCHMARK(expm6);

BENCHMARK_MAIN();
