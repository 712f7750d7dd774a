#include "plots/plot_chart.h"

#include <QFontMetricsF>
#include <QGraphicsRectItem>
#include <QGraphicsSimpleTextItem>
#include <QPainter>
#include <algorithm>
#include <cmath>
#include <limits>

#include "plots/decimate.h"
#include "plots/plot_style.h"

namespace strutt::ui::detail {

/// The boxed in-plot legend (Qt's own legend cannot sit inside the plot, QT-CHARTS §6), as an
/// item over the plot (z 5.5), in the corner that hides the fewest drawn points.
class PlotLegendItem : public QGraphicsItem {
public:
    explicit PlotLegendItem(PlotChart* chart) : QGraphicsItem(chart), m_chart(chart) { setZValue(5.5); }
    QRectF boundingRect() const override { return m_outside ? m_chart->rect() : m_chart->plotArea(); }
    /// Width of the box for items (text elided to maxText).
    static double boxWidth(const QVector<LegendItem>& items, double maxText) {
        const QFontMetricsF fm(plotFont(kPlotLegendPt));
        double width = 0;
        for (const auto& item : items) width = std::max(width, fm.horizontalAdvance(item.text));
        return std::min(width, maxText) + 36;
    }
    QRectF box() const {
        const auto& items = m_chart->legendItems();
        if (items.isEmpty()) return {};
        const QFontMetricsF fm(plotFont(kPlotLegendPt));
        const double row = fm.height() * 1.25;
        const QRectF plot = m_chart->plotArea();
        double width = 0;
        for (const auto& item : items) width = std::max(width, fm.horizontalAdvance(item.text));
        width = std::min(width, std::max(20.0, plot.width() - 52));  // elided in narrow plots
        const double bw = width + 36, bh = items.size() * row + 6;
        if (m_outside) {  // beside the plot, in the right margin that setLegendItems made
            width = std::min(width, std::max(20.0, m_chart->rect().right() - plot.right() - 54));
            m_textWidth = width;
            return QRectF(plot.right() + 12, plot.top(), width + 36, bh);
        }
        const double xl = plot.left() + 8, xr = plot.right() - bw - 8, yt = plot.top() + 8, yb = plot.bottom() - bh - 8;
        const QPointF corners[] = {m_left ? QPointF(xl, yt) : QPointF(xr, yt), m_left ? QPointF(xr, yt) : QPointF(xl, yt),
                                   m_left ? QPointF(xl, yb) : QPointF(xr, yb), m_left ? QPointF(xr, yb) : QPointF(xl, yb)};
        const std::vector<QPointF> drawn = m_chart->drawnPixels();
        QRectF best;
        long fewest = -1;
        for (const QPointF& c : corners) {
            const QRectF candidate(c, QSizeF(bw, bh));
            const QRectF grown = candidate.adjusted(-4, -4, 4, 4);
            long hidden = 0;
            for (const QPointF& q : drawn) hidden += grown.contains(q) ? 1 : 0;
            if (fewest < 0 || hidden < fewest) fewest = hidden, best = candidate;
        }
        m_textWidth = width;
        return best;
    }
    void paint(QPainter* p, const QStyleOptionGraphicsItem*, QWidget*) override {
        const auto& items = m_chart->legendItems();
        // The corner search maps up to 4,000 drawn points: once per layout, not per paint.
        if (!m_boxValid) m_box = box(), m_boxValid = true;
        const QRectF b = m_box;
        if (b.isEmpty()) return;
        p->save();
        p->setRenderHint(QPainter::Antialiasing);
        const QFont font = plotFont(kPlotLegendPt);
        const QFontMetricsF fm(font);
        const double row = fm.height() * 1.25;
        p->setFont(font);
        p->setPen(QPen(QColor(170, 170, 170), 1.0));
        p->setBrush(QColor(255, 255, 255, 235));
        p->drawRect(b);
        for (int i = 0; i < items.size(); ++i) {
            const auto& item = items[i];
            const double yy = b.top() + 3 + row * (i + 0.5);
            const QPointF a(b.left() + 6, yy), c(b.left() + 26, yy);
            switch (item.kind) {
                case LegendItem::Line: p->setPen(seriesPen(item.color, 2.0)); p->drawLine(a, c); break;
                case LegendItem::Dashed: p->setPen(seriesPen(item.color, 2.0, Qt::DashLine)); p->drawLine(a, c); break;
                case LegendItem::Box:
                    p->setPen(Qt::NoPen);
                    p->setBrush(item.color);
                    p->drawRect(QRectF(a.x() + 2, yy - 5, 16, 10));
                    break;
                case LegendItem::Marker:
                    p->setPen(QPen(item.color, 2.0));
                    p->setBrush(Qt::NoBrush);
                    p->drawEllipse(QPointF((a.x() + c.x()) / 2, yy), 5, 5);
                    break;
                case LegendItem::Text: break;
            }
            p->setPen(Qt::black);
            p->drawText(QPointF(b.left() + 32, yy + fm.ascent() / 2 - fm.descent() / 2),
                        fm.elidedText(item.text, Qt::ElideRight, m_textWidth + 1.0));
        }
        p->restore();
    }
    void setPreferLeft(bool left) { m_left = left; }
    void setOutside(bool outside) { m_outside = outside; }
    void refresh() {
        m_boxValid = false;
        prepareGeometryChange();
        update();
    }

private:
    PlotChart* m_chart;
    bool m_left = false;
    bool m_outside = false;
    mutable double m_textWidth = 0;
    QRectF m_box;
    bool m_boxValid = false;
};

namespace {

/// Centred grey text over the whole chart (no result yet, errors).
class MessageItem : public QGraphicsItem {
public:
    MessageItem(QChart* chart, QString text) : QGraphicsItem(chart), m_chart(chart), m_text(std::move(text)) {}
    QRectF boundingRect() const override { return m_chart->rect(); }
    void paint(QPainter* p, const QStyleOptionGraphicsItem*, QWidget*) override {
        p->save();
        p->setFont(plotFont(kPlotTextPt * 1.2));
        p->setPen(messageColor());
        p->drawText(m_chart->rect().adjusted(12, 12, -12, -12), Qt::AlignCenter | Qt::TextWordWrap, m_text);
        p->restore();
    }

private:
    QChart* m_chart;
    QString m_text;
};

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

PlotChart::PlotChart(const QString& title, const AxisSpec& x, const Extent& xData, const AxisSpec& y,
                     const Extent& yData) {
    applyPlotStyle(*this);
    if (!title.isEmpty()) setTitle(plainText(title));
    m_x = new TickAxis(x, Qt::Horizontal, this);
    m_y = new TickAxis(y, Qt::Vertical, this);
    m_x->install(*this);
    m_y->install(*this);
    m_x->setData(xData);
    m_y->setData(yData);
    m_anchor = new QLineSeries(this);
    addSeries(m_anchor);
    m_anchor->attachAxis(m_x);
    m_anchor->attachAxis(m_y);
    setUp();
}

PlotChart::PlotChart(const QString& message) : m_message(message) {
    applyPlotStyle(*this);
    new MessageItem(this, message);
}

PlotChart::~PlotChart() = default;

void PlotChart::setUp() {
    // The plot frame above the grid lines (which hide setPlotAreaBackgroundPen, QT-CHARTS §2).
    m_frame = new QGraphicsRectItem(this);
    m_frame->setPen(framePen());
    m_frame->setBrush(Qt::NoBrush);
    m_frame->setZValue(3.5);
    m_legend = new PlotLegendItem(this);
    auto relayout = [this] {
        m_frame->setRect(plotArea());
        redecimate();
        placeItems();
        m_legend->refresh();
    };
    connect(this, &QChart::plotAreaChanged, this, relayout);
    connect(m_x, &QCategoryAxis::rangeChanged, this, relayout);
    connect(m_y, &QCategoryAxis::rangeChanged, this, [this] {
        placeItems();
        m_legend->refresh();
    });
    // A zero line on linear y axes that cross 0 (as the QPainter plots drew it).
    if (!m_y->isLog() && m_y->homeMin() < 0 && m_y->homeMax() > 0)
        addHorizontalLine(0.0, QPen(QColor(150, 150, 150), 1.0));
}

void PlotChart::attach(QAbstractSeries* series) {
    addSeries(series);
    series->attachAxis(m_x);
    series->attachAxis(m_y);
}

double PlotChart::columnsX() const { return std::max(50.0, plotArea().width()); }

QLineSeries* PlotChart::addCurve(const QVector<double>& x, const QVector<double>& y, const QPen& pen,
                                 double markerRadius) {
    if (isMessage()) return nullptr;
    Curve c;
    const qsizetype n = std::min(x.size(), y.size());
    c.x.resize(n);
    c.y.resize(n);
    bool ascending = true;
    for (qsizetype i = 0; i < n; ++i) {
        const bool ok = m_x->accepts(x[i]) && m_y->accepts(y[i]);
        c.x[i] = m_x->accepts(x[i]) ? m_x->toAxis(x[i]) : kNaN;
        c.y[i] = ok ? m_y->toAxis(y[i]) : kNaN;
        if (i > 0 && std::isfinite(c.x[i]) && std::isfinite(c.x[i - 1]) && c.x[i] < c.x[i - 1]) ascending = false;
    }
    // x NaN (a point off a log x axis) becomes a gap in y so that x stays sortable.
    for (qsizetype i = 0; i < n; ++i)
        if (!std::isfinite(c.x[i])) c.x[i] = i > 0 ? c.x[i - 1] : -std::numeric_limits<double>::infinity(), c.y[i] = kNaN;
    c.decimate = ascending && n > 600;
    auto* series = new QLineSeries(this);
    series->setPen(pen);
    if (markerRadius > 0 && n <= 150) {
        series->setPointsVisible(true);
        // Qt 6.4 draws a line series' points with markerSize as their radius (measured: size 8
        // gave a 16 px disc, tests/ui/plots/test_plot_items.cpp).
        series->setMarkerSize(markerRadius);
    }
    c.series = series;
    m_curves.push_back(std::move(c));
    attach(series);
    redecimate();
    m_legend->refresh();
    return series;
}

void PlotChart::redecimate() {
    if (isMessage()) return;
    const double x0 = m_x->min(), x1 = m_x->max();
    const int columns = static_cast<int>(columnsX());
    for (Curve& c : m_curves) {
        if (c.series.isNull()) continue;
        QVector<QPointF> points;
        if (c.decimate) {
            points = decimateMinMax(c.x, c.y, x0, x1, columns);
        } else {
            points.reserve(c.x.size());
            for (qsizetype i = 0; i < c.x.size(); ++i) points.push_back(QPointF(c.x[i], c.y[i]));
        }
        // replace() keeps NaN points: a solid pen leaves a gap there (QT-CHARTS §4).
        c.series->replace(points);
    }
}

QLineSeries* PlotChart::addSegment(double xa, double ya, double xb, double yb, const QPen& pen) {
    if (isMessage() || !m_x->accepts(xa) || !m_x->accepts(xb) || !m_y->accepts(ya) || !m_y->accepts(yb)) return nullptr;
    auto* series = new QLineSeries(this);
    series->setPen(pen);
    series->append(m_x->toAxis(xa), m_y->toAxis(ya));
    series->append(m_x->toAxis(xb), m_y->toAxis(yb));
    attach(series);
    return series;
}

QLineSeries* PlotChart::addVerticalLine(double x, const QPen& pen) {
    if (isMessage() || !m_x->accepts(x)) return nullptr;
    auto* series = new QLineSeries(this);
    series->setPen(pen);
    series->append(m_x->toAxis(x), m_y->homeMin());
    series->append(m_x->toAxis(x), m_y->homeMax());
    attach(series);
    return series;
}

QLineSeries* PlotChart::addHorizontalLine(double y, const QPen& pen) {
    if (isMessage() || !m_y->accepts(y)) return nullptr;
    auto* series = new QLineSeries(this);
    series->setPen(pen);
    series->append(m_x->homeMin(), m_y->toAxis(y));
    series->append(m_x->homeMax(), m_y->toAxis(y));
    attach(series);
    return series;
}

QScatterSeries* PlotChart::addMarkers(const QVector<double>& x, const QVector<double>& y, const QColor& color,
                                      double size, const QPen& outline, bool filled) {
    if (isMessage()) return nullptr;
    auto* series = new QScatterSeries(this);
    series->setMarkerShape(QScatterSeries::MarkerShapeCircle);
    series->setMarkerSize(size);
    series->setPen(outline);
    series->setBrush(filled ? QBrush(color) : QBrush(Qt::NoBrush));
    series->setColor(color);
    if (!filled) series->setBrush(Qt::NoBrush);
    for (qsizetype i = 0; i < std::min(x.size(), y.size()); ++i)
        if (m_x->accepts(x[i]) && m_y->accepts(y[i])) series->append(m_x->toAxis(x[i]), m_y->toAxis(y[i]));
    attach(series);
    return series;
}

QGraphicsSimpleTextItem* PlotChart::addText(double x, double y, const QString& text, QPointF offset,
                                            const QColor& color) {
    if (isMessage()) return nullptr;
    auto* item = new QGraphicsSimpleTextItem(text, this);
    item->setFont(plotFont(kPlotLegendPt));
    item->setBrush(color);
    item->setZValue(5);
    m_placers.push_back([this, item, x, y, offset] {
        const QPointF q = toPixel(x, y);
        item->setVisible(plotArea().contains(q));
        item->setPos(q + offset);
    });
    m_placers.back()();
    return item;
}

QGraphicsSimpleTextItem* PlotChart::addTopLabel(double x, const QString& text, const QColor& color) {
    if (isMessage()) return nullptr;
    auto* item = new QGraphicsSimpleTextItem(text, this);
    item->setFont(plotFont(kPlotLegendPt));
    item->setBrush(color);
    item->setZValue(5);
    m_placers.push_back([this, item, x] {
        const QPointF q = toPixel(x, m_y->fromAxis(m_y->max()));
        const QRectF pa = plotArea();
        item->setVisible(q.x() >= pa.left() - 0.5 && q.x() <= pa.right() + 0.5);
        item->setPos(q.x() + 3, pa.top() + 2);
    });
    m_placers.back()();
    return item;
}

void PlotChart::addPlacer(std::function<void()> place) {
    if (isMessage() || !place) return;
    m_placers.push_back(std::move(place));
    m_placers.back()();
}

void PlotChart::placeItems() {
    for (const auto& place : m_placers) place();
}

void PlotChart::setLegendItems(const QVector<LegendItem>& items, bool preferLeft) {
    m_legendItems = items;
    m_legendLeft = preferLeft;
    if (m_legend != nullptr) {
        m_legend->setPreferLeft(preferLeft);
        m_legend->refresh();
    }
}

void PlotChart::setLegendOutside(const QVector<LegendItem>& items, double maxTextWidth) {
    m_legendItems = items;
    if (m_legend == nullptr) return;
    m_legend->setOutside(true);
    QMargins m = margins();
    m.setRight(m.right() + static_cast<int>(std::ceil(PlotLegendItem::boxWidth(items, maxTextWidth) + 16)));
    setMargins(m);
    m_legend->refresh();
}

QRectF PlotChart::legendRect() const { return m_legend != nullptr ? m_legend->box() : QRectF(); }

QPointF PlotChart::toPixel(double x, double y) const {
    if (isMessage()) return {};
    return const_cast<PlotChart*>(this)->mapToPosition(QPointF(m_x->toAxis(x), m_y->toAxis(y)), m_anchor);
}

QPointF PlotChart::toValue(QPointF scenePoint) const {
    if (isMessage()) return {};
    const QPointF a = const_cast<PlotChart*>(this)->mapToValue(scenePoint, m_anchor);
    return {m_x->fromAxis(a.x()), m_y->fromAxis(a.y())};
}

void PlotChart::resetZoom() {
    if (isMessage()) return;
    m_x->resetRange();
    m_y->resetRange();
}

void PlotChart::zoomAbout(QPointF scenePoint, double factor, bool zoomX, bool zoomY) {
    if (isMessage()) return;
    const QPointF a = mapToValue(scenePoint, m_anchor);
    if (zoomX) m_x->setRange(a.x() + (m_x->min() - a.x()) * factor, a.x() + (m_x->max() - a.x()) * factor);
    if (zoomY) m_y->setRange(a.y() + (m_y->min() - a.y()) * factor, a.y() + (m_y->max() - a.y()) * factor);
}

std::vector<QPointF> PlotChart::drawnPixels(std::size_t limit) const {
    // Every point of every line and scatter series (markers too: the legend must not hide a
    // design of a scatter plot), at most about `limit` of them.
    std::vector<QPointF> out;
    if (isMessage()) return out;
    std::vector<const QXYSeries*> all;
    std::size_t total = 0;
    for (QAbstractSeries* s : series()) {
        const auto* xy = qobject_cast<const QXYSeries*>(s);
        if (xy == nullptr || xy == m_anchor) continue;
        all.push_back(xy);
        total += static_cast<std::size_t>(xy->count());
    }
    const std::size_t stride = std::max<std::size_t>(1, total / std::max<std::size_t>(1, limit));
    auto* self = const_cast<PlotChart*>(this);
    for (const QXYSeries* xy : all) {
        const auto points = xy->points();
        for (qsizetype i = 0; i < points.size(); i += static_cast<qsizetype>(stride))
            if (std::isfinite(points[i].y())) out.push_back(self->mapToPosition(points[i], m_anchor));
    }
    return out;
}

}  // namespace strutt::ui::detail
