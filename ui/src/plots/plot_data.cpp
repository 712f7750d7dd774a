#include "plots/plot_data.h"

#include <algorithm>
#include <cmath>

#include "strutt/scene/number_text.h"

namespace strutt::ui::detail {

QString csvNumber(double v) { return QString::fromStdString(shortestNumberText(v)); }

void Extent::add(double v, bool log) {
    if (!std::isfinite(v) || (log && !(v > 0))) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
}

void Extent::add(const QVector<double>& values, bool log) {
    for (double v : values) add(v, log);
}

void axisRange(const Extent& e, const AxisSpec& spec, double& lo, double& hi) {
    double a = e.lo, b = e.hi;
    if (e.empty()) a = spec.log ? 1.0 : 0.0, b = spec.log ? 10.0 : 1.0;
    if (spec.log) {
        a = std::log10(a);
        b = std::log10(b);
        if (b - a < 1e-9) a -= 0.5, b += 0.5;
        lo = std::floor(a + 1e-9);
        hi = std::ceil(b - 1e-9);
        if (hi <= lo) hi = lo + 1;
        return;
    }
    if (spec.includeZero) a = std::min(a, 0.0), b = std::max(b, 0.0);
    if (b - a <= 1e-300 || b - a < 1e-12 * std::max(std::abs(a), std::abs(b))) {
        const double d = a == 0 ? 1.0 : 0.1 * std::abs(a);
        a -= d;
        b += d;
    }
    const double pad = spec.tight ? 0.0 : 0.04 * (b - a);
    lo = (spec.includeZero && a == 0.0) ? 0.0 : a - pad;
    hi = (spec.includeZero && b == 0.0) ? 0.0 : b + pad;
}

UnitScale unitScale(double maxAbs) {
    static const char* const prefixes[] = {"n", "µ", "m", "", "k", "M", "G"};
    if (!(maxAbs > 0) || !std::isfinite(maxAbs)) return {};
    int k = static_cast<int>(std::floor(std::log10(maxAbs) / 3.0 + 1e-9));
    k = std::clamp(k, -3, 3);
    return {std::pow(1000.0, k), QString::fromUtf8(prefixes[k + 3])};
}

}  // namespace strutt::ui::detail
