// ResultViews: the result tabs beside the chart are wired to the window's scene and chart
// clicks, and an edit reruns only the tab that is shown (the others when they are shown, and
// never when their inputs did not change).
#include <gtest/gtest.h>

#include <QDoubleSpinBox>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include "strutt/floquet/floquet.h"
#include "strutt/model/model.h"
#include "strutt/stability/perturbation.h"
#include "strutt/response/response.h"
#include "strutt/scene/scene_io.h"
#include "strutt/scene/scene_paths.h"
#include "strutt/ui/views/accuracy_view.h"
#include "strutt/ui/plots/exportable_view.h"
#include "strutt/ui/window/main_window.h"
#include "strutt/ui/stability/stability_tab.h"
#include "strutt/ui/views/mesh_view.h"
#include "strutt/ui/views/modes_view.h"
#include "strutt/ui/views/response_view.h"
#include "strutt/ui/views/study_view.h"
#include "strutt/ui/window/result_views.h"
#include "strutt/ui/editor/scene_editor.h"
#include "strutt/ui/views/sweep_view.h"

namespace strutt::ui::test {
namespace {

constexpr int kTimeoutMs = 30000;

struct ResultViewsFixture : ::testing::Test {
    void SetUp() override {
        window.setSettingsFile(dir.filePath(QStringLiteral("settings.ini")));
        window.setAutosaveDirectory(dir.filePath(QStringLiteral("autosave")));
        window.setChartResolution({20, 6});
        views = new ResultViews(&window);
        ASSERT_TRUE(window.loadPreset(QStringLiteral("liu-parker-table1")));
    }
    QTemporaryDir dir;
    MainWindow window;
    ResultViews* views = nullptr;
};

TEST_F(ResultViewsFixture, EveryResultTabIsAnExportableTabOfTheWindow) {
    QStringList titles;
    for (int i = 0; i < window.tabs()->count(); ++i) titles << window.tabs()->tabText(i);
    EXPECT_EQ(titles, (QStringList{"Stability", "Response", "Sweep", "Mesh", "Modes", "Accuracy", "Study"}));
    for (QObject* v : std::initializer_list<QObject*>{views->response(), views->sweep(), views->mesh(),
                                                      views->modes(), views->accuracy(), views->study()}) {
        QWidget* tab = views->tabOf(v);
        ASSERT_NE(tab, nullptr);
        EXPECT_TRUE(window.resultViews().contains(tab));
        EXPECT_NE(dynamic_cast<ExportableView*>(tab), nullptr);
    }
    // Defaults around the first natural frequency (Table 1: f1 = 1835 Hz).
    EXPECT_NEAR(views->responseFm()->value(), 1835.0, 0.5);
    EXPECT_NEAR(views->sweepFrom()->value(), 0.6 * 1835.0, 1.0);
    EXPECT_NEAR(views->sweepTo()->value(), 1.4 * 1835.0, 1.0);
}

TEST_F(ResultViewsFixture, AnEditRecomputesOnlyTheShownTabAndTheOthersWhenShown) {
    window.tabs()->setCurrentWidget(views->tabOf(views->mesh()));
    EXPECT_EQ(views->runCount(views->mesh()), 1);
    EXPECT_FALSE(views->isStale(views->mesh()));
    EXPECT_EQ(views->runCount(views->modes()), 0);  // never shown: never computed

    QDoubleSpinBox* mu = window.sceneEditor()->spinBox(QStringLiteral("friction.mu"));
    ASSERT_NE(mu, nullptr);
    mu->setValue(0.05);
    EXPECT_EQ(views->runCount(views->mesh()), 2);  // shown: recomputed at once
    EXPECT_TRUE(views->isStale(views->modes()));
    EXPECT_EQ(views->runCount(views->modes()), 0);
    // The mesh view shows the edited scene's numbers.
    EXPECT_TRUE(views->mesh()->csvText().startsWith(QStringLiteral("phase,k1,k2,l1,l2,dW_friction,dW_no_bending\n")));

    window.tabs()->setCurrentWidget(views->tabOf(views->modes()));
    EXPECT_EQ(views->runCount(views->modes()), 1);
    ASSERT_TRUE(views->modes()->hasExportableResult());
    const ModalData direct = modalAnalysis(window.scene());
    EXPECT_TRUE(views->modes()->csvText().contains(QString::number(direct.frequency[0], 'g', 17)) ||
                views->modes()->csvText().contains(QString::number(direct.frequency[0], 'g', 15)));

    // Back to Mesh and Modes without an edit: nothing reruns.
    window.tabs()->setCurrentWidget(views->tabOf(views->mesh()));
    window.tabs()->setCurrentWidget(views->tabOf(views->modes()));
    EXPECT_EQ(views->runCount(views->mesh()), 2);
    EXPECT_EQ(views->runCount(views->modes()), 1);

    // While Mesh is shown, an edit and its undo bring the inputs back to what Modes last
    // computed: Modes is stale, but showing it finds nothing changed and does not rerun.
    window.tabs()->setCurrentWidget(views->tabOf(views->mesh()));
    mu->setValue(0.07);
    window.undoStack()->undo();
    EXPECT_EQ(views->runCount(views->mesh()), 4);  // shown: ran for the edit and for the undo
    EXPECT_TRUE(views->isStale(views->modes()));
    window.tabs()->setCurrentWidget(views->tabOf(views->modes()));
    EXPECT_FALSE(views->isStale(views->modes()));
    EXPECT_EQ(views->runCount(views->modes()), 1);
}

TEST_F(ResultViewsFixture, AChartPointRunsTheTransientThereAndEditsKeepThePoint) {
    QSignalSpy chart(&window, &MainWindow::chartFinished);
    ASSERT_TRUE(chart.wait(kTimeoutMs));  // a click lands on a chart that is shown
    Scene point = window.scene();
    ASSERT_TRUE(setNumericField(point, "mesh.epsilon", 0.2));  // the default y axis is epsilon
    QSignalSpy done(views->response(), &ResponseView::finished);
    views->responsePeriods()->setValue(20);
    views->showPoint(point, 2000.0);
    EXPECT_EQ(window.tabs()->currentWidget(), views->tabOf(views->response()));
    ASSERT_TRUE(done.wait(kTimeoutMs));
    EXPECT_EQ(views->runCount(views->response()), 1);  // exactly one run for the click
    ASSERT_TRUE(views->response()->run().has_value());
    EXPECT_EQ(views->response()->run()->scene.mesh.epsilon, 0.2);
    EXPECT_EQ(views->response()->run()->spec.fm, 2000.0);
    EXPECT_EQ(views->response()->run()->spec.periods, 20.0);
    // The same numbers as a direct core call.
    const ResponseResult direct =
        simulateResponse(point, views->response()->specFor(point, 2000.0, 20.0));
    ASSERT_EQ(direct.samples.size(), views->response()->run()->response.samples.size());
    EXPECT_EQ(direct.samples.back().x[0], views->response()->run()->response.samples.back().x[0]);

    // An edit reruns it at the same point: mu changes, epsilon stays at the point's value.
    QDoubleSpinBox* mu = window.sceneEditor()->spinBox(QStringLiteral("friction.mu"));
    mu->setValue(0.02);
    ASSERT_TRUE(done.wait(kTimeoutMs));
    EXPECT_EQ(views->runCount(views->response()), 2);
    EXPECT_EQ(views->response()->run()->scene.friction.mu, 0.02);
    EXPECT_EQ(views->response()->run()->scene.mesh.epsilon, 0.2);
}

TEST_F(ResultViewsFixture, EditsTheFloquetAnalysisDoesNotReadKeepTheChart) {
    QSignalSpy chart(&window, &MainWindow::chartFinished);
    ASSERT_TRUE(chart.wait(kTimeoutMs));
    ASSERT_TRUE(window.isChartCurrent());
    window.tabs()->setCurrentWidget(views->tabOf(views->mesh()));
    const int meshRuns = views->runCount(views->mesh());
    QDoubleSpinBox* torque = window.sceneEditor()->spinBox(QStringLiteral("load.torque"));
    ASSERT_NE(torque, nullptr);
    torque->setValue(150.0);  // transients and the static analysis read it; Floquet does not
    EXPECT_EQ(window.scene().load.torque, 150.0);
    EXPECT_TRUE(window.isChartCurrent());                   // no rerun scheduled
    EXPECT_EQ(views->runCount(views->mesh()), meshRuns + 1);  // the shown mesh tab did rerun
    QDoubleSpinBox* mu = window.sceneEditor()->spinBox(QStringLiteral("friction.mu"));
    mu->setValue(0.03);
    EXPECT_FALSE(window.isChartCurrent());  // mu changes the chart: rerun scheduled
    ASSERT_TRUE(chart.wait(kTimeoutMs));
    EXPECT_TRUE(window.isChartCurrent());
}

TEST_F(ResultViewsFixture, TheChartCarriesTheMultipleScalesTonguesAsLabelledOverlays) {
    ASSERT_TRUE(window.loadPreset(QStringLiteral("liu-parker-sec5")));
    QSignalSpy chart(&window, &MainWindow::chartFinished);
    ASSERT_TRUE(chart.wait(kTimeoutMs));
    const auto& overlays = window.stabilityTab()->overlays();
    ASSERT_FALSE(overlays.isEmpty());
    // The primary 2f3 tongue: its low edge is labelled, and at the largest epsilon it equals the
    // core's multiple-scales edge.
    const ChartOverlayCurve* primary = nullptr;
    for (const auto& c : overlays)
        if (c.label == QStringLiteral("2f3, s=1")) primary = &c;
    ASSERT_NE(primary, nullptr);
    ASSERT_FALSE(primary->points.isEmpty());
    Scene at = window.scene();
    at.mesh.epsilon = primary->points.back().y();
    PerturbationSettings settings;
    settings.orders = 3;
    settings.variant = PerturbationVariant::MeanCorrected;
    const Tongue* t = computePerturbation(GearPairModel(at), settings).find("2f3, s=1");
    ASSERT_NE(t, nullptr);
    EXPECT_EQ(primary->points.back().x(), t->fmLow);
    EXPECT_TRUE(primary->dashed);
}

TEST_F(ResultViewsFixture, HoverReadsTheExponentTheLeadingMultiplierAndTheTongue) {
    ASSERT_TRUE(window.loadPreset(QStringLiteral("liu-parker-sec5")));
    QSignalSpy chart(&window, &MainWindow::chartFinished);
    ASSERT_TRUE(chart.wait(kTimeoutMs));
    ChartCell cell;
    cell.computed = true;
    cell.floquetExponent = 0.5;
    cell.verdict = Verdict::Unstable;
    emit window.stabilityTab()->cellHovered(11.4, 0.2, cell);  // inside the primary 2f3 tongue
    const QString text = window.statusText();
    Scene at = window.scene();
    at.mesh.epsilon = 0.2;
    const FloquetResult r = computeFloquet(at, 11.4, FloquetSettings{});
    EXPECT_TRUE(text.contains(QStringLiteral("in 2f3, s=1"))) << text.toStdString();
    EXPECT_TRUE(text.contains(QString::number(std::exp(r.multipliers.front().logModulus), 'g', 5)))
        << text.toStdString();
}

TEST_F(ResultViewsFixture, SweepTabRunsItsControlsRangeUpAndDown) {
    views->sweepFrom()->setValue(1800);
    views->sweepTo()->setValue(1900);
    views->sweepCount()->setValue(3);
    views->sweepPeriods()->setValue(20);
    QSignalSpy done(views->sweep(), &SweepView::finished);
    window.tabs()->setCurrentWidget(views->tabOf(views->sweep()));
    ASSERT_TRUE(done.wait(kTimeoutMs));
    ASSERT_TRUE(views->sweep()->result().has_value());
    const auto& r = *views->sweep()->result();
    EXPECT_EQ(r.spec.fmStart, 1800.0);
    EXPECT_EQ(r.spec.fmEnd, 1900.0);
    EXPECT_EQ(r.spec.count, 3);
    EXPECT_EQ(r.spec.periodsPerSpeed, 20);
    ASSERT_EQ(r.up.points.size(), 3u);
    ASSERT_EQ(r.down.points.size(), 3u);
    EXPECT_EQ(r.up.points.front().fm, 1800.0);
    EXPECT_EQ(r.down.points.front().fm, 1900.0);
}

}  // namespace
}  // namespace strutt::ui::test
