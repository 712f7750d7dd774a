#pragma once
// A hand-made stability chart for the UI tests: no Floquet computation, an analytic sigma with
// one unstable tongue, its exact boundary and a dashed overlay.

#include <QImage>
#include <algorithm>
#include <cmath>

#include "strutt/stability/chart.h"
#include "strutt/ui/stability/chart_render_options.h"

namespace strutt::ui::test {

/// sigma = -0.02 + 0.4 y - 0.1 |x - 3|: unstable inside the tongue |x - 3| < 4 y - 0.2 whose tip
/// is at (3, 0.05); stable (blue) elsewhere.
inline double syntheticSigma(double x, double y) { return -0.02 + 0.4 * y - 0.1 * std::abs(x - 3.0); }
inline double syntheticBoundaryY(double x) { return (std::abs(x - 3.0) + 0.2) / 4.0; }

/// Cells with ix >= kUncomputedX and iy >= kUncomputedY are not computed (hatched).
constexpr int kUncomputedX = 36;
constexpr int kUncomputedY = 27;

inline StabilityChart syntheticChart() {
    StabilityChart chart;
    chart.x = ChartAxis{"fm", 1.0, 5.0, 40};
    chart.y = ChartAxis{"mesh.epsilon", 0.0, 0.3, 30};
    chart.cells.resize(40 * 30);
    for (int iy = 0; iy < chart.y.count; ++iy)
        for (int ix = 0; ix < chart.x.count; ++ix) {
            ChartCell& c = chart.cells[static_cast<std::size_t>(iy * chart.x.count + ix)];
            if (ix >= kUncomputedX && iy >= kUncomputedY) continue;
            const double x = chart.x.value(ix), s = syntheticSigma(x, chart.y.value(iy));
            c.computed = true;
            c.floquetExponent = s;
            c.logSpectralRadius = s / x;  // period 1 / fm
            c.verdict = s > 1e-9 ? Verdict::Unstable : s < -1e-9 ? Verdict::Stable : Verdict::Marginal;
            ++chart.computedCells;
        }
    Polyline tongue;
    for (int k = 0; k <= 40; ++k) {
        const double x = 2.0 + 2.0 * k / 40.0;
        tongue.x.push_back(x);
        tongue.y.push_back(syntheticBoundaryY(x));
    }
    chart.boundaries.push_back(tongue);
    return chart;
}

inline ChartRenderOptions syntheticOptions() {
    ChartRenderOptions o;
    o.title = QStringLiteral("Synthetic tongue (test chart)");
    o.xLabel = QStringLiteral("Mesh frequency f\u2098");
    o.yLabel = QStringLiteral("Stiffness variation \u03b5");
    ChartOverlayCurve pert;
    pert.label = QStringLiteral("multiple scales");
    for (int k = 0; k <= 48; ++k) {
        const double x = 1.8 + 2.4 * k / 48.0;
        pert.points.append(QPointF(x, (std::abs(x - 3.0) + 0.12) / 4.4));
    }
    o.overlays.append(pert);
    return o;
}

inline int maxChannelDifference(QRgb a, QRgb b) {
    return std::max({std::abs(qRed(a) - qRed(b)), std::abs(qGreen(a) - qGreen(b)),
                     std::abs(qBlue(a) - qBlue(b))});
}

}  // namespace strutt::ui::test
