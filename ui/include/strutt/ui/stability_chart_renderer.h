#pragma once
// The one paint routine for stability charts: the widget, PNG and SVG all draw with it.

#include <QImage>
#include <QRectF>
#include <vector>

#include "strutt/chart.h"
#include "strutt/ui/chart_layout.h"
#include "strutt/ui/chart_render_options.h"

class QPainter;
class QPaintDevice;

namespace strutt::ui {

/// Draws a heat map of sigma (or ln r) on a diverging log-like colour scale, uncomputed cells
/// light grey hatched, failed cells grey cross-hatched, instability boundaries in black,
/// overlay curves dashed with their labels, axes with 1-2-5 ticks, a colour bar with ticks in
/// real units and a title.
///
/// Raster targets (widgets, QImage): the heat map is an image of x.count x y.count pixels (one
/// per cell) drawn scaled without smoothing, so cells stay crisp at any zoom. The image is
/// cached in the renderer and rebuilt only when the chart's cell storage (address and size),
/// its axes' counts and directions, the colour scale, quantity or previewFill change, or after
/// invalidateCache(); a pan or zoom only re-blits. Vector targets (SVG, PDF, QPicture) get one
/// rectangle per cell, so the file stays resolution-independent. Thread-compatible: one
/// renderer (and painter) per thread.
class StabilityChartRenderer {
public:
    /// The layout paint() uses for this target, with the font metrics of device.
    [[nodiscard]] ChartLayout layout(const QRectF& target, const StabilityChart& chart,
                                     const ChartRenderOptions& options,
                                     const QPaintDevice* device = nullptr) const;

    void paint(QPainter& painter, const QRectF& target, const StabilityChart& chart,
               const ChartRenderOptions& options) const;
    /// Paint with a layout computed before (by layout() for the same chart and options).
    void paint(QPainter& painter, const ChartLayout& chartLayout, const StabilityChart& chart,
               const ChartRenderOptions& options) const;

    /// Drops the cached cell image (needed only when cells were changed in place).
    void invalidateCache() const;
    /// How often the cell image has been built (for tests and profiling).
    [[nodiscard]] int cellImageBuilds() const { return m_builds; }

private:
    /// A run of non-coloured cells in one row: [ix0, ix1) of row iy, hatched over the image.
    struct GreyRun {
        int iy = 0;
        int ix0 = 0;
        int ix1 = 0;
        int kind = 0;
    };
    struct CellCache {
        const void* cells = nullptr;
        std::size_t cellCount = 0;
        int nx = 0;
        int ny = 0;
        bool flipX = false;
        bool flipY = false;
        ChartRenderOptions::Quantity quantity = ChartRenderOptions::Quantity::FloquetExponent;
        bool previewFill = false;
        double s0 = 0.0, lowest = 0.0, highest = 0.0;
        QImage image;  ///< nx x ny, in device orientation (column 0 = leftmost cell)
        std::vector<GreyRun> grey;
    };

    const CellCache& cellCache(const ChartLayout& layout, const StabilityChart& chart,
                               const ChartRenderOptions& options, bool flipX, bool flipY) const;
    void paintCellsImage(QPainter& p, const ChartLayout& layout, const StabilityChart& chart,
                         const ChartRenderOptions& options) const;

    mutable CellCache m_cache;
    mutable bool m_cacheValid = false;
    mutable int m_builds = 0;
};

}  // namespace strutt::ui
