#include "strutt/ui/plots/line_plot.h"

#include <QSaveFile>
#include <algorithm>
#include <cmath>

#include "plots/line_plot_chart.h"
#include "plots/plot_chart.h"
#include "plots/plot_render.h"
#include "plots/plot_style.h"

namespace strutt::ui {
namespace {

/// Series with more drawable points than this get no markers and a thin line (time histories:
/// markers on thousands of points only hide the curve).
constexpr qsizetype kMaxMarkers = 150;

}  // namespace

namespace detail {

std::unique_ptr<PlotChart> linePlotChart(const QVector<PlotSeries>& series, const LinePlotOptions& o) {
    const AxisSpec ax = axis(o.xLabel, o.logX), ay = axis(o.yLabel, o.logY);
    // The axes span the points that are drawn: both coordinates finite, positive on a log axis.
    Extent ex, ey;
    const auto ok = [](double v, bool log) { return std::isfinite(v) && (!log || v > 0); };
    for (const PlotSeries& s : series)
        for (qsizetype i = 0; i < std::min(s.x.size(), s.y.size()); ++i)
            if (ok(s.x[i], o.logX) && ok(s.y[i], o.logY)) {
                ex.add(s.x[i], o.logX);
                ey.add(s.y[i], o.logY);
            }
    auto chart = std::make_unique<PlotChart>(o.title, ax, ex, ay, ey);
    // Room at the right for the last x label, centred on the plot's right edge.
    chart->setMargins(chart->margins() + QMargins(0, 0, 12, 0));
    QVector<LegendItem> legend;
    for (int si = 0; si < series.size(); ++si) {
        const PlotSeries& s = series[si];
        qsizetype drawn = 0;
        for (qsizetype i = 0; i < std::min(s.x.size(), s.y.size()); ++i)
            drawn += ok(s.x[i], o.logX) && ok(s.y[i], o.logY) ? 1 : 0;
        const bool dense = drawn > kMaxMarkers;
        const QColor c = seriesColor(si);
        chart->addCurve(s.x, s.y, seriesPen(c, dense ? 1.0 : 1.8), dense ? 0.0 : 2.6);
        legend.push_back({s.name, c, LegendItem::Line});
    }
    chart->setLegendItems(legend);
    return chart;
}

}  // namespace detail

void paintLinePlot(QPainter& p, const QRectF& target, const QVector<PlotSeries>& series, const LinePlotOptions& o) {
    auto chart = detail::linePlotChart(series, o);
    p.save();
    p.fillRect(target, Qt::white);
    detail::paintChart(p, target, *chart);
    p.restore();
}

QImage renderLinePlot(const QVector<PlotSeries>& series, const LinePlotOptions& options) {
    QImage image(options.size, QImage::Format_RGB32);
    if (image.isNull()) return image;
    image.setDotsPerMeterX(static_cast<int>(std::lround(options.dpi / 0.0254)));
    image.setDotsPerMeterY(static_cast<int>(std::lround(options.dpi / 0.0254)));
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
