#pragma once
// Renders a QChart into any painter (screen image, PNG at any DPI, SVG), the one path for the
// GUI's export and strutt-cli's --png/--svg (QT-CHARTS.md §3): the chart is laid out at the
// target's logical size (96-dpi scene pixels: Qt Charts lays text out in scene pixels) and the
// painter scales it to the target, so text keeps its size at any DPI.

#include <QPainter>
#include <QRectF>

QT_BEGIN_NAMESPACE
class QChart;
QT_END_NAMESPACE

namespace strutt::ui::detail {

/// Device scale: logical DPI / 96 (1 on a normal screen, 2 for a 192-dpi PNG, 1 for SVG).
[[nodiscard]] double deviceScale(const QPainter& painter);

/// Paints chart, which must not be in a scene (it is added to a private one for the call and
/// taken out again), into target. On an SVG painter solid series are drawn as one path each
/// (a solid QLineSeries would be written as one <polyline> per segment).
void paintChart(QPainter& painter, const QRectF& target, QChart& chart);

/// Lays chart out at size (scene pixels) in a private scene and returns; for tests and for
/// views that read the mapping of an export-sized chart. The chart stays in no scene.
void layOutChart(QChart& chart, const QSizeF& size);

}  // namespace strutt::ui::detail
