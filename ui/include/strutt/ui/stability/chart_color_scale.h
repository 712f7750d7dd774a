#pragma once
// Diverging colour scale on a symmetric log-like axis for the Floquet exponent or ln r.

#include <QColor>
#include <utility>
#include <vector>

#include "strutt/stability/chart.h"
#include "strutt/ui/stability/chart_render_options.h"

namespace strutt::ui {

/// Maps a value v (sigma or ln r) to t = sign(v) * log10(1 + |v| / s0), linear for |v| << s0
/// and logarithmic above, then to a blue-white-red palette: negative (stable) blue, ~0
/// (neutral, marginal) white, positive (unstable) red. s0 is chosen from the data: 1e-3 times
/// the smaller of the largest stable and unstable |v| (within 3 to 5 decades below the largest
/// |v|). Each side of 0 saturates at its own extreme, so weak damping next to strong
/// instabilities still reads blue; the colour bar spans the data range [min(v, 0), max(v, 0)]
/// and its tick labels are values in real units.
class ChartColorScale {
public:
    /// A scale for |v| <= 1 (used when there is no data).
    ChartColorScale();
    /// From the finite values of the data (non-finite values are ignored).
    explicit ChartColorScale(const std::vector<double>& values);

    /// The scale of the chart's computed cells for the quantity.
    [[nodiscard]] static ChartColorScale forChart(const StabilityChart& chart,
                                                  ChartRenderOptions::Quantity quantity);
    /// The value a cell is coloured by: NaN when not computed or not finite, 0 for a marginal
    /// verdict (the sign is within the error estimate), otherwise sigma or ln r.
    [[nodiscard]] static double cellValue(const ChartCell& cell,
                                          ChartRenderOptions::Quantity quantity);

    [[nodiscard]] double transform(double v) const;
    [[nodiscard]] double inverse(double t) const;
    /// Invalid QColor for NaN.
    [[nodiscard]] QColor color(double v) const;
    [[nodiscard]] QColor colorAtTransformed(double t) const;

    /// s0: values with |v| << s0 are white.
    [[nodiscard]] double linearScale() const { return m_s0; }
    /// Colour bar range (values, not transformed); lowest() <= 0 <= highest().
    [[nodiscard]] double lowest() const { return m_lowest; }
    [[nodiscard]] double highest() const { return m_highest; }
    /// t of a palette position u in [-1, 1] (u = +-1: the saturated ends).
    [[nodiscard]] double paletteToTransformed(double u) const;

    /// Palette stops as (u, colour), u in [-1, 1].
    [[nodiscard]] static const std::vector<std::pair<double, QColor>>& palette();


private:
    double m_s0 = 1e-3;
    double m_lowest = -1.0;
    double m_highest = 1.0;
    double m_tPositive = 1.0;  ///< t where red saturates
    double m_tNegative = 1.0;  ///< -t where blue saturates
};

}  // namespace strutt::ui
