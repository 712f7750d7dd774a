// The Qt Charts building blocks of ui/src/plots (issue #14): decimation keeps each pixel
// column's extremes, the axes carry Strutt's ticks, the value <-> pixel mapping is exact, and a
// chart painted at 192 dpi puts its curve where the mapping says.

#include <gtest/gtest.h>

#include <QImage>
#include <QPainter>
#include <cmath>

#include "plots/decimate.h"
#include "plots/plot_chart.h"
#include "plots/plot_render.h"
#include "plots/plot_style.h"

namespace strutt::ui::detail {
namespace {

TEST(Decimate, KeepsEveryColumnsExtremesOfAMillionPoints) {
    const int n = 1'000'000, columns = 800;
    QVector<double> x(n), y(n);
    for (int i = 0; i < n; ++i) x[i] = i * 1e-4, y[i] = std::sin(x[i] * 37.0) + 0.3 * std::sin(x[i] * 1234.5);
    const double x0 = 0.0, x1 = x.back();
    const QVector<QPointF> d = decimateMinMax(x, y, x0, x1, columns);
    EXPECT_LE(d.size(), 4 * columns + 8);
    EXPECT_GT(d.size(), 2 * columns);
    // Per column: the decimated extremes equal the full record's.
    const double w = (x1 - x0) / columns;
    std::vector<double> fullLo(columns + 1, 1e9), fullHi(columns + 1, -1e9), decLo(columns + 1, 1e9), decHi(columns + 1, -1e9);
    for (int i = 0; i < n; ++i) {
        const int c = static_cast<int>(std::floor((x[i] - x0) / w));
        fullLo[c] = std::min(fullLo[c], y[i]), fullHi[c] = std::max(fullHi[c], y[i]);
    }
    for (const QPointF& p : d) {
        const int c = static_cast<int>(std::floor((p.x() - x0) / w));
        decLo[c] = std::min(decLo[c], p.y()), decHi[c] = std::max(decHi[c], p.y());
    }
    for (int c = 0; c <= columns; ++c) {
        EXPECT_EQ(decLo[c], fullLo[c]) << c;
        EXPECT_EQ(decHi[c], fullHi[c]) << c;
    }
    // x order is kept.
    for (qsizetype i = 1; i < d.size(); ++i) EXPECT_LE(d[i - 1].x(), d[i].x());
}

TEST(Decimate, KeepsGapsAndShortRecordsWhole) {
    const QVector<double> x = {0, 1, 2, 3, 4}, y = {1, 2, NAN, 4, 5};
    const QVector<QPointF> d = decimateMinMax(x, y, 0, 4, 100);
    ASSERT_EQ(d.size(), 5);
    EXPECT_TRUE(std::isnan(d[2].y()));
    EXPECT_EQ(d[4], QPointF(4, 5));
}

TEST(PlotChart, MapsValuesToThePlotAreaAndBack) {
    Extent xs, ys;
    xs.add(0.0), xs.add(10.0), ys.add(-1.0), ys.add(1.0);
    PlotChart chart(QStringLiteral("title"), axis(QStringLiteral("time t (s)"), false, false, true), xs,
                    axis(QStringLiteral("u (m)"), false, false, true), ys);
    layOutChart(chart, QSizeF(900, 600));
    const QRectF pa = chart.plotArea();
    EXPECT_GT(pa.width(), 700);
    EXPECT_GT(pa.height(), 450);
    EXPECT_NEAR(chart.toPixel(0, -1).x(), pa.left(), 1e-9);
    EXPECT_NEAR(chart.toPixel(0, -1).y(), pa.bottom(), 1e-9);
    EXPECT_NEAR(chart.toPixel(10, 1).x(), pa.right(), 1e-9);
    EXPECT_NEAR(chart.toPixel(10, 1).y(), pa.top(), 1e-9);
    const QPointF v = chart.toValue(chart.toPixel(3.25, 0.5));
    EXPECT_NEAR(v.x(), 3.25, 1e-12);
    EXPECT_NEAR(v.y(), 0.5, 1e-12);
    // 1-2-5 ticks with Strutt's labels: the decimals of the step (0.5 here), a real minus sign.
    const TickValues& ty = chart.axisY()->ticks();
    ASSERT_FALSE(ty.labels.empty());
    EXPECT_EQ(ty.labels.front(), QStringLiteral("\u22121.0"));
    EXPECT_EQ(ty.labels.back(), QStringLiteral("1.0"));
    EXPECT_EQ(chart.axisX()->ticks().labels.front(), QStringLiteral("0"));
}

TEST(PlotChart, LogAxesCarryDecadesAndFollowZoom) {
    Extent xs, ys;
    xs.add(1e-12), xs.add(1e-2), ys.add(1e2), ys.add(1e6);
    PlotChart chart(QString(), axis(QStringLiteral("error"), true), xs, axis(QStringLiteral("cost (µs)"), true), ys);
    layOutChart(chart, QSizeF(900, 600));
    EXPECT_DOUBLE_EQ(chart.axisX()->min(), -12);
    EXPECT_DOUBLE_EQ(chart.axisX()->max(), -2);
    EXPECT_EQ(chart.axisX()->ticks().labels.front(), QStringLiteral("1e-12"));
    EXPECT_NEAR(chart.toPixel(1e-7, 1e4).x(), chart.plotArea().center().x(), 1e-9);
    // Zoom in about the centre: the ticks are rebuilt for the new range.
    chart.zoomAbout(chart.plotArea().center(), 0.2);
    layOutChart(chart, QSizeF(900, 600));
    EXPECT_NEAR(chart.axisX()->min(), -8, 1e-12);
    EXPECT_NEAR(chart.axisX()->max(), -6, 1e-12);
    EXPECT_EQ(chart.axisX()->ticks().labels.front(), QStringLiteral("1e-8"));
    chart.resetZoom();
    EXPECT_DOUBLE_EQ(chart.axisX()->min(), -12);
}

TEST(PlotChart, PaintsTheCurveWhereTheMappingSaysAt192Dpi) {
    Extent xs, ys;
    xs.add(0.0), xs.add(1.0), ys.add(0.0), ys.add(1.0);
    auto* chart = new PlotChart(QStringLiteral("a line"), axis(QStringLiteral("x"), false, false, true), xs,
                                axis(QStringLiteral("y"), false, false, true), ys);
    const QColor red(214, 39, 40);
    chart->addCurve({0.0, 1.0}, {0.25, 0.25}, seriesPen(red, 3.0));
    QImage image(1800, 1200, QImage::Format_RGB32);
    image.setDotsPerMeterX(qRound(192 / 0.0254));
    image.setDotsPerMeterY(qRound(192 / 0.0254));
    image.fill(Qt::white);
    QPainter painter(&image);
    paintChart(painter, QRectF(0, 0, 1800, 1200), *chart);
    painter.end();
    image.save(QStringLiteral(STRUTT_TEST_OUTPUT_DIR "/plot_chart_192dpi.png"));
    layOutChart(*chart, QSizeF(900, 600));
    for (double x : {0.15, 0.55, 0.85}) {  // between the grid lines
        const QPointF q = chart->toPixel(x, 0.25) * 2.0;
        EXPECT_EQ(image.pixelColor(q.toPoint()), red) << x;
        EXPECT_EQ(image.pixelColor((q + QPointF(0, 12)).toPoint()), QColor(Qt::white)) << x;
    }
    delete chart;
}

}  // namespace
}  // namespace strutt::ui::detail
