#pragma once
// Interactive stability chart: hover read-out, click, wheel zoom and drag pan.

#include <QMetaType>
#include <QPointF>
#include <QThreadPool>
#include <QTimer>
#include <QWidget>
#include <memory>
#include <optional>

#include "strutt/stability/chart.h"
#include "strutt/ui/stability/chart_layout.h"
#include "strutt/ui/stability/chart_render_options.h"
#include "strutt/ui/stability/stability_chart_renderer.h"

namespace strutt::ui {

/// Paints a StabilityChart with StabilityChartRenderer (the same picture as the PNG/SVG export)
/// and maps mouse positions with the renderer's layout. Wheel zooms about the cursor (Ctrl: x
/// only, Shift: y only), left drag pans, double click (or Reset zoom in the context menu) shows the whole chart. The visible range
/// never leaves the chart and never gets narrower than one cell.
///
/// Latency (issue #5): a new chart or new options are shown once their boundary and overlay
/// line layer has been stroked on a background thread (StabilityChartRenderer::buildLineLayer,
/// at most kHoldMs; meanwhile the previous picture stays), so that paint only blits images. A
/// zoom, pan or resize repaints at once, with the old layer scaled (zoom steps up to 2x) or the
/// lines stroked, and then prepares the exact layer in the background and repaints with it.
/// GUI thread only.
class StabilityChartView : public QWidget {
    Q_OBJECT

public:
    explicit StabilityChartView(QWidget* parent = nullptr);
    /// Waits for a line-layer job still running (it only reads its own copies).
    ~StabilityChartView() override;

    /// Keeps the visible range when the axes are unchanged (progressive results of one run),
    /// else shows the whole chart.
    void setChart(strutt::StabilityChart chart);
    /// The same without a copy: the view shares the (immutable) chart; null shows an empty chart.
    /// cellImage: the chart's heat map made elsewhere (ChartResult::cellImage; also valid for a
    /// copy of its chart with the same cells), adopted by the renderer instead of building it.
    void setChart(std::shared_ptr<const strutt::StabilityChart> chart,
                  std::shared_ptr<const ChartCellImage> cellImage = {});
    [[nodiscard]] const strutt::StabilityChart& chart() const { return *m_chart; }
    [[nodiscard]] const std::shared_ptr<const strutt::StabilityChart>& sharedChart() const { return m_chart; }
    /// The renderer with its cached cell image (rebuilt when the chart or the colouring changes).
    [[nodiscard]] const StabilityChartRenderer& renderer() const { return m_renderer; }

    /// options.viewRange becomes the visible range (clamped); options.size is not used.
    void setOptions(const ChartRenderOptions& options);
    [[nodiscard]] const ChartRenderOptions& options() const { return m_options; }

    /// Clamped to the chart; an invalid range shows the whole chart.
    void setViewRange(const ChartViewRange& range);
    /// The visible range (always valid).
    [[nodiscard]] ChartViewRange viewRange() const;
    void resetView();

    /// True while a new chart or new options wait for their line layer before being painted.
    [[nodiscard]] bool isPreparing() const { return m_holding; }
    /// The longest wait for the line layer before the picture is painted with stroked lines.
    static constexpr int kHoldMs = 250;

    /// The layout of the current picture in widget coordinates.
    [[nodiscard]] const ChartLayout& chartLayout() const;

    [[nodiscard]] QSize sizeHint() const override;
    [[nodiscard]] QSize minimumSizeHint() const override;

signals:
    /// Mouse over a cell of the chart (axis coordinates of the cursor and that cell).
    void cellHovered(double x, double y, const strutt::ChartCell& cell);
    /// Click (press and release without dragging) inside the plot, in axis coordinates; sent
    /// once the double-click interval has passed without a second click.
    void pointClicked(double x, double y);
    void viewRangeChanged(const strutt::ui::ChartViewRange& range);

protected:
    void paintEvent(QPaintEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void contextMenuEvent(QContextMenuEvent* event) override;

private:
    [[nodiscard]] ChartViewRange clamped(ChartViewRange range) const;
    void applyViewRange(const ChartViewRange& range);
    void invalidateLayout();
    /// New chart or options: the repaint waits for the line layer (at most kHoldMs).
    void contentChanged();
    /// Starts stroking the line layer of the current picture off the GUI thread (one job at a
    /// time; a stale result is dropped and the job restarted).
    void prepareLineLayer();
    void release();

    std::shared_ptr<const strutt::StabilityChart> m_chart;  ///< never null
    ChartRenderOptions m_options;
    StabilityChartRenderer m_renderer;
    mutable std::optional<ChartLayout> m_layout;
    bool m_pressed = false;
    bool m_panning = false;
    QPointF m_pressPosition;
    ChartViewRange m_pressRange;
    bool m_holding = false;   ///< the repaint of new content waits for its line layer
    bool m_layerJob = false;  ///< a line-layer job is running
    bool m_approximate = false;  ///< the last paint drew the line layer scaled (view changed)
    quint64 m_pictureGeneration = 0;  ///< counts changes of chart, options, range and size
    QTimer m_prepareTimer;    ///< zero timer: setChart + setOptions start one job
    QTimer m_holdTimer;       ///< ends the wait after kHoldMs
    QThreadPool m_pool;       ///< one thread for line layers (not behind a chart's cells)
    /// A click waits for the double-click interval: a double click (reset) cancels it, so it
    /// never also counts as a click.
    QTimer m_clickTimer;
    QPointF m_clickAt;  ///< axis coordinates of the pending click
};

}  // namespace strutt::ui

Q_DECLARE_METATYPE(strutt::ChartCell)
Q_DECLARE_METATYPE(strutt::ui::ChartViewRange)
