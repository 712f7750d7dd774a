// The Response tab on Qt Charts (issue #14): the transient reaches its series decimated per pixel
// column from the full record (and again on zoom, from the full record), the spectrum's log axis
// drops zero bins, the hover read-out names the nearest sample / bin, the two plots' lefts are
// aligned, and PNG / SVG export draw what the screen shows (SVG with vector lines).
#include <gtest/gtest.h>

#include <QBuffer>
#include <QLineSeries>
#include <QSignalSpy>
#include <QSvgGenerator>
#include <QTest>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <limits>

#include "plots/plot_chart.h"
#include "strutt/scene/scene_io.h"
#include "strutt/ui/plots/plot_view.h"
#include "strutt/ui/views/response_view.h"

namespace strutt::ui::test {
namespace {

constexpr int kTimeoutMs = 60000;

/// The series with the most points (the transient, the spectrum).
QLineSeries* mainSeries(const detail::PlotChart& chart) {
    QLineSeries* best = nullptr;
    for (QAbstractSeries* a : chart.series())
        if (auto* l = qobject_cast<QLineSeries*>(a); l != nullptr && (best == nullptr || l->count() > best->count())) best = l;
    return best;
}

struct Shown {
    ResponseView view;
    bool run(const Scene& scene, double fm, double periods) {
        QSignalSpy done(&view, &ResponseView::finished);
        view.resize(900, 600);
        view.show();
        view.showTransient(scene, fm, periods);
        if (!done.wait(kTimeoutMs)) return false;
        QCoreApplication::processEvents();
        return true;
    }
};

// Sec. 5 at 11.4 (inside the 2f3 tongue), 200 periods x 50 samples = 10^4 samples.
TEST(ResponseCharts, TransientIsDecimatedFromTheFullRecordAndAgainOnZoom) {
    Shown s;
    ASSERT_TRUE(s.run(presetScene("liu-parker-sec5"), 11.4, 200));
    detail::PlotChart* chart = s.view.timeView()->plotChart();
    ASSERT_NE(chart, nullptr);
    ASSERT_FALSE(chart->isMessage());
    const auto& samples = s.view.run()->response.samples;
    ASSERT_GT(samples.size(), 10000u);
    QLineSeries* series = mainSeries(*chart);
    ASSERT_NE(series, nullptr);
    const double columns = chart->plotArea().width();
    EXPECT_LE(series->count(), 4 * std::max(50.0, columns) + 8);
    EXPECT_LT(series->count(), static_cast<qsizetype>(samples.size()) / 2);
    // The extremes of the full record are drawn.
    double lo = 1e300, hi = -1e300, dlo = 1e300, dhi = -1e300;
    for (const auto& p : samples) lo = std::min(lo, p.x[0]), hi = std::max(hi, p.x[0]);
    for (const QPointF& p : series->points())
        if (std::isfinite(p.y())) dlo = std::min(dlo, p.y()), dhi = std::max(dhi, p.y());
    EXPECT_EQ(dlo, lo);
    EXPECT_EQ(dhi, hi);

    // A wheel notch over the plot zooms in about the cursor: the series is re-decimated from the
    // full record over the new range (the largest sample inside it is drawn).
    PlotView* view = s.view.timeView();
    const QPointF at = view->positionOf(QPointF(samples[samples.size() / 2].t, 0.0));
    for (int i = 0; i < 12; ++i) {
        QWheelEvent wheel(at, view->viewport()->mapToGlobal(at), QPoint(), QPoint(0, 120), Qt::NoButton, Qt::NoModifier,
                          Qt::NoScrollPhase, false);
        QCoreApplication::sendEvent(view->viewport(), &wheel);
    }
    const double x0 = chart->axisX()->min(), x1 = chart->axisX()->max();
    EXPECT_LT(x1 - x0, 0.2 * (samples.back().t - samples.front().t));
    double zhi = -1e300;
    for (const auto& p : samples)
        if (p.t >= x0 && p.t <= x1) zhi = std::max(zhi, p.x[0]);
    double dzhi = -1e300;
    for (const QPointF& p : mainSeries(*chart)->points())
        if (p.x() >= x0 && p.x() <= x1) dzhi = std::max(dzhi, p.y());
    EXPECT_EQ(dzhi, zhi);
    // Double click: home again.
    QTest::mouseDClick(view->viewport(), Qt::LeftButton, Qt::NoModifier, at.toPoint());
    EXPECT_DOUBLE_EQ(chart->axisX()->min(), chart->axisX()->homeMin());
}

TEST(ResponseCharts, HoverReadsTheNearestSampleAndTheNearestBin) {
    Shown s;
    ASSERT_TRUE(s.run(presetScene("liu-parker-sec5"), 11.4, 20));
    const auto& run = *s.view.run();
    const auto& samples = run.response.samples;
    const ResponseSample& p = samples[samples.size() / 3];
    PlotView* time = s.view.timeView();
    QTest::mouseMove(time->viewport(), time->positionOf(QPointF(p.t, 0.0)).toPoint());
    const QString text = time->readoutText();
    // The sample nearest to the cursor's time (within a pixel of p.t; samples 0.0017 apart,
    // a pixel ~0.002: p or a neighbour).
    bool found = false;
    for (std::size_t i = samples.size() / 3 - 2; i <= samples.size() / 3 + 2; ++i)
        if (text.contains(QStringLiteral("t = %1 ").arg(QString::number(samples[i].t, 'g', 6))) &&
            text.contains(QStringLiteral("u (DTE) = %1 ").arg(QString::number(samples[i].x[0], 'g', 6))))
            found = true;
    EXPECT_TRUE(found) << text.toStdString();

    PlotView* spectrum = s.view.spectrumView();
    ASSERT_TRUE(spectrum->isVisible());
    const int j = 7;
    const double f = j * run.resolution;
    QTest::mouseMove(spectrum->viewport(), spectrum->positionOf(QPointF(f, run.spectra[0][j])).toPoint());
    const QString st = spectrum->readoutText();
    EXPECT_TRUE(st.contains(QStringLiteral("f = %1 ").arg(QString::number(f, 'g', 6)))) << st.toStdString();
    EXPECT_TRUE(st.contains(QStringLiteral("amplitude = %1 ").arg(QString::number(run.spectra[0][j], 'g', 6)))) << st.toStdString();
}

TEST(ResponseCharts, SpectrumDropsZeroBinsAndMarksTheHarmonics) {
    Shown s;
    ASSERT_TRUE(s.run(presetScene("liu-parker-sec5"), 1.55, 40));
    const auto& run = *s.view.run();
    detail::PlotChart* chart = s.view.spectrumView()->plotChart();
    ASSERT_NE(chart, nullptr);
    EXPECT_TRUE(chart->axisY()->isLog());
    // Every drawn point is a positive bin, in log10 on the axis.
    int positive = 0;
    for (int j = 1; j < run.spectra[0].size(); ++j) positive += run.spectra[0][j] > 0 ? 1 : 0;
    int finite = 0;
    for (const QPointF& q : mainSeries(*chart)->points()) {
        if (!std::isfinite(q.y())) continue;
        ++finite;
        const auto j = static_cast<int>(std::lround(q.x() / run.resolution));
        EXPECT_NEAR(q.y(), std::log10(run.spectra[0][j]), 1e-12);
    }
    EXPECT_EQ(finite, positive);
    // Labels fm, 2fm, ... and f1, f2, ... on the plot.
    QStringList labels;
    for (QGraphicsItem* item : chart->childItems())
        if (auto* t = dynamic_cast<QGraphicsSimpleTextItem*>(item); t != nullptr && t->isVisible()) labels << t->text();
    EXPECT_TRUE(labels.contains(QStringLiteral("fm")));
    EXPECT_TRUE(labels.contains(QStringLiteral("2fm")));
    EXPECT_TRUE(labels.contains(QStringLiteral("f1")));
}

TEST(ResponseCharts, PlotLeftsAlignedAndSvgHasVectorLines) {
    Shown s;
    ASSERT_TRUE(s.run(presetScene("liu-parker-table1"), 2000, 30));
    detail::PlotChart* time = s.view.timeView()->plotChart();
    detail::PlotChart* spectrum = s.view.spectrumView()->plotChart();
    const double lt = s.view.timeView()->mapFromScene(time->mapToScene(time->plotArea().topLeft())).x();
    const double ls = s.view.spectrumView()->mapFromScene(spectrum->mapToScene(spectrum->plotArea().topLeft())).x();
    EXPECT_NEAR(lt, ls, 1.0);

    QBuffer buffer;
    buffer.open(QIODevice::WriteOnly);
    QSvgGenerator g;
    g.setOutputDevice(&buffer);
    g.setSize({900, 600});
    g.setViewBox(QRect(0, 0, 900, 600));
    g.setResolution(96);
    QPainter painter(&g);
    s.view.paintExport(painter, QRectF(0, 0, 900, 600));
    painter.end();
    const QString svg = QString::fromUtf8(buffer.data());
    // Curves as paths, not a <polyline> per segment; shading as rectangles, not a bitmap.
    // (grid lines and ticks are a few polylines each; the transient alone has > 1000 points).
    const qsizetype points = mainSeries(*time)->count();
    EXPECT_GT(points, 1000);
    EXPECT_LT(svg.count(QStringLiteral("<polyline")), points / 8);
    EXPECT_GT(svg.count(QStringLiteral("<path")), 5);
    EXPECT_FALSE(svg.contains(QStringLiteral("<image")));
    EXPECT_TRUE(svg.contains(QStringLiteral("contact lost (gap)")));
}

}  // namespace
}  // namespace strutt::ui::test
