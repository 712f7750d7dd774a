// Issue #13, "fix what breaks trust": each defect a new user met, driven with real events
// (mouse clicks, wheel events, key sequences) on the offscreen platform. Every test here failed
// before its fix (see the commit messages).
#include <gtest/gtest.h>

#include <QAction>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QProcess>
#include <QRegularExpression>
#include <QScrollArea>
#include <QScrollBar>
#include <QSignalSpy>
#include <QSlider>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>
#include <QWheelEvent>
#include <cmath>

#include "strutt/floquet/floquet.h"
#include "strutt/model/model.h"
#include "strutt/scene/scene_io.h"
#include "strutt/scene/scene_paths.h"
#include "strutt/ui/stability/chart_axis_panel.h"
#include "strutt/ui/window/main_window.h"
#include "strutt/ui/views/response_view.h"
#include "strutt/ui/window/result_views.h"
#include "strutt/ui/editor/scene_editor.h"
#include "strutt/ui/stability/stability_chart_view.h"
#include "strutt/ui/stability/stability_tab.h"

namespace strutt::ui::test {
namespace {

constexpr int kTimeoutMs = 30000;

void wheel(QWidget* w, QPointF at, int angle) {
    QWheelEvent e(at, w->mapToGlobal(at), QPoint(), QPoint(0, angle), Qt::NoButton, Qt::NoModifier,
                  Qt::NoScrollPhase, false);
    QApplication::sendEvent(w, &e);
}

/// Types text into a spin box as a user does: click, select all, type, Enter.
void type(QDoubleSpinBox* box, const QString& text) {
    QTest::mouseClick(box, Qt::LeftButton, Qt::NoModifier, box->rect().center());
    box->setFocus(Qt::MouseFocusReason);
    box->selectAll();
    QTest::keyClicks(box, text);
    QTest::keyClick(box, Qt::Key_Return);
}

QAction* editAction(MainWindow& window, int index) {
    for (QAction* menu : window.menuBar()->actions())
        if (menu->text() == QStringLiteral("&Edit")) return menu->menu()->actions().at(index);
    return nullptr;
}

struct TrustFixture : ::testing::Test {
    void SetUp() override {
        window.setSettingsFile(dir.filePath(QStringLiteral("settings.ini")));
        window.setAutosaveDirectory(dir.filePath(QStringLiteral("autosave")));
        window.setChartResolution({40, 12});
        views = new ResultViews(&window);
        ASSERT_TRUE(window.loadPreset(QStringLiteral("liu-parker-sec5")));
        original = window.scene();
    }
    void showAndWaitForChart() {
        window.show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
        window.activateWindow();
        ASSERT_TRUE(QTest::qWaitForWindowActive(&window));
        ASSERT_TRUE(QTest::qWaitFor([&] { return window.isChartCurrent(); }, kTimeoutMs));
    }
    QTemporaryDir dir;
    MainWindow window;
    ResultViews* views = nullptr;
    Scene original;
};

// 1. Choosing y = friction.mu with the keyboard recomputes the chart over mu at once.
TEST_F(TrustFixture, AxisSelectorAppliesAtOnce) {
    showAndWaitForChart();
    QComboBox* y = window.axisPanel()->yPathBox();
    y->setFocus(Qt::TabFocusReason);
    for (int k = 0; k < y->count() && y->currentData().toString() != QStringLiteral("friction.mu"); ++k)
        QTest::keyClick(y, Qt::Key_Down);
    ASSERT_EQ(y->currentData().toString(), QStringLiteral("friction.mu"));
    ASSERT_TRUE(QTest::qWaitFor([&] { return window.isChartCurrent(); }, kTimeoutMs));
    EXPECT_EQ(window.chartView()->chart().y.name, "friction.mu");
    EXPECT_EQ(window.axisPanel()->spec({40, 12}).y.name, "friction.mu");
}

// 2. A wheel over an unfocused combo or spin box of the editor scrolls the editor, never edits.
TEST_F(TrustFixture, WheelOverUnfocusedFieldsScrollsTheEditorAndNeverEdits) {
    window.resize(900, 600);
    showAndWaitForChart();
    auto* scroll = window.sceneEditor()->findChild<QScrollArea*>(QStringLiteral("sceneEditorScroll"));
    ASSERT_NE(scroll, nullptr);
    QScrollBar* bar = scroll->verticalScrollBar();
    ASSERT_GT(bar->maximum(), 0);  // the editor is taller than the window
    window.chartView()->setFocus();
    const int top = bar->value();
    QComboBox* sign = window.sceneEditor()->momentSignBox();
    for (int k = 0; k < 3; ++k) wheel(sign, sign->rect().center(), -120);
    QDoubleSpinBox* epsilon = window.sceneEditor()->spinBox(QStringLiteral("mesh.epsilon"));
    for (int k = 0; k < 3; ++k) wheel(epsilon, epsilon->rect().center(), -120);
    QSlider* mu = window.sceneEditor()->slider(QStringLiteral("friction.mu"));
    wheel(mu, mu->rect().center(), -120);
    EXPECT_EQ(window.scene(), original);
    EXPECT_EQ(window.undoStack()->count(), 0);
    EXPECT_FALSE(window.isModified());
    EXPECT_NE(bar->value(), top);  // the editor scrolled instead
    // With the focus, the wheel edits as before (an explicit choice of the user).
    epsilon->setFocus(Qt::MouseFocusReason);
    wheel(epsilon, epsilon->rect().center(), 120);
    EXPECT_NE(window.scene().mesh.epsilon, original.mesh.epsilon);
}

// 3. Ctrl+Z undoes a committed edit while the field still has the focus; Ctrl+Shift+Z redoes.
TEST_F(TrustFixture, UndoShortcutWorksWhileAFieldHasFocus) {
    showAndWaitForChart();
    QDoubleSpinBox* c = window.sceneEditor()->spinBox(QStringLiteral("mesh.contact_ratio"));
    type(c, QStringLiteral("2.2"));
    ASSERT_EQ(window.scene().mesh.contactRatio, 2.2);
    ASSERT_TRUE(c->hasFocus());
    QTest::keySequence(c, QKeySequence::Undo);
    EXPECT_EQ(window.scene().mesh.contactRatio, original.mesh.contactRatio);
    EXPECT_EQ(c->value(), original.mesh.contactRatio);
    QTest::keySequence(c, QKeySequence::Redo);
    EXPECT_EQ(window.scene().mesh.contactRatio, 2.2);
}

// 4. After an undo every field shows the scene's value, also one that showed a rejected value.
TEST_F(TrustFixture, UndoReplacesARejectedValueWithTheScenesValue) {
    showAndWaitForChart();
    QDoubleSpinBox* c = window.sceneEditor()->spinBox(QStringLiteral("mesh.contact_ratio"));
    QSlider* slider = window.sceneEditor()->slider(QStringLiteral("mesh.contact_ratio"));
    const int sliderBefore = slider->value();
    type(c, QStringLiteral("2.2"));
    type(c, QStringLiteral("3.5"));  // refused
    ASSERT_TRUE(c->property("invalid").toBool());
    ASSERT_EQ(window.scene().mesh.contactRatio, 2.2);
    QAction* undo = editAction(window, 0);
    ASSERT_NE(undo, nullptr);
    undo->trigger();  // Edit -> Undo
    EXPECT_EQ(window.scene().mesh.contactRatio, original.mesh.contactRatio);
    EXPECT_EQ(c->value(), original.mesh.contactRatio);
    EXPECT_EQ(c->text(), QStringLiteral("1.5"));
    EXPECT_FALSE(c->property("invalid").toBool());
    EXPECT_TRUE(window.sceneEditor()->fieldError(QStringLiteral("mesh.contact_ratio")).isEmpty());
    EXPECT_TRUE(window.sceneEditor()->errorText().isEmpty());
    EXPECT_EQ(slider->value(), sliderBefore);
}

// 5. A click runs the transient at the chart point, and the Response says so next to the
// scene's value.
TEST_F(TrustFixture, ResponseSaysItRunsAtTheChartPointNotTheScenesValue) {
    showAndWaitForChart();
    views->responsePeriods()->setValue(10);
    StabilityChartView* view = window.chartView();
    const QPointF pixel = view->chartLayout().toPixel(11.4, 0.198);
    QTest::mouseClick(view->viewport(), Qt::LeftButton, Qt::NoModifier, pixel.toPoint());
    ASSERT_TRUE(QTest::qWaitFor([&] { return views->response()->run().has_value(); }, kTimeoutMs));
    const double epsilon = views->response()->run()->scene.mesh.epsilon;
    EXPECT_NE(epsilon, original.mesh.epsilon);
    auto* note = window.findChild<QLabel*>(QStringLiteral("responsePointNote"));
    ASSERT_NE(note, nullptr);
    EXPECT_TRUE(note->isVisible());
    const QString text = note->text();
    EXPECT_TRUE(text.contains(QStringLiteral("chart point"))) << text.toStdString();
    EXPECT_TRUE(text.contains(QString::number(epsilon, 'g', 5))) << text.toStdString();
    EXPECT_TRUE(text.contains(QStringLiteral("scene \u03b5 = %1").arg(original.mesh.epsilon)))
        << text.toStdString();
    window.grab().save(QStringLiteral(STRUTT_TEST_OUTPUT_DIR "/trust-response-chart-point.png"), "PNG");
}

// 6. The hover read-out equals strutt-cli floquet (computeFloquet of the periodic system with the
// CLI's default settings) at the printed coordinates to the printed digits, and a click at the
// same pixel uses exactly those coordinates.
TEST_F(TrustFixture, HoverReadsWhatTheCliComputesAtThePrintedPointAndTheClickUsesIt) {
    showAndWaitForChart();
    StabilityChartView* view = window.chartView();
    const QPoint pixel = view->chartLayout().toPixel(11.3933, 0.1981).toPoint();
    QTest::mouseMove(view->viewport(), pixel);
    const QString text = window.statusText();
    const QRegularExpression number(QStringLiteral("= ([-+0-9.e]+)"));
    auto it = number.globalMatch(text);
    QStringList values;
    while (it.hasNext()) values << it.next().captured(1);
    ASSERT_GE(values.size(), 3) << text.toStdString();
    const double fm = values[0].toDouble();
    const double epsilon = values[1].toDouble();
    const QString sigma = values[2];
    Scene at = original;
    at.mesh.epsilon = epsilon;
    const FloquetResult cli = computeFloquet(periodicSystem(at, fm), FloquetSettings{});
    const QString mantissa = sigma.section(QLatin1Char('e'), 0, 0);
    const int digits = static_cast<int>(mantissa.count(QRegularExpression(QStringLiteral("[0-9]"))));
    EXPECT_EQ(sigma, QString::number(cli.floquetExponent, 'g', std::max(digits, 1))) << text.toStdString();

    QSignalSpy activated(&window, &MainWindow::pointActivated);
    QTest::mouseClick(view->viewport(), Qt::LeftButton, Qt::NoModifier, pixel);
    ASSERT_TRUE(QTest::qWaitFor([&] { return activated.count() == 1; }, 2000));
    EXPECT_EQ(activated.at(0).at(1).toDouble(), fm);
    EXPECT_EQ(activated.at(0).at(0).value<Scene>().mesh.epsilon, epsilon);
}

// 7. The range boxes follow a zoom; a double click resets it without also counting as a click;
// Reset zoom (Ctrl+0) resets it too.
TEST_F(TrustFixture, ZoomShowsInTheRangeBoxesAndDoubleClickOrCtrl0ResetsIt) {
    showAndWaitForChart();
    StabilityChartView* view = window.chartView();
    const ChartViewRange full = view->viewRange();
    const QPointF centre = view->chartLayout().plot.center();
    for (int k = 0; k < 3; ++k) wheel(view->viewport(), centre, 120);
    const ChartViewRange zoomed = view->viewRange();
    ASSERT_LT(zoomed.width(), full.width());
    ChartAxisPanel* panel = window.axisPanel();
    EXPECT_DOUBLE_EQ(panel->xMinBox()->value(), zoomed.xMin);
    EXPECT_DOUBLE_EQ(panel->xMaxBox()->value(), zoomed.xMax);
    EXPECT_DOUBLE_EQ(panel->yMaxBox()->value(), zoomed.yMax);

    QSignalSpy activated(&window, &MainWindow::pointActivated);
    QTest::mouseClick(view->viewport(), Qt::LeftButton, Qt::NoModifier, centre.toPoint());
    QTest::mouseDClick(view->viewport(), Qt::LeftButton, Qt::NoModifier, centre.toPoint());
    QTest::mouseRelease(view->viewport(), Qt::LeftButton, Qt::NoModifier, centre.toPoint());
    QTest::qWait(QApplication::doubleClickInterval() + 200);
    EXPECT_EQ(activated.count(), 0);
    EXPECT_EQ(window.tabs()->currentWidget(), window.stabilityTab());
    EXPECT_EQ(view->viewRange(), full);
    EXPECT_EQ(panel->xMinBox()->value(), view->chart().x.min);  // the chart's axes again
    EXPECT_EQ(panel->yMaxBox()->value(), view->chart().y.max);

    for (int k = 0; k < 2; ++k) wheel(view->viewport(), centre, 120);
    ASSERT_LT(view->viewRange().width(), full.width());
    QTest::keySequence(view, QKeySequence(QStringLiteral("Ctrl+0")));
    EXPECT_EQ(view->viewRange(), full);
    EXPECT_EQ(activated.count(), 0);
}

// 9. An edit survives a kill -9 a few seconds later: the child process below makes the edit,
// this test kills it (SIGKILL) after the autosave delay and recovers the edit.
TEST(TrustProcess, AnEditSurvivesAKillSoonAfterIt) {
    QTemporaryDir dir;
    const QString autosave = dir.filePath(QStringLiteral("autosave"));
    QProcess child;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("STRUTT_TEST_AUTOSAVE_CHILD"), autosave);
    child.setProcessEnvironment(env);
    child.start(QCoreApplication::applicationFilePath(),
                {QStringLiteral("--gtest_filter=TrustProcess.ChildEditsAndWaits")});
    ASSERT_TRUE(child.waitForStarted(kTimeoutMs));
    QByteArray out;
    ASSERT_TRUE(QTest::qWaitFor(
        [&] {
            child.waitForReadyRead(50);
            out += child.readAllStandardOutput();
            return out.contains("edited");
        },
        kTimeoutMs))
        << out.toStdString();
    QTest::qWait(1500);  // the child's autosave delay is 300 ms; the periodic autosave 60 s
    child.kill();        // SIGKILL
    ASSERT_TRUE(child.waitForFinished(kTimeoutMs));

    MainWindow next;
    next.setSettingsFile(dir.filePath(QStringLiteral("settings.ini")));
    next.setAutosaveDirectory(autosave);
    ASSERT_TRUE(next.loadPreset(QStringLiteral("liu-parker-sec5")));
    next.setRecoveryDecider([](const QString&, const QString&) { return true; });
    ASSERT_TRUE(next.offerRecovery());
    EXPECT_EQ(next.scene().mesh.epsilon, 0.2);
    EXPECT_TRUE(next.isModified());
}

// The child of AnEditSurvivesAKillSoonAfterIt (skipped unless started by it): one edit, then it
// waits to be killed.
TEST(TrustProcess, ChildEditsAndWaits) {
    const QString autosave = qEnvironmentVariable("STRUTT_TEST_AUTOSAVE_CHILD");
    if (autosave.isEmpty()) GTEST_SKIP() << "run by AnEditSurvivesAKillSoonAfterIt";
    QTemporaryDir dir;
    MainWindow window;
    window.setSettingsFile(dir.filePath(QStringLiteral("settings.ini")));
    window.setAutosaveDirectory(autosave);
    window.setAutosaveDelay(300);
    window.setChartResolution({8, 4});
    ASSERT_TRUE(window.loadPreset(QStringLiteral("liu-parker-sec5")));
    ASSERT_TRUE(window.sceneEditor()->editField(QStringLiteral("mesh.epsilon"), 0.2));
    std::printf("edited\n");
    std::fflush(stdout);
    QTest::qWait(60000);
}

}  // namespace
}  // namespace strutt::ui::test
