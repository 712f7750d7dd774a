#pragma once
// The publication look of every Strutt plot, in one place (issue #14 item 5): fonts, palette,
// pens, margins and the Qt Charts set-up every QChart needs (QT-CHARTS.md §2). Sizes are in
// scene pixels at 96 dpi: Qt Charts lays text out in scene pixels whatever the target's DPI,
// so exports scale the painter instead (plot_render.h) and stay readable at any DPI.

#include <QColor>
#include <QFont>
#include <QPen>
#include <QString>

QT_BEGIN_NAMESPACE
class QChart;
class QAbstractAxis;
QT_END_NAMESPACE

namespace strutt::ui::detail {

/// Point sizes at 96 dpi (1 pt = 4/3 px).
inline constexpr double kPlotTextPt = 9.0, kPlotTitlePt = 10.5, kPlotLegendPt = 8.5;
/// Axis titles: between the tick labels and the chart title (the QPainter charts had 9.5 / 11 / 13).
inline constexpr double kPlotAxisTitlePt = 10.0;

/// "DejaVu Sans" (the control images were made with it; any sans serif will do) at pointSize.
[[nodiscard]] QFont plotFont(double pointSize = kPlotTextPt, bool bold = false);
/// The eight-colour palette of all line plots (tab10 order).
[[nodiscard]] QColor seriesColor(int index);
/// A series pen: flat caps, never round (a 1.5 px round-cap pen paints 6x slower, QT-CHARTS §4).
[[nodiscard]] QPen seriesPen(const QColor& color, double width = 1.5, Qt::PenStyle style = Qt::SolidLine);
[[nodiscard]] QPen gridPen();
[[nodiscard]] QPen framePen();
[[nodiscard]] QColor messageColor();

/// Theme first (a theme resets pens and fonts), then no animation, no drop shadow, white square
/// background, tight margins, black bold title, Qt's legend hidden (ours is drawn in the plot).
void applyPlotStyle(QChart& chart);
/// Label and title fonts and colours, grid pen, black axis line.
void styleAxis(QAbstractAxis& axis);

/// Rich-text safe: Qt Charts titles and names are rich text ("NaN for 4.2 < x" loses "< x").
[[nodiscard]] inline QString plainText(const QString& s) { return s.toHtmlEscaped(); }

}  // namespace strutt::ui::detail
