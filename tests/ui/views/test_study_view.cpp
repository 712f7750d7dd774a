// Study tab (issue #16 item 5): the study it runs is core runStudy's (CSV byte-identical to
// strutt-cli study's rows), the Pareto front is the non-dominated set, and a click on a design's
// point loads exactly that design into the editor as one undoable edit.
#include <gtest/gtest.h>

#include <QImage>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>
#include <cmath>
#include <set>

#include "strutt/scene/scene_io.h"
#include "strutt/study/study.h"
#include "strutt/ui/editor/scene_editor.h"
#include "strutt/ui/plots/exportable_view.h"
#include "strutt/ui/plots/plot_view.h"
#include "strutt/ui/views/study_view.h"
#include "strutt/ui/window/main_window.h"
#include "strutt/ui/window/result_views.h"

namespace strutt::ui::test {
namespace {

constexpr int kTimeoutMs = 60000;

StudySpec smallSpec() {
    StudySpec s;
    s.grid = {{"mesh.contact_ratio", 1.2, 1.8, 4}, {"friction.mu", 0.0, 0.2, 3}};
    s.metrics = {StudyMetric::UnstableFraction, StudyMetric::Margin, StudyMetric::MaxSigma};
    s.fmMin = 1.0;
    s.fmMax = 13.0;
    s.fmCount = 25;
    s.operatingFm = 6.0;
    return s;
}

struct StudyFixture : ::testing::Test {
    void SetUp() override {
        window.setSettingsFile(dir.filePath(QStringLiteral("settings.ini")));
        window.setAutosaveDirectory(dir.filePath(QStringLiteral("autosave")));
        window.setChartResolution({20, 8});
        views = new ResultViews(&window);
        ASSERT_TRUE(window.loadPreset(QStringLiteral("liu-parker-sec5")));
        base = window.scene();
        window.resize(1200, 800);
        window.show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
        study = views->study();
        for (int i = 0; i < window.tabs()->count(); ++i)
            if (window.tabs()->widget(i)->isAncestorOf(study)) window.tabs()->setCurrentIndex(i);
        study->setSpec(smallSpec());
        QSignalSpy done(study, &StudyView::resultChanged);
        ASSERT_TRUE(study->run()) << study->message().toStdString();
        ASSERT_TRUE(QTest::qWaitFor([&] { return done.count() == 1; }, kTimeoutMs));
    }
    QTemporaryDir dir;
    MainWindow window;
    ResultViews* views = nullptr;
    StudyView* study = nullptr;
    Scene base;
};

TEST_F(StudyFixture, RunsCoreRunStudyAndExportsItsCsv) {
    const StudySpec spec = smallSpec();
    const StudyResult direct = runStudy(base, spec);
    std::string csv = studyCsvHeader(spec);
    for (const StudyRow& row : direct.rows) csv += studyCsvRow(spec, row);
    EXPECT_EQ(study->csvText().toStdString(), csv);
    ASSERT_TRUE(study->result().has_value());
    EXPECT_EQ(study->result()->rows.size(), 12u);
    EXPECT_EQ(study->plotColumns(), QStringList({"mesh.contact_ratio", "friction.mu", "unstable_fraction", "margin",
                                                 "max_sigma"}));
    // The picture: render it and keep it for a look (PNG at 144 dpi, as Export does).
    const QImage image = renderExportImage(*study, QSize(1200, 800), 144);
    ASSERT_FALSE(image.isNull());
    image.save(QStringLiteral(STRUTT_TEST_OUTPUT_DIR "/study_view.png"));
}

TEST_F(StudyFixture, TheParetoFrontIsTheNonDominatedSet) {
    study->setPlotColumns(QStringLiteral("unstable_fraction"), QStringLiteral("max_sigma"), QStringLiteral("margin"));
    const auto front = study->paretoFront();
    ASSERT_FALSE(front.empty());
    const auto& rows = study->result()->rows;
    // Brute force: a design is on the front when no other is at least as good in both and
    // better in one (both minimised).
    std::vector<long long> expected;
    for (const StudyRow& a : rows) {
        bool dominated = false;
        for (const StudyRow& b : rows)
            dominated = dominated || (b.unstableFraction <= a.unstableFraction && b.maxSigma <= a.maxSigma &&
                                      (b.unstableFraction < a.unstableFraction || b.maxSigma < a.maxSigma));
        if (!dominated) expected.push_back(a.design);
    }
    std::vector<long long> got = front;
    std::sort(got.begin(), got.end());
    // Designs with equal values in both metrics are one point on the front: the set of values
    // must agree.
    auto values = [&](const std::vector<long long>& ds) {
        std::set<std::pair<double, double>> v;
        for (long long d : ds) v.insert({rows[d].unstableFraction, rows[d].maxSigma});
        return v;
    };
    EXPECT_EQ(values(got), values(expected));
}

TEST_F(StudyFixture, AClickOnADesignLoadsItIntoTheEditorUndoably) {
    study->setPlotColumns(QStringLiteral("mesh.contact_ratio"), QStringLiteral("friction.mu"), QStringLiteral("max_sigma"));
    PlotView* plot = study->plotView();
    const StudySpec spec = smallSpec();
    const long long design = 7;  // contact ratio 1.6, mu 0.1
    const std::vector<double> v = spec.designValues(design);
    const QPoint pixel = plot->positionOf(QPointF(v[0], v[1])).toPoint();
    QSignalSpy chosen(study, &StudyView::designChosen);
    QTest::mouseClick(plot->viewport(), Qt::LeftButton, Qt::NoModifier, pixel);
    ASSERT_EQ(chosen.count(), 1);
    EXPECT_EQ(chosen.at(0).at(1).toLongLong(), design);
    const Scene expected = spec.designScene(base, design);
    EXPECT_EQ(sceneToJsonText(window.scene()), sceneToJsonText(expected));
    window.undoStack()->undo();
    EXPECT_EQ(sceneToJsonText(window.scene()), sceneToJsonText(base));
    // A click beside every design picks none.
    const QPoint between = plot->positionOf(QPointF(v[0] + 0.1, v[1] + 0.05)).toPoint();
    QTest::mouseClick(plot->viewport(), Qt::LeftButton, Qt::NoModifier, between);
    EXPECT_EQ(chosen.count(), 1);
}

}  // namespace
}  // namespace strutt::ui::test
