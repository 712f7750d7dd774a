// Issue #13, item 8: the window is usable at 900 x 600 and at 200 % scaling. Each tab is shown
// at 900 x 600 logical pixels; the window must keep that size (no minimum size widens it), the
// axis bar's fields lie inside it, and a screenshot of each tab goes to the test output
// directory (layout-<scale>-<tab>.png) to be looked at. The 200 % run is this test in a child
// process with QT_SCALE_FACTOR=2.
#include <gtest/gtest.h>

#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QProcess>
#include <QSpinBox>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>

#include "strutt/ui/stability/chart_axis_panel.h"
#include "strutt/ui/window/main_window.h"
#include "strutt/ui/window/result_views.h"

namespace strutt::ui::test {
namespace {

TEST(Layout, EveryTabFits900x600) {
    QTemporaryDir dir;
    MainWindow window;
    window.setSettingsFile(dir.filePath(QStringLiteral("settings.ini")));
    window.setAutosaveDirectory(dir.filePath(QStringLiteral("autosave")));
    window.setChartResolution({40, 12});
    auto* views = new ResultViews(&window);
    ASSERT_TRUE(window.loadPreset(QStringLiteral("liu-parker-table1")));
    // Cheap results: the layout is under test, not the numbers.
    views->sweepCount()->setValue(3);
    views->sweepPeriods()->setValue(20);
    window.resize(900, 600);
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    ASSERT_TRUE(QTest::qWaitFor([&] { return window.isChartCurrent(); }, 30000));
    const QString scale = qEnvironmentVariable("QT_SCALE_FACTOR", QStringLiteral("1"));
    for (int i = 0; i < window.tabs()->count(); ++i) {
        window.tabs()->setCurrentIndex(i);
        QTest::qWait(20);
        const QString tab = window.tabs()->tabText(i).toLower();
        SCOPED_TRACE(tab.toStdString());
        EXPECT_EQ(window.width(), 900);
        EXPECT_EQ(window.height(), 600);
        EXPECT_LE(window.minimumSizeHint().width(), 900);
        const QString file = QDir(QStringLiteral(STRUTT_TEST_OUTPUT_DIR))
                                 .filePath(QStringLiteral("layout-%1-%2.png").arg(scale, tab));
        EXPECT_TRUE(window.grab().save(file, "PNG")) << file.toStdString();
    }
    // The axis bar's fields are inside the bar (the y-max box was cut off at 900 px).
    ChartAxisPanel* panel = window.axisPanel();
    window.tabs()->setCurrentIndex(0);
    for (QWidget* w : {static_cast<QWidget*>(panel->xMaxBox()), static_cast<QWidget*>(panel->yMaxBox()),
                       static_cast<QWidget*>(panel->unitBox())}) {
        const QRect r(w->mapTo(panel, QPoint(0, 0)), w->size());
        EXPECT_LE(r.right(), panel->width()) << w->objectName().toStdString();
    }
}

TEST(Layout, EveryTabFits900x600At200Percent) {
    if (qEnvironmentVariableIsSet("QT_SCALE_FACTOR")) GTEST_SKIP() << "already the scaled run";
    QProcess child;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("QT_SCALE_FACTOR"), QStringLiteral("2"));
    child.setProcessEnvironment(env);
    child.start(QCoreApplication::applicationFilePath(), {QStringLiteral("--gtest_filter=Layout.EveryTabFits900x600")});
    ASSERT_TRUE(child.waitForFinished(60000));
    EXPECT_EQ(child.exitCode(), 0) << child.readAllStandardOutput().toStdString();
}

}  // namespace
}  // namespace strutt::ui::test
