#pragma once
// A heat map on a QChart (issue #14, QT-CHARTS.md §7): Qt Charts has no heat-map series, so the
// cells are one image (a pixel per cell) drawn by a plain QGraphicsItem child of the chart into
// the visible part of the plot area, read from the chart's own value <-> pixel mapping at paint
// time, so the image follows resize, zoom and pan to the pixel. On vector targets (SVG) a
// callback draws the cells as shapes instead (an <image> would not scale as vectors); a second
// callback draws over the cells (hatching, lines), clipped to the plot.

#include <QGraphicsItem>
#include <QImage>
#include <QRectF>
#include <functional>

QT_BEGIN_NAMESPACE
class QChart;
class QAbstractSeries;
QT_END_NAMESPACE

namespace strutt::ui::detail {

/// The plot area of a chart and the axis range it shows, read from Qt Charts (plotArea() and
/// mapToValue() of its corners): the linear mapping Qt Charts itself uses for value axes.
struct PlotMapping {
    QRectF plot;  ///< scene pixels
    double x0 = 0, x1 = 1, y0 = 0, y1 = 1;  ///< visible range in axis units (x0 at the left, y0 at the bottom)

    [[nodiscard]] static PlotMapping of(const QChart& chart, QAbstractSeries* anchor);
    [[nodiscard]] double toPixelX(double x) const { return plot.left() + (x - x0) / (x1 - x0) * plot.width(); }
    [[nodiscard]] double toPixelY(double y) const { return plot.bottom() - (y - y0) / (y1 - y0) * plot.height(); }
    [[nodiscard]] QPointF toPixel(double x, double y) const { return {toPixelX(x), toPixelY(y)}; }
    [[nodiscard]] double toValueX(double px) const { return x0 + (px - plot.left()) / plot.width() * (x1 - x0); }
    [[nodiscard]] double toValueY(double py) const { return y0 + (plot.bottom() - py) / plot.height() * (y1 - y0); }
};

/// True for painters that rasterise (widgets, QImage); false for SVG, PDF, QPicture, printers.
[[nodiscard]] bool isRasterPainter(const QPainter& painter);

/// The cell image of a heat map, z 0.5: above the plot-area background, below grid, axes and
/// series. image: column 0 the leftmost cell, row 0 the topmost; it covers the axis rectangle
/// [xMin, xMax] x [yMin, yMax] (the outer cell edges), drawn without smoothing (crisp cells).
class HeatMapItem : public QGraphicsItem {
public:
    /// anchor: a series attached to both axes of chart (mapToValue needs one).
    HeatMapItem(QChart* chart, QAbstractSeries* anchor);

    void setImage(QImage image, double xMin, double xMax, double yMin, double yMax);
    [[nodiscard]] const QImage& image() const { return m_image; }

    /// Draws the cells on vector targets instead of the image (painter clipped to the plot).
    using Painter = std::function<void(QPainter&, const PlotMapping&)>;
    void setVectorCells(Painter painter) { m_vector = std::move(painter); }
    /// Draws over the cells on every target (painter clipped to the plot).
    void setOverlay(Painter painter) { m_overlay = std::move(painter); }

    [[nodiscard]] PlotMapping mapping() const { return PlotMapping::of(*m_chart, m_anchor); }
    /// Scene rectangle of the whole image (may reach outside the plot when zoomed).
    [[nodiscard]] QRectF imageRect() const;

    /// The plot area moved: new bounds, repaint.
    void refresh();

    [[nodiscard]] QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

private:
    QChart* m_chart;
    QAbstractSeries* m_anchor;
    QImage m_image;
    double m_xMin = 0, m_xMax = 1, m_yMin = 0, m_yMax = 1;
    Painter m_vector;
    Painter m_overlay;
};

}  // namespace strutt::ui::detail
