// Per-design metrics and the study run (study.h, docs/studies.md).
#include "strutt/study/study.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include "stability/chart_evaluator.h"
#include "stability/crossing.h"
#include "strutt/model/model.h"
#include "strutt/response/sweep.h"
#include "strutt/scene/number_text.h"
#include "strutt/stability/perturbation.h"
#include "strutt/stability/tongue.h"

namespace strutt {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

/// The Floquet analysis of one design along fm: the same evaluation as a stability chart's line
/// (computeStabilityChart, chart.cpp: the line's GearPairModel and PeriodFamily, its default
/// block, the same settings; stability/chart_evaluator.h), so a study row reproduces the cells
/// and located edges of a chart line over the same fm axis bit for bit (of a chart of up to ~260
/// lines; beyond, kLineFamilyBudget may cut a chart line's family shorter than the study's).
class FmLine {
public:
    FmLine(const GearPairModel& model, const StudySpec& spec, StudyCost& cost)
        : m_model(model),
          m_spec(spec),
          m_cost(cost),
          m_family(detail::lineFamily(model, std::min(spec.fmMin, spec.fmMax), spec.floquet, 1)) {}

    [[nodiscard]] double fmAt(int i) const {
        return m_spec.fmMin + (m_spec.fmMax - m_spec.fmMin) * i / (m_spec.fmCount - 1);
    }

    /// One cell, as the chart's Evaluator computes it.
    ChartCell evaluate(double fm) {
        ++m_cost.floquetEvaluations;
        return detail::evaluateOnLine(m_model, m_family ? &*m_family : nullptr, fm, m_spec.floquet);
    }

    /// The verdict change between fm = xa and xb (cells a, b of opposite verdicts), located as
    /// the chart locates it (stability/crossing.h): a final bracket of boundaryTolerance x the fm
    /// range, in the chart's own arithmetic for a grid edge (BoundaryTracer::refine) and for the
    /// narrow-tongue probe, so the edges are the chart's to the bit.
    double locateOnGridEdge(double xa, const ChartCell& a, double xb, const ChartCell& b) {
        return locate(xa, a, xb, b, std::min(0.25, m_spec.boundaryTolerance * (m_spec.fmCount - 1)));
    }
    double locateFromBackbone(double xa, const ChartCell& a, double xb, const ChartCell& b) {
        return locate(xa, a, xb, b,
                      std::min(0.25, m_spec.boundaryTolerance * (m_spec.fmMax - m_spec.fmMin) / std::abs(xb - xa)));
    }

private:
    double locate(double xa, const ChartCell& a, double xb, const ChartCell& b, double tolT) {
        const detail::Crossing c =
            detail::locateCrossing(a, b, [&](double t) { return evaluate(xa + t * (xb - xa)); }, tolT);
        return xa + c.t * (xb - xa);
    }

    const GearPairModel& m_model;
    const StudySpec& m_spec;
    StudyCost& m_cost;
    std::optional<PeriodFamily> m_family;  ///< the line's systems, as a chart line prepares them
};

bool unstable(const ChartCell& c) { return c.computed && c.verdict == Verdict::Unstable; }

std::string labelAt(const GearPairModel& model, double fm, const FloquetSettings& settings) {
    try {
        return identifyTongue(model, fm, settings).label;
    } catch (const std::exception&) {
        return "?";
    }
}

/// Unstable intervals, max sigma. Returns false when stopped.
bool stabilityMetrics(const GearPairModel& model, const StudySpec& spec, StudyRow& row, std::stop_token stop) {
    const auto start = Clock::now();
    FmLine line(model, spec, row.cost);
    const int n = spec.fmCount;
    std::vector<ChartCell> cells(static_cast<std::size_t>(n));
    row.maxSigma = -std::numeric_limits<double>::infinity();
    for (int i = 0; i < n; ++i) {
        if (stop.stop_requested()) return false;
        cells[static_cast<std::size_t>(i)] = line.evaluate(line.fmAt(i));
        const ChartCell& c = cells[static_cast<std::size_t>(i)];
        if (c.status == Status::Failed) {
            row.status = DesignStatus::Failed;
            row.message = "Floquet analysis failed at fm = " + shortestNumberText(line.fmAt(i));
            return true;
        }
        if (c.status == Status::NotConverged && row.status == DesignStatus::Ok) {
            row.status = DesignStatus::NotConverged;
            row.message = "Floquet not converged at fm = " + shortestNumberText(line.fmAt(i));
        }
        row.maxSigma = std::max(row.maxSigma, c.floquetExponent);
    }
    row.cost.gridCells += n;
    // Runs of unstable cells with bisected edges; the label at the run's most unstable cell
    // (as the chart's regions).
    for (int i = 0; i < n;) {
        if (!unstable(cells[static_cast<std::size_t>(i)])) {
            ++i;
            continue;
        }
        int j = i, peak = i;
        while (j + 1 < n && unstable(cells[static_cast<std::size_t>(j + 1)])) {
            ++j;
            if (cells[static_cast<std::size_t>(j)].floquetExponent > cells[static_cast<std::size_t>(peak)].floquetExponent) peak = j;
        }
        if (stop.stop_requested()) return false;
        UnstableInterval iv;
        auto at = [&](int k) -> const ChartCell& { return cells[static_cast<std::size_t>(k)]; };
        iv.fmLow = i == 0 ? spec.fmMin : line.locateOnGridEdge(line.fmAt(i - 1), at(i - 1), line.fmAt(i), at(i));
        iv.fmHigh = j == n - 1 ? spec.fmMax : line.locateOnGridEdge(line.fmAt(j), at(j), line.fmAt(j + 1), at(j + 1));
        iv.peakSigma = at(peak).floquetExponent;
        iv.label = labelAt(model, line.fmAt(peak), spec.floquet);
        row.intervals.push_back(std::move(iv));
        i = j + 1;
    }
    // Tongues narrower than a cell: the chart's probe (chart.cpp probeNarrow) on this line.
    if (spec.probeNarrowTongues) {
        const double dfm = (spec.fmMax - spec.fmMin) / (n - 1);
        PerturbationResult pr;
        bool havePr = true;
        try {
            pr = computePerturbation(model, {6, PerturbationVariant::MeanCorrected});
        } catch (const std::exception&) {
            havePr = false;
        }
        for (const Tongue& t : havePr ? pr.tongues : std::vector<Tongue>{}) {
            const double b = t.fmBackbone;
            if (!t.boundary.exists || !t.boundary.bounded || !(b > spec.fmMin && b < spec.fmMax)) continue;
            if (t.fmHigh - t.fmLow >= dfm) continue;
            const int left = static_cast<int>(std::floor((b - spec.fmMin) / dfm));
            const int right = std::min(left + 1, n - 1);
            const ChartCell& leftCell = cells[static_cast<std::size_t>(left)];
            const ChartCell& rightCell = cells[static_cast<std::size_t>(right)];
            if (unstable(leftCell) || unstable(rightCell)) continue;
            if (stop.stop_requested()) return false;
            const ChartCell atBackbone = line.evaluate(b);
            if (!unstable(atBackbone)) continue;
            UnstableInterval iv;
            iv.label = t.label;
            iv.fmLow = line.locateFromBackbone(b, atBackbone, line.fmAt(left), leftCell);
            iv.fmHigh = line.locateFromBackbone(b, atBackbone, line.fmAt(right), rightCell);
            iv.peakSigma = atBackbone.floquetExponent;
            row.intervals.push_back(std::move(iv));
        }
        std::sort(row.intervals.begin(), row.intervals.end(),
                  [](const UnstableInterval& a, const UnstableInterval& b) { return a.fmLow < b.fmLow; });
    }
    double unstable = 0.0;
    for (const auto& iv : row.intervals) unstable += iv.fmHigh - iv.fmLow;
    row.unstableFraction = unstable / (spec.fmMax - spec.fmMin);
    // Margin: 0 inside an interval, else the distance to the nearest edge (ties: the lower fm).
    row.margin = std::numeric_limits<double>::infinity();
    for (const auto& iv : row.intervals) {
        const double f = spec.operatingFm;
        const double d = f < iv.fmLow ? iv.fmLow - f : f > iv.fmHigh ? f - iv.fmHigh : 0.0;
        if (d < row.margin) {
            row.margin = d;
            row.marginLabel = iv.label;
        }
    }
    row.cost.floquetSeconds += secondsSince(start);
    return true;
}

/// Sweeps up and down; per metric the larger of the two. Returns false when stopped.
bool sweepMetrics(const Scene& scene, const StudySpec& spec, StudyRow& row, std::stop_token stop) {
    const auto start = Clock::now();
    std::atomic<bool> cancel{false};
    std::stop_callback onStop(stop, [&] { cancel = true; });
    row.maxURms = -1.0;
    row.contactLossFraction = 0.0;
    for (SweepDirection dir : {SweepDirection::Up, SweepDirection::Down}) {
        SweepSpec s;
        s.fmStart = spec.fmMin;
        s.fmEnd = spec.fmMax;
        s.count = spec.sweepCount > 0 ? spec.sweepCount : spec.fmCount;
        s.direction = dir;
        s.periodsPerSpeed = spec.periodsPerSpeed;
        s.measurePeriods = spec.measurePeriods;
        s.taylorTol = spec.taylorTol;
        s.maxStepNorm = spec.maxStepNorm;
        s.spectrum = false;
        const SweepResult r = runSweep(scene, s, &cancel);
        row.cost.sweepSteps += r.cost.steps;
        row.cost.sweepEvents += r.cost.events;
        if (r.cancelled) return false;
        for (const SweepPoint& p : r.points) {
            if (p.uRms > row.maxURms) {
                row.maxURms = p.uRms;
                row.maxURmsFm = p.fm;
            }
            row.contactLossFraction = std::max(row.contactLossFraction, p.contactLossFraction);
            if (p.status != ResponseStatus::Ok && row.status == DesignStatus::Ok) {
                row.status = DesignStatus::NotConverged;
                row.message = std::string(sweepDirectionName(dir)) + "-sweep at fm = " + shortestNumberText(p.fm) +
                              ": " + std::string(responseStatusName(p.status)) +
                              (p.message.empty() ? "" : " (" + p.message + ")");
            }
        }
    }
    row.cost.sweepSeconds += secondsSince(start);
    return true;
}

}  // namespace

StudyRow evaluateDesign(const Scene& base, const StudySpec& spec, long long design, std::stop_token stop) {
    const auto start = Clock::now();
    StudyRow row;
    row.design = design;
    row.values = spec.designValues(design);
    for (double v : row.values)
        if (!std::isfinite(v)) {
            row.status = DesignStatus::Invalid;
            row.message = "a design value is not finite";
            return row;
        }
    const Scene scene = spec.designScene(base, design);
    if (const auto errors = validate(scene); !errors.empty()) {
        row.status = DesignStatus::Invalid;
        for (const auto& e : errors) row.message += (row.message.empty() ? "" : "; ") + e.message;
        return row;
    }
    row.status = DesignStatus::Ok;
    try {
        const GearPairModel model(scene);
        for (std::size_t k = 0; k < 3; ++k) row.frequencies.push_back(model.modes().frequency[k]);
        bool finished = true;
        if (spec.needsFloquet()) finished = stabilityMetrics(model, spec, row, stop);
        if (finished && row.status != DesignStatus::Failed && spec.needsSweep())
            finished = sweepMetrics(scene, spec, row, stop);
        if (!finished) {
            row.status = DesignStatus::Cancelled;
            row.message = "cancelled";
        }
    } catch (const std::exception& e) {
        row.status = DesignStatus::Failed;
        row.message = e.what();
    }
    row.cost.seconds = secondsSince(start);
    return row;
}

StudyResult runStudy(const Scene& base, const StudySpec& spec, const StudyRunControl& control) {
    if (const auto errors = spec.validate(base); !errors.empty()) throw std::invalid_argument(formatErrors(errors));
    const auto start = Clock::now();
    StudyResult out;
    const long long n = spec.designCount();
    if (n > std::numeric_limits<int>::max()) throw std::invalid_argument("study: too many designs for one call");
    out.rows.resize(static_cast<std::size_t>(n));
    for (long long d = 0; d < n; ++d) out.rows[static_cast<std::size_t>(d)].design = d;
    SerialExecutor serial;
    Executor& exec = control.executor != nullptr ? *control.executor : serial;
    std::atomic<long long> done{0};
    exec.parallelFor(static_cast<int>(n), [&](int d) {
        if (control.stop.stop_requested()) return;
        StudyRow r = evaluateDesign(base, spec, d, control.stop);
        if (r.status == DesignStatus::Cancelled) return;  // stays NotComputed
        out.rows[static_cast<std::size_t>(d)] = std::move(r);
        const long long k = ++done;
        if (control.row) control.row(out.rows[static_cast<std::size_t>(d)]);
        if (control.progress) control.progress(static_cast<double>(k) / static_cast<double>(n));
    });
    for (const auto& r : out.rows) {
        if (r.status == DesignStatus::NotComputed) continue;
        ++out.computed;
        out.failed += r.status != DesignStatus::Ok;
        out.cost.floquetEvaluations += r.cost.floquetEvaluations;
        out.cost.gridCells += r.cost.gridCells;
        out.cost.floquetSeconds += r.cost.floquetSeconds;
        out.cost.sweepSteps += r.cost.sweepSteps;
        out.cost.sweepEvents += r.cost.sweepEvents;
        out.cost.sweepSeconds += r.cost.sweepSeconds;
    }
    out.cost.seconds = secondsSince(start);
    if (control.stop.stop_requested() && out.computed < n) {
        out.status = Status::Cancelled;
        out.message = "cancelled after " + std::to_string(out.computed) + " of " + std::to_string(n) + " designs";
    }
    return out;
}

}  // namespace strutt
