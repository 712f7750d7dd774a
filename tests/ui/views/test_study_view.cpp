// Study tab (issue #16 item 5): the study it runs is core runStudy's (CSV byte-identical to
// strutt-cli study's rows), the Pareto front is the non-dominated set, and a click on a design's
// point loads exactly that design into the editor as one undoable edit.
#include <gtest/gtest.h>

#include <QComboBox>
#include <QImage>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>
#include <algorithm>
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


TEST_F(StudyFixture, ParallelCoordinatesScaleEachColumnAndAClickOnALinePicksItsDesign) {
    study->setPlotKind(StudyView::PlotKind::ParallelCoordinates);
    const StudyView::ParallelColumns pc = study->parallelColumns();
    // Every column with values: both varied paths and the metrics (the margin may have none when
    // no design has an unstable interval; then it is left out).
    ASSERT_GE(pc.columns.size(), 4);
    EXPECT_EQ(pc.columns[0], QStringLiteral("mesh.contact_ratio"));
    EXPECT_EQ(pc.columns[1], QStringLiteral("friction.mu"));
    EXPECT_DOUBLE_EQ(pc.lo[0], 1.2);
    EXPECT_DOUBLE_EQ(pc.hi[0], 1.8);
    EXPECT_DOUBLE_EQ(pc.lo[1], 0.0);
    EXPECT_DOUBLE_EQ(pc.hi[1], 0.2);
    ASSERT_EQ(pc.designs.size(), 12u);
    const StudySpec spec = smallSpec();
    const auto& rows = study->result()->rows;
    for (std::size_t r = 0; r < pc.designs.size(); ++r) {
        const std::vector<double> v = spec.designValues(pc.designs[r]);
        EXPECT_NEAR(pc.scaled[r][0], (v[0] - 1.2) / 0.6, 1e-12);
        EXPECT_NEAR(pc.scaled[r][1], v[1] / 0.2, 1e-12);
        const int sigma = static_cast<int>(pc.columns.indexOf(QStringLiteral("max_sigma")));
        ASSERT_GE(sigma, 0);
        const double lo = pc.lo[sigma], hi = pc.hi[sigma];
        EXPECT_NEAR(pc.scaled[r][sigma], hi > lo ? (rows[r].maxSigma - lo) / (hi - lo) : 0.5, 1e-12);
    }
    // Each design's vertices are drawn where the scaled values map, and a click on one picks
    // that design.
    PlotView* plot = study->plotView();
    const long long design = 7;
    // The midpoint of its segment between the first two axes (off both axis lines) is drawn.
    const QPoint pixel = plot->positionOf(QPointF(1.5, 0.5 * (pc.scaled[design][0] + pc.scaled[design][1]))).toPoint();
    const QImage shot = plot->viewport()->grab().toImage();
    const qreal dpr = shot.devicePixelRatio();
    int darkest = 255;
    for (int dy = -1; dy <= 1; ++dy)  // within a pixel: the line is 1.2 px wide, antialiased
        darkest = std::min(darkest, shot.pixelColor(QPoint(pixel.x(), pixel.y() + dy) * dpr).lightness());
    EXPECT_LT(darkest, 200) << "the design's line passes through the midpoint of its segment";
    QSignalSpy chosen(study, &StudyView::designChosen);
    const QPoint onFirstAxis = plot->positionOf(QPointF(1.0, pc.scaled[design][0])).toPoint();
    QTest::mouseClick(plot->viewport(), Qt::LeftButton, Qt::NoModifier, onFirstAxis);
    ASSERT_EQ(chosen.count(), 1);
    // Several designs share the vertex on the first axis (same contact ratio): any of them has it.
    const long long picked = chosen.at(0).at(1).toLongLong();
    EXPECT_EQ(spec.designValues(picked)[0], spec.designValues(design)[0]);
    const QImage image = renderExportImage(*study, QSize(1200, 800), 144);
    ASSERT_FALSE(image.isNull());
    image.save(QStringLiteral(STRUTT_TEST_OUTPUT_DIR "/study_parallel.png"));
}

TEST_F(StudyFixture, RandomStudiesRoundTripTheirSpecAndRunCoreRunStudy) {
    StudySpec spec = smallSpec();
    spec.grid.clear();
    StudyRandomAxis mu;
    mu.path = "friction.mu";
    mu.distribution = StudyDistribution::Normal;
    mu.a = 0.1;
    mu.b = 0.03;
    StudyRandomAxis c;
    c.path = "mesh.contact_ratio";
    c.distribution = StudyDistribution::Normal;
    c.a = 1.5;
    c.b = 0.1;
    spec.random = {c, mu};
    spec.samples = 7;
    spec.seed = 42;
    spec.metrics = {StudyMetric::MaxSigma};
    study->setSpec(spec);
    const StudySpec shown = study->spec();
    ASSERT_EQ(shown.grid.size(), 0u);
    ASSERT_EQ(shown.random.size(), 2u);
    EXPECT_EQ(shown.random[0].path, "mesh.contact_ratio");
    EXPECT_EQ(shown.random[1].distribution, StudyDistribution::Normal);
    EXPECT_DOUBLE_EQ(shown.random[1].a, 0.1);
    EXPECT_DOUBLE_EQ(shown.random[1].b, 0.03);
    EXPECT_EQ(shown.samples, 7);
    EXPECT_EQ(shown.seed, 42u);
    QSignalSpy done(study, &StudyView::resultChanged);
    ASSERT_TRUE(study->run()) << study->message().toStdString();
    ASSERT_TRUE(QTest::qWaitFor([&] { return done.count() == 1; }, kTimeoutMs));
    // The same designs and rows as core runStudy of the same spec (seeded: bit for bit).
    const StudyResult direct = runStudy(base, shown);
    std::string csv = studyCsvHeader(shown);
    for (const StudyRow& row : direct.rows) csv += studyCsvRow(shown, row);
    EXPECT_EQ(study->csvText().toStdString(), csv);
    EXPECT_EQ(study->result()->rows.size(), 7u);
    // Switching the kind converts the spread: uniform from mean - 2 sd to mean + 2 sd.
    auto* kind = study->findChild<QComboBox*>(QStringLiteral("studyDesignKind"));
    ASSERT_NE(kind, nullptr);
    kind->setCurrentIndex(1);
    const StudySpec uniform = study->spec();
    ASSERT_EQ(uniform.random.size(), 2u);
    EXPECT_EQ(uniform.random[1].distribution, StudyDistribution::Uniform);
    EXPECT_NEAR(uniform.random[1].a, 0.04, 1e-12);
    EXPECT_NEAR(uniform.random[1].b, 0.16, 1e-12);
}

}  // namespace
}  // namespace strutt::ui::test
