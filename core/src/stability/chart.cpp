#include "strutt/stability/chart.h"

#include <atomic>
#include <charconv>
#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "strutt/model/model.h"
#include "strutt/stability/perturbation.h"
#include "strutt/scene/scene_paths.h"
#include "strutt/stability/tongue.h"
#include "stability/adaptive_chart.h"
#include "stability/chart_evaluator.h"
#include "stability/crossing.h"

namespace strutt {
namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point since) {
    return std::chrono::duration<double>(Clock::now() - since).count();
}

std::string fmt(double v) {
    std::ostringstream os;
    os << v;
    return os.str();
}

using Evaluator = detail::ChartEvaluator;

bool unstable(const ChartCell& c) { return c.computed && c.verdict == Verdict::Unstable; }

/// Marching squares on the unstable indicator with bisection-refined edge crossings.
class BoundaryTracer {
public:
    BoundaryTracer(const StabilityChart& chart, const Evaluator& eval, const ChartSpec& spec)
        : m_chart(chart), m_eval(eval), m_spec(spec), m_nx(chart.x.count), m_ny(chart.y.count) {}

    void run(StabilityChart& out, const RunControl& control) {
        const int nH = m_ny * (m_nx - 1);
        const int nEdges = nH + (m_ny - 1) * m_nx;
        std::vector<int> crossing;  // edge ids with a verdict change
        for (int e = 0; e < nEdges; ++e) {
            const auto [a, b] = endpoints(e, nH);
            if (unstable(cell(a)) != unstable(cell(b)) && cell(a).computed && cell(b).computed) crossing.push_back(e);
        }
        m_points.assign(static_cast<std::size_t>(nEdges), {std::nan(""), std::nan("")});
        std::atomic<long long> evaluations{0};
        auto body = [&](int k) {
            if (control.stop.stop_requested()) return;
            const int e = crossing[static_cast<std::size_t>(k)];
            m_points[static_cast<std::size_t>(e)] = refine(e, nH, evaluations);
        };
        if (control.executor != nullptr)
            control.executor->parallelFor(static_cast<int>(crossing.size()), body);
        else
            SerialExecutor{}.parallelFor(static_cast<int>(crossing.size()), body);
        out.boundaryEvaluations = evaluations.load();
        out.boundaryPoints = static_cast<int>(crossing.size());
        if (control.stop.stop_requested()) return;
        out.boundaries = trace(nH);
    }

private:
    [[nodiscard]] const ChartCell& cell(std::pair<int, int> ij) const { return m_chart.at(ij.first, ij.second); }

    /// Grid cells (ix, iy) at the two ends of edge e.
    [[nodiscard]] std::pair<std::pair<int, int>, std::pair<int, int>> endpoints(int e, int nH) const {
        if (e < nH) {
            const int iy = e / (m_nx - 1), ix = e % (m_nx - 1);
            return {{ix, iy}, {ix + 1, iy}};
        }
        const int v = e - nH;
        const int iy = v / m_nx, ix = v % m_nx;
        return {{ix, iy}, {ix, iy + 1}};
    }

    [[nodiscard]] std::pair<double, double> refine(int e, int nH, std::atomic<long long>& evaluations) const {
        const auto [a, b] = endpoints(e, nH);
        const double xa = m_chart.x.value(a.first), ya = m_chart.y.value(a.second);
        const double xb = m_chart.x.value(b.first), yb = m_chart.y.value(b.second);
        // Along the fm axis the non-fm coordinates are fixed: one model for the whole bisection.
        const bool alongFm = (e < nH && m_spec.x.isFm()) || (e >= nH && m_spec.y.isFm());
        const detail::ChartLine* line = alongFm ? m_eval.line(m_eval.lineOf(a.first, a.second)) : nullptr;
        // The tolerance is a fraction of the axis span; along one edge (one cell) in t.
        const ChartAxis& axis = e < nH ? m_chart.x : m_chart.y;
        const double tolT = std::min(0.25, m_spec.boundaryTolerance * (axis.count - 1));
        const detail::Crossing c = detail::locateCrossing(
            cell(a), cell(b),
            [&](double t) { return m_eval.evaluate(xa + t * (xb - xa), ya + t * (yb - ya), line); }, tolT);
        evaluations += c.evaluations;
        return {xa + c.t * (xb - xa), ya + c.t * (yb - ya)};
    }

    [[nodiscard]] std::vector<Polyline> trace(int nH) const {
        // Segments per square, as pairs of edge ids; squares with four crossings (saddles)
        // pair the edges so that the unstable corners of the lower row stay connected.
        std::vector<std::pair<int, int>> segments;
        for (int iy = 0; iy + 1 < m_ny; ++iy)
            for (int ix = 0; ix + 1 < m_nx; ++ix) {
                const int bottom = iy * (m_nx - 1) + ix;
                const int top = (iy + 1) * (m_nx - 1) + ix;
                const int left = nH + iy * m_nx + ix;
                const int right = left + 1;
                std::vector<int> edges;
                for (int e : {bottom, right, top, left})
                    if (!std::isnan(m_points[static_cast<std::size_t>(e)].first)) edges.push_back(e);
                if (edges.size() == 2) segments.emplace_back(edges[0], edges[1]);
                if (edges.size() == 4) {
                    segments.emplace_back(bottom, right);
                    segments.emplace_back(top, left);
                }
            }
        // Chain segments through shared edges.
        std::vector<std::vector<int>> byEdge(m_points.size());
        for (std::size_t s = 0; s < segments.size(); ++s) {
            byEdge[static_cast<std::size_t>(segments[s].first)].push_back(static_cast<int>(s));
            byEdge[static_cast<std::size_t>(segments[s].second)].push_back(static_cast<int>(s));
        }
        std::vector<bool> used(segments.size(), false);
        std::vector<Polyline> lines;
        auto other = [&](int s, int edge) {
            const auto& sg = segments[static_cast<std::size_t>(s)];
            return sg.first == edge ? sg.second : sg.first;
        };
        auto extend = [&](std::vector<int>& chain, int edge) {
            for (;;) {
                int next = -1;
                for (int s : byEdge[static_cast<std::size_t>(edge)])
                    if (!used[static_cast<std::size_t>(s)]) next = s;
                if (next < 0) return;
                used[static_cast<std::size_t>(next)] = true;
                edge = other(next, edge);
                chain.push_back(edge);
            }
        };
        // Open chains first (start at edges used once), then closed loops.
        for (int pass = 0; pass < 2; ++pass)
            for (std::size_t s = 0; s < segments.size(); ++s) {
                if (used[s]) continue;
                const auto [e0, e1] = segments[s];
                if (pass == 0 && byEdge[static_cast<std::size_t>(e0)].size() != 1) continue;
                used[s] = true;
                std::vector<int> chain{e0, e1};
                extend(chain, e1);
                Polyline pl;
                pl.closed = pass == 1;
                for (int e : chain) {
                    pl.x.push_back(m_points[static_cast<std::size_t>(e)].first);
                    pl.y.push_back(m_points[static_cast<std::size_t>(e)].second);
                }
                lines.push_back(std::move(pl));
            }
        return lines;
    }

    const StabilityChart& m_chart;
    const Evaluator& m_eval;
    const ChartSpec& m_spec;
    int m_nx, m_ny;
    std::vector<std::pair<double, double>> m_points;
};

/// Connected (4-neighbour) unstable regions, each labelled at its most unstable cell.
std::vector<ChartRegion> findRegions(const StabilityChart& chart, const Scene& scene, const Evaluator& eval,
                                     const ChartSpec& spec) {
    const int nx = chart.x.count, ny = chart.y.count;
    std::vector<int> region(chart.cells.size(), -1);
    std::vector<ChartRegion> out;
    for (int start = 0; start < nx * ny; ++start) {
        if (region[static_cast<std::size_t>(start)] >= 0 || !unstable(chart.cells[static_cast<std::size_t>(start)])) continue;
        const int id = static_cast<int>(out.size());
        ChartRegion r;
        int peak = start;
        std::vector<int> stack{start};
        region[static_cast<std::size_t>(start)] = id;
        while (!stack.empty()) {
            const int c = stack.back();
            stack.pop_back();
            ++r.cells;
            // The peak among evaluated cells (an inferred cell's exponent is for display only).
            const ChartCell& cc = chart.cells[static_cast<std::size_t>(c)];
            const ChartCell& cp = chart.cells[static_cast<std::size_t>(peak)];
            if (!cc.inferred && (cp.inferred || cc.floquetExponent > cp.floquetExponent)) peak = c;
            const int ix = c % nx, iy = c / nx;
            const int nb[4][2] = {{ix - 1, iy}, {ix + 1, iy}, {ix, iy - 1}, {ix, iy + 1}};
            for (const auto& n : nb) {
                if (n[0] < 0 || n[0] >= nx || n[1] < 0 || n[1] >= ny) continue;
                const int j = n[1] * nx + n[0];
                if (region[static_cast<std::size_t>(j)] < 0 && unstable(chart.cells[static_cast<std::size_t>(j)])) {
                    region[static_cast<std::size_t>(j)] = id;
                    stack.push_back(j);
                }
            }
        }
        r.x = chart.x.value(peak % nx);
        r.y = chart.y.value(peak / nx);
        r.floquetExponent = chart.cells[static_cast<std::size_t>(peak)].floquetExponent;
        if (scene.model == ModelKind::GearPair && spec.identifyTongues) {
            try {
                const GearPairModel model(eval.sceneAt(r.x, r.y));
                const TongueLabel t = identifyTongue(model, eval.fmAt(r.x, r.y), spec.settings);
                r.label = t.label;
                r.type = tongueTypeName(t.type);
                r.p = t.p;
                r.q = t.q;
                r.s = t.s;
                // Match to the theory: a predicted tongue of the same label around the peak.
                const PerturbationResult pr = computePerturbation(model, {6, PerturbationVariant::MeanCorrected});
                if (const Tongue* pt = pr.find(t.label); pt != nullptr && pt->boundary.exists) {
                    const ChartAxis& fa = spec.x.isFm() ? chart.x : chart.y;
                    const double cell = (fa.max - fa.min) / (fa.count - 1);
                    const double fm = eval.fmAt(r.x, r.y);
                    r.predictedFmLow = pt->fmLow;
                    r.predictedFmHigh = pt->fmHigh;
                    r.predicted = fm >= pt->fmLow - cell && fm <= pt->fmHigh + cell;
                }
            } catch (const std::exception&) {
                r.label = "?";
            }
        }
        out.push_back(std::move(r));
    }
    std::stable_sort(out.begin(), out.end(), [](const ChartRegion& a, const ChartRegion& b) { return a.cells > b.cells; });
    return out;
}

/// Predicted tongues that fall between grid cells of a line along fm: evaluate at the backbone
/// and bisect the edges against the neighbouring stable cells. Independent per line, so the
/// result does not depend on the executor.
std::vector<NarrowTongue> probeNarrow(const StabilityChart& chart, const Evaluator& eval, const ChartSpec& spec,
                                      Executor& exec, const RunControl& control, std::atomic<long long>& evaluations) {
    const ChartAxis& fmAxis = spec.x.isFm() ? chart.x : chart.y;
    const ChartAxis& other = spec.x.isFm() ? chart.y : chart.x;
    const double dfm = (fmAxis.max - fmAxis.min) / (fmAxis.count - 1);
    std::vector<std::vector<NarrowTongue>> perLine(static_cast<std::size_t>(other.count));
    exec.parallelFor(other.count, [&](int line) {
        if (control.stop.stop_requested()) return;
        const double ov = other.value(line);
        const detail::ChartLine* cl = eval.line(line);
        const GearPairModel* model = cl != nullptr ? cl->model.get() : nullptr;
        if (model == nullptr) return;
        PerturbationResult pr;
        try {
            pr = computePerturbation(*model, {6, PerturbationVariant::MeanCorrected});
        } catch (const std::exception&) {
            return;
        }
        auto cellAt = [&](int i) -> const ChartCell& { return spec.x.isFm() ? chart.at(i, line) : chart.at(line, i); };
        auto cellAtFm = [&](double fm) {
            ++evaluations;
            return spec.x.isFm() ? eval.evaluate(fm, ov, cl) : eval.evaluate(ov, fm, cl);
        };
        for (const Tongue& t : pr.tongues) {
            const double b = t.fmBackbone;
            if (!t.boundary.exists || !t.boundary.bounded || !(b > fmAxis.min && b < fmAxis.max)) continue;
            // Only tongues narrower than a cell matter; wider ones the grid resolves.
            if (t.fmHigh - t.fmLow >= dfm) continue;
            const int left = static_cast<int>(std::floor((b - fmAxis.min) / dfm));
            const int right = std::min(left + 1, fmAxis.count - 1);
            if (unstable(cellAt(left)) || unstable(cellAt(right))) continue;  // already on the grid
            const ChartCell atBackbone = cellAtFm(b);
            if (!unstable(atBackbone)) continue;
            // From the backbone (unstable) to a grid cell (stable), to the chart's tolerance. The
            // multiple-scales edge `predicted`, when it lies between them, is evaluated first: it
            // splits the bracket where the edge is expected, and the search continues on the
            // part whose ends disagree (a tongue narrower than a cell has its edge within ~w / 2
            // of the backbone, a small fraction of the bracket).
            auto locate = [&](double in, const ChartCell& outCell, double outFm, double predicted) {
                const double absTol = spec.boundaryTolerance * (fmAxis.max - fmAxis.min);
                auto search = [&](double from, const ChartCell& fromCell, double to, const ChartCell& toCell) {
                    const double tolT = std::min(0.25, absTol / std::abs(to - from));
                    const detail::Crossing c = detail::locateCrossing(
                        fromCell, toCell, [&](double u) { return cellAtFm(from + u * (to - from)); }, tolT);
                    return from + c.t * (to - from);
                };
                const double u = (predicted - in) / (outFm - in);
                if (std::abs(predicted - in) > absTol && u > 0.0 && u < 1.0) {
                    const ChartCell atPredicted = cellAtFm(predicted);
                    if (atPredicted.status != Status::Failed)
                        return unstable(atPredicted) ? search(predicted, atPredicted, outFm, outCell)
                                                     : search(in, atBackbone, predicted, atPredicted);
                }
                return search(in, atBackbone, outFm, outCell);
            };
            NarrowTongue nt;
            nt.label = t.label;
            nt.other = ov;
            // An inferred grid cell (adaptive charts) is evaluated here as the dense grid has it,
            // so that the located edges are the dense chart's.
            auto gridCell = [&](int i) { return cellAt(i).inferred ? cellAtFm(fmAxis.value(i)) : cellAt(i); };
            nt.fmLow = locate(b, gridCell(left), fmAxis.value(left), t.fmLow);
            nt.fmHigh = locate(b, gridCell(right), fmAxis.value(right), t.fmHigh);
            perLine[static_cast<std::size_t>(line)].push_back(nt);
        }
    });
    std::vector<NarrowTongue> out;
    for (auto& v : perLine) out.insert(out.end(), v.begin(), v.end());
    return out;
}

/// Edges of narrow tongues as boundary polylines, one low and one high edge per label.
void appendNarrowBoundaries(StabilityChart& chart, bool fmIsX) {
    std::vector<std::string> labels;
    for (const auto& n : chart.narrowTongues)
        if (std::find(labels.begin(), labels.end(), n.label) == labels.end()) labels.push_back(n.label);
    for (const auto& label : labels)
        for (int edge = 0; edge < 2; ++edge) {
            Polyline pl;
            for (const auto& n : chart.narrowTongues) {
                if (n.label != label) continue;
                const double fm = edge == 0 ? n.fmLow : n.fmHigh;
                pl.x.push_back(fmIsX ? fm : n.other);
                pl.y.push_back(fmIsX ? n.other : fm);
            }
            chart.boundaries.push_back(std::move(pl));
        }
}

std::optional<double> parseDouble(std::string_view s) {
    double v = 0.0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    if (r.ec != std::errc() || r.ptr != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
    return v;
}

}  // namespace

std::string_view refineName(ChartRefine refine) { return refine == ChartRefine::Auto ? "auto" : "off"; }

std::optional<ChartRefine> parseRefine(std::string_view name) {
    if (name == "auto") return ChartRefine::Auto;
    if (name == "off") return ChartRefine::Off;
    return std::nullopt;
}

ChartAxis parseChartAxis(std::string_view text) {
    std::vector<std::string_view> parts;
    std::size_t start = 0;
    for (std::size_t i = 0; i <= text.size(); ++i)
        if (i == text.size() || text[i] == ':') {
            parts.push_back(text.substr(start, i - start));
            start = i + 1;
        }
    const std::string form = "expected NAME:MIN:MAX:COUNT, e.g. fm:1:13:400 or mesh.epsilon:0:0.3:200";
    if (parts.size() != 4) throw std::invalid_argument("axis '" + std::string(text) + "': " + form);
    ChartAxis a;
    a.name = std::string(parts[0]);
    const auto mn = parseDouble(parts[1]), mx = parseDouble(parts[2]);
    int count = 0;
    const auto rc = std::from_chars(parts[3].data(), parts[3].data() + parts[3].size(), count);
    if (a.name.empty()) throw std::invalid_argument("axis '" + std::string(text) + "': empty NAME; " + form);
    if (!mn) throw std::invalid_argument("axis '" + std::string(text) + "': MIN '" + std::string(parts[1]) + "' is not a finite number; " + form);
    if (!mx) throw std::invalid_argument("axis '" + std::string(text) + "': MAX '" + std::string(parts[2]) + "' is not a finite number; " + form);
    if (rc.ec != std::errc() || rc.ptr != parts[3].data() + parts[3].size())
        throw std::invalid_argument("axis '" + std::string(text) + "': COUNT '" + std::string(parts[3]) + "' is not an integer; " + form);
    a.min = *mn;
    a.max = *mx;
    a.count = count;
    return a;
}

std::vector<FieldError> ChartSpec::validate(const Scene& scene) const {
    std::vector<FieldError> errors;
    const auto paths = numericScenePaths(scene.model);
    auto checkAxis = [&](const ChartAxis& a, const char* which) {
        const std::string p = std::string("--") + which;
        if (a.isFm()) {
            if (scene.model != ModelKind::GearPair)
                errors.push_back({p, p + ": fm is not an axis of a Hill scene (it has its own period)"});
            else if (!(a.min > 0 && a.max > a.min))
                errors.push_back({p, p + ": fm range " + fmt(a.min) + ".." + fmt(a.max) + " is invalid: allowed 0 < MIN < MAX"});
        } else if (std::find(paths.begin(), paths.end(), a.name) == paths.end()) {
            std::string known;
            for (const auto& q : paths) known += (known.empty() ? "" : ", ") + q;
            errors.push_back({p, p + ": unknown axis '" + a.name + "'; allowed fm or " + known});
        } else if (!(a.max > a.min)) {
            errors.push_back({p, p + ": range " + fmt(a.min) + ".." + fmt(a.max) + " is invalid: allowed MIN < MAX"});
        }
        if (a.count < 2 || a.count > 100000)
            errors.push_back({p, p + ": COUNT = " + std::to_string(a.count) + " is out of range: allowed 2 <= COUNT <= 100000"});
    };
    checkAxis(x, "x");
    checkAxis(y, "y");
    if (const long long cells = static_cast<long long>(x.count) * y.count; cells > kMaxCells)
        errors.push_back({"--y", "--x/--y: " + std::to_string(x.count) + " x " + std::to_string(y.count) + " = " +
                                     std::to_string(cells) + " cells exceed the limit of " + std::to_string(kMaxCells) +
                                     " cells (the results would not fit in memory); use fewer cells"});
    if (x.name == y.name) errors.push_back({"--y", "--x and --y name the same axis '" + x.name + "'"});
    if (scene.model == ModelKind::GearPair && !x.isFm() && !y.isFm() && !(fm > 0))
        errors.push_back({"--fm", "--fm = " + fmt(fm) + " is out of range: a chart without an fm axis needs 0 < fm"});
    if (!(boundaryTolerance >= 1e-14 && boundaryTolerance <= 0.1))
        errors.push_back({"--boundary-tol", "--boundary-tol = " + fmt(boundaryTolerance) +
                                                " is out of range: allowed 1e-14 <= tol <= 0.1 (a fraction of the axis span)"});
    for (const auto& e : settings.validate()) errors.push_back(e);
    if (!errors.empty()) return errors;
    // The scene must be valid over the whole chart: check its corners.
    for (double xv : {x.min, x.max})
        for (double yv : {y.min, y.max}) {
            Scene s = scene;
            if (!x.isFm()) setNumericField(s, x.name, xv);
            if (!y.isFm()) setNumericField(s, y.name, yv);
            for (auto& e : strutt::validate(s)) {
                e.message = "at the chart corner (" + fmt(xv) + ", " + fmt(yv) + "): " + e.message;
                errors.push_back(e);
            }
            if (!errors.empty()) return errors;
            // The work bound at the slowest speed of the chart (the work grows as 1 / fm).
            const double fmLow = x.isFm() ? x.min : y.isFm() ? y.min : fm;
            if (scene.model != ModelKind::GearPair) continue;
            try {
                const PeriodicSystem sys = periodicSystem(s, fmLow);
                const MonodromyWork work = estimateMonodromyWork(sys, settings);
                if (!(work.total() <= settings.maxSteps)) {
                    const std::string field = x.isFm() ? "--x" : y.isFm() ? "--y" : "--fm";
                    errors.push_back({field, field + ": fm = " + fmt(fmLow) + " at the chart corner (" + fmt(xv) + ", " +
                                                 fmt(yv) + "): " + workLimitMessage(sys, settings, work) +
                                                 "; allowed fm >= " + fmt(fmLow * work.total() / settings.maxSteps)});
                    return errors;
                }
            } catch (const std::exception& e) {
                errors.push_back({"--fm", std::string("at the chart corner: ") + e.what()});
                return errors;
            }
        }
    return errors;
}

Scene stabilityInputs(const Scene& scene) {
    Scene out = scene;
    const Scene defaults;
    out.name = defaults.name;
    out.description = defaults.description;
    out.load = defaults.load;
    out.mesh.surfaceDeviation = defaults.mesh.surfaceDeviation;
    out.effects.contactLoss = defaults.effects.contactLoss;
    return out;
}

ChartCell evaluateCell(const std::function<PeriodicSystem()>& makeSystem, const FloquetSettings& settings) {
    try {
        // The fast path (equal to computeFloquet to within the error estimate, floquet.h).
        return detail::cellOf(computeFloquetSummary(makeSystem(), settings));
    } catch (const std::exception&) {
        ChartCell c;
        c.status = Status::Failed;
        c.logSpectralRadius = c.floquetExponent = std::numeric_limits<double>::quiet_NaN();
        c.computed = true;
        return c;
    }
}

StabilityChart computeStabilityChart(const Scene& scene, const ChartSpec& spec, const ChartRunControl& control) {
    if (const auto errors = spec.validate(scene); !errors.empty()) throw std::invalid_argument(formatErrors(errors));
    const auto start = Clock::now();
    StabilityChart chart;
    chart.x = spec.x;
    chart.y = spec.y;
    const int nx = spec.x.count, ny = spec.y.count;
    chart.cells.resize(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny));
    const Evaluator eval(scene, spec);
    SerialExecutor serial;
    Executor& exec = control.executor != nullptr ? *control.executor : serial;

    // Work units: lines of constant non-fm coordinate along the fm axis, or single cells.
    const bool lines = eval.fmLines();
    const bool alongX = !lines || spec.x.isFm();  // lines run along x (rows) unless y is fm
    const int unitCount = lines ? (alongX ? ny : nx) : nx * ny;
    const int unitLength = lines ? (alongX ? nx : ny) : 1;
    std::atomic<int> done{0};
    const int total = nx * ny;

    auto runPass = [&](int stride, bool coarse) {
        std::vector<int> units;
        for (int u = 0; u < unitCount; ++u) {
            if (coarse && (lines ? u % stride != 0 : ((u % nx) % stride != 0 || (u / nx) % stride != 0)))
                continue;
            units.push_back(u);
        }
        if (!spec.workOrder.empty()) {
            std::vector<int> ordered;
            for (int w : spec.workOrder)
                if (std::find(units.begin(), units.end(), w) != units.end()) ordered.push_back(w);
            if (ordered.size() == units.size()) units = std::move(ordered);
        }
        exec.parallelFor(static_cast<int>(units.size()), [&](int k) {
            const int u = units[static_cast<std::size_t>(k)];
            if (control.stop.stop_requested()) return;
            auto cellIndex = [&](int pos) {
                if (!lines) return u;
                return alongX ? u * nx + pos : pos * nx + u;
            };
            const detail::ChartLine* line = nullptr;
            for (int pos = 0; pos < unitLength; ++pos) {
                if (coarse && pos % stride != 0) continue;
                const int idx = cellIndex(pos);
                ChartCell& c = chart.cells[static_cast<std::size_t>(idx)];
                if (c.computed) continue;
                if (control.stop.stop_requested()) return;
                const double xv = spec.x.value(idx % nx), yv = spec.y.value(idx / nx);
                if (lines && line == nullptr) line = eval.line(u);
                c = lines ? eval.evaluate(xv, yv, line) : eval.evaluate(xv, yv, static_cast<const GearPairModel*>(nullptr));
                const int d = ++done;
                if (control.progress && (d % 64 == 0 || d == total)) control.progress(static_cast<double>(d) / total);
            }
        });
    };

    chart.refine = spec.refine;
    // Adaptive where the theory can seed narrow tongues (lines along fm); elsewhere every cell
    // is evaluated also under Auto (docs/model.md, "Adaptive charts").
    if (spec.refine == ChartRefine::Auto && lines) {
        detail::computeAdaptiveCells(chart, eval, exec, control, [&] {
            chart.seconds = seconds(start);
            if (control.partial && !control.stop.stop_requested()) control.partial(chart);
        });
    } else {
        if (spec.coarseStride > 1 && nx * ny > 64) {
            runPass(spec.coarseStride, true);
            if (control.partial && !control.stop.stop_requested()) {
                chart.computedCells = done.load();
                chart.seconds = seconds(start);
                control.partial(chart);
            }
        }
        runPass(1, false);
        chart.computedCells = done.load();
    }
    chart.seconds = seconds(start);
    if (control.stop.stop_requested()) {
        chart.status = Status::Cancelled;
        chart.message = "cancelled after " + std::to_string(chart.computedCells) + " of " + std::to_string(total) + " cells";
        eval.reportLines(chart);
        return chart;
    }
    for (const auto& c : chart.cells)
        if (c.status == Status::Failed) chart.status = Status::Failed;
    if (chart.status == Status::Failed) chart.message = "some cells failed (NaN in the CSV)";

    chart.regions = findRegions(chart, scene, eval, spec);
    if (spec.boundaries) {
        const auto bstart = Clock::now();
        BoundaryTracer(chart, eval, spec).run(chart, control);
        if (spec.probeNarrowTongues && eval.fmLines() && !control.stop.stop_requested()) {
            std::atomic<long long> probeEvaluations{0};
            chart.narrowTongues = probeNarrow(chart, eval, spec, exec, control, probeEvaluations);
            chart.narrowEvaluations = probeEvaluations.load();
            appendNarrowBoundaries(chart, spec.x.isFm());
        }
        chart.boundarySeconds = seconds(bstart);
        if (control.stop.stop_requested()) {
            chart.status = Status::Cancelled;
            chart.message = "cancelled during boundary refinement";
        }
    }
    eval.reportLines(chart);
    return chart;
}

}  // namespace strutt
