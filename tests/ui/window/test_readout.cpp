// Issue #13: the hover read-out says how far the point is from the nearest stability boundary
// along f_m, and for SI scenes the pinion speed, torque and power there. The boundary it names
// is checked against independent Floquet analyses on either side of it.
#include <gtest/gtest.h>

#include <QLabel>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>

#include "strutt/floquet/floquet.h"
#include "strutt/model/model.h"
#include "strutt/ui/stability/stability_chart_view.h"
#include "strutt/ui/editor/scene_editor.h"
#include "strutt/ui/stability/stability_tab.h"
#include "strutt/ui/window/main_window.h"

namespace strutt::ui::test {
namespace {

constexpr int kTimeoutMs = 30000;

struct ReadoutFixture : ::testing::Test {
    void open(const QString& preset) {
        window.setSettingsFile(dir.filePath(QStringLiteral("settings.ini")));
        window.setAutosaveDirectory(dir.filePath(QStringLiteral("autosave")));
        window.setChartResolution({40, 12});
        ASSERT_TRUE(window.loadPreset(preset));
        window.show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
        ASSERT_TRUE(QTest::qWaitFor([&] { return window.isChartCurrent(); }, kTimeoutMs));
    }
    QString hover(double fm, double epsilon) {
        emit window.chartView()->cellHovered(fm, epsilon, ChartCell{});
        return window.statusText();
    }
    Verdict verdictAt(double fm, double epsilon) const {
        Scene at = window.scene();
        at.mesh.epsilon = epsilon;
        return computeFloquet(periodicSystem(at, fm), FloquetSettings{}).verdict;
    }
    QTemporaryDir dir;
    MainWindow window;
};

TEST_F(ReadoutFixture, NamesTheNearestBoundaryAlongFmAndTheVerdictChangesThere) {
    open(QStringLiteral("liu-parker-sec5"));
    const double epsilon = 0.2;
    int checked = 0;
    for (double fm : {2.5, 4.0, 6.0, 9.0}) {
        const QString text = hover(fm, epsilon);
        const QRegularExpression re(QStringLiteral("nearest boundary along f_m at ([-+0-9.e]+) \\((\\+|\u2212)([0-9.]+) %\\)"));
        const auto m = re.match(text);
        if (!m.hasMatch()) continue;  // no boundary crosses this row
        const double at = m.captured(1).toDouble();
        const double percent = m.captured(3).toDouble();
        EXPECT_NEAR(percent, std::abs(at - fm) / fm * 100.0, 0.006) << text.toStdString();
        EXPECT_EQ(m.captured(2) == QStringLiteral("+"), at >= fm) << text.toStdString();
        // The verdict changes across the named f_m, and the hovered point has the verdict of
        // the side it is on. (The boundary is located to 1e-9 of the axis span; the printed
        // value has 5 digits, so step well past that.)
        const double step = 2e-3 * at, towards = at >= fm ? -1.0 : 1.0;
        const Verdict near = verdictAt(at + towards * step, epsilon);
        const Verdict far = verdictAt(at - towards * step, epsilon);
        EXPECT_NE(near, far) << text.toStdString();
        EXPECT_EQ(verdictAt(fm, epsilon), near) << text.toStdString();
        ++checked;
    }
    EXPECT_GE(checked, 3);
}

TEST_F(ReadoutFixture, ShowsPinionSpeedTorqueAndPowerOfAnSIScene) {
    open(QStringLiteral("liu-parker-table1"));
    const Scene scene = window.scene();
    const StabilityChart& chart = window.stabilityTab()->chart();
    ASSERT_TRUE(chart.x.isFm());
    const double fm = 0.37 * chart.x.min + 0.63 * chart.x.max, y = 0.5 * (chart.y.min + chart.y.max);
    const QString text = hover(fm, y);
    const QRegularExpression re(QStringLiteral("n1 = ([0-9.e+]+) rpm, T1 = ([0-9.e+]+) N\u00b7m, P = ([0-9.e+]+) kW"));
    const auto m = re.match(text);
    ASSERT_TRUE(m.hasMatch()) << text.toStdString();
    // The read-out's f_m is the printed one (5 digits), so compare to 5 digits.
    const double rpm = 60.0 * fm / scene.pinion.teeth;
    EXPECT_NEAR(m.captured(1).toDouble(), rpm, 1e-4 * rpm);
    EXPECT_DOUBLE_EQ(m.captured(2).toDouble(), scene.load.torque);
    const double kw = scene.load.torque * 2.0 * std::acos(-1.0) * rpm / 60.0 / 1e3;
    EXPECT_NEAR(m.captured(3).toDouble(), kw, 1e-3 * kw);
}

TEST_F(ReadoutFixture, TheOperatingSpeedMarksTheDesignPointWithoutRecomputingTheChart) {
    open(QStringLiteral("liu-parker-sec5"));
    QSignalSpy finished(&window, &MainWindow::chartFinished);
    ASSERT_TRUE(window.sceneEditor()->editField(QStringLiteral("load.operating_fm"), 9.0));
    EXPECT_TRUE(window.isChartCurrent());  // read by no analysis: no rerun
    QTest::qWait(400);
    EXPECT_EQ(finished.count(), 0);
    // The status names the design point (the operating f_m and the scene's epsilon = 0.3),
    // its verdict and the nearest boundary along f_m; the chart carries the operating line.
    const auto* message = window.findChild<QLabel*>(QStringLiteral("messageLabel"));
    ASSERT_NE(message, nullptr);
    const QString text = message->text();
    EXPECT_TRUE(text.contains(QStringLiteral("design point f_m = 9, mesh.epsilon = 0.3: \u03c3 = "))) << text.toStdString();
    EXPECT_TRUE(text.contains(QStringLiteral("nearest boundary along f_m"))) << text.toStdString();
    Scene at = window.scene();
    const Verdict v = computeFloquet(periodicSystem(at, 9.0), FloquetSettings{}).verdict;
    EXPECT_TRUE(text.contains(v == Verdict::Unstable ? QStringLiteral("(unstable)") : QStringLiteral("(stable)")))
        << text.toStdString();
    bool line = false;
    for (const auto& c : window.stabilityTab()->overlays())
        line = line || (c.label == QStringLiteral("operating f_m = 9") && !c.dashed && c.points.front().x() == 9.0);
    EXPECT_TRUE(line);
}

}  // namespace
}  // namespace strutt::ui::test
