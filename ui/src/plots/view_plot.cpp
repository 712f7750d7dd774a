#include "plots/view_plot.h"

#include <QFontMetricsF>
#include <QPaintDevice>
#include <QPainterPath>
#include <algorithm>
#include <cmath>

#include "plots/chart_ticks.h"

namespace strutt::ui::detail {

QFont plotFont(const QPainter& painter, double relativeSize, bool bold) {
    QFont font = painter.font();
    font.setPointSizeF(9.0 * relativeSize);
    font.setBold(bold);
    return font;
}


bool PlotFrame::okX(double v) const { return std::isfinite(v) && (!logX || v > 0); }
bool PlotFrame::okY(double v) const { return std::isfinite(v) && (!logY || v > 0); }
double PlotFrame::px(double x) const {
    const double t = logX ? std::log10(x) : x;
    return plot.left() + (t - x0) / (x1 - x0) * plot.width();
}
double PlotFrame::py(double y) const {
    const double t = logY ? std::log10(y) : y;
    return plot.bottom() - (t - y0) / (y1 - y0) * plot.height();
}
double PlotFrame::yBottom() const { return logY ? std::pow(10.0, y0) : y0; }
double PlotFrame::yTop() const { return logY ? std::pow(10.0, y1) : y1; }
double PlotFrame::xLeft() const { return logX ? std::pow(10.0, x0) : x0; }
double PlotFrame::xRight() const { return logX ? std::pow(10.0, x1) : x1; }

PlotFrame paintFrame(QPainter& p, const QRectF& target, const QString& title, const AxisSpec& x, Extent xData,
                     const AxisSpec& y, Extent yData) {
    PlotFrame f;
    f.target = target;
    f.scale = deviceScale(p);
    f.logX = x.log;
    f.logY = y.log;
    axisRange(xData, x, f.x0, f.x1);
    axisRange(yData, y, f.y0, f.y1);
    const double s = f.scale;

    p.save();
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(target, Qt::white);
    const QFont font = plotFont(p);
    p.setFont(font);
    const QFontMetricsF fm(font, p.device());
    const double h = fm.height();

    // Y tick labels first (their width sets the left margin).
    const double top = target.top() + (title.isEmpty() ? 0.8 : 2.0) * h;
    const double bottom = target.bottom() - 3.0 * h;
    const double plotHeight = std::max(10.0, bottom - top);
    const TickValues ty = y.log ? decadeTicks(f.y0, f.y1, plotHeight, 2.5 * h)
                                : niceTicks(f.y0, f.y1, plotHeight, 2.5 * h, 0.6 * h, [&](const QString&) { return h; });
    double labelWidth = fm.horizontalAdvance(QStringLiteral("0.0"));
    for (const QString& l : ty.labels) labelWidth = std::max(labelWidth, fm.horizontalAdvance(l));
    const double left = target.left() + 1.6 * h + labelWidth + 8 * s;
    const double right = target.right() - 14 * s;
    f.plot = QRectF(QPointF(left, top), QPointF(std::max(left + 10, right), top + plotHeight));
    TickValues tx;
    if (!x.categories.isEmpty()) {
        for (int i = 0; i < x.categories.size(); ++i) {
            tx.values.push_back(i + 1.0);
            tx.labels.push_back(x.categories[i]);
        }
    } else {
        tx = x.log ? decadeTicks(f.x0, f.x1, f.plot.width(), 60 * s)
                   : niceTicks(f.x0, f.x1, f.plot.width(), 50 * s, 10 * s,
                               [&](const QString& l) { return fm.horizontalAdvance(l); });
    }

    p.setPen(QPen(QColor(228, 228, 228), 1.0 * s));
    for (double v : tx.values) p.drawLine(QPointF(f.px(v), f.plot.top()), QPointF(f.px(v), f.plot.bottom()));
    for (double v : ty.values) p.drawLine(QPointF(f.plot.left(), f.py(v)), QPointF(f.plot.right(), f.py(v)));
    if (!y.log && f.y0 < 0 && f.y1 > 0) {
        p.setPen(QPen(QColor(150, 150, 150), 1.0 * s));
        p.drawLine(QPointF(f.plot.left(), f.py(0)), QPointF(f.plot.right(), f.py(0)));
    }
    p.setPen(QPen(Qt::black, 1.0 * s));
    p.setBrush(Qt::NoBrush);
    p.drawRect(f.plot);
    const double tick = 4 * s;
    for (std::size_t i = 0; i < tx.values.size(); ++i) {
        const double xx = f.px(tx.values[i]);
        p.drawLine(QPointF(xx, f.plot.bottom()), QPointF(xx, f.plot.bottom() + tick));
        const QString& l = tx.labels[i];
        p.drawText(QPointF(xx - fm.horizontalAdvance(l) / 2, f.plot.bottom() + tick + fm.ascent() + 2 * s), l);
    }
    for (std::size_t i = 0; i < ty.values.size(); ++i) {
        const double yy = f.py(ty.values[i]);
        p.drawLine(QPointF(f.plot.left() - tick, yy), QPointF(f.plot.left(), yy));
        const QString& l = ty.labels[i];
        p.drawText(QPointF(f.plot.left() - tick - 3 * s - fm.horizontalAdvance(l), yy + fm.ascent() / 2 - fm.descent() / 2), l);
    }
    // Axis labels: shrunk (to 75 %), then elided, to fit along their axis.
    auto fitted = [&](const QString& text, double length) {
        QFont lf = font;
        for (double k = 1.0; k >= 0.74; k -= 0.05) {
            lf.setPointSizeF(font.pointSizeF() * k);
            if (QFontMetricsF(lf, p.device()).horizontalAdvance(text) <= length) return std::pair{lf, text};
        }
        return std::pair{lf, QFontMetricsF(lf, p.device()).elidedText(text, Qt::ElideRight, length)};
    };
    const auto [xf, xText] = fitted(x.label, f.plot.width());
    p.setFont(xf);
    p.drawText(QRectF(f.plot.left(), f.plot.bottom() + tick + h * 1.3, f.plot.width(), h * 1.3), Qt::AlignCenter, xText);
    const double yLength = std::min(f.plot.height() + 1.5 * h, target.height());
    const auto [yf, yText] = fitted(y.label, yLength);
    p.setFont(yf);
    p.save();
    p.translate(target.left() + 0.2 * h, f.plot.center().y());
    p.rotate(-90);
    p.drawText(QRectF(-yLength / 2, 0, yLength, h * 1.3), Qt::AlignCenter, yText);
    p.restore();
    p.setFont(font);
    if (!title.isEmpty()) {
        QFont tf = plotFont(p, 1.1, true);
        const double available = target.width() - 8 * s;
        QString text = title;
        for (double k = 1.0; k >= 0.74; k -= 0.05) {
            tf.setPointSizeF(9.0 * 1.1 * k);
            if (QFontMetricsF(tf, p.device()).horizontalAdvance(title) <= available) break;
        }
        text = QFontMetricsF(tf, p.device()).elidedText(title, Qt::ElideRight, available);
        p.setFont(tf);
        p.drawText(QRectF(target.left(), target.top() + 0.2 * h, target.width(), h * 1.6), Qt::AlignCenter, text);
    }
    p.restore();
    return f;
}

void drawCurve(QPainter& p, const PlotFrame& f, const QVector<double>& x, const QVector<double>& y, const QPen& pen,
               double markerRadius) {
    p.save();
    p.setRenderHint(QPainter::Antialiasing);
    p.setClipRect(f.plot.adjusted(-1, -1, 1, 1));
    QPainterPath path;
    bool started = false;
    QVector<QPointF> marks;
    const int n = static_cast<int>(std::min(x.size(), y.size()));
    for (int i = 0; i < n; ++i) {
        if (!f.okX(x[i]) || !f.okY(y[i])) {
            started = false;
            continue;
        }
        const QPointF q = f.map(x[i], y[i]);
        f.noteDrawn(q);
        started ? path.lineTo(q) : path.moveTo(q);
        started = true;
        if (markerRadius > 0) marks.push_back(q);
    }
    p.setPen(pen);
    p.setBrush(Qt::NoBrush);
    p.drawPath(path);
    if (!marks.isEmpty()) {
        p.setBrush(pen.color());
        p.setPen(Qt::NoPen);
        const double r = markerRadius * f.scale;
        for (const QPointF& q : marks) p.drawEllipse(q, r, r);
    }
    p.restore();
}

void drawLegend(QPainter& p, const PlotFrame& f, const QVector<LegendItem>& items, bool preferLeft) {
    if (items.isEmpty()) return;
    p.save();
    p.setRenderHint(QPainter::Antialiasing);
    const QFont font = plotFont(p, 0.95);
    p.setFont(font);
    const QFontMetricsF fm(font, p.device());
    const double s = f.scale, row = fm.height() * 1.25;
    double width = 0;
    for (const auto& item : items) width = std::max(width, fm.horizontalAdvance(item.text));
    // Never wider than the plot (narrow windows, issue #13): long entries are elided.
    const double maxText = std::max(20.0 * s, f.plot.width() - 16 * s - 36 * s);
    width = std::min(width, maxText);
    const double boxWidth = width + 36 * s, boxHeight = items.size() * row + 6 * s;
    const double xl = f.plot.left() + 8 * s, xr = f.plot.right() - boxWidth - 8 * s;
    const double yt = f.plot.top() + 8 * s, yb = f.plot.bottom() - boxHeight - 8 * s;
    const QPointF corners[] = {preferLeft ? QPointF(xl, yt) : QPointF(xr, yt), preferLeft ? QPointF(xr, yt) : QPointF(xl, yt),
                               preferLeft ? QPointF(xl, yb) : QPointF(xr, yb), preferLeft ? QPointF(xr, yb) : QPointF(xl, yb)};
    QRectF box;
    long best = -1;
    for (const QPointF& c : corners) {
        const QRectF candidate(c, QSizeF(boxWidth, boxHeight));
        const QRectF grown = candidate.adjusted(-4 * s, -4 * s, 4 * s, 4 * s);
        long hidden = 0;
        for (const QPointF& q : f.drawn) hidden += grown.contains(q) ? 1 : 0;
        if (best < 0 || hidden < best) best = hidden, box = candidate;
    }
    p.setPen(QPen(QColor(170, 170, 170), 1.0 * s));
    p.setBrush(QColor(255, 255, 255, 235));
    p.drawRect(box);
    for (int i = 0; i < items.size(); ++i) {
        const auto& item = items[i];
        const double yy = box.top() + 3 * s + row * (i + 0.5);
        const QPointF a(box.left() + 6 * s, yy), b(box.left() + 26 * s, yy);
        switch (item.kind) {
            case LegendItem::Line: p.setPen(QPen(item.color, 2.0 * s)); p.drawLine(a, b); break;
            case LegendItem::Dashed: p.setPen(QPen(item.color, 2.0 * s, Qt::DashLine)); p.drawLine(a, b); break;
            case LegendItem::Box:
                p.setPen(Qt::NoPen);
                p.setBrush(item.color);
                p.drawRect(QRectF(a.x() + 2 * s, yy - 5 * s, 16 * s, 10 * s));
                break;
            case LegendItem::Marker:
                p.setPen(QPen(item.color, 2.0 * s));
                p.setBrush(Qt::NoBrush);
                p.drawEllipse(QPointF((a.x() + b.x()) / 2, yy), 5 * s, 5 * s);
                break;
            case LegendItem::Text: break;
        }
        p.setPen(Qt::black);
        p.drawText(QPointF(box.left() + 32 * s, yy + fm.ascent() / 2 - fm.descent() / 2),
                   fm.elidedText(item.text, Qt::ElideRight, width + 1.0));
    }
    p.restore();
}

void paintMessage(QPainter& p, const QRectF& target, const QString& text) {
    p.save();
    p.fillRect(target, Qt::white);
    p.setFont(plotFont(p, 1.2));
    p.setPen(QColor(110, 110, 110));
    p.drawText(target, Qt::AlignCenter | Qt::TextWordWrap, text);
    p.restore();
}


}  // namespace strutt::ui::detail
