// The custom plot items of the Response and Sweep tabs (issue #14): the contact shading paints
// exactly the columns of its intervals (coverage image on screen / PNG, one rectangle per run in
// SVG) and follows zoom; the Campbell marks sit where the mapping says, coloured by amplitude;
// stacked plots align their plot lefts and share x.

#include <gtest/gtest.h>

#include <QBuffer>
#include <QImage>
#include <QPainter>
#include <QSvgGenerator>
#include <algorithm>
#include <cmath>
#include <memory>

#include "plots/campbell_marks_item.h"
#include "plots/contact_shading_item.h"
#include "plots/plot_chart.h"
#include "plots/plot_render.h"
#include "plots/plot_stack.h"
#include "plots/plot_style.h"

namespace strutt::ui::detail {
namespace {

PlotChart* unitChart(double yHi = 1.0, const QString& yLabel = QStringLiteral("y")) {
    Extent xs, ys;
    xs.add(0.0), xs.add(10.0), ys.add(0.0), ys.add(yHi);
    return new PlotChart(QString(), axis(QStringLiteral("x"), false, false, true), xs, axis(yLabel, false, false, true), ys);
}

QImage render(PlotChart& chart, QSize size = {900, 600}) {
    QImage image(size, QImage::Format_RGB32);
    image.fill(Qt::white);
    QPainter p(&image);
    paintChart(p, QRectF(QPointF(0, 0), QSizeF(size)), chart);
    p.end();
    layOutChart(chart, QSizeF(size));  // the mapping of the painted layout
    return image;
}

/// c drawn over base (alpha blending of a translucent fill).
QColor over(const QColor& base, const QColor& c) {
    const double a = c.alphaF();
    auto mix = [a](int b, int f) { return static_cast<int>(std::lround(f * a + b * (1 - a))); };
    return QColor(mix(base.red(), c.red()), mix(base.green(), c.green()), mix(base.blue(), c.blue()));
}

bool near(const QColor& a, const QColor& b) {
    return std::abs(a.red() - b.red()) <= 1 && std::abs(a.green() - b.green()) <= 1 && std::abs(a.blue() - b.blue()) <= 1;
}

// Each shaded pixel is its run's colour over what the plot shows without shading (white, or a
// grid line: the shading lies above the grid, below the series); every other pixel is unchanged.
TEST(ContactShading, PaintsTheColumnsOfItsIntervalsAndFollowsZoom) {
    std::unique_ptr<PlotChart> chart(unitChart());
    const QColor gap(255, 200, 200, 150), partial(200, 200, 255, 120);
    auto* item = new ContactShadingItem(chart.get(), {gap, partial});
    const std::vector<ShadedRun> runs = {{2.05, 2.95, 0}, {6.1, 7.9, 1}};
    auto check = [&](double x0, double x1) {
        item->setRuns({});
        const QImage base = render(*chart);
        item->setRuns(runs);
        const QImage image = render(*chart);
        const QRectF pa = chart->plotArea();
        int shaded = 0;
        for (int px = static_cast<int>(pa.left()) + 2; px < pa.right() - 2; ++px) {
            const double x = chart->toValue(QPointF(px + 0.5, pa.center().y())).x();
            const int py = static_cast<int>(pa.top() + 0.55 * pa.height());
            const QColor b = base.pixelColor(px, py), c = image.pixelColor(px, py);
            // Columns fully inside or outside a run (a pixel's width away from its edges).
            const double w = (x1 - x0) / pa.width();
            const ShadedRun* in = nullptr;
            bool edge = false;
            for (const auto& r : runs) {
                if (x > r.x0 + w && x < r.x1 - w) in = &r;
                if (std::abs(x - r.x0) <= w || std::abs(x - r.x1) <= w) edge = true;
            }
            if (edge) continue;
            if (in != nullptr) {
                EXPECT_TRUE(near(c, over(b, in->kind == 0 ? gap : partial))) << px << " " << c.name().toStdString();
                ++shaded;
            } else {
                EXPECT_EQ(c, b) << px;
            }
        }
        return shaded;
    };
    const int home = check(0.0, 10.0);
    EXPECT_GT(home, 200);  // 2.7 of 10 units of an ~850 px plot
    // Zoomed to x in [6, 8]: the second run covers most of the plot, the first has left it.
    chart->axisX()->setRange(6.0, 8.0);
    const int zoomed = check(6.0, 8.0);
    EXPECT_GT(zoomed, 700);
}

TEST(ContactShading, CoverageImageScalesAlphaByTheCoveredFraction) {
    std::unique_ptr<PlotChart> chart(unitChart());
    auto* item = new ContactShadingItem(chart.get(), {QColor(200, 200, 255, 120)});
    item->setRuns({{1.0, 1.5, 0}, {3.25, 3.5, 0}}, 0.0);
    const QImage img = item->coverageImage(10, 0.0, 10.0);  // one column per x unit
    ASSERT_EQ(img.width(), 10);
    EXPECT_EQ(qAlpha(img.pixel(0, 0)), 0);
    EXPECT_EQ(qAlpha(img.pixel(1, 0)), 60);  // half of column 1
    EXPECT_EQ(qAlpha(img.pixel(3, 0)), 30);  // a quarter of column 3
    EXPECT_EQ(qAlpha(img.pixel(5, 0)), 0);
    // A run narrower than the minimum width is widened to it (short contact losses stay visible).
    item->setRuns({{5.0, 5.001, 0}}, 0.6);
    EXPECT_EQ(qAlpha(item->coverageImage(10, 0.0, 10.0).pixel(5, 0)), 72);
}

TEST(ContactShading, SvgHasOneRectanglePerRun) {
    std::unique_ptr<PlotChart> chart(unitChart());
    auto* item = new ContactShadingItem(chart.get(), {QColor(255, 200, 200, 150)});
    std::vector<ShadedRun> runs;
    for (int i = 0; i < 40; ++i) runs.push_back({0.2 * i + 0.01, 0.2 * i + 0.1, 0});
    item->setRuns(runs);
    QBuffer buffer;
    buffer.open(QIODevice::WriteOnly);
    QSvgGenerator g;
    g.setOutputDevice(&buffer);
    g.setSize({900, 600});
    g.setViewBox(QRect(0, 0, 900, 600));
    g.setResolution(96);
    QPainter p(&g);
    paintChart(p, QRectF(0, 0, 900, 600), *chart);
    p.end();
    const QString svg = QString::fromUtf8(buffer.data());
    EXPECT_FALSE(svg.contains(QStringLiteral("<image"))) << "vector shading, no bitmap";
    // The fill colour of the runs, once per rectangle.
    EXPECT_EQ(svg.count(QStringLiteral("fill=\"#ffc8c8\"")), 40);
}

TEST(CampbellMarks, SitWhereTheMappingSaysColouredByAmplitude) {
    std::unique_ptr<PlotChart> chart(unitChart(10.0));
    auto* item = new CampbellMarksItem(chart.get(), {{2.0, 3.0, 1.0}, {5.0, 5.0, 1e-3}, {8.0, 7.0, 0.1}}, 10);
    EXPECT_EQ(item->marks().front().amplitude, 1e-3);  // smallest first
    const QImage image = render(*chart);
    item->setVisible(false);
    const QImage base = render(*chart);
    for (const auto& m : item->marks()) {
        const QPoint q = chart->toPixel(m.x, m.y).toPoint();
        if (item->radiusOf(m) >= 2)
            EXPECT_EQ(image.pixelColor(q), item->colorOf(m)) << m.x;
        else  // a 0.9 px disc: antialiased, but drawn
            EXPECT_NE(image.pixelColor(q), base.pixelColor(q)) << m.x;
        // Just outside the disc: white (between grid lines).
        const QPoint out = q + QPoint(static_cast<int>(std::ceil(item->radiusOf(m))) + 2, 0);
        EXPECT_EQ(image.pixelColor(out), base.pixelColor(out)) << m.x;
    }
    EXPECT_EQ(item->colorOf(item->marks().back()), campbellColor(1.0));
    EXPECT_EQ(item->colorOf(item->marks().front()), campbellColor(0.0));
    // Area ~ amplitude: radius ~ sqrt, the largest 0.35 of a speed step (clamped to 2 ... 9 px).
    const double rMax = std::clamp(0.35 * chart->plotArea().width() / 10, 2.0, 9.0);
    EXPECT_DOUBLE_EQ(item->radiusOf(item->marks().back()), rMax);
    EXPECT_DOUBLE_EQ(item->radiusOf(item->marks()[1]), std::max(0.9, rMax * std::sqrt(0.1)));
}

// addCurve's markerRadius is the radius of the drawn disc (the QPainter plots' markers): a row
// through a marker's centre crosses 2 r + the pen width of colour.
TEST(PlotChartMarkers, MarkerRadiusIsTheDiscsRadius) {
    std::unique_ptr<PlotChart> chart(unitChart());
    const QColor red(214, 39, 40);
    chart->addCurve({2.0, 5.0, 8.0}, {0.5, 0.5, 0.5}, seriesPen(red, 1.0), 4.0);
    const QImage image = render(*chart);
    const QPoint q = chart->toPixel(5.0, 0.5).toPoint();
    // Along the column through the marker (the line is horizontal): the red extent.
    int extent = 0;
    for (int dy = -12; dy <= 12; ++dy) {
        const QColor c = image.pixelColor(q.x(), q.y() + dy);
        extent += (c.red() > 180 && c.green() < 120) ? 1 : 0;
    }
    EXPECT_NEAR(extent, 2 * 4 + 1, 2);
}

TEST(PlotStack, AlignsPlotLeftsAndSharesX) {
    std::unique_ptr<PlotChart> a(unitChart(1.0, QStringLiteral("y")));
    std::unique_ptr<PlotChart> b(unitChart(123456.0, QStringLiteral("a much longer axis title")));
    layOutChart(*a, {600, 300});
    layOutChart(*b, {600, 200});
    ASSERT_GT(std::abs(a->plotArea().left() - b->plotArea().left()), 5.0) << "the y labels differ in width";
    alignPlotLefts({a.get(), b.get()});
    layOutChart(*a, {600, 300});
    layOutChart(*b, {600, 200});
    EXPECT_NEAR(a->plotArea().left(), b->plotArea().left(), 1.0);
    // Idempotent, and undone when the labels no longer need it.
    alignPlotLefts({a.get(), b.get()});
    EXPECT_NEAR(a->plotArea().left(), b->plotArea().left(), 1.0);
    shareX(*a, *b);
    a->axisX()->setRange(2.0, 3.0);
    EXPECT_DOUBLE_EQ(b->axisX()->min(), 2.0);
    EXPECT_DOUBLE_EQ(b->axisX()->max(), 3.0);
    b->axisX()->setRange(4.0, 6.0);
    EXPECT_DOUBLE_EQ(a->axisX()->min(), 4.0);
}

}  // namespace
}  // namespace strutt::ui::detail
