#pragma once
// PlotView: the interactive QChartView of every line plot (issue #14 item 3), with the gestures
// of the stability chart: wheel zoom about the cursor (Shift: y only, Ctrl: x only), left drag
// pans, Shift + left drag zooms to a rubber band, double click resets the zoom, a click picks
// the point under the cursor, hovering shows a read-out, right click opens "Reset zoom",
// "Copy image" and "Export…". Animations off; the chart is a detail::PlotChart.

#include <QChartView>
#include <QPointF>
#include <QString>
#include <functional>

QT_BEGIN_NAMESPACE
class QGraphicsSimpleTextItem;
class QGraphicsRectItem;
class QRubberBand;
QT_END_NAMESPACE

namespace strutt::ui {
namespace detail {
class PlotChart;
}

class PlotView : public QChartView {
    Q_OBJECT
public:
    explicit PlotView(QWidget* parent = nullptr);
    ~PlotView() override;

    /// Shows chart (owned from now on; the previous chart is deleted). Keeps the zoom when
    /// keepZoom and the new chart has the same axes' home ranges.
    void setPlotChart(detail::PlotChart* chart, bool keepZoom = false);
    [[nodiscard]] detail::PlotChart* plotChart() const { return m_chart; }

    /// The read-out text for a data point under the cursor (default: "x = …, y = …" with the
    /// axis titles); an empty text hides the read-out.
    using Readout = std::function<QString(const detail::PlotChart&, QPointF value)>;
    void setReadout(Readout readout) { m_readout = std::move(readout); }
    [[nodiscard]] QString readoutText() const;

    /// Data value under a widget position (viewport coordinates).
    [[nodiscard]] QPointF valueAt(QPointF viewportPos) const;
    /// Viewport position of a data value.
    [[nodiscard]] QPointF positionOf(QPointF value) const;

public slots:
    void resetZoom();
    void copyImage();

signals:
    void hovered(QPointF value);
    void picked(QPointF value);
    void exportRequested();
    void zoomChanged();

protected:
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void contextMenuEvent(QContextMenuEvent* event) override;
    void leaveEvent(QEvent* event) override;

private:
    void showReadout(QPointF viewportPos);
    void hideReadout();
    [[nodiscard]] bool inPlot(QPointF viewportPos) const;

    detail::PlotChart* m_chart = nullptr;
    Readout m_readout;
    QGraphicsSimpleTextItem* m_readoutText = nullptr;
    QGraphicsRectItem* m_readoutBox = nullptr;
    QRubberBand* m_band = nullptr;
    bool m_pressed = false, m_panning = false, m_banding = false;
    QPointF m_pressPos, m_lastPos;
    QString m_readoutString;
};

}  // namespace strutt::ui
