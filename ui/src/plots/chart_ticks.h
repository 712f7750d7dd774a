#pragma once
// Axis ticks (1-2-5 steps) and locale-independent number labels for the chart layout.

#include <QString>
#include <functional>
#include <vector>

namespace strutt::ui::detail {

struct TickValues {
    std::vector<double> values;
    std::vector<QString> labels;
};

/// Ticks at multiples of a 1-2-5 step inside [lo, hi] for an axis `length` pixels long: the
/// finest step whose neighbouring labels keep `gap` pixels apart (labelExtent: a label's size
/// along the axis) and whose ticks are at least minSpacing pixels apart.
[[nodiscard]] TickValues niceTicks(double lo, double hi, double length, double minSpacing,
                                   double gap,
                                   const std::function<double(const QString&)>& labelExtent);

/// Ticks of a log10 axis over [lo, hi] (in decades, i.e. log10 of the values; whole decades
/// lo..hi): every n-th decade, n the smallest stride that keeps ticks `spacing` pixels apart on
/// an axis `length` pixels long. Values are the decades' values 10^k, labels formatDecade(k).
[[nodiscard]] TickValues decadeTicks(double lo, double hi, double length, double spacing);
/// "1", "10", "1e-5", "1e6".
[[nodiscard]] QString formatDecade(int k);

struct ScaleTicks {
    std::vector<double> major;  ///< values, ascending
    std::vector<double> minor;  ///< values
};

/// Ticks of a symmetric-log colour bar over [lowest, highest] (lowest <= 0 <= highest) with
/// linear scale s0; position(v) is the pixel coordinate of v along the bar. Labelled: 0 and
/// every n-th decade +-10^k down from the largest (n the smallest stride whose labels keep
/// minSpacing apart), each side stopping where the decades crowd towards 0; with n = 1 also
/// 5 * 10^k and 2 * 10^k between labelled decades where they fit. Unlabelled minor ticks
/// m * 10^k (m = 2..9) in decades at least minorSpan pixels long.
[[nodiscard]] ScaleTicks symlogTicks(double lowest, double highest, double s0,
                                     const std::function<double(double)>& position,
                                     double minSpacing, double minorSpan);

/// A value on a 1-2-5 axis with the decimals of the step ("0.05", "12", "-0.1" with a real
/// minus sign; scientific for very large or small steps).
[[nodiscard]] QString formatAxisValue(double v, double step);

/// A colour-bar value m * 10^k: "0.01", "-0.5", "2" or "1×10⁻⁵" below 1e-3 / from 1e4.
[[nodiscard]] QString formatScaleValue(double v);

}  // namespace strutt::ui::detail
