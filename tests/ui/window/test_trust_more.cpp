// Issue #13, the remaining defects: the Accuracy tab's hidden expm curve and fabricated
// floor value, overlapping tongue labels. Each test failed before its fix.
#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QDoubleSpinBox>
#include <QFile>
#include <QImage>
#include <QLabel>
#include <QMap>
#include <QPainter>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include "strutt/ui/views/accuracy_view.h"
#include "strutt/ui/stability/chart_layout.h"
#include "strutt/ui/plots/exportable_view.h"
#include "strutt/ui/window/main_window.h"
#include "strutt/ui/window/result_views.h"
#include "strutt/ui/editor/scene_editor.h"
#include "strutt/ui/stability/stability_tab.h"

namespace strutt::ui::test {
namespace {

constexpr int kTimeoutMs = 60000;

struct MoreFixture : ::testing::Test {
    void SetUp() override {
        window.setSettingsFile(dir.filePath(QStringLiteral("settings.ini")));
        window.setAutosaveDirectory(dir.filePath(QStringLiteral("autosave")));
        views = new ResultViews(&window);
        ASSERT_TRUE(window.loadPreset(QStringLiteral("liu-parker-sec5")));
    }
    void runAccuracy(bool includeAuto = true) {
        WorkPrecisionOptions options;
        options.methods = {Method::Expm};  // cheap: the timings and other methods do not matter here
        options.minSeconds = 1e-4;
        options.includeAuto = includeAuto;
        views->accuracy()->setOptions(options);
        QSignalSpy done(views->accuracy(), &AccuracyView::finished);
        views->run(views->accuracy());
        ASSERT_TRUE(done.wait(kTimeoutMs));
    }
    QImage render() const {
        QImage image(1200, 800, QImage::Format_ARGB32);
        image.fill(Qt::white);
        QPainter p(&image);
        views->accuracy()->paintExport(p, QRectF(0, 0, 1200, 800));
        return image;
    }
    QTemporaryDir dir;
    MainWindow window;
    ResultViews* views = nullptr;
};

int countColor(const QImage& image, const QColor& c) {
    int n = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) n += image.pixelColor(x, y) == c;
    return n;
}

// auto resolves to expm, so its points coincide with expm's: the expm curve must still be
// visible (before: auto, drawn last, covered it; only its legend swatch showed).
TEST_F(MoreFixture, AccuracyDrawsTheExpmCurveUnderTheCoincidingAutoCurve) {
    const QColor expmColor(31, 119, 180);  // seriesColor(0): the curves are expm, then auto
    runAccuracy(false);
    const int alone = countColor(render(), expmColor);
    ASSERT_GT(alone, 300) << "the expm curve without auto";
    runAccuracy(true);
    const int withAuto = countColor(render(), expmColor);
    EXPECT_GT(withAuto, 0.7 * alone) << "expm pixels with auto " << withAuto << ", without " << alone;
}

QString svgText(const QString& path) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) return {};
    const QString svg = QString::fromUtf8(file.readAll());
    QString text;
    const QRegularExpression run(QStringLiteral(">([^<]*)</text>"));
    for (auto it = run.globalMatch(svg); it.hasNext();) text += it.next().captured(1).trimmed() + QLatin1Char(' ');
    return text;
}

// A point that agrees with the reference to below 1e-16 is said to, at the axis floor, and not
// reported as "error 0" drawn at a made-up 1e-17.
// Without stiffness variation and friction the system is time-invariant, so every expm / auto
// monodromy is the reference's exponential to the bit: error exactly 0.
TEST_F(MoreFixture, AccuracyShowsAnErrorBelowTheFloorHonestly) {
    ASSERT_TRUE(window.sceneEditor()->editField(QStringLiteral("mesh.epsilon"), 0.0));
    ASSERT_TRUE(window.sceneEditor()->editField(QStringLiteral("friction.mu"), 0.0));
    runAccuracy();
    const int mark = views->accuracy()->markedPoint();
    ASSERT_GE(mark, 0);
    const double error = views->accuracy()->result()->points[static_cast<std::size_t>(mark)].error;
    ASSERT_LT(error, 1e-16) << "the situation of the issue: the point in use at error " << error;
    const QString path = dir.filePath(QStringLiteral("accuracy.svg"));
    ASSERT_TRUE(writeExportSvg(path, *views->accuracy(), {1200, 800}));
    // For a look: the picture the user sees.
    writeExportPng(QStringLiteral(STRUTT_TEST_OUTPUT_DIR "/accuracy-below-floor.png"), *views->accuracy(), {1200, 800}, 96);
    const QString text = svgText(path);
    EXPECT_TRUE(text.contains(QStringLiteral("error below 1e-16"))) << text.toStdString();
    EXPECT_TRUE(text.contains(QStringLiteral("below 1e-16"))) << text.toStdString();
    EXPECT_FALSE(text.contains(QStringLiteral("→ error 0,"))) << text.toStdString();
    EXPECT_FALSE(text.contains(QStringLiteral("1e-17"))) << "the axis reaches a fabricated 1e-17";
}

// The tongue labels of the Sec. 5 chart are placed apart or dropped, lesser orders first
// (before: touching or overlapping, "2f3-f2, s=1f2, s=1").
TEST_F(MoreFixture, TongueLabelsDoNotOverlap) {
    ASSERT_TRUE(QTest::qWaitFor([&] { return window.isChartCurrent(); }, kTimeoutMs));
    const auto& overlays = window.stabilityTab()->overlays();
    ASSERT_GT(overlays.size(), 4);
    const StabilityChart& chart = window.stabilityTab()->chart();
    ChartRenderOptions options;
    options.overlays = overlays;
    for (const QSizeF size : {QSizeF(700, 450), QSizeF(900, 600), QSizeF(1400, 900)}) {
        const ChartLayout layout = ChartLayout::compute(QRectF(QPointF(0, 0), size), chart, options);
        std::vector<QRectF> drawn;
        for (const ChartTextBox& b : layout.overlayLabels)
            if (!b.rect.isEmpty()) drawn.push_back(b.rect);
        ASSERT_GE(drawn.size(), 3u) << "some labels are shown at " << size.width();
        for (std::size_t i = 0; i < drawn.size(); ++i)
            for (std::size_t j = i + 1; j < drawn.size(); ++j)
                // At least 4 px apart: touching boxes read as one text ("2f3-f2, s=1f2, s=1").
                EXPECT_FALSE(drawn[i].adjusted(-2, -2, 2, 2).intersects(drawn[j].adjusted(-2, -2, 2, 2)))
                    << "labels " << i << " and " << j << " overlap or touch at width " << size.width();
    }
}


// A rejected value changes no field's place in the scene editor: the error lines do not push
// the fields below them down (before: each group's error line opened under its grid).
TEST_F(MoreFixture, AnErrorLineMovesNoFieldOfTheEditor) {
    window.resize(1200, 860);
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    SceneEditor* editor = window.sceneEditor();
    const auto places = [&] {
        QMap<QString, QRect> out;
        for (const QString& name : {QStringLiteral("pinion.mass"), QStringLiteral("mesh.epsilon"),
                                    QStringLiteral("mesh.contact_ratio"), QStringLiteral("mesh.alpha"),
                                    QStringLiteral("friction.mu"), QStringLiteral("damping.zeta")}) {
            QDoubleSpinBox* box = editor->spinBox(name);
            if (box != nullptr) out[name] = QRect(box->mapTo(&window, QPoint(0, 0)), box->size());
        }
        return out;
    };
    const auto before = places();
    ASSERT_EQ(before.size(), 6);
    for (const QString& invalid : {QStringLiteral("pinion.mass"), QStringLiteral("mesh.contact_ratio")}) {
        QDoubleSpinBox* box = editor->spinBox(invalid);
        QTest::mouseClick(box, Qt::LeftButton, Qt::NoModifier, box->rect().center());
        box->setFocus(Qt::MouseFocusReason);
        box->selectAll();
        QTest::keyClicks(box, invalid == QStringLiteral("pinion.mass") ? QStringLiteral("-1") : QStringLiteral("3.5"));
        QTest::keyClick(box, Qt::Key_Return);
        QApplication::processEvents();
        ASSERT_TRUE(box->property("invalid").toBool()) << invalid.toStdString();
        EXPECT_FALSE(editor->errorText().isEmpty());
        const auto after = places();
        for (auto it = before.begin(); it != before.end(); ++it)
            EXPECT_EQ(after.value(it.key()), it.value()) << it.key().toStdString() << " moved after " << invalid.toStdString();
    }
    window.grab().save(QStringLiteral(STRUTT_TEST_OUTPUT_DIR "/editor-with-errors.png"));  // for a look
    // The message is on screen, below the fields.
    const auto* summary = editor->findChild<QLabel*>(QStringLiteral("sceneEditorError"));
    ASSERT_NE(summary, nullptr);
    EXPECT_TRUE(summary->isVisible());
    EXPECT_TRUE(summary->text().contains(QStringLiteral("contact_ratio")) || summary->text().contains(QStringLiteral("Contact")))
        << summary->text().toStdString();
}


// File > Export all tabs writes every tab with a result as PNG + CSV into one folder, the same
// bytes the single-view export writes (before: no such action).
TEST_F(MoreFixture, ExportAllTabsWritesAPngAndACsvPerTabWithAResult) {
    QAction* action = window.findChild<QAction*>(QStringLiteral("exportAllTabs"));
    ASSERT_NE(action, nullptr) << "File > Export All Tabs...";
    EXPECT_TRUE(action->isEnabled());
    ASSERT_TRUE(QTest::qWaitFor([&] { return window.isChartCurrent(); }, kTimeoutMs));
    runAccuracy();
    const QString folder = dir.filePath(QStringLiteral("all/tabs"));
    QString error;
    const QStringList written = window.exportAllTabs(folder, &error);
    EXPECT_TRUE(error.isEmpty()) << error.toStdString();
    QStringList expected;
    for (const ExportableView* view : {static_cast<const ExportableView*>(window.stabilityTab()),
                                       static_cast<const ExportableView*>(views->accuracy())}) {
        const QString base = folder + QLatin1Char('/') + view->exportName();
        ASSERT_TRUE(written.contains(base + QStringLiteral(".png"))) << written.join(' ').toStdString();
        ASSERT_TRUE(written.contains(base + QStringLiteral(".csv")));
        QImage png(base + QStringLiteral(".png"));
        EXPECT_FALSE(png.isNull());
        EXPECT_GT(png.width(), 100);
        QFile csv(base + QStringLiteral(".csv"));
        ASSERT_TRUE(csv.open(QIODevice::ReadOnly));
        const QString single = dir.filePath(view->exportName() + QStringLiteral("-single.csv"));
        ASSERT_TRUE(writeExportCsv(single, *view));
        QFile one(single);
        ASSERT_TRUE(one.open(QIODevice::ReadOnly));
        EXPECT_EQ(csv.readAll(), one.readAll()) << view->exportName().toStdString();
    }
    // Every file written is there, two per tab with a result.
    EXPECT_EQ(written.size() % 2, 0);
    for (const QString& f : written) EXPECT_TRUE(QFile::exists(f)) << f.toStdString();
    EXPECT_TRUE(window.lastError().isEmpty()) << window.lastError().toStdString();
}

}  // namespace
}  // namespace strutt::ui::test
