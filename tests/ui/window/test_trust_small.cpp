// Issue #13, the smaller defects (item 10), each failed before its fix (see the commit message).
#include <gtest/gtest.h>

#include <QAction>
#include <QComboBox>
#include <QDialog>
#include <QTextBrowser>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QProgressBar>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>

#include "strutt/scene/scene_io.h"
#include "strutt/ui/stability/chart_axis_panel.h"
#include "strutt/ui/plots/export_dialog.h"
#include "strutt/ui/plots/exportable_view.h"
#include "strutt/ui/window/main_window.h"
#include "strutt/ui/views/response_view.h"
#include "strutt/ui/window/result_views.h"
#include "strutt/ui/stability/stability_tab.h"
#include "strutt/ui/views/sweep_view.h"
#include "strutt/ui/editor/scene_editor.h"

namespace strutt::ui::test {
namespace {

constexpr int kTimeoutMs = 30000;

struct SmallFixture : ::testing::Test {
    void SetUp() override {
        window.setSettingsFile(dir.filePath(QStringLiteral("settings.ini")));
        window.setAutosaveDirectory(dir.filePath(QStringLiteral("autosave")));
        window.setChartResolution({12, 4});
        views = new ResultViews(&window);
        ASSERT_TRUE(window.loadPreset(QStringLiteral("liu-parker-table1")));
    }
    QString message() const {
        return window.findChild<QLabel*>(QStringLiteral("messageLabel"))->text();
    }
    QTemporaryDir dir;
    MainWindow window;
    ResultViews* views = nullptr;
};

void type(QDoubleSpinBox* box, const QString& text) {
    box->setFocus(Qt::MouseFocusReason);
    box->selectAll();
    QTest::keyClicks(box, text);
    QTest::keyClick(box, Qt::Key_Return);
}

// The growth envelope's legend reads e^(σt), not the TeX source e^{σt}.
TEST_F(SmallFixture, ResponseLegendShowsTheEnvelopeAsPlainText) {
    ASSERT_TRUE(window.loadPreset(QStringLiteral("liu-parker-sec5")));  // unstable at 11.4
    QSignalSpy done(views->response(), &ResponseView::finished);
    views->responseFm()->setValue(11.4);
    views->responsePeriods()->setValue(10);
    views->run(views->response());
    ASSERT_TRUE(done.wait(kTimeoutMs));
    const QString svg = dir.filePath(QStringLiteral("response.svg"));
    ASSERT_TRUE(writeExportSvg(svg, *views->response(), {900, 600}));
    QFile file(svg);
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    // The SVG splits a line into runs by font (sigma may come from a fallback font): join them.
    const QString svgText = QString::fromUtf8(file.readAll());
    QString text;
    const QRegularExpression run(QStringLiteral(">([^<]*)</text>"));
    for (auto it = run.globalMatch(svgText); it.hasNext();) text += it.next().captured(1).trimmed();
    EXPECT_FALSE(text.contains(QStringLiteral("e^{"))) << "TeX braces in the picture";
    EXPECT_TRUE(text.contains(QStringLiteral("e^(\u03c3t)"))) << text.toStdString();
}

// A preset's description names only documents of the project (docs/...), not MODEL-NOTES.md.
TEST_F(SmallFixture, PresetDescriptionsNameOnlyDocumentsOfTheProject) {
    const QDir docs(QStringLiteral(STRUTT_TEST_DATA_DIR "/../../docs"));
    ASSERT_TRUE(docs.exists(QStringLiteral("model.md")));
    const QRegularExpression md(QStringLiteral("([\\w./-]+\\.md)"));
    for (const auto& name : presetNames()) {
        const QString description = QString::fromStdString(presetScene(name).description);
        auto it = md.globalMatch(description);
        while (it.hasNext()) {
            QString file = it.next().captured(1);
            if (file.startsWith(QStringLiteral("docs/"))) file = file.mid(5);
            EXPECT_TRUE(docs.exists(file)) << name << ": " << file.toStdString();
        }
    }
}

// A rejection's message leaves the status bar once the field holds a valid value again.
TEST_F(SmallFixture, StatusBarForgetsARejectionOnceTheFieldIsCorrected) {
    QDoubleSpinBox* c = window.sceneEditor()->spinBox(QStringLiteral("mesh.contact_ratio"));
    type(c, QStringLiteral("3.5"));
    ASSERT_TRUE(message().contains(QStringLiteral("Contact ratio"))) << message().toStdString();
    type(c, QStringLiteral("1.6"));
    EXPECT_EQ(window.scene().mesh.contactRatio, 1.6);
    EXPECT_FALSE(message().contains(QStringLiteral("out of range"))) << message().toStdString();
}

// The export file name follows the view chosen in the dialog (pair-response -> pair-stability).
TEST_F(SmallFixture, ExportFileNameFollowsTheChosenView) {
    ASSERT_TRUE(window.saveFile(dir.filePath(QStringLiteral("pair.json"))));
    window.tabs()->setCurrentWidget(views->tabOf(views->response()));
    ExportDialog* dialog = window.createExportDialog();
    dialog->setFormat(ExportFormat::Csv);
    EXPECT_TRUE(dialog->fileName().endsWith(QStringLiteral("pair-response.csv"))) << dialog->fileName().toStdString();
    QComboBox* viewBox = nullptr;
    for (auto* box : dialog->findChildren<QComboBox*>())
        if (box->findText(QStringLiteral("Stability")) >= 0) viewBox = box;
    ASSERT_NE(viewBox, nullptr);
    viewBox->setCurrentIndex(viewBox->findText(QStringLiteral("Stability")));
    EXPECT_TRUE(dialog->fileName().endsWith(QStringLiteral("pair-stability.csv"))) << dialog->fileName().toStdString();
    delete dialog;
}

// rpm range boxes show six significant digits; the chart keeps the exact range, also after
// the box had the focus.
TEST_F(SmallFixture, RpmRangeBoxesShowFewDigitsAndKeepTheExactRange) {
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    ASSERT_TRUE(QTest::qWaitFor([&] { return window.isChartCurrent(); }, kTimeoutMs));
    ChartAxisPanel* panel = window.axisPanel();
    const ChartSpec before = panel->spec({12, 4});
    panel->setFrequencyUnit(FrequencyUnit::Rpm);
    const QString text = panel->xMinBox()->text();
    const QString digits = text.section(QLatin1Char('e'), 0, 0).remove(QRegularExpression(QStringLiteral("[^0-9]")));
    EXPECT_LE(digits.size(), 6) << text.toStdString();
    panel->xMinBox()->setFocus(Qt::MouseFocusReason);
    window.sceneEditor()->spinBox(QStringLiteral("friction.mu"))->setFocus(Qt::TabFocusReason);
    QTest::qWait(50);
    const ChartSpec after = panel->spec({12, 4});
    EXPECT_EQ(after.x.min, before.x.min);
    EXPECT_EQ(after.x.max, before.x.max);
    EXPECT_TRUE(window.isChartCurrent());
}

// The design point: the scene's value of the y axis (epsilon) is a labelled line on the chart,
// and it follows an edit.
TEST_F(SmallFixture, TheScenesDesignPointIsMarkedOnTheChart) {
    ASSERT_TRUE(QTest::qWaitFor([&] { return window.isChartCurrent(); }, kTimeoutMs));
    const auto line = [&] {
        const auto& overlays = window.stabilityTab()->overlays();
        return overlays.isEmpty() ? ChartOverlayCurve{} : overlays.back();
    };
    ASSERT_TRUE(line().label.startsWith(QStringLiteral("scene mesh.epsilon = 0.28"))) << line().label.toStdString();
    ASSERT_EQ(line().points.size(), 2);
    EXPECT_EQ(line().points[0].y(), 0.28);
    EXPECT_FALSE(line().dashed);
    ASSERT_TRUE(window.sceneEditor()->editField(QStringLiteral("mesh.epsilon"), 0.2));
    ASSERT_TRUE(QTest::qWaitFor([&] { return window.isChartCurrent(); }, kTimeoutMs));
    EXPECT_EQ(line().points[0].y(), 0.2);
}

// Speeds in rpm beside every mesh frequency in Hz (Response, Sweep, Accuracy): n1 = 60 f_m / N1.
TEST_F(SmallFixture, EveryMeshFrequencyBoxShowsThePinionSpeedInRpm) {
    const int n1 = window.scene().pinion.teeth;  // 38
    for (QDoubleSpinBox* box : {views->responseFm(), views->sweepFrom(), views->sweepTo(), views->accuracyFm()}) {
        box->setValue(1900.0);
        auto* unit = qobject_cast<QLabel*>(box->property("unitLabel").value<QObject*>());
        ASSERT_NE(unit, nullptr);
        EXPECT_EQ(unit->text(), QStringLiteral("Hz (%1 rpm)").arg(60.0 * 1900.0 / n1, 0, 'g', 5));
    }
    EXPECT_EQ(qobject_cast<QLabel*>(views->responseFm()->property("unitLabel").value<QObject*>())->text(),
              QStringLiteral("Hz (3000 rpm)"));
    ASSERT_TRUE(window.loadPreset(QStringLiteral("liu-parker-sec5")));  // dimensionless: no rpm
    EXPECT_EQ(qobject_cast<QLabel*>(views->responseFm()->property("unitLabel").value<QObject*>())->text(),
              QStringLiteral("(dimensionless)"));
}

// A sweep of an unloaded scene (sec5: T1 = 0) says why it shows zeros, on screen and in the picture.
TEST_F(SmallFixture, SweepOfAnUnloadedSceneSaysWhyItIsZero) {
    ASSERT_TRUE(window.loadPreset(QStringLiteral("liu-parker-sec5")));
    ASSERT_EQ(window.scene().load.torque, 0.0);
    views->sweepCount()->setValue(3);
    views->sweepPeriods()->setValue(20);
    QSignalSpy done(views->sweep(), &SweepView::finished);
    views->run(views->sweep());
    ASSERT_TRUE(done.wait(kTimeoutMs));
    const QString svg = dir.filePath(QStringLiteral("sweep.svg"));
    ASSERT_TRUE(writeExportSvg(svg, *views->sweep(), {900, 600}));
    QFile file(svg);
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    const QString svgText = QString::fromUtf8(file.readAll());
    QString text;
    const QRegularExpression run(QStringLiteral(">([^<]*)</text>"));
    for (auto it = run.globalMatch(svgText); it.hasNext();) text += it.next().captured(1).trimmed() + QLatin1Char(' ');
    EXPECT_TRUE(text.contains(QStringLiteral("T1 = 0"))) << text.toStdString();
}

// The status bar's progress bar says it is the chart's, so that it never contradicts a tab's.
TEST_F(SmallFixture, TheStatusBarProgressSaysItIsTheCharts) {
    auto* bar = window.findChild<QProgressBar*>(QStringLiteral("chartProgress"));
    ASSERT_NE(bar, nullptr);
    ASSERT_TRUE(QTest::qWaitFor([&] { return window.isChartCurrent(); }, kTimeoutMs));
    EXPECT_EQ(bar->text(), QStringLiteral("chart 100%"));
}

// Help menu: the user guide rendered from docs/, the keyboard shortcuts, About with the version.
TEST_F(SmallFixture, HelpMenuShowsTheUserGuideTheShortcutsAndTheVersion) {
    QAction* guide = window.findChild<QAction*>(QStringLiteral("userGuideAction"));
    ASSERT_NE(guide, nullptr);
    guide->trigger();
    auto* doc = window.findChild<QDialog*>(QStringLiteral("helpDocument"));
    ASSERT_NE(doc, nullptr);
    EXPECT_TRUE(doc->property("documentPath").toString().endsWith(QStringLiteral("user-guide.md")));
    auto* browser = doc->findChild<QTextBrowser*>(QStringLiteral("helpBrowser"));
    ASSERT_NE(browser, nullptr);
    EXPECT_TRUE(browser->toPlainText().contains(QStringLiteral("The command line"))) << "rendered guide";
    EXPECT_FALSE(browser->toPlainText().contains(QStringLiteral("## "))) << "Markdown rendered, not raw";

    window.findChild<QAction*>(QStringLiteral("shortcutsAction"))->trigger();
    auto* keys = window.findChild<QDialog*>(QStringLiteral("keyboardShortcuts"));
    ASSERT_NE(keys, nullptr);
    const QString list = keys->findChild<QLabel*>(QStringLiteral("shortcutList"))->text();
    EXPECT_TRUE(list.contains(QStringLiteral("Ctrl+0"))) << list.toStdString();
    EXPECT_TRUE(list.contains(QStringLiteral("Reset zoom")));
    EXPECT_TRUE(list.contains(QKeySequence(QKeySequence::Undo).toString(QKeySequence::NativeText)));

    QAction* about = nullptr;
    for (QAction* a : window.findChildren<QAction*>())
        if (a->text() == QStringLiteral("&About Strutt")) about = a;
    ASSERT_NE(about, nullptr);
    about->trigger();
    auto* box = window.findChild<QDialog*>(QStringLiteral("aboutStrutt"));
    ASSERT_NE(box, nullptr);
    EXPECT_TRUE(box->findChild<QLabel*>(QStringLiteral("aboutText"))->text().contains(QStringLiteral("0.1.0")));
}

}  // namespace
}  // namespace strutt::ui::test
