#include "plots/heat_map_item.h"

#include <QAbstractSeries>
#include <QChart>
#include <QPaintEngine>
#include <QPainter>
#include <QValueAxis>

namespace strutt::ui::detail {

PlotMapping PlotMapping::of(const QChart& chart, QAbstractSeries* anchor) {
    PlotMapping m;
    m.plot = chart.plotArea();
    auto& c = const_cast<QChart&>(chart);  // mapToValue is not const in Qt 6.4
    const QPointF lo = c.mapToValue(m.plot.bottomLeft(), anchor), hi = c.mapToValue(m.plot.topRight(), anchor);
    m.x0 = lo.x();
    m.y0 = lo.y();
    m.x1 = hi.x();
    m.y1 = hi.y();
    // The range itself from the value axes (mapToValue(corner) is it up to rounding).
    for (QAbstractAxis* a : anchor->attachedAxes())
        if (const auto* v = qobject_cast<const QValueAxis*>(a)) {
            if (v->orientation() == Qt::Horizontal) m.x0 = v->min(), m.x1 = v->max();
            else m.y0 = v->min(), m.y1 = v->max();
        }
    if (!(m.x1 != m.x0)) m.x1 = m.x0 + 1;
    if (!(m.y1 != m.y0)) m.y1 = m.y0 + 1;
    return m;
}

bool isRasterPainter(const QPainter& painter) {
    const QPaintEngine* e = painter.paintEngine();
    if (e == nullptr) return false;
    return e->type() == QPaintEngine::Raster || e->type() == QPaintEngine::OpenGL ||
           e->type() == QPaintEngine::OpenGL2;
}

HeatMapItem::HeatMapItem(QChart* chart, QAbstractSeries* anchor)
    : QGraphicsItem(chart), m_chart(chart), m_anchor(anchor) {
    setZValue(0.5);
    setFlag(QGraphicsItem::ItemUsesExtendedStyleOption, false);
}

void HeatMapItem::setImage(QImage image, double xMin, double xMax, double yMin, double yMax) {
    m_image = std::move(image);
    m_xMin = xMin;
    m_xMax = xMax;
    m_yMin = yMin;
    m_yMax = yMax;
    update();
}

void HeatMapItem::refresh() {
    prepareGeometryChange();
    update();
}

QRectF HeatMapItem::boundingRect() const { return m_chart->plotArea(); }

QRectF HeatMapItem::imageRect() const {
    const PlotMapping m = mapping();
    return QRectF(m.toPixel(m_xMin, m_yMax), m.toPixel(m_xMax, m_yMin)).normalized();
}

void HeatMapItem::paint(QPainter* p, const QStyleOptionGraphicsItem*, QWidget*) {
    const PlotMapping m = mapping();
    if (m.plot.isEmpty()) return;
    p->save();
    // Rounded out to whole pixels on raster targets: a fractional clip takes the antialiased
    // (mask) path, several times slower for every blit and stroke under it.
    p->setClipRect(isRasterPainter(*p) ? QRectF(m.plot.toAlignedRect()) : m.plot);
    p->setRenderHint(QPainter::Antialiasing, false);
    if (!isRasterPainter(*p) && m_vector) {
        m_vector(*p, m);
    } else if (!m_image.isNull()) {
        // QT-CHARTS §7: only the visible part of the image, so deep zooms stay cheap and never
        // scale to huge coordinates; nearest-neighbour sampling keeps every cell one block.
        const QRectF full = QRectF(m.toPixel(m_xMin, m_yMax), m.toPixel(m_xMax, m_yMin)).normalized();
        const QRectF vis = full.intersected(m.plot);
        if (!vis.isEmpty() && full.width() > 0 && full.height() > 0) {
            const double sx = m_image.width() / full.width(), sy = m_image.height() / full.height();
            p->setRenderHint(QPainter::SmoothPixmapTransform, false);
            p->drawImage(vis, m_image,
                         QRectF((vis.left() - full.left()) * sx, (vis.top() - full.top()) * sy, vis.width() * sx,
                                vis.height() * sy));
        }
    }
    if (m_overlay) m_overlay(*p, m);
    p->restore();
}

}  // namespace strutt::ui::detail
