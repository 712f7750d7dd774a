#pragma once
// Views of several PlotCharts (issue #14): the export paints fresh charts built from the view's
// core result with the zoom of the charts on screen, each into its sub-rectangle, the plot lefts
// of the panels in one column aligned (QT-CHARTS.md §9), so that PNG, SVG and strutt-cli draw
// what the screen shows.

#include <QPainter>
#include <QRectF>
#include <vector>

namespace strutt::ui {
class PlotView;
}

namespace strutt::ui::detail {

class PlotChart;

/// One panel of an export: its rectangle in painter coordinates and its chart (not owned, in
/// no scene). Panels with the same column >= 0 get their plot lefts aligned.
struct PlotPanel {
    QRectF rect;
    PlotChart* chart = nullptr;
    int column = -1;
};

/// Gives fresh the visible ranges of the chart `shown` shows, when both have axes with the same
/// home ranges (the same data extent); otherwise fresh keeps its home ranges.
void copyZoom(const PlotView* shown, PlotChart& fresh);

/// Narrow charts (small panels, 200 % scaling) keep their title and axis titles whole where they
/// can: each is shrunk down to 75 % of its size to fit the chart's width (y: its height), and only
/// then elided by Qt, as the QPainter plots did. Redone whenever the chart is resized.
void fitTitles(PlotChart& chart);

/// Lays the chart of view out now at the view's size (three passes: new tick labels change the
/// plot's size), so that a grab right after a new chart (the --screenshot mode) shows it laid out.
void settle(PlotView* view);

/// Lays the panels' charts out at their logical sizes, aligns the plot lefts per column by
/// widening the left margins, and paints each with paintChart.
void paintPanels(QPainter& painter, const std::vector<PlotPanel>& panels);

}  // namespace strutt::ui::detail
