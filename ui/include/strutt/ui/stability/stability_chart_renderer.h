#pragma once
// The one paint routine for stability charts: the widget, PNG and SVG all draw with it.

#include <QImage>
#include <QRectF>
#include <QVector>
#include <memory>
#include <vector>

#include "strutt/stability/chart.h"
#include "strutt/ui/stability/chart_layout.h"
#include "strutt/ui/stability/chart_render_options.h"

class QPainter;
class QPaintDevice;

namespace strutt::ui {

/// The heat map of a chart as an image of one pixel per cell (device orientation: column 0 is
/// the leftmost cell, row 0 the topmost), with the runs of uncomputed / failed / preview cells
/// that are hatched over it, and what it was coloured for. Built by
/// StabilityChartRenderer::buildCellImage on any thread (a QImage, no QPixmap), e.g. on the
/// chart job's worker, and handed to a renderer with adoptCellImage().
struct ChartCellImage {
    /// A run of non-coloured cells in one row: [ix0, ix1) of row iy (chart indices).
    struct GreyRun {
        int iy = 0;
        int ix0 = 0;
        int ix1 = 0;
        int kind = 0;
        friend bool operator==(const GreyRun&, const GreyRun&) = default;
    };
    std::size_t cellCount = 0;
    int nx = 0;
    int ny = 0;
    bool flipX = false;  ///< x decreases with the cell index (image column = nx - 1 - ix)
    bool flipY = false;  ///< y increases with the cell index (image row = ny - 1 - iy)
    ChartRenderOptions::Quantity quantity = ChartRenderOptions::Quantity::FloquetExponent;
    bool previewFill = false;
    double s0 = 0.0, lowest = 0.0, highest = 0.0;  ///< the colour scale it was coloured with
    QImage image;                                 ///< nx x ny, Format_RGB32 (null when empty)
    std::vector<GreyRun> grey;
};

/// The boundaries and overlay curves of a chart stroked into a transparent
/// ARGB32_Premultiplied image of the plot area (device pixels), for one layout (plot rectangle,
/// visible range, line scale px), one set of overlays and one device pixel ratio. Built by
/// StabilityChartRenderer::buildLineLayer on any thread; a repaint with the same layout only
/// blits it.
struct ChartLineLayer {
    const void* chart = nullptr;  ///< identity of the chart it was stroked for (not owned)
    std::size_t boundaryCount = 0;
    QRectF plot;
    ChartViewRange range;
    double px = 1.0;
    qreal devicePixelRatio = 1.0;
    bool drawBoundaries = true;
    QVector<ChartOverlayCurve> overlays;
    QImage image;  ///< plot-sized (times devicePixelRatio), with that device pixel ratio
};

/// Draws a heat map of sigma (or ln r) on a diverging log-like colour scale, uncomputed cells
/// light grey hatched, failed cells grey cross-hatched, instability boundaries in black,
/// overlay curves dashed with their labels; the axes (1-2-5 ticks), title and mapping are Qt
/// Charts' (StabilityPlot), the colour bar with ticks in real units a plots/ColorBarItem.
///
/// Raster targets (widgets, QImage): the heat map is an image of x.count x y.count pixels (one
/// per cell) drawn scaled without smoothing by plots/HeatMapItem, so cells stay crisp at any zoom. The image is
/// cached in the renderer and rebuilt only when the chart's cell storage (address and size),
/// its axes' counts and directions, the colour scale, quantity or previewFill change, or after
/// invalidateCache(); a pan or zoom only re-blits. An image built elsewhere (the chart job's
/// worker) can be adopted instead. Boundaries and overlays are stroked directly unless a line
/// layer was adopted (adoptLineLayer), which is then blitted (see there). Vector
/// targets (SVG, PDF, QPicture) get one rectangle per cell and stroked vector lines, so the
/// file stays resolution-independent. Thread-compatible: one renderer (and painter) per
/// thread; the static builders are reentrant.
class StabilityChartRenderer {
public:
    /// The layout paint() uses for this target, with the font metrics of device.
    [[nodiscard]] ChartLayout layout(const QRectF& target, const StabilityChart& chart,
                                     const ChartRenderOptions& options,
                                     const QPaintDevice* device = nullptr) const;

    /// Paints the chart (a StabilityPlot, stability/stability_plot.h: Qt Charts axes and title,
    /// the heat-map item, the colour bar) into target, laid out at target / (options.dpi / 96).
    void paint(QPainter& painter, const QRectF& target, const StabilityChart& chart,
               const ChartRenderOptions& options) const;

    /// The cached cell image for chart and options (built now when the chart's cell storage,
    /// counts, colour scale, quantity or previewFill changed, or after invalidateCache()).
    [[nodiscard]] const ChartCellImage& cellImageFor(const StabilityChart& chart, const ChartRenderOptions& options) const;
    /// What the heat-map item draws besides the image, in the painter's coordinates (layout in
    /// scene pixels, px 1): on raster targets the hatching of preview / uncomputed / failed runs
    /// and the boundaries and overlays (the adopted line layer when it fits, else scaled or
    /// stroked; holdLines: left out rather than stroked); on vector targets every cell as a
    /// shape (paintCellsVector) and the stroked lines.
    void paintPlot(QPainter& painter, const ChartLayout& layout, const StabilityChart& chart,
                   const ChartRenderOptions& options, bool raster, bool holdLines) const;

    /// The heat-map image paint() draws for the chart with this quantity and previewFill (the
    /// colour scale is ChartColorScale::forChart). Any thread.
    [[nodiscard]] static ChartCellImage buildCellImage(const StabilityChart& chart,
                                                       ChartRenderOptions::Quantity quantity,
                                                       bool previewFill);
    /// Uses image (built by buildCellImage for chart's cells, possibly for a copy of chart with
    /// the same cells) as the cached cell image of chart; ignored when its counts do not fit.
    void adoptCellImage(const StabilityChart& chart, std::shared_ptr<const ChartCellImage> image) const;
    /// The cached cell image (null when none).
    [[nodiscard]] const std::shared_ptr<const ChartCellImage>& cellImage() const { return m_cells; }

    /// The boundaries (options.drawBoundaries) and options.overlays of chart stroked for layout
    /// into a transparent plot-sized image, exactly as paint() strokes them on a raster target.
    /// Any thread. The result keeps chart's address as its key, not the chart.
    [[nodiscard]] static ChartLineLayer buildLineLayer(const ChartLayout& layout, const StabilityChart& chart,
                                                       const ChartRenderOptions& options,
                                                       qreal devicePixelRatio = 1.0);
    /// True when layer was built for this chart, layout and options (and pixel ratio).
    [[nodiscard]] static bool lineLayerFits(const ChartLineLayer& layer, const ChartLayout& layout,
                                            const StabilityChart& chart, const ChartRenderOptions& options,
                                            qreal devicePixelRatio);
    /// Blits layer instead of stroking the lines while it fits the painted layout. For the same
    /// chart and overlays at another range or plot (zoom, pan, resize) the layer is drawn scaled
    /// to its range's new place when that changes its size by at most a factor 2 (an
    /// approximation until the exact layer is adopted); beyond that the lines are stroked.
    void adoptLineLayer(std::shared_ptr<const ChartLineLayer> layer) const;
    [[nodiscard]] const std::shared_ptr<const ChartLineLayer>& lineLayer() const { return m_lines; }

    /// Drops the cached cell image and line layer (needed when cells were changed in place).
    void invalidateCache() const;
    /// How often this renderer has built the cell image itself (for tests and profiling).
    [[nodiscard]] int cellImageBuilds() const { return m_builds; }
    /// Raster paints that stroked the lines directly / blitted the adopted line layer / drew it
    /// scaled for another range.
    [[nodiscard]] int directLinePaints() const { return m_directLines; }
    [[nodiscard]] int lineLayerBlits() const { return m_layerBlits; }
    [[nodiscard]] int approximateLinePaints() const { return m_approximateLines; }

private:
    void paintHatching(QPainter& p, const ChartLayout& layout, const StabilityChart& chart,
                       const ChartRenderOptions& options) const;
    void paintLines(QPainter& p, const ChartLayout& layout, const StabilityChart& chart,
                    const ChartRenderOptions& options, bool hold) const;

    mutable std::shared_ptr<const ChartCellImage> m_cells;
    mutable const void* m_cellsData = nullptr;  ///< the cell storage m_cells was made for
    mutable std::shared_ptr<const ChartLineLayer> m_lines;
    mutable int m_builds = 0;
    mutable int m_directLines = 0;
    mutable int m_layerBlits = 0;
    mutable int m_approximateLines = 0;
};

}  // namespace strutt::ui
