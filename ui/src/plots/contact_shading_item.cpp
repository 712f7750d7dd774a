#include "plots/contact_shading_item.h"

#include <QPaintEngine>
#include <QPainter>
#include <algorithm>
#include <cmath>

#include "plots/plot_chart.h"

namespace strutt::ui::detail {

ContactShadingItem::ContactShadingItem(PlotChart* chart, QVector<QColor> colors)
    : QGraphicsItem(chart), m_chart(chart), m_colors(std::move(colors)) {
    setZValue(3.4);
    auto refresh = [this] {
        prepareGeometryChange();
        update();
    };
    QObject::connect(chart, &QChart::plotAreaChanged, chart, refresh);
    if (chart->axisX() != nullptr) QObject::connect(chart->axisX(), &QCategoryAxis::rangeChanged, chart, refresh);
}

void ContactShadingItem::setRuns(std::vector<ShadedRun> runs, double minWidth) {
    m_runs = std::move(runs);
    m_minWidth = minWidth;
    update();
}

QRectF ContactShadingItem::boundingRect() const { return m_chart->plotArea(); }

QImage ContactShadingItem::coverageImage(int columns, double x0, double x1) const {
    QImage image(std::max(1, columns), 1, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::transparent);
    if (columns <= 0 || !(x1 > x0) || m_runs.empty() || m_colors.isEmpty()) return image;
    const int kinds = static_cast<int>(m_colors.size());
    // Coverage per column and kind, in [0, 1].
    std::vector<float> cover(static_cast<std::size_t>(columns) * kinds, 0.0f);
    const double perUnit = columns / (x1 - x0);
    // First run that ends at or after x0 (runs are sorted and disjoint, so x1 ascends too).
    auto it = std::lower_bound(m_runs.begin(), m_runs.end(), x0,
                               [](const ShadedRun& r, double x) { return r.x1 < x; });
    for (; it != m_runs.end() && it->x0 <= x1; ++it) {
        if (it->kind < 0 || it->kind >= kinds) continue;
        double a = (it->x0 - x0) * perUnit, b = (it->x1 - x0) * perUnit;
        if (b - a < m_minWidth) b = a + m_minWidth;
        a = std::max(a, 0.0);
        b = std::min(b, static_cast<double>(columns));
        for (int c = static_cast<int>(std::floor(a)); c < columns && c < b; ++c) {
            const double covered = std::min(b, c + 1.0) - std::max(a, static_cast<double>(c));
            if (covered > 0) cover[static_cast<std::size_t>(c) * kinds + it->kind] += static_cast<float>(covered);
        }
    }
    auto* line = reinterpret_cast<QRgb*>(image.scanLine(0));
    for (int c = 0; c < columns; ++c) {
        const float* k = &cover[static_cast<std::size_t>(c) * kinds];
        int best = 0;
        float total = 0;
        for (int j = 0; j < kinds; ++j) {
            total += k[j];
            if (k[j] > k[best]) best = j;
        }
        if (total <= 0) continue;
        const QColor& col = m_colors[best];
        const int alpha = static_cast<int>(std::lround(col.alpha() * std::min(1.0f, total)));
        line[c] = qPremultiply(qRgba(col.red(), col.green(), col.blue(), alpha));
    }
    return image;
}

void ContactShadingItem::paint(QPainter* p, const QStyleOptionGraphicsItem*, QWidget*) {
    TickAxis* ax = m_chart->axisX();
    const QRectF pa = m_chart->plotArea();
    if (ax == nullptr || pa.isEmpty() || m_runs.empty()) return;
    const double x0 = ax->min(), x1 = ax->max();
    p->save();
    p->setClipRect(pa);
    if (p->paintEngine() != nullptr && p->paintEngine()->type() == QPaintEngine::SVG) {
        // Vector output: one rectangle per (merged) run.
        p->setPen(Qt::NoPen);
        const double perUnit = pa.width() / (x1 - x0);
        auto it = std::lower_bound(m_runs.begin(), m_runs.end(), x0,
                                   [](const ShadedRun& r, double x) { return r.x1 < x; });
        for (; it != m_runs.end() && it->x0 <= x1; ++it) {
            if (it->kind < 0 || it->kind >= m_colors.size()) continue;
            const double a = pa.left() + (it->x0 - x0) * perUnit;
            const double b = std::max(pa.left() + (it->x1 - x0) * perUnit, a + m_minWidth);
            p->fillRect(QRectF(QPointF(a, pa.top()), QPointF(b, pa.bottom())), m_colors[it->kind]);
        }
    } else {
        // One texel per device pixel column of the plot, stretched over its height.
        const double scale = std::hypot(p->deviceTransform().m11(), p->deviceTransform().m12());
        const int columns = std::max(1, static_cast<int>(std::lround(pa.width() * (scale > 0 ? scale : 1.0))));
        p->setRenderHint(QPainter::SmoothPixmapTransform, false);
        p->drawImage(pa, coverageImage(columns, x0, x1));
    }
    p->restore();
}

}  // namespace strutt::ui::detail
