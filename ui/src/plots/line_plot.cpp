#include "strutt/ui/plots/line_plot.h"

#include <QBuffer>
#include <QFontMetricsF>
#include <QPainterPath>
#include <QSaveFile>
#include <algorithm>
#include <cmath>
#include <limits>

#include "plots/chart_ticks.h"

namespace strutt::ui {
namespace {

/// Series with more drawable points than this get no markers.
constexpr qsizetype kMaxMarkers = 150;
const QColor kPalette[] = {QColor(31, 119, 180), QColor(214, 39, 40), QColor(44, 160, 44), QColor(255, 127, 14),
                           QColor(148, 103, 189), QColor(140, 86, 75), QColor(23, 190, 207), QColor(127, 127, 127)};

struct Axis {
    bool log = false;
    double lo = 0, hi = 1;  // in transformed units (log10 when log)
    [[nodiscard]] double t(double v) const { return log ? std::log10(v) : v; }
    [[nodiscard]] bool ok(double v) const { return std::isfinite(v) && (!log || v > 0); }
};

Axis axisFor(const QVector<PlotSeries>& series, bool x, bool log) {
    Axis a;
    a.log = log;
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto& s : series)
        for (int i = 0; i < s.x.size(); ++i) {
            const double vx = s.x[i], vy = s.y[i];
            const double v = x ? vx : vy;
            if (!std::isfinite(vx) || !std::isfinite(vy) || !a.ok(v)) continue;
            lo = std::min(lo, a.t(v));
            hi = std::max(hi, a.t(v));
        }
    if (!std::isfinite(lo)) lo = 0, hi = 1;
    if (hi - lo < 1e-12) lo -= 0.5, hi += 0.5;
    if (log) {
        a.lo = std::floor(lo);
        a.hi = std::ceil(hi);
    } else {
        const double pad = 0.04 * (hi - lo);
        a.lo = lo - pad;
        a.hi = hi + pad;
    }
    return a;
}

QString decade(int k) { return QStringLiteral("1e%1").arg(k); }

}  // namespace

void paintLinePlot(QPainter& p, const QRectF& target, const QVector<PlotSeries>& series, const LinePlotOptions& o) {
    const double scale = o.dpi / 96.0;
    p.save();
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(target, Qt::white);
    QFont font = p.font();
    font.setPointSizeF(9.0 * scale * 96.0 / std::max(1.0, static_cast<double>(p.device()->logicalDpiY())));
    p.setFont(font);
    const QFontMetricsF fm(font, p.device());
    const Axis ax = axisFor(series, true, o.logX), ay = axisFor(series, false, o.logY);
    const double left = target.left() + fm.height() * 2.0 + fm.horizontalAdvance(QStringLiteral("-1e-10")) + 8 * scale;
    const double right = target.right() - 12 * scale;
    const double top = target.top() + fm.height() * 2.2;
    const double bottom = target.bottom() - fm.height() * 3.2;
    const QRectF plot(QPointF(left, top), QPointF(right, bottom));
    auto px = [&](double v) { return plot.left() + (ax.t(v) - ax.lo) / (ax.hi - ax.lo) * plot.width(); };
    auto py = [&](double v) { return plot.bottom() - (ay.t(v) - ay.lo) / (ay.hi - ay.lo) * plot.height(); };

    // Grid and tick labels.
    QPen grid(QColor(225, 225, 225), 1.0 * scale);
    auto ticks = [&](const Axis& a, double length) {
        detail::TickValues tv;
        if (a.log) {
            const int step = std::max(1, static_cast<int>(std::ceil((a.hi - a.lo) / std::max(2.0, length / (60 * scale)))));
            for (int k = static_cast<int>(a.lo); k <= static_cast<int>(a.hi); k += step) {
                tv.values.push_back(std::pow(10.0, k));
                tv.labels.push_back(decade(k));
            }
            return tv;
        }
        return detail::niceTicks(a.lo, a.hi, length, 50 * scale, 8 * scale,
                                 [&](const QString& s) { return fm.horizontalAdvance(s); });
    };
    const auto tx = ticks(ax, plot.width()), ty = ticks(ay, plot.height());
    p.setPen(grid);
    for (double v : tx.values) p.drawLine(QPointF(px(v), plot.top()), QPointF(px(v), plot.bottom()));
    for (double v : ty.values) p.drawLine(QPointF(plot.left(), py(v)), QPointF(plot.right(), py(v)));
    p.setPen(QPen(Qt::black, 1.0 * scale));
    p.drawRect(plot);
    for (std::size_t i = 0; i < tx.values.size(); ++i) {
        const double x = px(tx.values[i]);
        const QString& s = tx.labels[i];
        p.drawText(QPointF(x - fm.horizontalAdvance(s) / 2, plot.bottom() + fm.ascent() + 4 * scale), s);
    }
    for (std::size_t i = 0; i < ty.values.size(); ++i) {
        const double y = py(ty.values[i]);
        const QString& s = ty.labels[i];
        p.drawText(QPointF(plot.left() - fm.horizontalAdvance(s) - 5 * scale, y + fm.ascent() / 2.5), s);
    }
    p.drawText(QRectF(plot.left(), bottom + fm.height() * 1.6, plot.width(), fm.height() * 1.4), Qt::AlignCenter, o.xLabel);
    p.save();
    p.translate(target.left() + fm.height() * 0.9, plot.center().y());
    p.rotate(-90);
    p.drawText(QRectF(-plot.height() / 2, -fm.height() / 2, plot.height(), fm.height() * 1.4), Qt::AlignCenter, o.yLabel);
    p.restore();
    QFont bold = font;
    bold.setBold(true);
    p.setFont(bold);
    p.drawText(QRectF(target.left(), target.top() + 2 * scale, target.width(), fm.height() * 1.6), Qt::AlignCenter, o.title);
    p.setFont(font);

    // Series, clipped to the plot, then the legend (top right).
    p.save();
    p.setClipRect(plot);
    for (int si = 0; si < series.size(); ++si) {
        const auto& s = series[si];
        const QColor c = kPalette[si % 8];
        QPainterPath path;
        bool started = false;
        QVector<QPointF> marks;
        for (int i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
            if (!ax.ok(s.x[i]) || !ay.ok(s.y[i])) {
                started = false;
                continue;
            }
            const QPointF q(px(s.x[i]), py(s.y[i]));
            started ? path.lineTo(q) : path.moveTo(q);
            started = true;
            marks.push_back(q);
        }
        // Dense series (time histories) are drawn as thin lines without markers: markers on
        // thousands of points only hide the curve.
        const bool dense = marks.size() > kMaxMarkers;
        p.setPen(QPen(c, (dense ? 1.0 : 1.8) * scale));
        p.setBrush(Qt::NoBrush);
        p.drawPath(path);
        if (dense) continue;
        p.setBrush(c);
        for (const auto& q : marks) p.drawEllipse(q, 2.6 * scale, 2.6 * scale);
    }
    p.restore();
    double ly = plot.top() + 8 * scale;
    double width = 0;
    for (const auto& s : series) width = std::max(width, fm.horizontalAdvance(s.name));
    const QRectF box(plot.right() - width - 40 * scale, ly - 4 * scale, width + 34 * scale, series.size() * fm.height() * 1.3 + 6 * scale);
    p.setPen(QPen(QColor(180, 180, 180), 1.0 * scale));
    p.setBrush(QColor(255, 255, 255, 230));
    p.drawRect(box);
    for (int si = 0; si < series.size(); ++si) {
        const QColor c = kPalette[si % 8];
        const double yy = ly + fm.height() * 1.3 * si + fm.height() * 0.5;
        p.setPen(QPen(c, 2.0 * scale));
        p.drawLine(QPointF(box.left() + 6 * scale, yy), QPointF(box.left() + 24 * scale, yy));
        p.setPen(Qt::black);
        p.drawText(QPointF(box.left() + 30 * scale, yy + fm.ascent() / 2.5), series[si].name);
    }
    p.restore();
}

QImage renderLinePlot(const QVector<PlotSeries>& series, const LinePlotOptions& options) {
    QImage image(options.size, QImage::Format_RGB32);
    if (image.isNull()) return image;
    image.setDotsPerMeterX(static_cast<int>(options.dpi / 0.0254));
    image.setDotsPerMeterY(static_cast<int>(options.dpi / 0.0254));
    image.fill(Qt::white);
    QPainter painter(&image);
    paintLinePlot(painter, QRectF(QPointF(0, 0), QSizeF(options.size)), series, options);
    return image;
}

bool writeLinePlotPng(const QString& file, const QVector<PlotSeries>& series, const LinePlotOptions& options,
                      QString* error) {
    const QImage image = renderLinePlot(series, options);
    QSaveFile out(file);
    if (image.isNull() || !out.open(QIODevice::WriteOnly) || !image.save(&out, "PNG") || !out.commit()) {
        if (error) *error = QStringLiteral("cannot write '%1': %2").arg(file, out.errorString());
        return false;
    }
    return true;
}

}  // namespace strutt::ui
