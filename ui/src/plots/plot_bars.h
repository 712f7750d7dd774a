#pragma once
// Bar charts on a PlotChart (issue #14, QT-CHARTS.md §1): the mesh-function harmonics (grouped
// bars, one colour per mesh function) and the mode shapes (stacked bars: positive and negative
// values in their own sets, so that each bar carries its sign's colour). Qt Charts draws the bars
// (QBarSeries / QStackedBarSeries) on the chart's own axes: the x axis is a TickAxis with
// categories (category i at x = i + 1, plot_axis.h), and Qt places bar i of a series at x = i,
// so a leading empty category puts them at Strutt's x = i + 1. The value <-> pixel mapping of
// PlotChart therefore holds for the bars too (a bar of category i, value v spans
// toPixel(i + 1 +- width / 2, 0 .. v)).

#include <QColor>
#include <QString>
#include <QVector>

QT_BEGIN_NAMESPACE
class QAbstractBarSeries;
class QGraphicsSimpleTextItem;
QT_END_NAMESPACE

namespace strutt::ui::detail {

class PlotChart;

/// One set of bars: its values per category (index i at x = i + 1) and its colour.
struct BarGroup {
    QVector<double> values;
    QColor color;
};

/// Grouped (side by side in each category) or stacked bars; width is the share of a category's
/// slot the bars of one category take together (Qt's barWidth). The bars are also added as
/// invisible points, so that the in-plot legend goes where it hides the fewest of them.
QAbstractBarSeries* addBars(PlotChart& chart, const QVector<BarGroup>& groups, bool stacked,
                            double width = 0.8);

/// The x centre of group g's bar in category index i (x = i + 1) for grouped bars of n groups.
[[nodiscard]] double groupedBarCentre(int i, int g, int n, double width = 0.8);

/// Text in the plot's top left corner (inset by pixels), kept there on resize and zoom, elided
/// to the plot's width.
QGraphicsSimpleTextItem* addCornerText(PlotChart& chart, const QString& text, double inset = 4.0);

}  // namespace strutt::ui::detail
