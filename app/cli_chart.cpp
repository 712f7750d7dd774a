#include "cli_chart.h"
#include "cli_io.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <ostream>
#include <stdexcept>

#include "chart_image.h"
#include "strutt/stability/chart.h"
#include "strutt/stability/chart_csv.h"

namespace strutt::cli {
namespace {

// Shared with the GUI's export (strutt/chart_csv.h).
std::string gridCsv(const StabilityChart& chart) { return chartGridCsv(chart); }
std::string boundaryCsv(const StabilityChart& chart) { return chartBoundaryCsv(chart); }

/// Perturbation CSV -> two curves (low and high edge) per tongue label, in (fm, y).
std::vector<OverlayCurve> readOverlay(const std::string& file, const ChartSpec& spec) {
    std::ifstream in(file);
    if (!in) throw InputError("--overlay: cannot read '" + file + "'");
    if (!spec.x.isFm()) throw InputError("--overlay needs --x fm:...: perturbation edges are mesh frequencies");
    std::string line;
    std::getline(in, line);
    if (line.rfind("y,label,type,p,q,s,fm_low,fm_high", 0) != 0)
        throw InputError("--overlay '" + file + "': expected the header y,label,type,p,q,s,fm_low,fm_high of `strutt-cli perturbation`");
    std::vector<OverlayCurve> lows, highs;
    int row = 1;
    while (std::getline(in, line)) {
        ++row;
        if (line.empty()) continue;
        // Fields separated by commas; a label is quoted because it holds one ("2f3, s=1").
        std::vector<std::string> f(1);
        bool quoted = false;
        for (char ch : line) {
            if (ch == '"') {
                quoted = !quoted;
            } else if (ch == ',' && !quoted) {
                f.emplace_back();
            } else if (ch != '\r') {
                f.back() += ch;
            }
        }
        if (f.size() < 8) throw InputError("--overlay '" + file + "' row " + std::to_string(row) + ": expected 8 columns");
        double y = 0, lo = 0, hi = 0;
        const auto parse = [&](const std::string& t, double& v) {
            const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
            if (r.ec != std::errc() || r.ptr != t.data() + t.size())
                throw InputError("--overlay '" + file + "' row " + std::to_string(row) + ": '" + t + "' is not a number");
        };
        parse(f[0], y);
        parse(f[6], lo);
        parse(f[7], hi);
        auto find = [&](std::vector<OverlayCurve>& v) -> OverlayCurve& {
            for (auto& c : v)
                if (c.label == f[1]) return c;
            v.push_back({f[1], {}, {}});
            return v.back();
        };
        if (!std::isfinite(lo) || !std::isfinite(hi)) continue;  // unbounded (undamped, friction)
        OverlayCurve& l = find(lows);
        l.x.push_back(lo);
        l.y.push_back(y);
        OverlayCurve& h = find(highs);
        h.x.push_back(hi);
        h.y.push_back(y);
    }
    for (auto& h : highs) h.label.clear();  // label each tongue once
    std::vector<OverlayCurve> out = std::move(lows);
    out.insert(out.end(), highs.begin(), highs.end());
    return out;
}

}  // namespace

int runChart(const ChartOptions& o, std::ostream& out) {
    const Scene scene = loadSceneFromOptions(o.scene);
    if (o.csv.empty()) throw InputError("--csv OUT is required");
    ChartSpec spec;
    try {
        spec.x = parseChartAxis(o.x);
        spec.y = parseChartAxis(o.y);
    } catch (const std::invalid_argument& e) {
        throw InputError(std::string("--x/--y: ") + e.what());
    }
    const auto method = parseMethod(o.method);
    if (!method) throw InputError("--method '" + o.method + "' is unknown: allowed auto, peano-baker, hsu, expm, reference");
    spec.settings.method = *method;
    spec.settings.tol = o.tol;
    spec.fm = o.fm.value_or(0.0);
    spec.boundaryTolerance = o.boundaryTol;
    const auto refine = parseRefine(o.refine);
    if (!refine) throw InputError("--refine '" + o.refine + "' is unknown: allowed auto, off");
    spec.refine = *refine;
    spec.boundaries = !o.noBoundaries || !o.boundaries.empty() || !o.png.empty() || !o.svg.empty();
    if (o.threads < 0 || o.threads > 256)
        throw InputError("--threads = " + std::to_string(o.threads) + " is out of range: allowed 0 (all cores) .. 256");
    if (const auto errors = spec.validate(scene); !errors.empty()) throw InputError(formatErrors(errors));

    ThreadPoolExecutor pool(o.threads);
    ChartRunControl control;
    control.executor = &pool;
    const StabilityChart chart = computeStabilityChart(scene, spec, control);
    writeFileAtomically(o.csv, gridCsv(chart));
    if (!o.boundaries.empty()) writeFileAtomically(o.boundaries, boundaryCsv(chart));
    const std::vector<OverlayCurve> overlays = o.overlay.empty() ? std::vector<OverlayCurve>{} : readOverlay(o.overlay, spec);
    std::string imageError;
    if (!o.png.empty() && !writeChartImage(chart, scene, overlays, o.png, ImageFormat::Png, &imageError)) throw InputError(imageError);
    if (!o.svg.empty() && !writeChartImage(chart, scene, overlays, o.svg, ImageFormat::Svg, &imageError)) throw InputError(imageError);

    int unstable = 0;
    for (const auto& c : chart.cells) unstable += c.computed && c.verdict == Verdict::Unstable;
    nlohmann::ordered_json j;
    j["status"] = statusName(chart.status);
    if (!chart.message.empty()) j["message"] = chart.message;
    j["cells"] = chart.cells.size();
    j["refine"] = std::string(refineName(chart.refine));
    j["computed_cells"] = chart.computedCells;
    j["inferred_cells"] = chart.inferredCells;
    j["unstable_cells"] = unstable;
    j["threads"] = pool.concurrency();
    j["method"] = methodName(spec.settings.method);
    j["tol"] = spec.settings.tol;
    j["seconds"] = chart.seconds;
    j["boundary_seconds"] = chart.boundarySeconds;
    j["boundary_tol"] = spec.boundaryTolerance;
    j["boundary_evaluations"] = chart.boundaryEvaluations;
    j["boundary_points"] = chart.boundaryPoints;
    j["evaluations_per_boundary_point"] =
        chart.boundaryPoints > 0 ? static_cast<double>(chart.boundaryEvaluations) / chart.boundaryPoints : 0.0;
    j["narrow_tongue_evaluations"] = chart.narrowEvaluations;
    if (chart.familyLines > 0)
        j["line_families"] = {{"lines", chart.familyLines},
                              {"preparation_seconds", chart.familySeconds},
                              {"evaluations", chart.familyEvaluations},
                              {"fallbacks", chart.familyFallbacks}};
    j["boundary_polylines"] = chart.boundaries.size();
    nlohmann::ordered_json regions = nlohmann::ordered_json::array();
    for (const auto& r : chart.regions)
        regions.push_back({{"label", r.label}, {"type", r.type}, {"cells", r.cells}, {"peak_x", r.x}, {"peak_y", r.y},
                           {"peak_floquet_exponent", r.floquetExponent}, {"predicted", r.predicted}});
    j["regions"] = regions;
    j["csv"] = o.csv;
    out << j.dump(2) << '\n';
    return chart.status == Status::Failed ? kExitFailure : kExitOk;
}

}  // namespace strutt::cli
