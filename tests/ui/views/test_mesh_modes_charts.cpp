// The Mesh and Modes tabs on Qt Charts (issue #14): every panel's series hold the core result's
// numbers, the bars sit where the value <-> pixel mapping says (sign colours for the mode
// shapes), the panels are laid out as on screen, and the interactions (hover read-out of the
// nearest sample, wheel zoom, double-click reset, export with the zoom on screen) act on them.
#include <gtest/gtest.h>

#include <QApplication>
#include <QBarSeries>
#include <QImage>
#include <QLineSeries>
#include <QPainter>
#include <QStackedBarSeries>
#include <QTest>
#include <QWheelEvent>
#include <cmath>

#include "plots/plot_bars.h"
#include "plots/plot_chart.h"
#include "plots/plot_render.h"
#include "plots/plot_style.h"
#include "strutt/model/model.h"
#include "strutt/model/static_analysis.h"
#include "strutt/scene/scene_io.h"
#include "strutt/stability/perturbation.h"
#include "strutt/ui/plots/plot_view.h"
#include "strutt/ui/views/mesh_view.h"
#include "strutt/ui/views/modes_view.h"

namespace strutt::ui::test {
namespace {

using detail::PlotChart;

struct TickAxisRange {
    double lo, hi;
};

/// The first QLineSeries of chart with a visible pen: the curves in the order they were added.
std::vector<QLineSeries*> curves(const PlotChart& chart) {
    std::vector<QLineSeries*> out;
    for (QAbstractSeries* s : chart.series()) {
        auto* line = qobject_cast<QLineSeries*>(s);
        if (line != nullptr && line->type() == QAbstractSeries::SeriesTypeLine &&
            line->pen().style() != Qt::NoPen && line->count() > 10)
            out.push_back(line);
    }
    return out;
}

QImage render(PlotChart& chart, QSize size) {
    QImage image(size, QImage::Format_RGB32);
    image.fill(Qt::white);
    QPainter p(&image);
    detail::paintChart(p, QRectF(QPointF(0, 0), QSizeF(size)), chart);
    return image;
}

int colourDistance(const QColor& a, const QColor& b) {
    return std::abs(a.red() - b.red()) + std::abs(a.green() - b.green()) +
           std::abs(a.blue() - b.blue());
}

TEST(MeshCharts, AllFourPairsOfALongApproachAreDrawn) {
    // gamma < 0 (approach longer than one base pitch), c = 2.4: pairs j = -1 .. 2, numbered
    // 4, 2, 1, 3 (docs/model.md). Every pair has its curve, and k_m is the sum of all four.
    Scene scene = presetScene("liu-parker-sec5");
    scene.mesh.gamma = -0.2;
    scene.mesh.contactRatio = 2.4;
    MeshView view;
    view.setScene(scene);
    ASSERT_TRUE(view.hasExportableResult()) << view.message().toStdString();
    const StaticResult direct = staticAnalysis(scene, MeshView::kDefaultSamples);
    ASSERT_EQ(direct.pairCount, 4);
    auto stiffness = view.buildChart(MeshView::Stiffness);
    stiffness->resize(450, 300);
    const auto k = curves(*stiffness);
    ASSERT_EQ(k.size(), 5u);  // k1 .. k4, k_m
    int pair4InContact = 0;
    for (std::size_t i = 0; i < direct.samples.size(); ++i) {
        const auto& s = direct.samples[i];
        const int n = static_cast<int>(i);
        if (s.k4 > 0) {
            EXPECT_EQ(k[3]->at(n).y(), s.k4) << i;
            ++pair4InContact;
        } else {
            EXPECT_TRUE(std::isnan(k[3]->at(n).y())) << i;
        }
        EXPECT_EQ(k[4]->at(n).y(), s.k1 + s.k2 + s.k3 + s.k4) << i;
    }
    EXPECT_EQ(pair4InContact, 100);  // pair 4 enters at gamma + 1 = 0.8: 100 of 500 samples
    EXPECT_TRUE(view.csvText().startsWith(
        QStringLiteral("phase,k1,k2,k3,k4,l1,l2,l3,l4,dW_friction,dW_no_bending\n")));
    render(*stiffness, QSize(450, 300))
        .save(QStringLiteral(STRUTT_TEST_OUTPUT_DIR "/mesh-chart-stiffness-long-approach.png"));
}

TEST(MeshCharts, CurvesHoldTheCoreSamplesAndTheBarsSitOnTheMapping) {
    const Scene scene = presetScene("liu-parker-sec5");  // dimensionless: no unit scaling
    MeshView view;
    view.setScene(scene);
    ASSERT_TRUE(view.hasExportableResult());
    const StaticResult direct = staticAnalysis(scene, MeshView::kDefaultSamples);

    // Stiffness: k1, k2 (NaN out of contact: a gap) and k_m, point by point (500 <= 600: whole).
    auto stiffness = view.buildChart(MeshView::Stiffness);
    stiffness->resize(450, 300);
    const auto k = curves(*stiffness);
    ASSERT_EQ(k.size(), 3u);
    ASSERT_EQ(k[0]->count(), static_cast<int>(direct.samples.size()));
    for (std::size_t i = 0; i < direct.samples.size(); ++i) {
        const auto& s = direct.samples[i];
        const QPointF a = k[0]->at(static_cast<int>(i)), m = k[2]->at(static_cast<int>(i));
        EXPECT_EQ(a.x(), s.phase);
        if (s.k1 > 0)
            EXPECT_EQ(a.y(), s.k1) << i;
        else
            EXPECT_TRUE(std::isnan(a.y())) << i;
        EXPECT_EQ(m.y(), s.k1 + s.k2 + s.k3) << i;
    }
    // A sample in double contact (phase 0.5, apart from k2 and k_m): its pixel is k1's, i.e.
    // nearer to k1's colour than to white and to k2's (the lines are antialiased).
    const QImage image = render(*stiffness, QSize(450, 300));
    image.save(QStringLiteral(STRUTT_TEST_OUTPUT_DIR "/mesh-chart-stiffness.png"));
    const auto& mid = direct.samples[direct.samples.size() / 2];
    const QPointF q = stiffness->toPixel(mid.phase, mid.k1);
    const QColor c = image.pixelColor(static_cast<int>(q.x()), static_cast<int>(q.y()));
    EXPECT_LT(colourDistance(c, detail::seriesColor(0)), colourDistance(c, Qt::white))
        << q.x() << ", " << q.y();
    EXPECT_LT(colourDistance(c, detail::seriesColor(0)), colourDistance(c, detail::seriesColor(1)))
        << q.x() << ", " << q.y();
    // The legend hides no curve point.
    const QRectF legend = stiffness->legendRect();
    ASSERT_FALSE(legend.isEmpty());
    for (const QPointF& p : stiffness->drawnPixels())
        EXPECT_FALSE(legend.contains(p)) << p.x() << ", " << p.y();

    // Harmonics: grouped bars |Theta_s|, |A_s|, |chi_s| / k-bar; the middle of each bar has its
    // group's colour exactly (bar interiors are not antialiased).
    const MeshHarmonics h = meshHarmonics(GearPairModel(scene), MeshView::kDefaultHarmonics);
    auto harmonics = view.buildChart(MeshView::Harmonics);
    const QImage bars = render(*harmonics, QSize(600, 400));
    const std::vector<std::complex<double>>* groups[] = {&h.theta, &h.A, &h.chi};
    int checked = 0;
    for (int g = 0; g < 3; ++g)
        for (int s = 1; s <= h.count(); ++s) {
            const double v = std::abs((*groups[g])[static_cast<std::size_t>(s)]) / h.kMean;
            const QPointF top = harmonics->toPixel(detail::groupedBarCentre(s - 1, g, 3), v);
            const QPointF base = harmonics->toPixel(detail::groupedBarCentre(s - 1, g, 3), 0.0);
            if (base.y() - top.y() < 6) continue;  // too short to sample its middle
            const QPointF middle = (top + base) / 2;
            if (harmonics->legendRect().contains(middle)) continue;
            EXPECT_EQ(bars.pixelColor(middle.toPoint()), detail::seriesColor(g))
                << "group " << g << ", s = " << s;
            // and just above its top: not the bar's colour any more
            EXPECT_NE(bars.pixelColor(QPoint(qRound(top.x()), qRound(top.y()) - 3)),
                      detail::seriesColor(g));
            ++checked;
        }
    EXPECT_GT(checked, 12);
}

TEST(MeshCharts, PanelsAreLaidOutAndAMessageFillsTheView) {
    MeshView view;
    view.resize(900, 600);
    view.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
    // Without a result: one panel with the message over the whole view.
    ASSERT_TRUE(view.plotView(MeshView::Stiffness)->plotChart()->isMessage());
    EXPECT_GT(view.plotView(MeshView::Stiffness)->width(), 850);
    view.setScene(presetScene("liu-parker-table1"));
    QApplication::processEvents();
    // Lumped: 2 x 2 panels, stiffness | arms over deflection | harmonics, each about a quarter.
    const auto at = [&](MeshView::Panel p) {
        return QRect(view.plotView(p)->mapTo(&view, QPoint(0, 0)), view.plotView(p)->size());
    };
    for (int p = 0; p < MeshView::PanelCount; ++p) {
        const QRect r = at(static_cast<MeshView::Panel>(p));
        EXPECT_TRUE(view.plotView(static_cast<MeshView::Panel>(p))->isVisible()) << p;
        EXPECT_NEAR(r.width(), 450, 2) << p;
        EXPECT_NEAR(r.height(), 300, 2) << p;
    }
    EXPECT_EQ(at(MeshView::Arms).left(), at(MeshView::Harmonics).left());
    EXPECT_GT(at(MeshView::Arms).left(), at(MeshView::Stiffness).right());
    EXPECT_GT(at(MeshView::Deflection).top(), at(MeshView::Stiffness).bottom());
    // Geometry scene: the gears 3/5 of the height over the stiffness; three panels right.
    view.setScene(presetScene("fzg-type-c"));
    QApplication::processEvents();
    EXPECT_NEAR(at(MeshView::Stiffness).top(), 360, 3);
    EXPECT_NEAR(at(MeshView::Arms).height(), 200, 2);
    EXPECT_NEAR(at(MeshView::Harmonics).top(), 400, 2);
    // A Hill scene: the message again, the other panels hidden.
    view.setScene(presetScene("mathieu"));
    QApplication::processEvents();
    EXPECT_TRUE(view.plotView(MeshView::Stiffness)->plotChart()->isMessage());
    EXPECT_FALSE(view.plotView(MeshView::Arms)->isVisible());
    EXPECT_GT(view.plotView(MeshView::Stiffness)->width(), 850);
}

TEST(MeshCharts, HoverReadsTheNearestSampleAndZoomReachesTheExport) {
    const Scene scene = presetScene("liu-parker-sec5");
    MeshView view;
    view.setScene(scene);
    view.resize(900, 600);
    view.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
    PlotView* plot = view.plotView(MeshView::Stiffness);
    const StaticResult direct = staticAnalysis(scene, MeshView::kDefaultSamples);
    // The pixel of sample 200 (phase 0.4), rounded to whole pixels: samples are less than a pixel
    // apart, so the read-out names the sample nearest to the value under that pixel (sample 200
    // or a neighbour).
    const QPoint pixel = plot->positionOf(QPointF(direct.samples[200].phase, direct.samples[200].k1)).toPoint();
    const double under = plot->valueAt(QPointF(pixel)).x();
    std::size_t nearest = 0;
    for (std::size_t i = 0; i < direct.samples.size(); ++i)
        if (std::abs(direct.samples[i].phase - under) < std::abs(direct.samples[nearest].phase - under)) nearest = i;
    ASSERT_LE(nearest > 200 ? nearest - 200 : 200 - nearest, 1u);
    const auto& s = direct.samples[nearest];
    QTest::mouseMove(plot->viewport(), pixel);
    const QString text = plot->readoutText();
    EXPECT_TRUE(text.contains(QStringLiteral("t / T = %1").arg(QString::number(s.phase, 'g', 4))))
        << text.toStdString();
    EXPECT_TRUE(text.contains(QStringLiteral("k1 = %1").arg(QString::number(s.k1, 'g', 4))))
        << text.toStdString();

    // A wheel step in about phase 0.5 narrows x about the cursor; the export's fresh chart gets
    // the zoomed ranges; a double click resets them.
    PlotChart* chart = plot->plotChart();
    const QPointF at = plot->positionOf(QPointF(0.5, 500.0));
    QWheelEvent wheel(at, plot->viewport()->mapToGlobal(at), QPoint(), QPoint(0, 240), Qt::NoButton,
                      Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(plot->viewport(), &wheel);
    const double x0 = chart->axisX()->min(), x1 = chart->axisX()->max();
    EXPECT_NEAR(x1 - x0, 0.85 * 0.85, 1e-9);
    EXPECT_NEAR(plot->valueAt(at).x(), 0.5, 0.01);
    QImage zoomed(900, 600, QImage::Format_RGB32);
    {
        QPainter p(&zoomed);
        view.paintExport(p, QRectF(0, 0, 900, 600));
    }
    QImage home = zoomed;
    QTest::mouseDClick(plot->viewport(), Qt::LeftButton, Qt::NoModifier, at.toPoint());
    EXPECT_EQ(chart->axisX()->min(), 0.0);
    EXPECT_EQ(chart->axisX()->max(), 1.0);
    {
        QPainter p(&home);
        view.paintExport(p, QRectF(0, 0, 900, 600));
    }
    // The zoom changes the stiffness panel (top left) of the export, not the right column (the
    // deflection panel below it may move by the plot-left alignment).
    const auto differs = [&](QRect r) {
        for (int y = r.top(); y <= r.bottom(); ++y)
            for (int x = r.left(); x <= r.right(); ++x)
                if (zoomed.pixel(x, y) != home.pixel(x, y)) return true;
        return false;
    };
    EXPECT_TRUE(differs(QRect(0, 0, 450, 300)));
    EXPECT_FALSE(differs(QRect(450, 0, 450, 600)));
}

TEST(MeshCharts, ANewResultKeepsTheZoomOnlyWhereTheHomeRangesStay) {
    Scene scene = presetScene("liu-parker-sec5");
    MeshView view;
    view.setScene(scene);
    PlotView* plot = view.plotView(MeshView::Stiffness);
    plot->plotChart()->zoomAbout(plot->plotChart()->toPixel(0.5, 500.0), 0.5);
    const double x0 = plot->plotChart()->axisX()->min(), y0 = plot->plotChart()->axisY()->min();
    // The same scene again (an edit the mesh does not read): the zoom stays.
    view.setScene(scene);
    EXPECT_EQ(plot->plotChart()->axisX()->min(), x0);
    EXPECT_EQ(plot->plotChart()->axisY()->min(), y0);
    // A stiffer mesh: same phase axis, new stiffness range: the whole new curve is shown (the old
    // zoom's y range would cut it).
    scene.mesh.kMean *= 2;
    view.setScene(scene);
    const TickAxisRange y{plot->plotChart()->axisY()->min(), plot->plotChart()->axisY()->max()};
    EXPECT_EQ(y.lo, plot->plotChart()->axisY()->homeMin());
    EXPECT_EQ(y.hi, plot->plotChart()->axisY()->homeMax());
    EXPECT_EQ(plot->plotChart()->axisX()->min(), 0.0);
}

TEST(ModesCharts, ShapeBarsCarryTheirSignColourAtTheMappedPixels) {
    const Scene scene = presetScene("liu-parker-sec5");
    ModesView view;
    view.setScene(scene);
    const ModalData md = modalAnalysis(scene);
    ASSERT_EQ(view.panelCount(), static_cast<int>(md.frequency.size()) + 1);
    int negative = 0, positive = 0;
    for (int m = 0; m < static_cast<int>(md.frequency.size()); ++m) {
        auto chart = view.buildChart(m);
        const QImage image = render(*chart, QSize(400, 300));
        double maxAbs = 0;
        for (int d = 0; d < 5; ++d) maxAbs = std::max(maxAbs, std::abs(md.shapes(d, m)));
        for (int d = 0; d < 5; ++d) {
            const double v = md.shapes(d, m) / maxAbs;
            const QPointF middle = chart->toPixel(d + 1, v / 2);
            const QPointF top = chart->toPixel(d + 1, v);
            const QColor c = image.pixelColor(middle.toPoint());
            if (std::abs(chart->toPixel(d + 1, 0).y() - top.y()) < 6) {
                // no bar (a zero component): the plot's background (or a grid line) above 0
                const QColor above = image.pixelColor(chart->toPixel(d + 1, 0.25).toPoint());
                EXPECT_GT(above.lightness(), 200) << "mode " << m + 1 << ", dof " << d;
                continue;
            }
            EXPECT_EQ(c, v >= 0 ? QColor(31, 119, 180) : QColor(214, 39, 40))
                << "mode " << m + 1 << ", dof " << d;
            (v >= 0 ? positive : negative) += 1;
        }
    }
    EXPECT_GT(positive, 5);
    EXPECT_GE(negative, 2);  // mode 1's y1 and mode 3's y2 (docs/images: the red bars)
    // The energy panel: one bar per mode, rotational blue, translational grey.
    auto energy = view.buildChart(view.panelCount() - 1);
    const QImage image = render(*energy, QSize(400, 300));
    // Its legend hides no bar (modes 4 and 5 have none: their corner is free).
    ASSERT_FALSE(energy->legendRect().isEmpty());
    for (const QPointF& p : energy->drawnPixels())
        EXPECT_FALSE(energy->legendRect().adjusted(-4, -4, 4, 4).contains(p)) << p.x() << ", " << p.y();
    for (std::size_t m = 0; m < md.frequency.size(); ++m) {
        const double v = 100.0 * md.meshEnergyFraction[m];
        const QPointF middle = energy->toPixel(static_cast<double>(m) + 1, v / 2);
        if (std::abs(energy->toPixel(1, 0).y() - energy->toPixel(1, v).y()) < 6 ||
            energy->legendRect().contains(middle))
            continue;
        EXPECT_EQ(image.pixelColor(middle.toPoint()),
                  md.rotational[m] ? QColor(31, 119, 180) : QColor(150, 150, 150));
    }
}

TEST(ModesCharts, SixPanelsFitThreeColumnsAndHoverNamesTheBar) {
    const Scene scene = presetScene("liu-parker-sec5");
    ModesView view;
    view.setScene(scene);
    view.resize(900, 800);
    view.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
    ASSERT_EQ(view.panelCount(), 6);
    const QRect first(view.plotView(0)->mapTo(&view, QPoint(0, 0)), view.plotView(0)->size());
    const QRect last(view.plotView(5)->mapTo(&view, QPoint(0, 0)), view.plotView(5)->size());
    EXPECT_NEAR(first.width(), 300, 2);
    EXPECT_EQ(first.width(), last.width());
    EXPECT_GT(last.top(), first.bottom());
    EXPECT_GT(last.left(), first.right() + first.width());
    const ModalData md = modalAnalysis(scene);
    PlotView* plot = view.plotView(0);
    QTest::mouseMove(plot->viewport(),
                     plot->positionOf(QPointF(3.0, 0.2)).toPoint());  // y1 of mode 1
    EXPECT_EQ(plot->readoutText(),
              QStringLiteral("mode 1, y1: shape %1").arg(QString::number(md.shapes(2, 0), 'g', 4)));
}

}  // namespace
}  // namespace strutt::ui::test
