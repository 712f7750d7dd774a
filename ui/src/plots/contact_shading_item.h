#pragma once
// Shaded x intervals over the whole height of a PlotChart's plot (issue #14, QT-CHARTS.md §9):
// the transient's contact-loss / back-contact / partial-contact stretches. A QAreaSeries per
// state costs 57-74 ms per paint at 139 intervals; this item paints a W x 1 ARGB coverage image
// (one texel per device pixel column of the plot) stretched over the plot, 0.25 ms, rebuilt on
// every paint from the visible runs (found by binary search). On an SVG painter it writes one
// rectangle per run instead (runs of equal state are merged by the caller), so SVG stays vector.

#include <QColor>
#include <QGraphicsItem>
#include <QImage>
#include <QVector>
#include <vector>

namespace strutt::ui::detail {

class PlotChart;

/// One shaded interval [x0, x1] (x axis units, x0 <= x1) in colour `kind` of the item.
struct ShadedRun {
    double x0 = 0, x1 = 0;
    int kind = 0;
};

class ContactShadingItem : public QGraphicsItem {
public:
    /// A child of chart (z 3.4: above the grid and the plot frame's background, below the
    /// series); colors[kind] are translucent fills (alpha as drawn over white).
    ContactShadingItem(PlotChart* chart, QVector<QColor> colors);

    /// Runs sorted by x0, not overlapping. Runs narrower than minWidth device pixels are drawn
    /// minWidth wide (as the QPainter view drew them, 0.6 px) so that short events stay visible.
    void setRuns(std::vector<ShadedRun> runs, double minWidth = 0.6);
    [[nodiscard]] const std::vector<ShadedRun>& runs() const { return m_runs; }

    /// The coverage image for `columns` device columns over the axis range [x0, x1]: texel c is
    /// the colour of the kind covering most of column c, its alpha scaled by the covered fraction.
    [[nodiscard]] QImage coverageImage(int columns, double x0, double x1) const;

    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

private:
    PlotChart* m_chart;
    QVector<QColor> m_colors;
    std::vector<ShadedRun> m_runs;
    double m_minWidth = 0.6;
};

}  // namespace strutt::ui::detail
