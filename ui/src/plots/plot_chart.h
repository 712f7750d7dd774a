#pragma once
// PlotChart: the QChart every Strutt line / scatter plot is built on (issue #14): the style of
// plot_style.h, two TickAxis axes from data extents, curves that keep their full record and reach
// Qt Charts decimated per pixel column, reference lines, text on the plot, a plot frame, the
// boxed in-plot legend (Qt's own legend cannot sit inside the plot, QT-CHARTS.md §6), a message
// in place of the plot while there is no result, and the value <-> pixel mapping that views and
// tests use. Items that Qt Charts lacks are plain QGraphicsItems parented to the chart.

#include <QChart>
#include <QLineSeries>
#include <QPen>
#include <QPointer>
#include <QScatterSeries>
#include <QString>
#include <QVector>
#include <functional>
#include <memory>
#include <vector>

#include "plots/plot_axis.h"
#include "plots/plot_data.h"

QT_BEGIN_NAMESPACE
class QGraphicsSimpleTextItem;
class QGraphicsRectItem;
QT_END_NAMESPACE

namespace strutt::ui::detail {

class PlotLegendItem;

class PlotChart : public QChart {
public:
    /// Axes from the data extents (axisRange()); title may be empty.
    PlotChart(const QString& title, const AxisSpec& x, const Extent& xData, const AxisSpec& y, const Extent& yData);
    /// A chart that shows only a centred grey message ("Computing…", an error): no axes.
    explicit PlotChart(const QString& message);
    ~PlotChart() override;

    [[nodiscard]] TickAxis* axisX() const { return m_x; }
    [[nodiscard]] TickAxis* axisY() const { return m_y; }
    [[nodiscard]] bool isMessage() const { return m_x == nullptr; }
    [[nodiscard]] QString message() const { return m_message; }

    /// A curve through (x, y) in data units. Points outside an axis' domain (non-finite, or <= 0
    /// on a log axis) break the line. Long records with ascending x are decimated to the visible
    /// range per pixel column (decimate.h), redone on zoom and resize. markerRadius > 0 adds
    /// round markers (only when the curve has at most 150 points; dense markers cost 30-130 ms).
    QLineSeries* addCurve(const QVector<double>& x, const QVector<double>& y, const QPen& pen,
                          double markerRadius = 0.0);
    /// A straight line between two points in data units (k·fm lines, tolerance lines): 2 points.
    QLineSeries* addSegment(double xa, double ya, double xb, double yb, const QPen& pen);
    /// A vertical line at x over the home y range, and a horizontal one at y over the home x range.
    QLineSeries* addVerticalLine(double x, const QPen& pen);
    QLineSeries* addHorizontalLine(double y, const QPen& pen);
    /// Unconnected markers (circles of `size` px; filled unless brush is Qt::NoBrush).
    QScatterSeries* addMarkers(const QVector<double>& x, const QVector<double>& y, const QColor& color, double size,
                               const QPen& outline = Qt::NoPen, bool filled = true);
    /// Text at a data point (offset in pixels), kept there on zoom and resize; hidden when the
    /// point leaves the plot.
    QGraphicsSimpleTextItem* addText(double x, double y, const QString& text, QPointF offset = {},
                                     const QColor& color = Qt::black);
    /// Text at the top of the plot beside a vertical line at data x ("2fm").
    QGraphicsSimpleTextItem* addTopLabel(double x, const QString& text, const QColor& color);
    /// Calls place now and after every change of the plot area or of either axis' range: for
    /// items the caller places itself (labels in rows, labels where a ray leaves the plot).
    void addPlacer(std::function<void()> place);

    /// The boxed legend, in the plot corner that hides the fewest drawn points (ties: top right,
    /// or top left when preferLeft).
    void setLegendItems(const QVector<LegendItem>& items, bool preferLeft = false);
    /// The boxed legend beside the plot, in a right margin made for it (scatter plots whose
    /// points fill every corner); entries elided to maxTextWidth pixels.
    void setLegendOutside(const QVector<LegendItem>& items, double maxTextWidth = 260);
    [[nodiscard]] const QVector<LegendItem>& legendItems() const { return m_legendItems; }
    /// The legend's box in scene pixels (empty without a legend), for tests.
    [[nodiscard]] QRectF legendRect() const;

    /// Scene pixel of a data point, and the data point under a scene pixel.
    [[nodiscard]] QPointF toPixel(double x, double y) const;
    [[nodiscard]] QPointF toValue(QPointF scenePoint) const;
    /// Both axes back to their home ranges.
    void resetZoom();
    /// Zoom by factor (< 1 zooms in) about a scene point; x and/or y.
    void zoomAbout(QPointF scenePoint, double factor, bool zoomX = true, bool zoomY = true);
    /// Data points of the curves mapped to pixels, at most `limit` of them (legend placement).
    [[nodiscard]] std::vector<QPointF> drawnPixels(std::size_t limit = 4000) const;

private:
    struct Curve {
        QPointer<QLineSeries> series;
        QVector<double> x, y;  // axis units (log10 on log axes), NaN for gaps
        bool decimate = false;
    };
    void setUp();
    void attach(QAbstractSeries* series);
    void redecimate();
    void placeItems();
    double columnsX() const;

    TickAxis* m_x = nullptr;
    TickAxis* m_y = nullptr;
    QLineSeries* m_anchor = nullptr;  // empty series on both axes: mapToPosition needs one
    QString m_message;
    std::vector<Curve> m_curves;
    std::vector<std::function<void()>> m_placers;
    QGraphicsRectItem* m_frame = nullptr;
    PlotLegendItem* m_legend = nullptr;
    QVector<LegendItem> m_legendItems;
    bool m_legendLeft = false;
};

}  // namespace strutt::ui::detail
