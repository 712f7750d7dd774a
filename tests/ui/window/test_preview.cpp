// Issue #15 item 6: while a slider is dragged the Stability tab shows live previews (a grid of at
// most MainWindow::kPreviewCells cells, computed like the full chart), cancelled and restarted,
// never queued; the full chart follows the release. The previews' verdicts are those of
// independent Floquet analyses of the dragged scene.
#include <gtest/gtest.h>

#include <QSignalSpy>
#include <QSlider>
#include <QTemporaryDir>
#include <QTest>
#include <algorithm>
#include <utility>
#include <vector>

#include "strutt/floquet/floquet.h"
#include "strutt/model/model.h"
#include "strutt/ui/editor/scene_editor.h"
#include "strutt/ui/stability/stability_tab.h"
#include "strutt/ui/window/main_window.h"

namespace strutt::ui::test {
namespace {

constexpr int kTimeoutMs = 30000;

ChartSpec specOf(int nx, int ny) {
    ChartSpec spec;
    spec.x = ChartAxis{"fm", 1.0, 20.0, nx};
    spec.y = ChartAxis{"mesh.epsilon", 0.0, 0.4, ny};
    return spec;
}

TEST(PreviewSpec, ScalesBothCountsByOneFactorToAtMostTheCap) {
    const ChartSpec p = MainWindow::previewSpec(specOf(400, 200));
    EXPECT_EQ(p.x.count, 100);
    EXPECT_EQ(p.y.count, 50);
    EXPECT_EQ(p.x.min, 1.0);
    EXPECT_EQ(p.x.max, 20.0);
    EXPECT_EQ(p.y.max, 0.4);
    EXPECT_EQ(p.coarseStride, 1);
    EXPECT_FALSE(p.boundaries);
    EXPECT_FALSE(p.identifyTongues);
    EXPECT_FALSE(p.probeNarrowTongues);
    EXPECT_EQ(p.refine, ChartRefine::Off);
    const ChartSpec big = MainWindow::previewSpec(specOf(1600, 800));
    EXPECT_EQ(big.x.count, 100);
    EXPECT_EQ(big.y.count, 50);
    // A slower machine: the cell budget the measured cost allows.
    const ChartSpec slow = MainWindow::previewSpec(specOf(400, 200), 1250);
    EXPECT_EQ(slow.x.count, 50);
    EXPECT_EQ(slow.y.count, 25);
    // Small grids are previewed whole; elongated ones keep two lines and at most the cap.
    const ChartSpec small = MainWindow::previewSpec(specOf(40, 12));
    EXPECT_EQ(small.x.count, 40);
    EXPECT_EQ(small.y.count, 12);
    const ChartSpec thin = MainWindow::previewSpec(specOf(2, 100000));
    EXPECT_EQ(thin.x.count, 2);
    EXPECT_LE(static_cast<long long>(thin.x.count) * thin.y.count, MainWindow::kPreviewCells);
    EXPECT_GE(thin.y.count, MainWindow::kPreviewCells / 2 - 1);
    // The settings are the full chart's: a preview cell is the full chart's cell.
    ChartSpec tight = specOf(400, 200);
    tight.settings.tol = 1e-12;
    EXPECT_EQ(MainWindow::previewSpec(tight).settings.tol, 1e-12);
}

struct PreviewFixture : ::testing::Test {
    void SetUp() override {
        window.setSettingsFile(dir.filePath(QStringLiteral("settings.ini")));
        window.setAutosaveDirectory(dir.filePath(QStringLiteral("autosave")));
        window.setChartResolution({120, 60});  // previewed as at most 100 x 50
        ASSERT_TRUE(window.loadPreset(QStringLiteral("liu-parker-sec5")));
        window.show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
        ASSERT_TRUE(QTest::qWaitFor([&] { return window.isChartCurrent(); }, kTimeoutMs));
    }
    QTemporaryDir dir;
    MainWindow window;
};

TEST_F(PreviewFixture, ADragShowsPreviewsOfTheDraggedSceneThenTheFullChart) {
    QSlider* slider = window.sceneEditor()->slider(QStringLiteral("friction.mu"));
    ASSERT_NE(slider, nullptr);
    // Each preview as it is shown: its chart and the friction coefficient it was computed for.
    std::vector<std::pair<StabilityChart, double>> shown;
    QObject::connect(&window, &MainWindow::previewShown, &window, [&] {
        shown.emplace_back(window.stabilityTab()->chart(), window.sceneAtCell(0, 0).first.friction.mu);
    });
    QSignalSpy finished(&window, &MainWindow::chartFinished);
    slider->setSliderDown(true);  // emits sliderPressed, as a mouse press on the handle does
    ASSERT_TRUE(window.sceneEditor()->isDragging());
    const int start = slider->value();
    // Steps faster than a preview: each restarts the young one or waits for the running one;
    // nothing is queued behind it. No full chart starts while the slider moves.
    for (int k = 1; k <= 12; ++k) {
        slider->setValue(start + 5 * k);
        QTest::qWait(3);
    }
    EXPECT_EQ(finished.count(), 0);
    const double dragged = window.scene().friction.mu;
    // The newest value's preview is the last to arrive (restarted, or started the moment the
    // one running was shown). (Held still, the debounced full chart starts too: allowed.)
    ASSERT_TRUE(QTest::qWaitFor([&] { return !shown.empty() && shown.back().second == dragged; }, kTimeoutMs));
    EXPECT_LE(shown.size(), 12u);
    // Its grid: the full 120 x 60 scaled by one factor to the cells the measured cost allows
    // (MainWindow::previewCells: at most 100 x 50, at least 20 x 10).
    const StabilityChart& preview = shown.back().first;
    const int nx = preview.x.count, ny = preview.y.count;
    EXPECT_LE(nx * ny, MainWindow::kPreviewCells);
    EXPECT_GE(nx * ny, MainWindow::kMinPreviewCells - nx - ny);
    EXPECT_NEAR(static_cast<double>(nx) / ny, 2.0, 2.0 / ny + 0.05);
    EXPECT_EQ(preview.computedCells, nx * ny);
    EXPECT_EQ(preview.x.min, window.stabilityTab()->chart().x.min);
    // Its cells are the Floquet results of the scene with the newest slider value (cells spread
    // over the grid, against independent analyses).
    Scene at = window.scene();
    ASSERT_EQ(at.friction.mu, dragged);
    int agree = 0, checked = 0;
    for (int iy = ny / 10; iy < ny; iy += std::max(1, ny / 5))
        for (int ix = nx / 20; ix < nx; ix += std::max(1, nx / 4)) {
            at.mesh.epsilon = preview.y.value(iy);
            const FloquetResult r = computeFloquet(periodicSystem(at, preview.x.value(ix)), FloquetSettings{});
            const ChartCell& cell = preview.at(ix, iy);
            ASSERT_TRUE(cell.computed);
            ++checked;
            if (r.verdict == cell.verdict) ++agree;
            EXPECT_NEAR(cell.logSpectralRadius, r.logSpectralRadius, 1e-6 + 1e-6 * std::abs(r.logSpectralRadius));
        }
    EXPECT_EQ(agree, checked);
    // After the release the full chart of the released value is shown, and no late preview
    // replaces it.
    slider->setSliderDown(false);
    ASSERT_TRUE(QTest::qWaitFor([&] { return window.isChartCurrent(); }, kTimeoutMs));
    EXPECT_GE(finished.count(), 1);
    EXPECT_EQ(window.stabilityTab()->chart().x.count, 120);
    EXPECT_EQ(window.stabilityTab()->chart().y.count, 60);
    EXPECT_EQ(window.sceneAtCell(0, 0).first.friction.mu, dragged);
    const std::size_t before = shown.size();
    QTest::qWait(100);
    EXPECT_EQ(shown.size(), before);
}

TEST_F(PreviewFixture, SpinBoxEditsAndReleasedSlidersRunNoPreview) {
    QSignalSpy previews(&window, &MainWindow::previewShown);
    QSignalSpy finished(&window, &MainWindow::chartFinished);
    ASSERT_TRUE(window.sceneEditor()->editField(QStringLiteral("friction.mu"), 0.05));
    QSlider* slider = window.sceneEditor()->slider(QStringLiteral("mesh.epsilon"));
    ASSERT_NE(slider, nullptr);
    slider->setValue(slider->value() + 20);  // a keyboard step: not a drag
    ASSERT_TRUE(QTest::qWaitFor([&] { return finished.count() == 1; }, kTimeoutMs));
    EXPECT_EQ(previews.count(), 0);
    EXPECT_EQ(window.stabilityTab()->chart().x.count, 120);
}

}  // namespace
}  // namespace strutt::ui::test
