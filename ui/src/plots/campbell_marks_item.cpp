#include "plots/campbell_marks_item.h"

#include <QPaintEngine>
#include <QPainter>
#include <algorithm>
#include <cmath>

#include "plots/plot_chart.h"

namespace strutt::ui::detail {

QColor campbellColor(double t) {
    t = std::clamp(t, 0.0, 1.0);
    const QColor stops[] = {QColor(245, 205, 70), QColor(245, 140, 60), QColor(200, 50, 90), QColor(90, 20, 120),
                            QColor(20, 10, 60)};
    const double x = t * 4.0;
    const int i = std::min(3, static_cast<int>(x));
    const double f = x - i;
    auto mix = [&](int a, int b) { return static_cast<int>(std::lround(a + (b - a) * f)); };
    return QColor(mix(stops[i].red(), stops[i + 1].red()), mix(stops[i].green(), stops[i + 1].green()),
                  mix(stops[i].blue(), stops[i + 1].blue()));
}

CampbellMarksItem::CampbellMarksItem(PlotChart* chart, std::vector<CampbellMark> marks, int columns)
    : QGraphicsItem(chart), m_chart(chart), m_marks(std::move(marks)), m_columns(std::max(1, columns)) {
    setZValue(4.5);
    std::sort(m_marks.begin(), m_marks.end(), [](const CampbellMark& a, const CampbellMark& b) { return a.amplitude < b.amplitude; });
    for (const auto& m : m_marks) m_max = std::max(m_max, m.amplitude);
    auto refresh = [this] {
        prepareGeometryChange();
        update();
    };
    QObject::connect(chart, &QChart::plotAreaChanged, chart, refresh);
    if (chart->axisX() != nullptr) {
        QObject::connect(chart->axisX(), &QCategoryAxis::rangeChanged, chart, refresh);
        QObject::connect(chart->axisY(), &QCategoryAxis::rangeChanged, chart, refresh);
    }
}

QRectF CampbellMarksItem::boundingRect() const { return m_chart->plotArea(); }

QColor CampbellMarksItem::colorOf(const CampbellMark& m) const {
    const double floor = m_max * 1e-3;
    return campbellColor(floor > 0 ? std::log10(m.amplitude / floor) / 3.0 : 0.0);
}

double CampbellMarksItem::radiusOf(const CampbellMark& m) const {
    const double rMax = std::clamp(0.35 * m_chart->plotArea().width() / m_columns, 2.0, 9.0);
    return std::max(0.9, rMax * std::sqrt(m_max > 0 ? m.amplitude / m_max : 0.0));
}

void CampbellMarksItem::paintMarks(QPainter& p) const {
    const QRectF pa = m_chart->plotArea();
    TickAxis* ax = m_chart->axisX();
    TickAxis* ay = m_chart->axisY();
    const double x0 = ax->min(), x1 = ax->max(), y0 = ay->min(), y1 = ay->max();
    const double sx = pa.width() / (x1 - x0), sy = pa.height() / (y1 - y0);
    p.setRenderHint(QPainter::Antialiasing);
    p.setPen(Qt::NoPen);
    for (const CampbellMark& m : m_marks) {
        const QPointF q(pa.left() + (m.x - x0) * sx, pa.bottom() - (m.y - y0) * sy);
        const double r = radiusOf(m);
        if (q.x() < pa.left() - r || q.x() > pa.right() + r || q.y() < pa.top() - r || q.y() > pa.bottom() + r) continue;
        p.setBrush(colorOf(m));
        p.drawEllipse(q, r, r);
    }
}

void CampbellMarksItem::paint(QPainter* p, const QStyleOptionGraphicsItem*, QWidget*) {
    if (m_chart->axisX() == nullptr || m_marks.empty()) return;
    const QRectF pa = m_chart->plotArea();
    if (pa.isEmpty()) return;
    p->save();
    p->setClipRect(pa);
    if (p->paintEngine() != nullptr && p->paintEngine()->type() == QPaintEngine::SVG) {
        paintMarks(*p);
        p->restore();
        return;
    }
    // Cached at the device resolution of this painter.
    const double scale = std::hypot(p->deviceTransform().m11(), p->deviceTransform().m12());
    const double key[5] = {m_chart->axisX()->min(), m_chart->axisX()->max(), m_chart->axisY()->min(),
                           m_chart->axisY()->max(), scale};
    if (m_cache.isNull() || m_cachePlot != pa || !std::equal(key, key + 5, m_cacheKey)) {
        const QSize size(std::max(1, static_cast<int>(std::ceil(pa.width() * scale))),
                         std::max(1, static_cast<int>(std::ceil(pa.height() * scale))));
        m_cache = QImage(size, QImage::Format_ARGB32_Premultiplied);
        m_cache.fill(Qt::transparent);
        QPainter cp(&m_cache);
        cp.scale(size.width() / pa.width(), size.height() / pa.height());
        cp.translate(-pa.topLeft());
        paintMarks(cp);
        cp.end();
        m_cachePlot = pa;
        std::copy(key, key + 5, m_cacheKey);
    }
    p->setRenderHint(QPainter::SmoothPixmapTransform, true);
    p->drawImage(pa, m_cache);
    p->restore();
}

}  // namespace strutt::ui::detail
