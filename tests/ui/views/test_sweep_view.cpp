// The Sweep tab on Qt Charts (issue #14): the stacked amplitude / contact-loss plots share the x
// zoom and their plot lefts, the curves hold the core result's numbers (u_rms or peak-to-peak),
// the Campbell diagram's marks are the spectrum bins above the floor, placed by the mapping, and
// the read-out names the speed under the cursor.
#include <gtest/gtest.h>

#include <QImage>
#include <QProcess>
#include <QSpinBox>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QLineSeries>
#include <QSignalSpy>
#include <QTest>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

#include "plots/campbell_marks_item.h"
#include "plots/plot_chart.h"
#include "plots/plot_render.h"
#include "strutt/scene/scene_io.h"
#include "strutt/ui/plots/plot_view.h"
#include "strutt/ui/views/response_view.h"
#include "strutt/ui/views/sweep_view.h"
#include "strutt/ui/window/main_window.h"
#include "strutt/ui/window/result_views.h"

namespace strutt::ui::test {
namespace {

constexpr int kTimeoutMs = 60000;

struct Shown {
    SweepView view;
    bool run(int count = 8) {
        SweepSpec spec;
        spec.fmStart = 1600;
        spec.fmEnd = 2400;
        spec.count = count;
        spec.periodsPerSpeed = 24;
        spec.measurePeriods = 8;
        QSignalSpy done(&view, &SweepView::finished);
        view.resize(1000, 600);
        view.show();
        view.startSweep(presetScene("liu-parker-table1"), spec);
        if (!done.wait(kTimeoutMs)) return false;
        QCoreApplication::processEvents();
        return true;
    }
};

/// Line series with at least two points other than reference lines: the up and down curves.
std::vector<QLineSeries*> curves(const detail::PlotChart& chart, int count) {
    std::vector<QLineSeries*> out;
    for (QAbstractSeries* a : chart.series())
        if (auto* l = qobject_cast<QLineSeries*>(a); l != nullptr && l->count() == count) out.push_back(l);
    return out;
}

TEST(SweepCharts, StackedPlotsShareTheZoomAndTheirLefts) {
    Shown s;
    ASSERT_TRUE(s.run());
    PlotView* amp = s.view.amplitudeView();
    PlotView* loss = s.view.contactView();
    auto left = [](PlotView* v) { return v->mapFromScene(v->plotChart()->mapToScene(v->plotChart()->plotArea().topLeft())).x(); };
    EXPECT_NEAR(left(amp), left(loss), 1.0);
    const QPointF at = amp->positionOf(QPointF(2000, 0));
    for (int i = 0; i < 4; ++i) {
        QWheelEvent wheel(at, amp->viewport()->mapToGlobal(at), QPoint(), QPoint(0, 120), Qt::NoButton, Qt::NoModifier,
                          Qt::NoScrollPhase, false);
        QCoreApplication::sendEvent(amp->viewport(), &wheel);
    }
    const double x0 = amp->plotChart()->axisX()->min(), x1 = amp->plotChart()->axisX()->max();
    EXPECT_LT(x1 - x0, 0.6 * 800);
    EXPECT_DOUBLE_EQ(loss->plotChart()->axisX()->min(), x0);
    EXPECT_DOUBLE_EQ(loss->plotChart()->axisX()->max(), x1);
    // Panning the lower plot moves the upper one.
    QTest::mousePress(loss->viewport(), Qt::LeftButton, Qt::NoModifier, QPoint(300, 60));
    QTest::mouseMove(loss->viewport(), QPoint(340, 60));
    QTest::mouseMove(loss->viewport(), QPoint(380, 60));
    QTest::mouseRelease(loss->viewport(), Qt::LeftButton, Qt::NoModifier, QPoint(380, 60));
    EXPECT_LT(amp->plotChart()->axisX()->min(), x0);
    EXPECT_DOUBLE_EQ(amp->plotChart()->axisX()->min(), loss->plotChart()->axisX()->min());
}

TEST(SweepCharts, CurvesHoldTheCoreNumbersRmsOrPeakToPeak) {
    Shown s;
    ASSERT_TRUE(s.run());
    const auto& r = *s.view.result();
    auto check = [&](auto get) {
        const auto lines = curves(*s.view.amplitudeView()->plotChart(), 8);
        ASSERT_EQ(lines.size(), 2u);
        const double factor = s.view.amplitudeView()->plotChart()->axisY()->property("factor").toDouble();
        for (int i = 0; i < 8; ++i) {
            EXPECT_DOUBLE_EQ(lines[0]->at(i).x(), r.up.points[static_cast<std::size_t>(i)].fm);
            EXPECT_DOUBLE_EQ(lines[0]->at(i).y(), get(r.up.points[static_cast<std::size_t>(i)]) / factor);
            EXPECT_DOUBLE_EQ(lines[1]->at(i).y(), get(r.down.points[static_cast<std::size_t>(i)]) / factor);
        }
    };
    check([](const SweepPoint& p) { return p.uRms; });
    s.view.setMeasure(SweepView::Measure::PeakToPeak);
    check([](const SweepPoint& p) { return p.uMax - p.uMin; });
    const auto loss = curves(*s.view.contactView()->plotChart(), 8);
    ASSERT_EQ(loss.size(), 2u);
    for (int i = 0; i < 8; ++i) EXPECT_DOUBLE_EQ(loss[0]->at(i).y(), 100.0 * r.up.points[static_cast<std::size_t>(i)].contactLossFraction);
    // The read-out names the speed nearest to the cursor and both sweeps' values there.
    PlotView* amp = s.view.amplitudeView();
    const SweepPoint& p = r.up.points[3];
    QTest::mouseMove(amp->viewport(), amp->positionOf(QPointF(p.fm + 5, 1.0)).toPoint());
    EXPECT_TRUE(amp->readoutText().contains(QStringLiteral("fm = %1 Hz").arg(QString::number(p.fm, 'g', 6))))
        << amp->readoutText().toStdString();
}

TEST(SweepCharts, CampbellMarksAreTheBinsAboveTheFloorWhereTheMappingSays) {
    Shown s;
    ASSERT_TRUE(s.run());
    const auto& sweep = s.view.result()->down;
    detail::PlotChart* chart = s.view.campbellView()->plotChart();
    const detail::CampbellMarksItem* item = nullptr;
    for (QGraphicsItem* child : chart->childItems())
        if (auto* m = dynamic_cast<detail::CampbellMarksItem*>(child)) item = m;
    ASSERT_NE(item, nullptr);
    double amax = 0;
    for (const auto& p : sweep.points)
        for (std::size_t j = 1; j < p.spectrum.size(); ++j) amax = std::max(amax, p.spectrum[j]);
    const double yTop = chart->axisY()->homeMax();
    std::size_t expected = 0;
    for (const auto& p : sweep.points)
        for (std::size_t j = 1; j < p.spectrum.size() && j * p.spectrumResolution <= yTop; ++j)
            expected += p.spectrum[j] >= 1e-3 * amax ? 1 : 0;
    EXPECT_EQ(item->marks().size(), expected);
    EXPECT_EQ(item->largest(), amax);
    // The largest mark in the exported picture: the Campbell panel is the right half.
    const QImage image = renderExportImage(s.view, QSize(1000, 600));
    detail::PlotChart* fresh = s.view.buildCampbellChart();
    detail::layOutChart(*fresh, QSizeF(500, 600));
    const auto& m = item->marks().back();
    const QPoint q = (fresh->toPixel(m.x, m.y) + QPointF(500, 0)).toPoint();
    EXPECT_EQ(image.pixelColor(q), detail::campbellColor(1.0));
    delete fresh;
    // Hovering the mark reads its amplitude.
    PlotView* view = s.view.campbellView();
    QTest::mouseMove(view->viewport(), view->positionOf(QPointF(m.x, m.y)).toPoint());
    EXPECT_TRUE(view->readoutText().contains(QStringLiteral("|U| = %1").arg(QString::number(m.amplitude, 'g', 6))))
        << view->readoutText().toStdString();
}

// A click on the amplitude plot picks the nearest swept speed; in the main window the Response
// tab then runs the transient there.
TEST(SweepCharts, AClickPicksTheNearestSpeedAndTheWindowRunsItsTransient) {
    QTemporaryDir dir;
    MainWindow window;
    window.setSettingsFile(dir.filePath(QStringLiteral("settings.ini")));
    window.setAutosaveDirectory(dir.filePath(QStringLiteral("autosave")));
    window.setChartResolution({12, 4});
    auto* views = new ResultViews(&window);
    ASSERT_TRUE(window.loadPreset(QStringLiteral("liu-parker-table1")));
    window.resize(900, 600);
    window.show();
    views->sweepFrom()->setValue(1600);
    views->sweepTo()->setValue(2400);
    views->sweepCount()->setValue(5);
    views->sweepPeriods()->setValue(20);
    QSignalSpy done(views->sweep(), &SweepView::finished);
    window.tabs()->setCurrentWidget(views->tabOf(views->sweep()));
    ASSERT_TRUE(done.wait(kTimeoutMs));
    QCoreApplication::processEvents();
    PlotView* amp = views->sweep()->amplitudeView();
    QSignalSpy picked(views->sweep(), &SweepView::speedPicked);
    QSignalSpy response(views->response(), &ResponseView::finished);
    QTest::mouseClick(amp->viewport(), Qt::LeftButton, Qt::NoModifier, amp->positionOf(QPointF(2210, 1.0)).toPoint());
    ASSERT_EQ(picked.count(), 1);
    EXPECT_EQ(picked.front().front().toDouble(), 2200.0);  // speeds 1600, 1800, ..., 2400
    EXPECT_EQ(window.tabs()->currentWidget(), views->tabOf(views->response()));
    ASSERT_TRUE(response.count() > 0 || response.wait(kTimeoutMs));
    ASSERT_TRUE(views->response()->run().has_value());
    EXPECT_EQ(views->response()->run()->spec.fm, 2200.0);
}

// The tool row (Campbell direction, u_rms / peak-to-peak, status, progress, Cancel) never widens a
// 900 px window, also while a sweep runs (progress bar and Cancel shown), at 100 % and 200 %
// (issue #13, item 8; Layout.EveryTabFits900x600 checks it only as far as its sweep still runs).
TEST(SweepCharts, TheToolRowFits900PxWhileASweepRuns) {
    QTemporaryDir dir;
    MainWindow window;
    window.setSettingsFile(dir.filePath(QStringLiteral("settings.ini")));
    window.setAutosaveDirectory(dir.filePath(QStringLiteral("autosave")));
    window.setChartResolution({12, 4});
    auto* views = new ResultViews(&window);
    ASSERT_TRUE(window.loadPreset(QStringLiteral("liu-parker-table1")));
    window.resize(900, 600);
    window.show();
    window.tabs()->setCurrentWidget(views->tabOf(views->sweep()));
    SweepSpec longer;
    longer.fmStart = 1600;
    longer.fmEnd = 2400;
    longer.count = 40;
    longer.periodsPerSpeed = 400;
    views->sweep()->startSweep(window.scene(), longer);
    ASSERT_TRUE(views->sweep()->isRunning());
    QCoreApplication::processEvents();
    EXPECT_LE(window.minimumSizeHint().width(), 900);
    EXPECT_EQ(window.width(), 900);
    views->sweep()->cancel();
    QTRY_COMPARE_WITH_TIMEOUT(views->sweep()->runsInFlight(), 0, kTimeoutMs);
}

TEST(SweepCharts, TheToolRowFits900PxWhileASweepRunsAt200Percent) {
    if (qEnvironmentVariableIsSet("QT_SCALE_FACTOR")) GTEST_SKIP() << "already the scaled run";
    QProcess child;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("QT_SCALE_FACTOR"), QStringLiteral("2"));
    child.setProcessEnvironment(env);
    child.start(QCoreApplication::applicationFilePath(),
                {QStringLiteral("--gtest_filter=SweepCharts.TheToolRowFits900PxWhileASweepRuns")});
    ASSERT_TRUE(child.waitForFinished(60000));
    EXPECT_EQ(child.exitCode(), 0) << child.readAllStandardOutput().toStdString();
}

}  // namespace
}  // namespace strutt::ui::test
