// StabilityChartView (a QChartView): mouse mapping with Qt Charts' mapping, hover, zoom, pan,
// and the same picture as the exported image. Real mouse events on the viewport.
#include <gtest/gtest.h>

#include <QApplication>
#include <QMouseEvent>
#include <QTest>
#include <QWheelEvent>
#include <memory>
#include <vector>

#include "strutt/ui/stability/chart_export.h"
#include "strutt/ui/stability/stability_chart_view.h"
#include "synthetic_chart.h"

namespace strutt::ui::test {
namespace {

void send(QWidget& w, QEvent::Type type, const QPointF& pos, Qt::MouseButton button,
          Qt::MouseButtons buttons) {
    QMouseEvent e(type, pos, w.mapToGlobal(pos), button, buttons, Qt::NoModifier);
    QApplication::sendEvent(&w, &e);
}

void click(QWidget& w, const QPointF& pos) {
    send(w, QEvent::MouseButtonPress, pos, Qt::LeftButton, Qt::LeftButton);
    send(w, QEvent::MouseButtonRelease, pos, Qt::LeftButton, Qt::NoButton);
}

void wheel(QWidget& w, const QPointF& pos, int angle) {
    QWheelEvent e(pos, w.mapToGlobal(pos), QPoint(), QPoint(0, angle), Qt::NoButton, Qt::NoModifier,
                  Qt::NoScrollPhase, false);
    QApplication::sendEvent(&w, &e);
}

/// Integer widget position of a pixel coordinate, as a mouse would deliver it.
QPointF mousePosition(const QPointF& p) { return {std::round(p.x()), std::round(p.y())}; }

struct ViewFixture : ::testing::Test {
    void SetUp() override {
        view.resize(900, 600);
        view.setOptions(syntheticOptions());
        view.setChart(chart);
        view.show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
    }
    StabilityChart chart = syntheticChart();
    StabilityChartView view;
};

TEST_F(ViewFixture, ClickAtCellCentreMapsBackToThatCell) {
    std::vector<QPointF> clicks;
    QObject::connect(&view, &StabilityChartView::pointClicked,
                     [&clicks](double x, double y) { clicks.emplace_back(x, y); });
    const double halfX = 0.5 * (chart.x.max - chart.x.min) / (chart.x.count - 1);
    const double halfY = 0.5 * (chart.y.max - chart.y.min) / (chart.y.count - 1);
    const std::vector<std::pair<int, int>> cells = {{0, 0}, {20, 25}, {39, 29}, {7, 13}, {33, 2}};
    // A click is sent once the double-click interval has passed (issue #13): a short one here.
    const int interval = QApplication::doubleClickInterval();
    QApplication::setDoubleClickInterval(20);
    for (const auto& [ix, iy] : cells) {
        const ChartLayout& layout = view.chartLayout();
        const std::size_t before = clicks.size();
        click(*view.viewport(), mousePosition(layout.toPixel(chart.x.value(ix), chart.y.value(iy))));
        EXPECT_EQ(clicks.size(), before);  // not yet: it could be the first of a double click
        ASSERT_TRUE(QTest::qWaitFor([&] { return clicks.size() == before + 1; }, 2000));
        EXPECT_NEAR(clicks.back().x(), chart.x.value(ix), halfX) << ix;
        EXPECT_NEAR(clicks.back().y(), chart.y.value(iy), halfY) << iy;
        const auto hit = cellIndexAt(chart, clicks.back().x(), clicks.back().y());
        ASSERT_TRUE(hit.has_value());
        EXPECT_EQ(*hit, QPoint(ix, iy));
    }
    EXPECT_EQ(clicks.size(), cells.size());
    QApplication::setDoubleClickInterval(interval);
    // Outside the plot: no click.
    click(*view.viewport(), QPointF(2, 2));
    EXPECT_EQ(clicks.size(), cells.size());
}

TEST_F(ViewFixture, HoverReportsTheCellUnderTheCursor) {
    std::vector<std::pair<QPointF, ChartCell>> hovers;
    QObject::connect(&view, &StabilityChartView::cellHovered,
                     [&hovers](double x, double y, const ChartCell& c) { hovers.push_back({QPointF(x, y), c}); });
    const ChartLayout& layout = view.chartLayout();
    send(*view.viewport(), QEvent::MouseMove, mousePosition(layout.toPixel(chart.x.value(20), chart.y.value(25))),
         Qt::NoButton, Qt::NoButton);
    ASSERT_EQ(hovers.size(), 1u);
    EXPECT_EQ(hovers[0].second.floquetExponent, chart.at(20, 25).floquetExponent);
    EXPECT_EQ(hovers[0].second.verdict, Verdict::Unstable);
    send(*view.viewport(), QEvent::MouseMove, mousePosition(layout.toPixel(chart.x.value(38), chart.y.value(28))),
         Qt::NoButton, Qt::NoButton);
    ASSERT_EQ(hovers.size(), 2u);
    EXPECT_FALSE(hovers[1].second.computed);
}

TEST_F(ViewFixture, WheelZoomKeepsThePointUnderTheCursor) {
    const ChartViewRange before = view.viewRange();
    EXPECT_EQ(before, chartExtent(chart));
    const QPointF pos = mousePosition(view.chartLayout().plot.center() + QPointF(80, -40));
    const QPointF pivot = view.chartLayout().toAxis(pos);
    wheel(*view.viewport(), pos, 240);  // two notches in
    const ChartViewRange after = view.viewRange();
    EXPECT_NEAR(after.width(), before.width() * 0.85 * 0.85, 1e-9);
    EXPECT_NEAR(after.height(), before.height() * 0.85 * 0.85, 1e-9);
    const QPointF again = view.chartLayout().toAxis(pos);
    EXPECT_NEAR(again.x(), pivot.x(), 1e-9);
    EXPECT_NEAR(again.y(), pivot.y(), 1e-9);
    // Zooming out never shows more than the chart.
    wheel(*view.viewport(), pos, -1200);
    EXPECT_EQ(view.viewRange(), chartExtent(chart));
}

TEST_F(ViewFixture, DragPansWithoutClicking) {
    int clicks = 0;
    QObject::connect(&view, &StabilityChartView::pointClicked, [&clicks](double, double) { ++clicks; });
    view.setViewRange({2.0, 3.0, 0.1, 0.2});
    const ChartViewRange start = view.viewRange();
    const ChartLayout& layout = view.chartLayout();
    const QPointF from = mousePosition(layout.plot.center());
    const QPointF to = from + QPointF(-100, 50);
    const double expectDx = 100 / layout.plot.width() * start.width();
    const double expectDy = 50 / layout.plot.height() * start.height();
    send(*view.viewport(), QEvent::MouseButtonPress, from, Qt::LeftButton, Qt::LeftButton);
    send(*view.viewport(), QEvent::MouseMove, from + QPointF(-50, 25), Qt::NoButton, Qt::LeftButton);
    send(*view.viewport(), QEvent::MouseMove, to, Qt::NoButton, Qt::LeftButton);
    send(*view.viewport(), QEvent::MouseButtonRelease, to, Qt::LeftButton, Qt::NoButton);
    const ChartViewRange r = view.viewRange();
    EXPECT_NEAR(r.xMin, start.xMin + expectDx, 1e-9);
    EXPECT_NEAR(r.yMin, start.yMin + expectDy, 1e-9);
    EXPECT_NEAR(r.width(), start.width(), 1e-9);
    EXPECT_EQ(clicks, 0);
    // A progressive update of the same chart keeps the zoom; new axes reset it.
    view.setChart(chart);
    EXPECT_EQ(view.viewRange(), r);
    StabilityChart other = chart;
    other.x.max = 6.0;
    view.setChart(other);
    EXPECT_EQ(view.viewRange(), chartExtent(other));
}

TEST_F(ViewFixture, PaintsTheSamePictureAsTheExport) {
    // Once the boundaries' line layer is there (new content paints without them until then).
    ASSERT_TRUE(QTest::qWaitFor([&] { return !view.isPreparing(); }, 20000));
    const QImage shown = view.grab().toImage().convertToFormat(QImage::Format_RGB32);
    ChartRenderOptions o = syntheticOptions();
    o.size = QSize(900, 600);
    const QImage exported = renderChartImage(chart, o);
    ASSERT_EQ(shown.size(), exported.size());
    long long same = 0;
    for (int y = 0; y < shown.height(); ++y)
        for (int x = 0; x < shown.width(); ++x)
            same += maxChannelDifference(shown.pixel(x, y), exported.pixel(x, y)) <= 16 ? 1 : 0;
    EXPECT_GE(static_cast<double>(same) / (shown.width() * shown.height()), 0.999);
}

// The view paints its heat map from the renderer's cached cell image: repaints, zooms and hovers
// reuse it; a new chart rebuilds it once.
TEST_F(ViewFixture, RepaintsReuseTheCellImageUntilTheChartChanges) {
    (void)view.grab();
    const int builds = view.renderer().cellImageBuilds();
    EXPECT_GE(builds, 1);
    (void)view.grab();
    wheel(*view.viewport(), view.chartLayout().plot.center(), 120);
    (void)view.grab();
    EXPECT_EQ(view.renderer().cellImageBuilds(), builds);

    auto shared = std::make_shared<const StabilityChart>(chart);
    view.setChart(shared);
    EXPECT_EQ(view.sharedChart(), shared);  // shared, not copied
    EXPECT_EQ(&view.chart(), shared.get());
    (void)view.grab();
    EXPECT_EQ(view.renderer().cellImageBuilds(), builds + 1);
    (void)view.grab();
    EXPECT_EQ(view.renderer().cellImageBuilds(), builds + 1);
    view.setChart(nullptr);  // an empty chart, not a crash
    (void)view.grab();
    EXPECT_TRUE(view.chart().cells.empty());
}

// New content is painted once its boundary and overlay layer has been stroked off the GUI
// thread; that repaint (and later ones) blits it, with the picture of direct strokes. A zoom
// step repaints at once with the old layer scaled and then gets the exact layer of its range.
TEST_F(ViewFixture, NewContentWaitsForItsLineLayerThenBlitsIt) {
    constexpr int kTimeoutMs = 20000;
    view.show();
    view.setChart(std::make_shared<const StabilityChart>(chart));
    EXPECT_TRUE(view.isPreparing());
    const auto layerFits = [this] {
        const auto& layer = view.renderer().lineLayer();
        return layer && StabilityChartRenderer::lineLayerFits(*layer, view.chartLayout(), view.chart(),
                                                              view.options(), view.devicePixelRatioF());
    };
    ASSERT_TRUE(QTest::qWaitFor([&] { return !view.isPreparing() && layerFits(); }, kTimeoutMs));
    const int direct = view.renderer().directLinePaints();
    const int blits = view.renderer().lineLayerBlits();
    const QImage blitted = view.grab().toImage().convertToFormat(QImage::Format_RGB32);
    EXPECT_EQ(view.renderer().directLinePaints(), direct);
    EXPECT_EQ(view.renderer().lineLayerBlits(), blits + 1);

    view.renderer().invalidateCache();  // drops the layer: the lines stroked directly
    const QImage stroked = view.grab().toImage().convertToFormat(QImage::Format_RGB32);
    EXPECT_EQ(view.renderer().directLinePaints(), direct + 1);
    ASSERT_EQ(blitted.size(), stroked.size());
    int worst = 0;
    for (int y = 0; y < blitted.height(); ++y)
        for (int x = 0; x < blitted.width(); ++x)
            worst = std::max(worst, maxChannelDifference(blitted.pixel(x, y), stroked.pixel(x, y)));
    EXPECT_LE(worst, 2);

    ASSERT_TRUE(QTest::qWaitFor(layerFits, kTimeoutMs));
    wheel(*view.viewport(), view.chartLayout().plot.center(), 120);
    EXPECT_FALSE(view.isPreparing());  // a zoom is not held back
    EXPECT_FALSE(layerFits());
    const int beforeZoomPaint = view.renderer().directLinePaints();
    const int scaledBefore = view.renderer().approximateLinePaints();
    (void)view.grab();  // one notch: the old layer scaled by 1 / 0.85, no strokes
    EXPECT_EQ(view.renderer().directLinePaints(), beforeZoomPaint);
    EXPECT_EQ(view.renderer().approximateLinePaints(), scaledBefore + 1);
    ASSERT_TRUE(QTest::qWaitFor(layerFits, kTimeoutMs));
    const int directAfter = view.renderer().directLinePaints(), blitsAfter = view.renderer().lineLayerBlits();
    (void)view.grab();
    EXPECT_EQ(view.renderer().directLinePaints(), directAfter);
    EXPECT_EQ(view.renderer().lineLayerBlits(), blitsAfter + 1);
}

}  // namespace
}  // namespace strutt::ui::test
