#pragma once
// The marks of a Campbell diagram (issue #14, QT-CHARTS.md §8): one disc per spectrum bin, its
// area ~ amplitude and its colour ~ log amplitude over three decades, drawn smallest first. A
// QScatterSeries with per-point Size is misplaced in Qt 6.4.2 and one series per mark class makes
// a graphics item per point, so the marks are this item (z 4.5: above the reference lines). On
// screen the marks are cached in an image of the plot, redrawn only when the plot, its ranges or
// the device scale change (a hover repaint then costs a blit); SVG gets vector discs.

#include <QColor>
#include <QGraphicsItem>
#include <QImage>
#include <QRectF>
#include <vector>

namespace strutt::ui::detail {

class PlotChart;

struct CampbellMark {
    double x = 0, y = 0;  ///< axis units (mesh frequency, response frequency)
    double amplitude = 0; ///< > 0
};

/// Light yellow (t = 0, small) -> dark purple (t = 1, large).
[[nodiscard]] QColor campbellColor(double t);

class CampbellMarksItem : public QGraphicsItem {
public:
    /// columns: the number of speeds (marks are at most 0.35 of a speed step in radius, 2 ... 9 px).
    CampbellMarksItem(PlotChart* chart, std::vector<CampbellMark> marks, int columns);

    [[nodiscard]] const std::vector<CampbellMark>& marks() const { return m_marks; }  ///< sorted by amplitude
    [[nodiscard]] double largest() const { return m_max; }
    /// Colour of a mark (t = log10(a / floor) / 3, floor = largest / 1000) and its radius in
    /// scene pixels for the current plot width.
    [[nodiscard]] QColor colorOf(const CampbellMark& m) const;
    [[nodiscard]] double radiusOf(const CampbellMark& m) const;

    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

private:
    void paintMarks(QPainter& p) const;

    PlotChart* m_chart;
    std::vector<CampbellMark> m_marks;
    int m_columns = 1;
    double m_max = 0;
    QImage m_cache;
    QRectF m_cachePlot;
    double m_cacheKey[5] = {0, 0, 0, 0, 0};
};

}  // namespace strutt::ui::detail
