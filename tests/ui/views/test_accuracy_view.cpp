// The Accuracy tab on Qt Charts (issue #14, QT-CHARTS.md §5): hovering reads the nearest point
// of the diagram, the labels follow the value <-> pixel mapping through zoom, the SVG keeps vector
// lines (one path per curve) and its texts, and every chart's context-menu "Export..." opens File
// > Export on its tab.
#include <gtest/gtest.h>

#include <QApplication>
#include <QFile>
#include <QGraphicsSimpleTextItem>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QWheelEvent>
#include <cmath>

#include "plots/plot_chart.h"
#include "strutt/scene/scene_io.h"
#include "strutt/ui/plots/export_dialog.h"
#include "strutt/ui/plots/plot_view.h"
#include "strutt/ui/views/accuracy_view.h"
#include "strutt/ui/views/mesh_view.h"
#include "strutt/ui/window/main_window.h"
#include "strutt/ui/window/result_views.h"

namespace strutt::ui::test {
namespace {

constexpr int kTimeoutMs = 60000;

/// Two cheap methods, no repeated timing: a fraction of a second.
WorkPrecisionOptions quickOptions() {
    WorkPrecisionOptions o;
    o.methods = {Method::Expm, Method::Hsu};
    o.includeAuto = false;
    o.minSeconds = 0.0;
    return o;
}

/// One work-precision run for the suite (about a second); each test shows the view afresh.
struct AccuracyFixture : ::testing::Test {
    static void SetUpTestSuite() {
        shared = new AccuracyView;
        AccuracyView& view = *shared;
        view.setOptions(quickOptions());
        FloquetSettings inUse;
        inUse.method = Method::Expm;
        inUse.tol = 1e-10;
        view.setSettingInUse(inUse);
        QSignalSpy done(&view, &AccuracyView::finished);
        view.start(presetScene("liu-parker-sec5"), 11.4);
        ASSERT_TRUE(done.wait(kTimeoutMs));
    }
    static void TearDownTestSuite() {
        delete shared;
        shared = nullptr;
    }
    void SetUp() override {
        ASSERT_TRUE(view.hasExportableResult());
        view.plotView()->resetZoom();
        view.resize(900, 600);
        view.show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
    }
    /// The "in use: ..." label of the chart on screen.
    QGraphicsSimpleTextItem* inUseLabel() const {
        for (QGraphicsItem* item : view.plotView()->plotChart()->childItems())
            if (auto* text = dynamic_cast<QGraphicsSimpleTextItem*>(item);
                text && text->text().startsWith(QStringLiteral("in use:")))
                return text;
        return nullptr;
    }
    static inline AccuracyView* shared = nullptr;
    AccuracyView& view = *shared;
};

TEST_F(AccuracyFixture, HoverReadsTheNearestPoint) {
    PlotView* plot = view.plotView();
    const auto& points = view.result()->points;
    const auto& p = points[3];
    ASSERT_GT(p.error, 1e-16);
    const QPointF at =
        plot->positionOf(QPointF(p.error, p.seconds)) + QPointF(3, -2);  // beside the marker
    QTest::mouseMove(plot->viewport(), at.toPoint());
    const QString text = plot->readoutText();
    EXPECT_TRUE(text.startsWith(QStringLiteral("%1 %2\n").arg(
        QString::fromLatin1(methodName(p.method).data()), QString::fromStdString(p.setting))))
        << text.toStdString();
    EXPECT_TRUE(text.contains(QStringLiteral("error %1").arg(QString::number(p.error, 'g', 3))))
        << text.toStdString();
    // Far from every point (the empty top left corner): no read-out.
    const QRectF pa = plot->plotChart()->plotArea();
    QTest::mouseMove(
        plot->viewport(),
        plot->mapFromScene(plot->plotChart()->mapToScene(pa.topLeft() + QPointF(8, 8))));
    EXPECT_TRUE(plot->readoutText().isEmpty()) << plot->readoutText().toStdString();
}

TEST_F(AccuracyFixture, TheInUseLabelFollowsTheRingThroughZoom) {
    PlotView* plot = view.plotView();
    const auto& p = view.result()->points[static_cast<std::size_t>(view.markedPoint())];
    const auto besideRing = [&] {
        const QGraphicsSimpleTextItem* label = inUseLabel();
        if (label == nullptr || !label->isVisible()) return false;
        const QPointF ring = plot->plotChart()->toPixel(std::max(p.error, 1e-16), p.seconds);
        const QRectF box = label->sceneBoundingRect();
        const double gap = box.left() > ring.x() ? box.left() - ring.x() : ring.x() - box.right();
        return gap >= 11 && gap <= 13 && std::abs(box.bottom() - ring.y()) < 20;
    };
    EXPECT_TRUE(besideRing());
    // Three wheel steps in about the ring: the label is re-placed beside it.
    const QPointF at = plot->positionOf(QPointF(std::max(p.error, 1e-16), p.seconds));
    QWheelEvent wheel(at, plot->viewport()->mapToGlobal(at), QPoint(), QPoint(0, 360), Qt::NoButton,
                      Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(plot->viewport(), &wheel);
    EXPECT_LT(
        plot->plotChart()->axisX()->max() - plot->plotChart()->axisX()->min(),
        0.7 * (plot->plotChart()->axisX()->homeMax() - plot->plotChart()->axisX()->homeMin()));
    EXPECT_TRUE(besideRing());
}

TEST_F(AccuracyFixture, SvgHasOnePathPerCurveAndTheLabels) {
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("accuracy.svg"));
    ASSERT_TRUE(writeExportSvg(file, view, QSize(900, 600)));
    QFile f(file);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QString svg = QString::fromUtf8(f.readAll());
    // A solid QLineSeries would be written as one <polyline> per segment (QT-CHARTS.md §3): each
    // curve (expm, hsu: 10 segments each) is one path; in their colours only the legend's
    // swatch is a polyline. (The grid lines and ticks are polylines of their own.)
    for (const char* colour : {"#1f77b4", "#d62728"}) {
        int polylines = 0, paths = 0;
        for (const QString& group : svg.split(QStringLiteral("<g "))) {
            const QString head = group.left(group.indexOf(QLatin1Char('>')));
            if (!head.contains(QStringLiteral("stroke=\"%1\"").arg(QLatin1String(colour))))
                continue;
            const QString body = group.left(group.indexOf(QStringLiteral("</g>")));
            polylines += static_cast<int>(body.count(QStringLiteral("<polyline")));
            paths += static_cast<int>(body.count(QStringLiteral("<path")));
        }
        EXPECT_LE(polylines, 1) << colour;
        EXPECT_GE(paths, 1) << colour;
    }
    EXPECT_TRUE(svg.contains(QStringLiteral("tol in use 1e-10")));
    EXPECT_TRUE(svg.contains(QStringLiteral("in use: expm tol=1e-10")));
    EXPECT_TRUE(svg.contains(QStringLiteral("setting in use")));
}

TEST(ChartExportMenu, ExportOnAChartOpensTheExportDialogOfItsTab) {
    QTemporaryDir dir;
    MainWindow window;
    window.setSettingsFile(dir.filePath(QStringLiteral("settings.ini")));
    window.setAutosaveDirectory(dir.filePath(QStringLiteral("autosave")));
    window.setChartResolution({40, 12});  // the stability chart is not under test: cheap
    auto* views = new ResultViews(&window);
    ASSERT_TRUE(window.loadPreset(QStringLiteral("liu-parker-sec5")));
    window.show();
    for (PlotView* plot :
         {views->mesh()->plotView(MeshView::Harmonics), views->accuracy()->plotView()}) {
        QObject* view = plot == views->accuracy()->plotView()
                            ? static_cast<QObject*>(views->accuracy())
                            : static_cast<QObject*>(views->mesh());
        window.tabs()->setCurrentWidget(views->tabOf(view));
        emit plot->exportRequested();  // what the context menu's "Export..." sends
        auto* dialog = window.findChild<ExportDialog*>();
        ASSERT_NE(dialog, nullptr);
        EXPECT_TRUE(dialog->isVisible());
        // The dialog exports the tab whose chart asked (its targets are the tabs in order).
        EXPECT_EQ(dialog->viewIndex(), window.tabs()->currentIndex());
        dialog->close();
        delete dialog;
    }
}

}  // namespace
}  // namespace strutt::ui::test
