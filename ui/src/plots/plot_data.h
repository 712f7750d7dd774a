#pragma once
// The plain data of every plot: extents, axis specifications, legend entries, unit scales and
// CSV numbers. No Qt Charts here, so core-result adapters and tests use them cheaply.

#include <QColor>
#include <QString>
#include <QVector>
#include <limits>
#include <utility>

namespace strutt::ui::detail {

/// Shortest round-trip decimal ('.' separator, locale independent; "nan", "inf", "-inf"), the
/// same numbers strutt-cli writes.
[[nodiscard]] QString csvNumber(double v);

/// Running min/max of the data shown on one axis.
struct Extent {
    double lo = std::numeric_limits<double>::infinity();
    double hi = -std::numeric_limits<double>::infinity();
    void add(double v, bool log = false);
    void add(const QVector<double>& values, bool log = false);
    [[nodiscard]] bool empty() const { return !(lo <= hi); }
};

struct AxisSpec {
    QString label;  ///< with units, e.g. "time t (s)"
    bool log = false;
    bool includeZero = false;  ///< linear axes: widen the range to contain 0
    bool tight = false;        ///< linear axes: no 4 % padding
    /// x axis only: category names at x = 1, 2, ... instead of numeric ticks.
    QVector<QString> categories;
};

[[nodiscard]] inline AxisSpec axis(QString label, bool log = false, bool includeZero = false, bool tight = false) {
    AxisSpec a;
    a.label = std::move(label);
    a.log = log;
    a.includeZero = includeZero;
    a.tight = tight;
    return a;
}

/// The axis range shown for data extent e (in axis units: log10 of the values on a log axis):
/// log axes whole decades; linear axes 4 % padding unless tight, 0 included when asked; an empty
/// extent becomes [0, 1] (log: [1, 10]); a zero-width extent is widened.
void axisRange(const Extent& e, const AxisSpec& spec, double& lo, double& hi);

/// One entry of the in-plot legend (plot_chart.h draws it where it hides the fewest points).
struct LegendItem {
    enum Kind { Line, Dashed, Box, Marker, Text };
    QString text;
    QColor color;
    Kind kind = Line;
};

/// Engineering scale for an axis: the power of 1000 that brings maxAbs into [1, 1000), its SI
/// prefix ("µ", "m", "", "k", "M", "G") and factor (value / factor is shown).
struct UnitScale {
    double factor = 1.0;
    QString prefix;
};
[[nodiscard]] UnitScale unitScale(double maxAbs);

}  // namespace strutt::ui::detail
