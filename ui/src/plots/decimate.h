#pragma once
// Min/max decimation per pixel column (issue #14, QT-CHARTS.md §4): Qt Charts maps, strokes and
// hit-tests every point of a series, visible or not (10^5 points: 31-81 ms per replace(), 11-14 ms
// per mouse move), so long records reach a series only decimated. The full record is kept by
// the caller; decimation is redone when the visible range or the plot width changes.

#include <QPointF>
#include <QVector>

namespace strutt::ui::detail {

/// Points of (x, y) (x ascending; NaN in x or y marks a gap) to draw over the visible x range
/// [x0, x1] on `columns` pixel columns: per column the first, the lowest, the highest and the
/// last point, in x order, plus one point either side of the range so the line leaves the plot
/// at the right slope. Gaps are kept as a NaN point between runs. Records with no more than four
/// points per column are returned whole (within the range plus one point either side). The drawn
/// polyline covers exactly the pixels the full one would (each column's extremes and the joins
/// between neighbouring columns).
[[nodiscard]] QVector<QPointF> decimateMinMax(const QVector<double>& x, const QVector<double>& y, double x0,
                                              double x1, int columns);

}  // namespace strutt::ui::detail
