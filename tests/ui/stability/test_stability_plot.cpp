// The stability chart on Qt Charts (issue #14 item 2): the cell image is exactly where Qt Charts'
// mapping puts each cell (0 misplaced cell centres, QT-CHARTS.md §7) at 900 x 600, at 192 dpi,
// after a resize, a zoom and a pan; the axes' tick labels are TickAxis's and are drawn where
// their values are; hover and click (real mouse events) report the cell under the cursor.
#include <gtest/gtest.h>

#include <QApplication>
#include <QGraphicsScene>
#include <QMouseEvent>
#include <QTest>
#include <QWheelEvent>
#include <cmath>

#include "strutt/ui/stability/chart_export.h"
#include "strutt/ui/stability/stability_chart_renderer.h"
#include "strutt/ui/stability/stability_chart_view.h"
#include "synthetic_chart.h"

#include "plots/plot_axis.h"
#include "stability/stability_plot.h"

namespace strutt::ui::test {
namespace {

/// The synthetic chart without lines and labels: every cell centre shows its own colour.
StabilityChart plainChart() {
    StabilityChart c = syntheticChart();
    c.boundaries.clear();
    return c;
}

ChartRenderOptions plainOptions() {
    ChartRenderOptions o = syntheticOptions();
    o.overlays.clear();
    return o;
}

struct Misplaced {
    int checked = 0;
    int wrong = 0;
};

/// Compares the pixel at every visible computed cell centre (mapped with layout, at least 1.5 px
/// inside the plot) with that cell's colour in the cell image.
Misplaced countMisplaced(const QImage& picture, const ChartLayout& layout, const StabilityChart& chart,
                         const ChartRenderOptions& o) {
    const ChartCellImage cells = StabilityChartRenderer::buildCellImage(chart, o.quantity, o.previewFill);
    const QRectF inner = layout.plot.adjusted(1.5, 1.5, -1.5, -1.5);
    Misplaced m;
    for (int iy = 0; iy < chart.y.count; ++iy)
        for (int ix = 0; ix < chart.x.count; ++ix) {
            if (!chart.at(ix, iy).computed) continue;  // hatched
            const QPointF c = layout.toPixel(chart.x.value(ix), chart.y.value(iy));
            if (!inner.contains(c)) continue;
            const QRgb expected = cells.image.pixel(cells.flipX ? cells.nx - 1 - ix : ix,
                                                    cells.flipY ? cells.ny - 1 - iy : iy);
            const QRgb got = picture.pixel(static_cast<int>(std::floor(c.x())), static_cast<int>(std::floor(c.y())));
            ++m.checked;
            if ((got & 0xffffff) != (expected & 0xffffff)) ++m.wrong;
        }
    return m;
}

TEST(StabilityPlot, CellCentresShowTheirCellAt900x600And192Dpi) {
    const StabilityChart chart = plainChart();
    for (const double dpi : {96.0, 192.0}) {
        ChartRenderOptions o = plainOptions();
        o.dpi = dpi;
        o.size = QSize(900, 600) * (dpi / 96.0);
        const QImage image = renderChartImage(chart, o);
        const ChartLayout layout = ChartLayout::compute(QRectF(QPointF(0, 0), QSizeF(o.size)), chart, o);
        const Misplaced m = countMisplaced(image, layout, chart, o);
        EXPECT_EQ(m.wrong, 0) << "at " << dpi << " dpi, of " << m.checked;
        EXPECT_GT(m.checked, 1000) << dpi;
        // Laid out in 96-dpi scene pixels: the 192-dpi plot is the 96-dpi one twice as large.
        if (dpi == 192.0) {
            ChartRenderOptions base = plainOptions();
            const ChartLayout l96 = ChartLayout::compute(QRectF(0, 0, 900, 600), chart, base);
            EXPECT_NEAR(layout.plot.left(), 2 * l96.plot.left(), 1e-9);
            EXPECT_NEAR(layout.plot.width(), 2 * l96.plot.width(), 1e-9);
        }
    }
}

/// The layout's mapping is Qt Charts' own: plot->mapToPosition of the anchor series.
TEST(StabilityPlot, TheLayoutMapsValuesAsQtChartsDoes) {
    const StabilityChart chart = plainChart();
    QGraphicsScene scene;  // before the plot: the plot leaves the scene when destroyed
    StabilityPlot plot;
    plot.setContent(&chart, plainOptions());
    scene.addItem(&plot);
    plot.resize(900, 600);
    plot.settle();
    const ChartLayout layout = plot.snapshot();
    for (const QPointF v : {QPointF(1.0, 0.0), QPointF(2.37, 0.1), QPointF(5.05, 0.3), QPointF(3.0, 0.2265)}) {
        const QPointF qt = plot.toPosition(v);
        EXPECT_NEAR(layout.toPixelX(v.x()), qt.x(), 1e-9) << v.x();
        EXPECT_NEAR(layout.toPixelY(v.y()), qt.y(), 1e-9) << v.y();
        const QPointF back = plot.toValue(qt);
        EXPECT_NEAR(back.x(), v.x(), 1e-12);
        EXPECT_NEAR(back.y(), v.y(), 1e-12);
    }
    EXPECT_EQ(layout.range, chartExtent(chart));  // the whole chart: outer cell edges
}

/// The tick labels on the axes are TickAxis's (1-2-5 steps, real minus), and Qt Charts draws each
/// one centred on (x) or level with (y) its value's pixel.
TEST(StabilityPlot, AxisTickLabelsAreTickAxisTicksAtTheirValues) {
    const StabilityChart chart = plainChart();
    QGraphicsScene scene;  // before the plot: the plot leaves the scene when destroyed
    StabilityPlot plot;
    plot.setContent(&chart, plainOptions());
    scene.addItem(&plot);
    plot.resize(900, 600);
    plot.settle();
    const ChartLayout layout = plot.snapshot();
    for (const bool isX : {true, false}) {
        detail::TickAxis* axis = isX ? plot.axisX() : plot.axisY();
        const auto& ticks = isX ? layout.xTicks : layout.yTicks;
        const detail::TickValues& tv = axis->ticks();
        ASSERT_GE(tv.values.size(), 3u);
        ASSERT_EQ(ticks.size(), tv.values.size());
        // The axis shows exactly these labels (QCategoryAxis categories).
        EXPECT_EQ(axis->categoriesLabels(), QStringList(tv.labels.begin(), tv.labels.end()));
        for (std::size_t k = 0; k < ticks.size(); ++k) {
            EXPECT_EQ(ticks[k].label, tv.labels[k]);
            ASSERT_FALSE(ticks[k].labelRect.isEmpty()) << "label " << tv.labels[k].toStdString() << " not drawn";
            if (isX)
                EXPECT_NEAR(ticks[k].labelRect.center().x(), layout.toPixelX(tv.values[k]), 1.0) << tv.labels[k].toStdString();
            else
                EXPECT_NEAR(ticks[k].labelRect.center().y(), layout.toPixelY(tv.values[k]), 1.0) << tv.labels[k].toStdString();
        }
    }
}

void send(QWidget& w, QEvent::Type type, const QPointF& pos, Qt::MouseButton button, Qt::MouseButtons buttons) {
    QMouseEvent e(type, pos, w.mapToGlobal(pos), button, buttons, Qt::NoModifier);
    QApplication::sendEvent(&w, &e);
}

void wheel(QWidget& w, const QPointF& pos, int angle) {
    QWheelEvent e(pos, w.mapToGlobal(pos), QPoint(), QPoint(0, angle), Qt::NoButton, Qt::NoModifier,
                  Qt::NoScrollPhase, false);
    QApplication::sendEvent(&w, &e);
}

struct PlotViewFixture : ::testing::Test {
    void SetUp() override {
        view.resize(900, 600);
        view.setOptions(options);
        view.setChart(chart);
        view.show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
    }
    Misplaced shownMisplaced() {
        QApplication::processEvents();
        const ChartLayout& layout = view.chartLayout();
        return countMisplaced(view.grab().toImage().convertToFormat(QImage::Format_RGB32), layout, chart, options);
    }
    /// Hovers and clicks the centre of cell (ix, iy): both report that cell.
    void expectHoverAndClickOn(int ix, int iy) {
        const QPointF c = view.chartLayout().toPixel(chart.x.value(ix), chart.y.value(iy));
        const QPointF pos(std::round(c.x()), std::round(c.y()));
        std::vector<ChartCell> hovered;
        std::vector<QPointF> clicked;
        auto h = QObject::connect(&view, &StabilityChartView::cellHovered,
                                  [&](double, double, const ChartCell& cell) { hovered.push_back(cell); });
        auto k = QObject::connect(&view, &StabilityChartView::pointClicked,
                                  [&](double x, double y) { clicked.emplace_back(x, y); });
        send(*view.viewport(), QEvent::MouseMove, pos, Qt::NoButton, Qt::NoButton);
        ASSERT_EQ(hovered.size(), 1u);
        EXPECT_EQ(hovered[0].floquetExponent, chart.at(ix, iy).floquetExponent) << ix << "," << iy;
        send(*view.viewport(), QEvent::MouseButtonPress, pos, Qt::LeftButton, Qt::LeftButton);
        send(*view.viewport(), QEvent::MouseButtonRelease, pos, Qt::LeftButton, Qt::NoButton);
        ASSERT_TRUE(QTest::qWaitFor([&] { return clicked.size() == 1; }, 2000));
        const auto cell = cellIndexAt(chart, clicked[0].x(), clicked[0].y());
        ASSERT_TRUE(cell.has_value());
        EXPECT_EQ(*cell, QPoint(ix, iy));
        QObject::disconnect(h);
        QObject::disconnect(k);
    }
    StabilityChart chart = plainChart();
    ChartRenderOptions options = plainOptions();
    StabilityChartView view;
};

TEST_F(PlotViewFixture, CellCentresStayOnTheirCellsThroughResizeZoomAndPan) {
    const int interval = QApplication::doubleClickInterval();
    QApplication::setDoubleClickInterval(20);
    Misplaced m = shownMisplaced();
    EXPECT_EQ(m.wrong, 0) << "900 x 600, of " << m.checked;
    EXPECT_GT(m.checked, 1000);

    view.resize(700, 450);
    m = shownMisplaced();
    EXPECT_EQ(m.wrong, 0) << "700 x 450, of " << m.checked;
    EXPECT_GT(m.checked, 1000);
    expectHoverAndClickOn(12, 9);

    const QPointF centre = view.chartLayout().plot.center();
    for (int k = 0; k < 6; ++k) wheel(*view.viewport(), QPointF(std::round(centre.x()), std::round(centre.y())), 120);
    ASSERT_LT(view.viewRange().width(), 0.5 * chartExtent(chart).width());
    m = shownMisplaced();
    EXPECT_EQ(m.wrong, 0) << "zoomed, of " << m.checked;
    EXPECT_GT(m.checked, 100);

    const QPointF from(std::round(centre.x()), std::round(centre.y()));
    const ChartViewRange before = view.viewRange();
    send(*view.viewport(), QEvent::MouseButtonPress, from, Qt::LeftButton, Qt::LeftButton);
    send(*view.viewport(), QEvent::MouseMove, from + QPointF(-60, 35), Qt::NoButton, Qt::LeftButton);
    send(*view.viewport(), QEvent::MouseMove, from + QPointF(-120, 70), Qt::NoButton, Qt::LeftButton);
    send(*view.viewport(), QEvent::MouseButtonRelease, from + QPointF(-120, 70), Qt::LeftButton, Qt::NoButton);
    ASSERT_GT(view.viewRange().xMin, before.xMin);
    m = shownMisplaced();
    EXPECT_EQ(m.wrong, 0) << "panned, of " << m.checked;
    EXPECT_GT(m.checked, 100);
    const ChartViewRange r = view.viewRange();
    // A cell near the middle of the panned view.
    const int ix = static_cast<int>(std::round((0.5 * (r.xMin + r.xMax) - chart.x.min) / axisSpacing(chart.x)));
    const int iy = static_cast<int>(std::round((0.5 * (r.yMin + r.yMax) - chart.y.min) / axisSpacing(chart.y)));
    expectHoverAndClickOn(ix, iy);
    QApplication::setDoubleClickInterval(interval);
}

}  // namespace
}  // namespace strutt::ui::test
