#include "plots/plot_render.h"

#include <QChart>
#include <QGraphicsLayout>
#include <QGraphicsScene>
#include <QPaintDevice>
#include <QPaintEngine>
#include <QXYSeries>
#include <utility>
#include <vector>

namespace strutt::ui::detail {
namespace {

void activate(QChart& chart) {
    // Three passes: new tick labels change the plot width, which can change the ticks once more.
    for (int pass = 0; pass < 3; ++pass) {
        chart.layout()->invalidate();
        chart.layout()->activate();
    }
}

}  // namespace

double deviceScale(const QPainter& painter) {
    const QPaintDevice* device = painter.device();
    if (painter.paintEngine() != nullptr && painter.paintEngine()->type() == QPaintEngine::SVG) return 1.0;
    const double dpi = device != nullptr ? device->logicalDpiY() : 96.0;
    return dpi > 0 ? dpi / 96.0 : 1.0;
}

void layOutChart(QChart& chart, const QSizeF& size) {
    QGraphicsScene scene;
    scene.addItem(&chart);
    chart.setPos(0, 0);
    chart.resize(size);
    activate(chart);
    scene.removeItem(&chart);
}

void paintChart(QPainter& painter, const QRectF& target, QChart& chart) {
    if (target.isEmpty()) return;
    const double s = deviceScale(painter);
    const QSizeF logical = target.size() / s;
    QGraphicsScene scene;
    scene.addItem(&chart);
    chart.setPos(0, 0);
    chart.resize(logical);
    activate(chart);
    scene.setSceneRect(QRectF(QPointF(0, 0), logical));
    std::vector<std::pair<QXYSeries*, QPen>> restore;
    if (painter.paintEngine() != nullptr && painter.paintEngine()->type() == QPaintEngine::SVG) {
        for (QAbstractSeries* a : chart.series()) {
            auto* xy = qobject_cast<QXYSeries*>(a);
            if (xy == nullptr || xy->type() == QAbstractSeries::SeriesTypeScatter || xy->pen().style() != Qt::SolidLine)
                continue;
            restore.emplace_back(xy, xy->pen());
            QPen pen = xy->pen();
            pen.setDashPattern({1e6, 1e-6});  // Qt::CustomDashLine: one path (QT-CHARTS §3)
            xy->setPen(pen);
        }
    }
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing);
    scene.render(&painter, target, QRectF(QPointF(0, 0), logical));
    painter.restore();
    for (auto& [series, pen] : restore) series->setPen(pen);
    scene.removeItem(&chart);
}

}  // namespace strutt::ui::detail
