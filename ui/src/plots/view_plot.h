#pragma once
// Shared painting for the result views (mesh, modes, accuracy, response, sweep): one plot
// frame (title, axes with ticks and labels, grid) whose data-to-pixel mapping the views use to
// draw curves, bars, shading and markers on top, plus a legend. Sizes follow the paint
// device's logical DPI (screen, PNG at any DPI, SVG), so exports stay readable.

#include <QColor>
#include <QFont>
#include <QPainter>
#include <QPen>
#include <QRectF>
#include <QString>
#include <QVector>
#include <limits>
#include <string>
#include <utility>

#include "plots/plot_data.h"
#include "plots/plot_render.h"
#include "plots/plot_style.h"

namespace strutt::ui::detail {


/// The views' text font (9 pt on the painter's device), optionally bold / scaled.
[[nodiscard]] QFont plotFont(const QPainter& painter, double relativeSize = 1.0, bool bold = false);


/// A laid-out plot: map() converts data to device coordinates inside target.
struct PlotFrame {
    QRectF target, plot;
    double scale = 1.0;
    bool logX = false, logY = false;
    double x0 = 0, x1 = 1, y0 = 0, y1 = 1;  ///< axis ranges in transformed units (log10 when log)
    [[nodiscard]] bool okX(double v) const;
    [[nodiscard]] bool okY(double v) const;
    [[nodiscard]] double px(double x) const;
    [[nodiscard]] double py(double y) const;
    [[nodiscard]] QPointF map(double x, double y) const { return {px(x), py(y)}; }
    /// Data value at the bottom / top edge of the plot (untransformed).
    [[nodiscard]] double yBottom() const;
    [[nodiscard]] double yTop() const;
    [[nodiscard]] double xLeft() const;
    [[nodiscard]] double xRight() const;
    /// Device points drawn so far (curves, bar tops): the legend goes where it hides fewest.
    mutable QVector<QPointF> drawn;
    void noteDrawn(QPointF q) const { drawn.push_back(q); }
};

/// Fills target white, lays out and paints title, grid, frame, ticks and axis labels.
/// Linear axes get 1-2-5 ticks, log axes decades. An empty extent becomes [0, 1].
PlotFrame paintFrame(QPainter& painter, const QRectF& target, const QString& title, const AxisSpec& x,
                     Extent xData, const AxisSpec& y, Extent yData);

/// A polyline through the finite points (gaps where a point is not drawable), clipped to the
/// plot; optional round markers of radius markerRadius (device-scaled).
void drawCurve(QPainter& painter, const PlotFrame& frame, const QVector<double>& x, const QVector<double>& y,
               const QPen& pen, double markerRadius = 0.0);

/// A boxed legend in the plot corner that hides the fewest drawn points (ties: top right, or
/// top left when preferLeft).
void drawLegend(QPainter& painter, const PlotFrame& frame, const QVector<LegendItem>& items, bool preferLeft = false);

/// Centred grey text for "no result yet" / errors.
void paintMessage(QPainter& painter, const QRectF& target, const QString& text);


}  // namespace strutt::ui::detail
