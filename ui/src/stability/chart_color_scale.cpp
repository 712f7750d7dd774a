#include "strutt/ui/stability/chart_color_scale.h"

#include <algorithm>
#include <cmath>

namespace strutt::ui {
namespace {

/// s0 = kLinearFraction times the smaller side's largest |v| (so that both the stable and the
/// unstable side get about three decades of shading), but at most kMaxDecades below the
/// largest |v| overall (a lone tiny value must not stretch the scale).
constexpr double kLinearFraction = 1e-3;
constexpr double kMaxDecades = 5;

double clamp01(double v) { return std::clamp(v, 0.0, 1.0); }

}  // namespace

ChartColorScale::ChartColorScale() : ChartColorScale(std::vector<double>{}) {}

ChartColorScale::ChartColorScale(const std::vector<double>& values) {
    double lo = 0.0, hi = 0.0;
    for (double v : values) {
        if (!std::isfinite(v)) continue;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    }
    if (lo == 0.0 && hi == 0.0) {  // no data or all neutral: a nominal range, all white
        lo = -1.0;
        hi = 1.0;
    }
    const double maxAbs = std::max(-lo, hi);
    const double smallerSide = (lo < 0.0 && hi > 0.0) ? std::min(-lo, hi) : maxAbs;
    m_s0 = std::clamp(kLinearFraction * smallerSide, std::pow(10.0, -kMaxDecades) * maxAbs,
                      kLinearFraction * maxAbs);
    m_s0 = std::max(m_s0, 1e-300);
    m_lowest = lo;
    m_highest = hi;
    // Each side saturates at its own extreme (a two-slope norm); a missing side borrows the
    // other's so that its colours stay meaningful.
    m_tPositive = hi > 0.0 ? transform(hi) : -transform(lo);
    m_tNegative = lo < 0.0 ? -transform(lo) : transform(hi);
}

ChartColorScale ChartColorScale::forChart(const StabilityChart& chart,
                                          ChartRenderOptions::Quantity quantity) {
    std::vector<double> values;
    values.reserve(chart.cells.size());
    for (const ChartCell& c : chart.cells) values.push_back(cellValue(c, quantity));
    return ChartColorScale(values);
}

double ChartColorScale::cellValue(const ChartCell& cell, ChartRenderOptions::Quantity quantity) {
    if (!cell.computed) return std::nan("");
    const double v = quantity == ChartRenderOptions::Quantity::FloquetExponent
                         ? cell.floquetExponent
                         : cell.logSpectralRadius;
    if (!std::isfinite(v)) return std::nan("");
    return cell.verdict == Verdict::Marginal ? 0.0 : v;
}

double ChartColorScale::transform(double v) const {
    return std::copysign(std::log10(1.0 + std::abs(v) / m_s0), v);
}

double ChartColorScale::inverse(double t) const {
    return std::copysign(m_s0 * (std::pow(10.0, std::abs(t)) - 1.0), t);
}

const std::vector<std::pair<double, QColor>>& ChartColorScale::palette() {
    // ColorBrewer RdBu (9 classes) with a pure white centre; the darkest classes are left out
    // so that black boundary lines stay visible on both ends.
    static const std::vector<std::pair<double, QColor>> stops = {
        {-1.0, QColor(0x21, 0x66, 0xac)}, {-0.75, QColor(0x43, 0x93, 0xc3)},
        {-0.5, QColor(0x92, 0xc5, 0xde)}, {-0.25, QColor(0xd1, 0xe5, 0xf0)},
        {0.0, QColor(0xff, 0xff, 0xff)},  {0.25, QColor(0xfd, 0xdb, 0xc7)},
        {0.5, QColor(0xf4, 0xa5, 0x82)},  {0.75, QColor(0xd6, 0x60, 0x4d)},
        {1.0, QColor(0xb2, 0x18, 0x2b)}};
    return stops;
}

QColor ChartColorScale::color(double v) const {
    if (std::isnan(v)) return {};
    return colorAtTransformed(transform(v));
}

double ChartColorScale::paletteToTransformed(double u) const {
    return u * (u >= 0.0 ? m_tPositive : m_tNegative);
}

QColor ChartColorScale::colorAtTransformed(double t) const {
    const auto& stops = palette();
    const double u = std::clamp(t / (t >= 0.0 ? m_tPositive : m_tNegative), -1.0, 1.0);
    std::size_t k = 1;
    while (k + 1 < stops.size() && stops[k].first < u) ++k;
    const auto& [u0, c0] = stops[k - 1];
    const auto& [u1, c1] = stops[k];
    const double f = clamp01((u - u0) / (u1 - u0));
    auto mix = [f](int a, int b) { return static_cast<int>(std::lround(a + f * (b - a))); };
    return {mix(c0.red(), c1.red()), mix(c0.green(), c1.green()), mix(c0.blue(), c1.blue())};
}

}  // namespace strutt::ui
