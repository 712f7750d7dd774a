#include "strutt/stability/chart_csv.h"

#include <cmath>

#include "strutt/scene/number_text.h"

namespace strutt {

std::string chartCsvNumber(double v) { return shortestNumberText(v); }

std::string chartGridCsv(const StabilityChart& chart) {
    // Adaptive charts add computed (1 evaluated, 0 inferred) and the sigma range; the first
    // five columns of an evaluated cell are the dense chart's row, an inferred cell writes nan
    // for r and sigma (never an interpolated value) and its block's range.
    const bool adaptive = chart.refine == ChartRefine::Auto;
    std::string s = adaptive ? "x,y,spectral_radius,floquet_exponent,stable,computed,sigma_min,sigma_max\n"
                             : "x,y,spectral_radius,floquet_exponent,stable\n";
    for (int iy = 0; iy < chart.y.count; ++iy)
        for (int ix = 0; ix < chart.x.count; ++ix) {
            const ChartCell& c = chart.at(ix, iy);
            s += chartCsvNumber(chart.x.value(ix)) + ',' + chartCsvNumber(chart.y.value(iy)) + ',';
            if (!c.computed) {
                s += adaptive ? "nan,nan,,0,nan,nan\n" : "nan,nan,\n";
                continue;
            }
            const char* stable = c.verdict == Verdict::Unstable ? "0" : "1";
            if (c.inferred) {
                s += std::string("nan,nan,") + stable + ",0," + chartCsvNumber(c.sigmaMin) + ',' +
                     chartCsvNumber(c.sigmaMax) + '\n';
                continue;
            }
            const double r = std::exp(c.logSpectralRadius);
            s += chartCsvNumber(r) + ',' + chartCsvNumber(c.floquetExponent) + ',' + stable;
            if (adaptive)
                s += ",1," + chartCsvNumber(c.floquetExponent) + ',' + chartCsvNumber(c.floquetExponent);
            s += '\n';
        }
    return s;
}

std::string chartBoundaryCsv(const StabilityChart& chart) {
    std::string s = "curve,x,y\n";
    for (std::size_t k = 0; k < chart.boundaries.size(); ++k) {
        const auto& pl = chart.boundaries[k];
        for (std::size_t i = 0; i < pl.x.size(); ++i)
            s += std::to_string(k) + ',' + chartCsvNumber(pl.x[i]) + ',' + chartCsvNumber(pl.y[i]) +
                 '\n';
    }
    return s;
}

}  // namespace strutt
