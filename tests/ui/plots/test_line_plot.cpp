// strutt-cli's line plots on Qt Charts (issue #14): renderLinePlot keeps the CLI's picture size
// and resolution (1350 x 900 at 144 dpi, text laid out at 900 x 600 scene pixels), draws each
// series' markers where linePlotChart's value <-> pixel mapping says, the log axes span whole
// decades of the drawn points only, and the legend goes where it hides no point.
#include <gtest/gtest.h>

#include <QImage>
#include <QLineSeries>
#include <cmath>

#include "plots/line_plot_chart.h"
#include "plots/plot_chart.h"
#include "plots/plot_render.h"
#include "plots/plot_style.h"
#include "strutt/ui/plots/line_plot.h"

namespace strutt::ui::detail {
namespace {

/// A work-precision-like pair of curves: error 10^-k against time, log-log.
QVector<PlotSeries> twoMethods() {
    PlotSeries a{QStringLiteral("expm"), {}, {}}, b{QStringLiteral("hsu"), {}, {}};
    for (int k = 2; k <= 12; ++k) {
        a.x.push_back(std::pow(10.0, -k));
        a.y.push_back(3e-6 * (1 + 0.02 * k));
        b.x.push_back(std::pow(10.0, -k / 2.0));
        b.y.push_back(1e-4 * std::pow(10.0, k / 4.0));
    }
    a.x.push_back(0.0);  // not drawable on a log axis: dropped, and ignored by the axis range
    a.y.push_back(1.0);
    return {a, b};
}

LinePlotOptions cliOptions() {
    LinePlotOptions o;
    o.title = QStringLiteral("work-precision");
    o.xLabel = QStringLiteral("error");
    o.yLabel = QStringLiteral("seconds");
    o.logX = o.logY = true;
    o.size = QSize(1350, 900);  // what app/chart_image_qt.cpp asks for
    o.dpi = 144;
    return o;
}

TEST(LinePlot, MarkersSitWhereTheMappingSaysAt144Dpi) {
    const auto series = twoMethods();
    const LinePlotOptions o = cliOptions();
    const QImage image = renderLinePlot(series, o);
    ASSERT_EQ(image.size(), QSize(1350, 900));
    EXPECT_NEAR(image.dotsPerMeterX() * 0.0254, 144, 0.5);
    EXPECT_NEAR(image.dotsPerMeterY() * 0.0254, 144, 0.5);

    // The same chart laid out at the logical size (900 x 600 scene pixels, 1.5 device pixels each).
    auto chart = linePlotChart(series, o);
    layOutChart(*chart, QSizeF(900, 600));
    // Decades over the drawn points: x 1e-12 .. 1e-1, y 1e-6 .. 1e-1 (the point at x = 0 is not
    // drawn).
    EXPECT_EQ(chart->axisX()->homeMin(), -12.0);
    EXPECT_EQ(chart->axisX()->homeMax(), -1.0);
    EXPECT_EQ(chart->axisY()->homeMin(), -6.0);
    EXPECT_EQ(chart->axisY()->homeMax(), -1.0);
    int checked = 0;
    for (int si = 0; si < series.size(); ++si)
        for (qsizetype i = 0; i < series[si].x.size(); ++i) {
            if (!(series[si].x[i] > 0)) continue;
            const QPointF q = chart->toPixel(series[si].x[i], series[si].y[i]) * 1.5;
            if (chart->legendRect().contains(q / 1.5)) continue;
            // The marker (radius 2.6 scene px = 3.9 device px) fills the pixel at its centre.
            const QColor c = image.pixelColor(static_cast<int>(q.x()), static_cast<int>(q.y()));
            const QColor want = seriesColor(si);
            EXPECT_LT(std::abs(c.red() - want.red()) + std::abs(c.green() - want.green()) +
                          std::abs(c.blue() - want.blue()),
                      40)
                << series[si].name.toStdString() << " point " << i;
            ++checked;
        }
    EXPECT_GT(checked, 18);
    // Markers are 2 x 2.6 scene pixels wide: 4 device pixels from the centre is off the marker
    // on a line's normal (the expm line is nearly horizontal: look straight up).
    const QPointF q = chart->toPixel(series[0].x[5], series[0].y[5]) * 1.5;
    EXPECT_GT(image.pixelColor(static_cast<int>(q.x()), static_cast<int>(q.y() - 5)).lightness(),
              200);
    // The legend hides no point.
    for (const QPointF& p : chart->drawnPixels()) EXPECT_FALSE(chart->legendRect().contains(p));
    image.save(QStringLiteral(STRUTT_TEST_OUTPUT_DIR "/line-plot-work-precision.png"));
}

TEST(LinePlot, DenseSeriesAreThinLinesWithoutMarkers) {
    PlotSeries s{QStringLiteral("u"), {}, {}};
    for (int i = 0; i < 2000; ++i) s.x.push_back(i * 1e-3), s.y.push_back(std::sin(i * 1e-2));
    LinePlotOptions o;
    auto chart = linePlotChart({s}, o);
    auto* line = qobject_cast<QLineSeries*>(chart->series().back());  // the curve, added last
    ASSERT_NE(line, nullptr);
    EXPECT_FALSE(line->pointsVisible());
    EXPECT_EQ(line->pen().widthF(), 1.0);
    EXPECT_EQ(line->pen().capStyle(), Qt::FlatCap);  // never round caps (QT-CHARTS.md §4)
}

}  // namespace
}  // namespace strutt::ui::detail
