#include "strutt/ui/stability/chart_layout.h"

#include <QFontMetricsF>
#include <QGuiApplication>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "plots/chart_ticks.h"

namespace strutt::ui {
namespace {

/// Sizes in 96-dpi pixels (multiplied by ChartLayout::px) and points.
constexpr double kPad = 10, kGap = 4, kTick = 5, kBarWidth = 18, kBarGap = 22, kLabelGap = 6,
                 kTitleGap = 8;
constexpr double kTickPt = 9.5, kLabelPt = 11, kTitlePt = 13;

QFont chartFont(double pointSize, double px) {
    QFont f = QGuiApplication::font();
    // Prefer the font the control images were made with; any sans serif will do.
    f.setFamilies({QStringLiteral("DejaVu Sans"), f.family()});
    f.setStyleHint(QFont::SansSerif);
    f.setPixelSize(std::max(1, static_cast<int>(std::lround(pointSize * px * 96.0 / 72.0))));
    return f;
}

QString axisTitle(const QString& label, const ChartAxis& axis) {
    return label.isEmpty() ? QString::fromStdString(axis.name) : label;
}

QString barTitle(ChartRenderOptions::Quantity q) {
    return q == ChartRenderOptions::Quantity::FloquetExponent
               ? QStringLiteral("Floquet exponent \u03c3")
               : QStringLiteral("ln r (log spectral radius)");
}

/// Label placement near `anchor` at least `offset` away from every box of `taken`, inside
/// `bounds`; an empty box when no candidate place is free.
QRectF placeLabel(const QSizeF& size, const QPointF& anchor, const QRectF& bounds,
                  const std::vector<QRectF>& taken, double offset) {
    const double w = size.width(), h = size.height();
    std::vector<QRectF> candidates = {
        QRectF(anchor.x() - w / 2, anchor.y() - offset - h, w, h),  // above
        QRectF(anchor.x() + offset, anchor.y() - h / 2, w, h),      // right
        QRectF(anchor.x() - offset - w, anchor.y() - h / 2, w, h),  // left
        QRectF(anchor.x() - w / 2, anchor.y() + offset, w, h)};     // below
    for (int k = 1; k <= 6; ++k)  // further down, for labels of curves that share a top
        candidates.emplace_back(anchor.x() - w / 2, anchor.y() + offset + k * (h + offset), w, h);
    auto clamp = [&bounds](QRectF r) {
        r.moveLeft(std::clamp(r.left(), bounds.left(), std::max(bounds.left(), bounds.right() - r.width())));
        r.moveTop(std::clamp(r.top(), bounds.top(), std::max(bounds.top(), bounds.bottom() - r.height())));
        return r;
    };
    for (const QRectF& c : candidates) {
        const QRectF r = clamp(c);
        // A gap of `offset` to every placed label: touching boxes read as one text (issue #13).
        const QRectF spaced = r.adjusted(-offset / 2, -offset / 2, offset / 2, offset / 2);
        if (std::none_of(taken.begin(), taken.end(), [&spaced](const QRectF& t) { return t.intersects(spaced); }))
            return r;
    }
    return {};  // no free place: the label is dropped, never drawn over another (issue #13)
}

/// A tongue label's rank: its order s ("2f3-f2, s=1" -> 1); unranked labels (the design point)
/// come first. Lower ranks are placed first, so the lesser labels are the ones dropped.
int labelRank(const QString& label) {
    const qsizetype at = label.lastIndexOf(QStringLiteral("s="));
    if (at < 0) return 0;
    bool ok = false;
    const int s = label.mid(at + 2).trimmed().toInt(&ok);
    return ok ? s : 0;
}

}  // namespace

double axisSpacing(const ChartAxis& axis) {
    if (axis.count > 1 && axis.max != axis.min) return (axis.max - axis.min) / (axis.count - 1);
    return axis.max != axis.min ? axis.max - axis.min : 1.0;
}

ChartViewRange chartExtent(const StabilityChart& chart) {
    if (chart.x.count <= 0 || chart.y.count <= 0) return {0.0, 1.0, 0.0, 1.0};
    auto edges = [](const ChartAxis& a, double& lo, double& hi) {
        const double half = 0.5 * std::abs(axisSpacing(a));
        lo = std::min(a.value(0), a.value(a.count - 1)) - half;
        hi = std::max(a.value(0), a.value(a.count - 1)) + half;
    };
    ChartViewRange r;
    edges(chart.x, r.xMin, r.xMax);
    edges(chart.y, r.yMin, r.yMax);
    return r.isValid() ? r : ChartViewRange{0.0, 1.0, 0.0, 1.0};
}

std::optional<QPoint> cellIndexAt(const StabilityChart& chart, double x, double y) {
    if (chart.x.count <= 0 || chart.y.count <= 0) return std::nullopt;
    if (chart.cells.size() < static_cast<std::size_t>(chart.x.count) * static_cast<std::size_t>(chart.y.count))
        return std::nullopt;
    auto index = [](const ChartAxis& a, double v) -> std::optional<int> {
        const double d = axisSpacing(a);
        const double i = std::round((v - a.min) / d);
        if (!std::isfinite(i) || i < 0 || i >= a.count) return std::nullopt;
        const int k = static_cast<int>(i);
        if (std::abs(v - a.value(k)) > 0.5 * std::abs(d) * (1 + 1e-12)) return std::nullopt;
        return k;
    };
    const auto ix = index(chart.x, x), iy = index(chart.y, y);
    if (!ix || !iy) return std::nullopt;
    return QPoint(*ix, *iy);
}

double ChartLayout::toPixelX(double x) const {
    return plot.left() + (x - range.xMin) / range.width() * plot.width();
}
double ChartLayout::toPixelY(double y) const {
    return plot.bottom() - (y - range.yMin) / range.height() * plot.height();
}
double ChartLayout::toAxisX(double pxX) const {
    return range.xMin + (pxX - plot.left()) / plot.width() * range.width();
}
double ChartLayout::toAxisY(double pxY) const {
    return range.yMin + (plot.bottom() - pxY) / plot.height() * range.height();
}

double ChartLayout::barPosition(double value) const {
    const double t0 = colorScale.transform(colorScale.lowest());
    const double t1 = colorScale.transform(colorScale.highest());
    const double t = colorScale.transform(value);
    return colorBar.bottom() - (t - t0) / (t1 - t0) * colorBar.height();
}

std::vector<QRectF> ChartLayout::textRects() const {
    std::vector<QRectF> out;
    for (const auto* ticks : {&xTicks, &yTicks, &barTicks})
        for (const ChartTick& t : *ticks) out.push_back(t.labelRect);
    for (const ChartTextBox* b : {&title, &xLabel, &yLabel, &barLabel})
        if (!b->text.isEmpty()) out.push_back(b->rect);
    for (const ChartTextBox& b : overlayLabels)
        if (!b.rect.isEmpty()) out.push_back(b.rect);
    return out;
}

ChartLayout ChartLayout::compute(const QRectF& target, const StabilityChart& chart,
                                 const ChartRenderOptions& options, const QPaintDevice* device) {
    ChartLayout out;
    out.target = target;
    out.px = (options.dpi > 0 && std::isfinite(options.dpi) ? options.dpi : 96.0) / 96.0;
    const double px = out.px, pad = kPad * px, gap = kGap * px;
    out.tickLength = kTick * px;
    out.tickFont = chartFont(kTickPt, px);
    out.labelFont = chartFont(kLabelPt, px);
    out.titleFont = chartFont(kTitlePt, px);
    out.titleFont.setBold(true);
    const QFontMetricsF tm(out.tickFont, device), lm(out.labelFont, device), ttm(out.titleFont, device);
    auto width = [&tm](const QString& s) { return tm.horizontalAdvance(s); };
    auto height = [&tm](const QString&) { return tm.height(); };

    out.extent = chartExtent(chart);
    out.range = options.viewRange.isValid() ? options.viewRange : out.extent;
    out.colorScale = ChartColorScale::forChart(chart, options.quantity);

    // Vertical: title, plot, x tick labels, x label.
    double top = target.top() + pad;
    if (!options.title.isEmpty()) {
        out.title.text = options.title;
        out.title.rect = QRectF(target.left() + pad, top, target.width() - 2 * pad, ttm.height());
        top += ttm.height() + kTitleGap * px;
    } else {
        top += 0.5 * tm.height();  // room for the top y tick label
    }
    out.xLabel.text = axisTitle(options.xLabel, chart.x);
    double bottom = target.bottom() - pad - lm.height();
    const double xLabelTop = bottom;
    bottom -= gap + tm.height();
    const double xTickLabelTop = bottom;
    bottom -= gap + out.tickLength;
    top = std::round(top);
    bottom = std::round(std::max(bottom, top + 10 * px));
    const double plotHeight = bottom - top;

    // Left: y label (rotated), y tick labels.
    const detail::TickValues yt = detail::niceTicks(out.range.yMin, out.range.yMax, plotHeight,
                                                    28 * px, 0.6 * tm.height(), height);
    double yTickWidth = 0;
    for (const QString& s : yt.labels) yTickWidth = std::max(yTickWidth, width(s));
    out.yLabel.text = axisTitle(options.yLabel, chart.y);
    out.yLabel.rotated = true;
    const double left = std::round(target.left() + pad + lm.height() + kLabelGap * px + yTickWidth +
                                   gap + out.tickLength);

    // Right: colour bar, its tick labels, its rotated title.
    out.barLabel.text = barTitle(options.quantity);
    out.barLabel.rotated = true;
    const double t0 = out.colorScale.transform(out.colorScale.lowest());
    const double t1 = out.colorScale.transform(out.colorScale.highest());
    auto barPos = [&](double v) { return bottom - (out.colorScale.transform(v) - t0) / (t1 - t0) * plotHeight; };
    const detail::ScaleTicks scaleTicks =
        detail::symlogTicks(out.colorScale.lowest(), out.colorScale.highest(), out.colorScale.linearScale(),
                            barPos, std::max(1.8 * tm.height(), 24 * px), 40 * px);
    const std::vector<double>& barValues = scaleTicks.major;
    double barTickWidth = 0;
    for (double v : barValues) barTickWidth = std::max(barTickWidth, width(detail::formatScaleValue(v)));
    const double barRight = std::round(target.right() - pad - lm.height() - kLabelGap * px -
                                       barTickWidth - gap - out.tickLength);
    const double barLeft = barRight - std::round(kBarWidth * px);
    const double right = std::max(left + 10 * px, barLeft - std::round(kBarGap * px));
    out.plot = QRectF(QPointF(left, top), QPointF(right, bottom));
    out.colorBar = QRectF(QPointF(barLeft, top), QPointF(barRight, bottom));

    // Ticks.
    const detail::TickValues xt = detail::niceTicks(out.range.xMin, out.range.xMax, out.plot.width(),
                                                    40 * px, 1.2 * tm.height(), width);
    for (std::size_t k = 0; k < xt.values.size(); ++k) {
        ChartTick t{xt.values[k], out.toPixelX(xt.values[k]), xt.labels[k], {}};
        const double w = width(t.label);
        const double x0 = std::max(target.left() + pad, std::min(t.position - w / 2, barLeft - gap - w));
        t.labelRect = QRectF(x0, xTickLabelTop, w, tm.height());
        out.xTicks.push_back(t);
    }
    for (std::size_t k = 0; k < yt.values.size(); ++k) {
        ChartTick t{yt.values[k], out.toPixelY(yt.values[k]), yt.labels[k], {}};
        const double w = width(t.label);
        t.labelRect = QRectF(left - out.tickLength - gap - w, t.position - tm.height() / 2, w, tm.height());
        out.yTicks.push_back(t);
    }
    for (double v : barValues) {
        ChartTick t{v, out.barPosition(v), detail::formatScaleValue(v), {}};
        const double w = width(t.label);
        t.labelRect = QRectF(barRight + out.tickLength + gap, t.position - tm.height() / 2, w, tm.height());
        out.barTicks.push_back(t);
    }
    for (double v : scaleTicks.minor) out.barMinorTicks.push_back(out.barPosition(v));

    // Axis and bar titles, elided to the length they label.
    auto elide = [&lm](const QString& s, double len) { return lm.elidedText(s, Qt::ElideRight, len); };
    out.xLabel.text = elide(out.xLabel.text, out.plot.width());
    const double xlw = lm.horizontalAdvance(out.xLabel.text);
    out.xLabel.rect = QRectF(out.plot.center().x() - xlw / 2, xLabelTop, xlw, lm.height());
    out.yLabel.text = elide(out.yLabel.text, plotHeight);
    const double ylw = lm.horizontalAdvance(out.yLabel.text);
    out.yLabel.rect = QRectF(target.left() + pad, out.plot.center().y() - ylw / 2, lm.height(), ylw);
    out.barLabel.text = elide(out.barLabel.text, plotHeight);
    const double blw = lm.horizontalAdvance(out.barLabel.text);
    out.barLabel.rect = QRectF(barRight + out.tickLength + gap + barTickWidth + kLabelGap * px,
                             out.plot.center().y() - blw / 2, lm.height(), blw);
    if (!out.title.text.isEmpty()) {
        out.title.text = ttm.elidedText(out.title.text, Qt::ElideRight, out.title.rect.width());
        const double tw = ttm.horizontalAdvance(out.title.text);
        // Centred over the plot when it fits there, else over the whole picture.
        double cx = out.plot.center().x();
        cx = std::max(out.title.rect.left() + tw / 2, std::min(cx, out.title.rect.right() - tw / 2));
        out.title.rect = QRectF(cx - tw / 2, out.title.rect.top(), tw, ttm.height());
    }

    // Overlay labels near each curve's topmost visible point; when several points share the top
    // (both edges of a tongue cut by the top of the view), centred between them.
    std::vector<QRectF> taken;
    const double labelPad = 2 * px;
    auto visible = [&out](const QPointF& p) {
        return p.x() >= out.range.xMin && p.x() <= out.range.xMax && p.y() >= out.range.yMin && p.y() <= out.range.yMax;
    };
    out.overlayLabels.resize(static_cast<std::size_t>(options.overlays.size()));
    std::vector<qsizetype> byRank(static_cast<std::size_t>(options.overlays.size()));
    std::iota(byRank.begin(), byRank.end(), qsizetype{0});
    std::stable_sort(byRank.begin(), byRank.end(), [&options](qsizetype a, qsizetype b) {
        return labelRank(options.overlays[a].label) < labelRank(options.overlays[b].label);
    });
    for (const qsizetype index : byRank) {
        const ChartOverlayCurve& curve = options.overlays[index];
        ChartTextBox box{curve.label, {}, false};
        double topY = -std::numeric_limits<double>::infinity();
        for (const QPointF& p : curve.points)
            if (visible(p)) topY = std::max(topY, p.y());
        if (std::isfinite(topY) && !curve.label.isEmpty()) {
            double xLo = std::numeric_limits<double>::infinity(), xHi = -xLo;
            for (const QPointF& p : curve.points)
                if (visible(p) && p.y() >= topY - 1e-9 * out.range.height()) {
                    xLo = std::min(xLo, p.x());
                    xHi = std::max(xHi, p.x());
                }
            const QSizeF size(width(curve.label) + 2 * labelPad, tm.height() + labelPad);
            box.rect = placeLabel(size, out.toPixel(0.5 * (xLo + xHi), topY), out.plot, taken, 4 * px);
            if (!box.rect.isEmpty()) taken.push_back(box.rect);
        }
        out.overlayLabels[static_cast<std::size_t>(index)] = box;
    }
    return out;
}

}  // namespace strutt::ui
