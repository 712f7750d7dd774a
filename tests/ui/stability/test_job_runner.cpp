// ChartJobRunner: results equal the direct computation, superseded and cancelled runs deliver
// nothing, destruction mid-run neither crashes nor hangs. Waits with QSignalSpy / qWaitFor.
#include <gtest/gtest.h>

#include <QImage>
#include <QPainter>
#include <QSignalSpy>
#include <QTest>
#include <QThreadPool>
#include <memory>
#include <vector>

#include "strutt/scene/scene_io.h"
#include "strutt/ui/stability/chart_defaults.h"
#include "strutt/ui/stability/chart_job_runner.h"
#include "strutt/ui/stability/stability_chart_view.h"

namespace strutt::ui::test {
namespace {

constexpr int kTimeoutMs = 20000;

Scene sec5() { return presetScene("liu-parker-sec5"); }

/// 40 x 10 cells at tol 1e-6: well under a second.
ChartSpec smallSpec(int xCount = 40) {
    ChartSpec spec;
    spec.x = parseChartAxis("fm:1:13:" + std::to_string(xCount));
    spec.y = parseChartAxis("mesh.epsilon:0:0.3:10");
    spec.settings.tol = 1e-6;
    return spec;
}

StabilityChart chartArgument(const QSignalSpy& spy, int index) {
    return spy.at(index).at(0).value<StabilityChart>();
}

void expectSameCells(const StabilityChart& a, const StabilityChart& b) {
    ASSERT_EQ(a.cells.size(), b.cells.size());
    EXPECT_EQ(a.x.count, b.x.count);
    EXPECT_EQ(a.y.count, b.y.count);
    EXPECT_EQ(a.computedCells, b.computedCells);
    for (std::size_t i = 0; i < a.cells.size(); ++i) {
        EXPECT_EQ(a.cells[i].computed, b.cells[i].computed) << "cell " << i;
        EXPECT_EQ(a.cells[i].floquetExponent, b.cells[i].floquetExponent) << "cell " << i;
        EXPECT_EQ(a.cells[i].verdict, b.cells[i].verdict) << "cell " << i;
    }
    EXPECT_EQ(a.boundaries.size(), b.boundaries.size());
    EXPECT_EQ(a.regions.size(), b.regions.size());
}

TEST(ChartJobRunner, ResultEqualsDirectComputation) {
    ChartJobRunner runner;
    QSignalSpy finished(&runner, &ChartJobRunner::finished);
    QSignalSpy partial(&runner, &ChartJobRunner::partialReady);
    QSignalSpy progress(&runner, &ChartJobRunner::progress);
    runner.start(sec5(), smallSpec());
    EXPECT_TRUE(runner.isRunning());
    ASSERT_TRUE(finished.wait(kTimeoutMs));
    EXPECT_FALSE(runner.isRunning());
    const StabilityChart chart = chartArgument(finished, 0);
    EXPECT_EQ(chart.status, Status::Ok);
    expectSameCells(chart, computeStabilityChart(sec5(), smallSpec()));
    // The coarse preview came first and was incomplete.
    ASSERT_GE(partial.count(), 1);
    const StabilityChart preview = chartArgument(partial, 0);
    EXPECT_LT(preview.computedCells, chart.computedCells);
    EXPECT_GE(progress.count(), 1);
}

// The shared signals carry the same chart as the reference ones, without a copy per receiver.
TEST(ChartJobRunner, SharedSignalsCarryTheSameChart) {
    ChartJobRunner runner;
    std::vector<const StabilityChart*> byReference;
    std::vector<std::shared_ptr<const StabilityChart>> shared;
    std::vector<std::shared_ptr<const StabilityChart>> previews;
    QObject::connect(&runner, &ChartJobRunner::finished, [&](const StabilityChart& c) { byReference.push_back(&c); });
    QObject::connect(&runner, &ChartJobRunner::finishedShared,
                     [&](std::shared_ptr<const StabilityChart> c) { shared.push_back(std::move(c)); });
    QObject::connect(&runner, &ChartJobRunner::partialReadyShared,
                     [&](std::shared_ptr<const StabilityChart> c) { previews.push_back(std::move(c)); });
    QSignalSpy finished(&runner, &ChartJobRunner::finishedShared);
    runner.start(sec5(), smallSpec());
    ASSERT_TRUE(finished.wait(kTimeoutMs));
    ASSERT_EQ(byReference.size(), 1u);
    ASSERT_EQ(shared.size(), 1u);
    ASSERT_TRUE(shared[0]);
    EXPECT_EQ(byReference[0], shared[0].get());  // one chart object for both signals
    expectSameCells(*shared[0], computeStabilityChart(sec5(), smallSpec()));
    ASSERT_GE(previews.size(), 1u);
    ASSERT_TRUE(previews[0]);
    EXPECT_LT(previews[0]->computedCells, shared[0]->computedCells);
}

// The finished result carries its heat map, made on the worker: pixel for pixel the image the
// renderer builds on the GUI thread for the Stability tab's colouring, and a view showing the
// result repaints without building it.
TEST(ChartJobRunner, FinishedResultCarriesTheReadyCellImage) {
    ChartJobRunner runner;
    std::vector<std::shared_ptr<const StabilityChart>> shared;
    QObject::connect(&runner, &ChartJobRunner::finishedShared,
                     [&](std::shared_ptr<const StabilityChart> c) { shared.push_back(std::move(c)); });
    QSignalSpy results(&runner, &ChartJobRunner::finishedResult);
    runner.start(sec5(), smallSpec());
    ASSERT_TRUE(results.wait(kTimeoutMs));
    ASSERT_EQ(results.count(), 1);
    const ChartResult result = results.at(0).at(0).value<ChartResult>();
    ASSERT_TRUE(result.chart);
    ASSERT_TRUE(result.cellImage);
    ASSERT_EQ(shared.size(), 1u);
    EXPECT_EQ(result.chart, shared[0]);  // the same chart as the other signals

    const ChartRenderOptions options = chartOptions(*result.chart, sec5(), false);
    const StabilityChartRenderer gui;
    QImage picture(900, 600, QImage::Format_RGB32);
    {
        QPainter p(&picture);
        gui.paint(p, QRectF(0, 0, 900, 600), *result.chart, options);
    }
    ASSERT_EQ(gui.cellImageBuilds(), 1);
    ASSERT_TRUE(gui.cellImage());
    EXPECT_EQ(result.cellImage->image.size(), QSize(40, 10));
    EXPECT_TRUE(result.cellImage->image == gui.cellImage()->image);
    EXPECT_TRUE(result.cellImage->grey == gui.cellImage()->grey);

    StabilityChartView view;
    view.resize(900, 600);
    view.setOptions(options);
    view.setChart(result.chart, result.cellImage);
    (void)view.grab();
    (void)view.grab();
    EXPECT_EQ(view.renderer().cellImageBuilds(), 0);
    EXPECT_EQ(view.renderer().cellImage(), result.cellImage);
}

TEST(ChartJobRunner, OnlyTheNewestRunIsDelivered) {
    ChartJobRunner runner;
    QSignalSpy finished(&runner, &ChartJobRunner::finished);
    runner.start(sec5(), smallSpec(30));  // A
    runner.start(sec5(), smallSpec(40));  // B
    ASSERT_TRUE(finished.wait(kTimeoutMs));
    // Every run has returned (A too, completed or stopped) and been delivered or dropped.
    ASSERT_TRUE(QTest::qWaitFor([&] { return runner.runsInFlight() == 0; }, kTimeoutMs));
    ASSERT_EQ(finished.count(), 1);
    EXPECT_EQ(chartArgument(finished, 0).x.count, 40);
}

TEST(ChartJobRunner, ACompletedSupersededRunIsDropped) {
    ChartJobRunner runner;
    QSignalSpy finished(&runner, &ChartJobRunner::finished);
    runner.start(sec5(), smallSpec(30));  // A
    // Block this thread until A has completed on its worker: its result is queued, not delivered.
    QThreadPool::globalInstance()->waitForDone();
    ASSERT_EQ(finished.count(), 0);
    runner.start(sec5(), smallSpec(40));  // B supersedes the completed A
    ASSERT_TRUE(finished.wait(kTimeoutMs));
    ASSERT_TRUE(QTest::qWaitFor([&] { return runner.runsInFlight() == 0; }, kTimeoutMs));
    ASSERT_EQ(finished.count(), 1);
    EXPECT_EQ(chartArgument(finished, 0).x.count, 40);
}

TEST(ChartJobRunner, NothingIsDeliveredAfterCancel) {
    ChartJobRunner runner;
    QSignalSpy finished(&runner, &ChartJobRunner::finished);
    QSignalSpy failed(&runner, &ChartJobRunner::failed);
    runner.start(sec5(), smallSpec());
    runner.cancel();
    EXPECT_FALSE(runner.isRunning());
    ASSERT_TRUE(QTest::qWaitFor([&] { return runner.runsInFlight() == 0; }, kTimeoutMs));
    EXPECT_EQ(finished.count(), 0);
    EXPECT_EQ(failed.count(), 0);
}

TEST(ChartJobRunner, InvalidSpecFails) {
    ChartJobRunner runner;
    QSignalSpy failed(&runner, &ChartJobRunner::failed);
    ChartSpec spec = smallSpec();
    spec.y = parseChartAxis("mesh.epsilon:0:2:10");  // epsilon <= 1
    runner.start(sec5(), spec);
    ASSERT_TRUE(failed.wait(kTimeoutMs));
    EXPECT_TRUE(failed.at(0).at(0).toString().contains(QStringLiteral("mesh.epsilon")))
        << failed.at(0).at(0).toString().toStdString();
}

TEST(ChartJobRunner, DestroyedMidComputationNeitherCrashesNorHangs) {
    auto runner = std::make_unique<ChartJobRunner>();
    QSignalSpy progress(runner.get(), &ChartJobRunner::progress);
    ChartSpec big = smallSpec(400);
    big.y = parseChartAxis("mesh.epsilon:0:0.3:100");
    runner->start(sec5(), big);
    ASSERT_TRUE(progress.wait(kTimeoutMs));
    runner.reset();  // requests a stop and waits
    SUCCEED();
}

}  // namespace
}  // namespace strutt::ui::test
