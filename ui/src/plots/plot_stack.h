#pragma once
// Plots stacked in a column (issue #14, QT-CHARTS.md §9): the left edges of their plot areas
// aligned through the left margins (Qt Charts places each plot after its own y labels, 45 vs
// 68 px), x zoom shared between panels that plot over the same x, and the column painted into
// one target for PNG / SVG with the same alignment.

#include <QPainter>
#include <QRectF>
#include <utility>
#include <vector>

QT_BEGIN_NAMESPACE
class QChart;
QT_END_NAMESPACE

namespace strutt::ui::detail {

class PlotChart;

/// Pads the left margins of the (laid-out) charts so that their plot areas start at the same x
/// (the rightmost of their natural left edges). Idempotent; re-run after the labels change.
void alignPlotLefts(const std::vector<QChart*>& charts);
/// Re-aligns the charts whenever one's plot area changes (on screen, each in its own view).
void keepPlotLeftsAligned(const std::vector<QChart*>& charts);
/// Keeps the x ranges of a and b equal (zoom and pan of either moves both).
void shareX(PlotChart& a, PlotChart& b);
/// Paints the charts one above the other into target, heights in proportion to the weights,
/// plot lefts aligned; the charts must not be in a scene.
void paintColumn(QPainter& painter, const QRectF& target, const std::vector<std::pair<QChart*, double>>& charts);

}  // namespace strutt::ui::detail
