#include "strutt/ui/stability/stability_chart_renderer.h"

#include <QGraphicsScene>
#include <QPaintEngine>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "stability/stability_plot.h"

namespace strutt::ui {
namespace {

const QColor kUncomputedFill(0xe8, 0xe8, 0xe8);
const QColor kUncomputedHatch(0xb4, 0xb4, 0xb4);
const QColor kFailedFill(0xa8, 0xa8, 0xa8);
const QColor kFailedHatch(0x60, 0x60, 0x60);
const QColor kOverlayColor(0x1a, 0x1a, 0x1a);
const QColor kPreviewHatch(255, 255, 255, 120);

/// Cell edges in pixels along one axis: edge i is between cells i - 1 and i.
std::vector<double> cellEdges(const ChartAxis& axis, double (ChartLayout::*map)(double) const,
                              const ChartLayout& layout) {
    const double d = axisSpacing(axis);
    std::vector<double> edges(static_cast<std::size_t>(std::max(axis.count, 0)) + 1);
    for (std::size_t i = 0; i < edges.size(); ++i)
        edges[i] = (layout.*map)(axis.min + (static_cast<double>(i) - 0.5) * d);
    return edges;
}

/// Diagonal hatching of r on a lattice anchored at the device origin (seamless across
/// neighbouring rectangles): "/" lines x + y = k * spacing, and "\" lines x - y = k * spacing
/// when cross. Computed segments rather than pattern brushes or clipping, which the SVG
/// generator does not support.
void hatch(QPainter& p, const QRectF& r, double spacing, bool cross) {
    for (int dir = 0; dir < (cross ? 2 : 1); ++dir) {
        const double kLo = dir == 0 ? r.left() + r.top() : r.left() - r.bottom();
        const double kHi = dir == 0 ? r.right() + r.bottom() : r.right() - r.top();
        for (double k = std::ceil(kLo / spacing) * spacing; k <= kHi; k += spacing) {
            // dir 0: y = k - x, x in [k - bottom, k - top]; dir 1: y = x - k, x in [k + top, k + bottom]
            const double xa = std::max(r.left(), dir == 0 ? k - r.bottom() : k + r.top());
            const double xb = std::min(r.right(), dir == 0 ? k - r.top() : k + r.bottom());
            if (xb <= xa) continue;
            auto y = [&](double x) { return dir == 0 ? k - x : x - k; };
            p.drawLine(QPointF(xa, y(xa)), QPointF(xb, y(xb)));
        }
    }
}

enum class CellKind { Colored, Preview, Uncomputed, Failed };

/// Cells around an uncomputed one searched for a preview colour (a coarse pass with stride 4
/// leaves every cell within 2 of a computed one).
constexpr int kPreviewRadius = 3;

/// The nearest computed cell within kPreviewRadius (deterministic ties), or null.
const ChartCell* nearestComputed(const StabilityChart& chart, int ix, int iy) {
    const ChartCell* best = nullptr;
    int bestDistance = 0;
    for (int dy = -kPreviewRadius; dy <= kPreviewRadius; ++dy)
        for (int dx = -kPreviewRadius; dx <= kPreviewRadius; ++dx) {
            const int jx = ix + dx, jy = iy + dy;
            if (jx < 0 || jy < 0 || jx >= chart.x.count || jy >= chart.y.count) continue;
            const ChartCell& c = chart.at(jx, jy);
            const int d = dx * dx + dy * dy;
            if (c.computed && (best == nullptr || d < bestDistance)) {
                best = &c;
                bestDistance = d;
            }
        }
    return best;
}

/// One rectangle per cell: the path for vector targets (SVG, PDF, QPicture, printers).
void paintCellsVector(QPainter& p, const ChartLayout& layout, const StabilityChart& chart,
                      const ChartRenderOptions& o) {
    p.save();
    p.setClipRect(layout.plot);  // rasters; every rectangle is also intersected with the plot
    p.setRenderHint(QPainter::Antialiasing, false);
    p.setPen(Qt::NoPen);
    // Vector output is drawn anti-aliased by viewers, which leaves light seams between abutting
    // rectangles; there every coloured cell reaches over its +x and +y neighbours, which are
    // painted later and cover the overlap.
    const bool vector = p.paintEngine() != nullptr && p.paintEngine()->type() == QPaintEngine::SVG;
    const std::vector<double> ex = cellEdges(chart.x, &ChartLayout::toPixelX, layout);
    const std::vector<double> ey = cellEdges(chart.y, &ChartLayout::toPixelY, layout);
    const std::size_t nCells = static_cast<std::size_t>(std::max(chart.x.count, 0)) *
                               static_cast<std::size_t>(std::max(chart.y.count, 0));
    std::vector<std::pair<QRectF, CellKind>> grey;  // runs of preview / uncomputed / failed cells per row
    for (int iy = 0; iy < chart.y.count; ++iy) {
        const double y0 = std::min(ey[iy], ey[iy + 1]), y1 = std::max(ey[iy], ey[iy + 1]);
        if (y1 <= layout.plot.top() || y0 >= layout.plot.bottom()) continue;
        for (int ix = 0; ix < chart.x.count; ++ix) {
            const double x0 = std::min(ex[ix], ex[ix + 1]), x1 = std::max(ex[ix], ex[ix + 1]);
            if (x1 <= layout.plot.left() || x0 >= layout.plot.right()) continue;
            const QRectF r = QRectF(QPointF(x0, y0), QPointF(x1, y1)).intersected(layout.plot);
            const std::size_t k = static_cast<std::size_t>(iy) * static_cast<std::size_t>(chart.x.count) +
                                  static_cast<std::size_t>(ix);
            CellKind kind = CellKind::Uncomputed;
            QColor c;
            if (chart.cells.size() >= nCells && chart.cells[k].computed) {
                c = layout.colorScale.color(ChartColorScale::cellValue(chart.cells[k], o.quantity));
                kind = c.isValid() ? CellKind::Colored : CellKind::Failed;
            } else if (o.previewFill && chart.cells.size() >= nCells) {
                if (const ChartCell* source = nearestComputed(chart, ix, iy)) {
                    c = layout.colorScale.color(ChartColorScale::cellValue(*source, o.quantity));
                    if (c.isValid()) {
                        kind = CellKind::Preview;
                        p.fillRect(r, c);
                    }
                }
            }
            if (kind == CellKind::Colored) {
                if (!vector) {
                    p.fillRect(r, c);
                    continue;
                }
                const std::size_t jx = static_cast<std::size_t>(std::min(ix + 2, chart.x.count));
                const std::size_t jy = static_cast<std::size_t>(std::min(iy + 2, chart.y.count));
                p.fillRect(QRectF(QPointF(ex[static_cast<std::size_t>(ix)], ey[static_cast<std::size_t>(iy)]),
                                  QPointF(ex[jx], ey[jy])).normalized().intersected(layout.plot), c);
            } else if (!grey.empty() && grey.back().second == kind && grey.back().first.top() == r.top() &&
                       grey.back().first.right() == r.left()) {
                grey.back().first.setRight(r.right());
            } else {
                grey.emplace_back(r, kind);
            }
        }
    }
    p.setRenderHint(QPainter::Antialiasing, true);
    for (const auto& [r, kind] : grey) {
        if (kind == CellKind::Preview) {  // borrowed colour, lightly hatched: not computed yet
            p.setPen(QPen(kPreviewHatch, layout.px));
            hatch(p, r, 7 * layout.px, false);
            continue;
        }
        const bool failed = kind == CellKind::Failed;
        p.fillRect(r, failed ? kFailedFill : kUncomputedFill);
        p.setPen(QPen(failed ? kFailedHatch : kUncomputedHatch, layout.px));
        hatch(p, r, 7 * layout.px, failed);
        p.setPen(Qt::NoPen);
    }
    p.restore();
}

/// The kind and colour of cell (ix, iy), as paintCellsVector decides them.
CellKind classify(const StabilityChart& chart, const ChartColorScale& scale, const ChartRenderOptions& o,
                  bool haveCells, int ix, int iy, QColor& c) {
    if (!haveCells) return CellKind::Uncomputed;
    const ChartCell& cell = chart.at(ix, iy);
    if (cell.computed) {
        c = scale.color(ChartColorScale::cellValue(cell, o.quantity));
        return c.isValid() ? CellKind::Colored : CellKind::Failed;
    }
    if (o.previewFill) {
        if (const ChartCell* source = nearestComputed(chart, ix, iy)) {
            c = scale.color(ChartColorScale::cellValue(*source, o.quantity));
            if (c.isValid()) return CellKind::Preview;
        }
    }
    return CellKind::Uncomputed;
}

/// The plot rounded out to whole pixels: a raster clip on fractional coordinates takes the
/// antialiased (mask) path, which made every stroke and blit several times slower. The frame
/// (z 3.5) covers the fraction of a pixel drawn beyond the plot.
QRectF clipRect(const QRectF& plot) { return QRectF(plot.toAlignedRect()); }

/// The whole pixel at or before the plot's top-left corner: where a line layer starts.
QPointF layerOrigin(const QRectF& plot) { return {std::floor(plot.left()), std::floor(plot.top())}; }

/// Liang-Barsky: clips the segment a-b to r; false when nothing is left.
bool clipSegment(QPointF& a, QPointF& b, const QRectF& r) {
    double t0 = 0.0, t1 = 1.0;
    const double dx = b.x() - a.x(), dy = b.y() - a.y();
    const double pq[4][2] = {{-dx, a.x() - r.left()}, {dx, r.right() - a.x()},
                             {-dy, a.y() - r.top()}, {dy, r.bottom() - a.y()}};
    for (const auto& [pp, q] : pq) {
        if (pp == 0.0) {
            if (q < 0.0) return false;
            continue;
        }
        const double t = q / pp;
        if (pp < 0.0) t0 = std::max(t0, t);
        else t1 = std::min(t1, t);
        if (t0 > t1) return false;
    }
    const QPointF a0 = a;
    a = a0 + t0 * QPointF(dx, dy);
    b = a0 + t1 * QPointF(dx, dy);
    return true;
}

/// Douglas-Peucker: drops the points of line that lie within tol of the simplified polyline
/// (tol in device pixels; the first and last point stay).
QPolygonF simplified(const QPolygonF& line, double tol) {
    const auto n = static_cast<std::size_t>(line.size());
    if (n < 3 || tol <= 0.0) return line;
    std::vector<bool> keep(n, false);
    keep.front() = keep.back() = true;
    std::vector<std::pair<std::size_t, std::size_t>> stack{{0, n - 1}};
    const double tol2 = tol * tol;
    while (!stack.empty()) {
        const auto [a, b] = stack.back();
        stack.pop_back();
        const QPointF pa = line[static_cast<qsizetype>(a)], d = line[static_cast<qsizetype>(b)] - pa;
        const double len2 = d.x() * d.x() + d.y() * d.y();
        double worst = -1.0;
        std::size_t at = a;
        for (std::size_t i = a + 1; i < b; ++i) {
            const QPointF v = line[static_cast<qsizetype>(i)] - pa;
            double dist2;
            if (len2 > 0.0) {
                const double t = std::clamp((v.x() * d.x() + v.y() * d.y()) / len2, 0.0, 1.0);
                const QPointF e = v - t * d;
                dist2 = e.x() * e.x() + e.y() * e.y();
            } else {
                dist2 = v.x() * v.x() + v.y() * v.y();
            }
            if (dist2 > worst) {
                worst = dist2;
                at = i;
            }
        }
        if (worst > tol2) {
            keep[at] = true;
            stack.emplace_back(a, at);
            stack.emplace_back(at, b);
        }
    }
    QPolygonF out;
    for (std::size_t i = 0; i < n; ++i)
        if (keep[i]) out.append(line[static_cast<qsizetype>(i)]);
    return out;
}

/// The polyline in pixels, clipped to the plot (non-finite points break it). tol > 0: each
/// sub-path simplified to within tol pixels (raster targets: stroking cost falls with the points).
QPainterPath polylinePath(const ChartLayout& layout, const std::vector<double>& xs,
                          const std::vector<double>& ys, bool closed, double tol = 0.0) {
    QPainterPath path;
    QPolygonF sub;
    auto flush = [&] {
        if (sub.size() >= 2) path.addPolygon(simplified(sub, tol));
        sub.clear();
    };
    const std::size_t n = std::min(xs.size(), ys.size());
    auto finite = [&](std::size_t i) { return std::isfinite(xs[i]) && std::isfinite(ys[i]); };
    bool drawing = false;  // a sub-path is open and ends at penAt
    QPointF penAt;
    const std::size_t segments = closed && n > 2 ? n : (n > 0 ? n - 1 : 0);
    for (std::size_t s = 0; s < segments; ++s) {
        const std::size_t i = s, j = (s + 1) % n;
        if (!finite(i) || !finite(j)) {
            drawing = false;
            continue;
        }
        QPointF a = layout.toPixel(xs[i], ys[i]), b = layout.toPixel(xs[j], ys[j]);
        if (!clipSegment(a, b, layout.plot)) {
            drawing = false;
            continue;
        }
        if (!drawing || penAt != a) {
            flush();
            sub.append(a);
        }
        sub.append(b);
        penAt = b;
        drawing = true;
    }
    flush();
    return path;
}

/// Raster targets simplify the boundaries to within this many device pixels (invisible under
/// a 1.5 px anti-aliased pen; the 400 x 200 chart's 6 800 boundary points stroke in a fraction
/// of the time). Vector targets keep every point.
constexpr double kRasterSimplifyTolerance = 0.2;

void paintCurves(QPainter& p, const ChartLayout& layout, const StabilityChart& chart,
                 const ChartRenderOptions& o, bool raster) {
    p.save();
    p.setClipRect(raster ? clipRect(layout.plot) : layout.plot);
    p.setRenderHint(QPainter::Antialiasing, true);
    p.setBrush(Qt::NoBrush);
    if (o.drawBoundaries) {
        p.setPen(QPen(Qt::black, 1.5 * layout.px, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
        const double tol = raster ? kRasterSimplifyTolerance : 0.0;  // overlays below too
        for (const Polyline& line : chart.boundaries)
            p.drawPath(polylinePath(layout, line.x, line.y, line.closed, tol));
    }
    for (const ChartOverlayCurve& curve : o.overlays) {
        QPen pen(kOverlayColor, 1.3 * layout.px, Qt::SolidLine, Qt::FlatCap, Qt::RoundJoin);
        if (curve.dashed) pen.setDashPattern({5.0, 3.5});
        p.setPen(pen);
        std::vector<double> xs, ys;
        for (const QPointF& q : curve.points) {
            xs.push_back(q.x());
            ys.push_back(q.y());
        }
        p.drawPath(polylinePath(layout, xs, ys, false, raster ? kRasterSimplifyTolerance : 0.0));
    }
    p.restore();
}

bool sameOverlays(const QVector<ChartOverlayCurve>& a, const QVector<ChartOverlayCurve>& b) {
    if (a.size() != b.size()) return false;
    if (a.constData() == b.constData()) return true;
    for (qsizetype i = 0; i < a.size(); ++i)
        if (a[i].label != b[i].label || a[i].dashed != b[i].dashed || a[i].points != b[i].points) return false;
    return true;
}

}  // namespace

void StabilityChartRenderer::invalidateCache() const {
    m_cells.reset();
    m_cellsData = nullptr;
    m_lines.reset();
}

ChartCellImage StabilityChartRenderer::buildCellImage(const StabilityChart& chart,
                                                      ChartRenderOptions::Quantity quantity,
                                                      bool previewFill) {
    ChartRenderOptions o;
    o.quantity = quantity;
    o.previewFill = previewFill;
    const ChartColorScale s = ChartColorScale::forChart(chart, quantity);
    ChartCellImage c;
    c.cellCount = chart.cells.size();
    c.nx = chart.x.count;
    c.ny = chart.y.count;
    // Device orientation: pixel x grows with the axis value, pixel y falls with it.
    c.flipX = axisSpacing(chart.x) < 0.0;
    c.flipY = axisSpacing(chart.y) > 0.0;
    c.quantity = quantity;
    c.previewFill = previewFill;
    c.s0 = s.linearScale();
    c.lowest = s.lowest();
    c.highest = s.highest();
    const int nx = std::max(chart.x.count, 0), ny = std::max(chart.y.count, 0);
    c.image = nx > 0 && ny > 0 ? QImage(nx, ny, QImage::Format_RGB32) : QImage();
    const bool haveCells = chart.cells.size() >= static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);
    const QRgb uncomputed = kUncomputedFill.rgb(), failed = kFailedFill.rgb();
    for (int iy = 0; iy < ny && !c.image.isNull(); ++iy) {
        auto* line = reinterpret_cast<QRgb*>(c.image.scanLine(c.flipY ? ny - 1 - iy : iy));
        for (int ix = 0; ix < nx; ++ix) {
            QColor color;
            const CellKind kind = classify(chart, s, o, haveCells, ix, iy, color);
            line[c.flipX ? nx - 1 - ix : ix] = kind == CellKind::Colored || kind == CellKind::Preview ? color.rgb()
                                               : kind == CellKind::Failed                              ? failed
                                                                                                       : uncomputed;
            if (kind == CellKind::Colored) continue;
            if (!c.grey.empty() && c.grey.back().iy == iy && c.grey.back().ix1 == ix &&
                c.grey.back().kind == static_cast<int>(kind))
                c.grey.back().ix1 = ix + 1;
            else
                c.grey.push_back({iy, ix, ix + 1, static_cast<int>(kind)});
        }
    }
    return c;
}

void StabilityChartRenderer::adoptCellImage(const StabilityChart& chart,
                                            std::shared_ptr<const ChartCellImage> image) const {
    if (!image || image->cellCount != chart.cells.size() || image->nx != chart.x.count ||
        image->ny != chart.y.count || image->flipX != (axisSpacing(chart.x) < 0.0) ||
        image->flipY != (axisSpacing(chart.y) > 0.0))
        return;
    m_cells = std::move(image);
    m_cellsData = chart.cells.data();
}

const ChartCellImage& StabilityChartRenderer::cellImageFor(const StabilityChart& chart,
                                                           const ChartRenderOptions& o) const {
    const ChartColorScale s = ChartColorScale::forChart(chart, o.quantity);
    const ChartCellImage* c = m_cells.get();
    if (c != nullptr && m_cellsData == chart.cells.data() && c->cellCount == chart.cells.size() &&
        c->nx == chart.x.count && c->ny == chart.y.count && c->flipX == (axisSpacing(chart.x) < 0.0) &&
        c->flipY == (axisSpacing(chart.y) > 0.0) && c->quantity == o.quantity &&
        c->previewFill == o.previewFill && c->s0 == s.linearScale() && c->lowest == s.lowest() &&
        c->highest == s.highest())
        return *c;
    ++m_builds;
    m_cells = std::make_shared<const ChartCellImage>(buildCellImage(chart, o.quantity, o.previewFill));
    m_cellsData = chart.cells.data();
    return *m_cells;
}

ChartLineLayer StabilityChartRenderer::buildLineLayer(const ChartLayout& layout, const StabilityChart& chart,
                                                      const ChartRenderOptions& options, qreal devicePixelRatio) {
    ChartLineLayer l;
    l.chart = &chart;
    l.boundaryCount = chart.boundaries.size();
    l.plot = layout.plot;
    l.range = layout.range;
    l.px = layout.px;
    l.devicePixelRatio = devicePixelRatio > 0 ? devicePixelRatio : 1.0;
    l.drawBoundaries = options.drawBoundaries;
    l.overlays = options.overlays;
    // The layer starts on the whole pixel at or before the plot's corner (Qt Charts' plot area
    // lies on fractional pixels), so that a blit copies pixels 1:1.
    const QPointF origin = layerOrigin(layout.plot);
    const QSize size(static_cast<int>(std::ceil((layout.plot.right() - origin.x()) * l.devicePixelRatio)),
                     static_cast<int>(std::ceil((layout.plot.bottom() - origin.y()) * l.devicePixelRatio)));
    if (size.isEmpty() || layout.plot.isEmpty()) return l;
    l.image = QImage(size, QImage::Format_ARGB32_Premultiplied);
    l.image.setDevicePixelRatio(l.devicePixelRatio);
    l.image.fill(Qt::transparent);
    QPainter p(&l.image);
    p.translate(-origin);  // an integer shift
    paintCurves(p, layout, chart, options, true);
    return l;
}

bool StabilityChartRenderer::lineLayerFits(const ChartLineLayer& layer, const ChartLayout& layout,
                                           const StabilityChart& chart, const ChartRenderOptions& options,
                                           qreal devicePixelRatio) {
    return layer.chart == &chart && layer.boundaryCount == chart.boundaries.size() && layer.plot == layout.plot &&
           layer.range == layout.range && layer.px == layout.px && layer.devicePixelRatio == devicePixelRatio &&
           layer.drawBoundaries == options.drawBoundaries && sameOverlays(layer.overlays, options.overlays);
}

void StabilityChartRenderer::adoptLineLayer(std::shared_ptr<const ChartLineLayer> layer) const {
    m_lines = std::move(layer);
}

void StabilityChartRenderer::paintLines(QPainter& p, const ChartLayout& layout, const StabilityChart& chart,
                                        const ChartRenderOptions& o, bool hold) const {
    const qreal dpr = p.device() != nullptr ? p.device()->devicePixelRatioF() : 1.0;
    const ChartLineLayer* l = m_lines.get();
    const QTransform& t = p.worldTransform();
    const bool integerShift = t.type() <= QTransform::TxTranslate && t.dx() == std::round(t.dx()) &&
                              t.dy() == std::round(t.dy());
    if (l != nullptr && !l->image.isNull() && integerShift) {
        if (lineLayerFits(*l, layout, chart, o, dpr)) {
            ++m_layerBlits;
            p.drawImage(layerOrigin(layout.plot), l->image);
            return;
        }
        // The same lines for another range or plot (a zoom step, pan or resize): the layer
        // scaled to where its range lies now, when that is within a factor 2 (thicker or thinner
        // lines, none where the old range did not reach); the view replaces it with the exact
        // layer a moment later.
        ChartLineLayer same = *l;
        same.plot = layout.plot;
        same.range = layout.range;
        if (l->range.isValid() && l->plot.width() > 0 && l->plot.height() > 0 &&
            lineLayerFits(same, layout, chart, o, dpr)) {
            const QRectF full(layout.toPixel(l->range.xMin, l->range.yMax), layout.toPixel(l->range.xMax, l->range.yMin));
            const double fx = full.width() / l->plot.width(), fy = full.height() / l->plot.height();
            if (fx >= 0.5 && fx <= 2.0 && fy >= 0.5 && fy <= 2.0) {
                ++m_approximateLines;
                const QRectF visible = full.intersected(layout.plot);
                if (visible.isEmpty()) return;
                const double sx = l->image.width() / full.width(), sy = l->image.height() / full.height();
                const QRectF source((visible.left() - full.left()) * sx, (visible.top() - full.top()) * sy,
                                    visible.width() * sx, visible.height() * sy);
                p.save();
                p.setRenderHint(QPainter::SmoothPixmapTransform, true);
                p.drawImage(visible, l->image, source);
                p.restore();
                return;
            }
        }
    }
    if (hold) return;  // new content: the layer is on its way (StabilityChartView)
    ++m_directLines;
    paintCurves(p, layout, chart, o, true);
}

void StabilityChartRenderer::paintHatching(QPainter& p, const ChartLayout& layout, const StabilityChart& chart,
                                           const ChartRenderOptions& o) const {
    // The cells themselves are the HeatMapItem's image (plots/heat_map_item.h); here the runs of
    // preview, uncomputed and failed cells get their hatching over it.
    const int nx = chart.x.count, ny = chart.y.count;
    if (nx <= 0 || ny <= 0) return;
    const std::vector<double> ex = cellEdges(chart.x, &ChartLayout::toPixelX, layout);
    const std::vector<double> ey = cellEdges(chart.y, &ChartLayout::toPixelY, layout);
    // The image set on the heat map for this chart (no colour scale computed per paint).
    const ChartCellImage* c = m_cells.get();
    const ChartCellImage& cache = c != nullptr && m_cellsData == chart.cells.data() && c->nx == nx && c->ny == ny
                                      ? *c
                                      : cellImageFor(chart, o);
    p.save();
    p.setClipRect(clipRect(layout.plot));
    p.setRenderHint(QPainter::Antialiasing, true);
    for (const ChartCellImage::GreyRun& run : cache.grey) {
        const auto iy = static_cast<std::size_t>(run.iy);
        const auto ix0 = static_cast<std::size_t>(run.ix0), ix1 = static_cast<std::size_t>(run.ix1);
        const QRectF r = QRectF(QPointF(ex[ix0], ey[iy]), QPointF(ex[ix1], ey[iy + 1])).normalized().intersected(layout.plot);
        if (r.isEmpty()) continue;
        const auto kind = static_cast<CellKind>(run.kind);
        if (kind == CellKind::Preview) {  // borrowed colour, lightly hatched: not computed yet
            p.setPen(QPen(kPreviewHatch, layout.px));
            hatch(p, r, 7 * layout.px, false);
            continue;
        }
        const bool failed = kind == CellKind::Failed;
        p.setPen(QPen(failed ? kFailedHatch : kUncomputedHatch, layout.px));
        hatch(p, r, 7 * layout.px, failed);
    }
    p.restore();
}

ChartLayout StabilityChartRenderer::layout(const QRectF& target, const StabilityChart& chart,
                                           const ChartRenderOptions& options,
                                           const QPaintDevice* device) const {
    return ChartLayout::compute(target, chart, options, device);
}

void StabilityChartRenderer::paint(QPainter& painter, const QRectF& target, const StabilityChart& chart,
                                   const ChartRenderOptions& options) const {
    if (target.isEmpty()) return;
    // One chart for every target (QT-CHARTS §3): laid out at the logical size (96-dpi scene
    // pixels), the painter scaled by dpi / 96, so text and lines keep their size at any DPI.
    const double px = (options.dpi > 0 && std::isfinite(options.dpi) ? options.dpi : 96.0) / 96.0;
    const QSizeF logical = target.size() / px;
    QGraphicsScene scene;  // before the plot: the plot leaves the scene when destroyed
    StabilityPlot plot(this);
    plot.setContent(&chart, options);
    scene.addItem(&plot);
    plot.setPos(0, 0);
    plot.resize(logical);
    plot.settle();
    scene.setSceneRect(QRectF(QPointF(0, 0), logical));
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing, true);
    painter.setRenderHint(QPainter::TextAntialiasing, true);
    scene.render(&painter, target, QRectF(QPointF(0, 0), logical), Qt::IgnoreAspectRatio);
    painter.restore();
}

void StabilityChartRenderer::paintPlot(QPainter& p, const ChartLayout& layout, const StabilityChart& chart,
                                       const ChartRenderOptions& options, bool raster, bool holdLines) const {
    if (raster) {
        paintHatching(p, layout, chart, options);
        paintLines(p, layout, chart, options, holdLines);
    } else {
        paintCellsVector(p, layout, chart, options);
        paintCurves(p, layout, chart, options, false);
    }
}

}  // namespace strutt::ui
