// Rendering against what the geometry dictates (issue #17 item 4), not against a picture the same
// code produced: the axis mapping is rebuilt here from the chart's definition (cells centred on
// the axis values, the plot spanning the outer cell edges), and the image must show the known
// boundary on the pixel column that mapping gives, each cell in the colour the colour scale gives
// for its analytic sigma, and tick marks and labels at the values they name.
#include <gtest/gtest.h>

#include <QImage>
#include <algorithm>
#include <cmath>
#include <vector>

#include "strutt/ui/stability/chart_color_scale.h"
#include "strutt/ui/stability/chart_export.h"
#include "strutt/ui/stability/chart_layout.h"
#include "strutt/ui/stability/stability_chart_renderer.h"
#include "synthetic_chart.h"

namespace strutt::ui::test {
namespace {

/// The chart's own geometry: axis value v_i = min + (max - min) i / (n - 1) is the centre of cell
/// i, so the plot spans [min - d/2, max + d/2], d the spacing.
struct IndependentMapping {
    QRectF plot;
    double x0, x1, y0, y1;
    IndependentMapping(const StabilityChart& c, const QRectF& plotRect) : plot(plotRect) {
        const double dx = (c.x.max - c.x.min) / (c.x.count - 1),
                     dy = (c.y.max - c.y.min) / (c.y.count - 1);
        x0 = c.x.min - dx / 2, x1 = c.x.max + dx / 2, y0 = c.y.min - dy / 2, y1 = c.y.max + dy / 2;
    }
    [[nodiscard]] double column(double x) const {
        return plot.left() + (x - x0) / (x1 - x0) * plot.width();
    }
    [[nodiscard]] double row(double y) const {
        return plot.bottom() - (y - y0) / (y1 - y0) * plot.height();
    }
};

struct Rendered {
    StabilityChart chart = syntheticChart();
    ChartRenderOptions options = syntheticOptions();
    QImage image;
    ChartLayout layout;
    Rendered() {
        image = renderChartImage(chart, options);
        layout = StabilityChartRenderer().layout(QRectF(QPointF(0, 0), QSizeF(options.size)), chart,
                                                 options, &image);
    }
};

TEST(ChartGeometry, AxisMappingIsTheChartsCellGeometry) {
    const Rendered r;
    const IndependentMapping m(r.chart, r.layout.plot);
    for (double x : {0.9, 1.0, 2.37, 3.0, 5.0, 5.05})
        EXPECT_NEAR(r.layout.toPixelX(x), m.column(x), 1e-9) << x;
    for (double y : {0.0, 0.1, 0.2265, 0.3}) EXPECT_NEAR(r.layout.toPixelY(y), m.row(y), 1e-9) << y;
}

// The synthetic boundary is y = (|x - 3| + 0.2) / 4: on the image row of a given y it crosses at
// x = 3 -/+ (4 y - 0.2). The dark boundary stroke's centre on that row is on the predicted
// column to within a pixel (the stroke is ~1.5 px wide and antialiased).
TEST(ChartGeometry, BoundaryLandsOnThePredictedPixelColumn) {
    const Rendered r;
    const IndependentMapping m(r.chart, r.layout.plot);
    for (double y : {0.12, 0.17, 0.22}) {
        const int row = static_cast<int>(std::floor(m.row(y)));
        for (double side : {-1.0, 1.0}) {
            const double x = 3.0 + side * (4.0 * y - 0.2);
            const double col = m.column(x);
            double weight = 0, centroid = 0;
            for (int c = static_cast<int>(col) - 6; c <= static_cast<int>(col) + 6; ++c) {
                const int darkness = 255 - qGray(r.image.pixel(c, row));
                if (darkness < 120) continue;  // cells are light (|sigma| small) or saturated hues
                weight += darkness;
                centroid += darkness * (c + 0.5);
            }
            ASSERT_GT(weight, 0) << "no dark stroke near column " << col
                                 << " on the row of y = " << y;
            // The row's pixel centre is up to half a pixel off y: the stroke's column moves by
            // |dx/dy| = 1/4 in axis units per unit y, well under a pixel here.
            EXPECT_NEAR(centroid / weight, col, 1.0) << "y = " << y << ", x = " << x;
        }
    }
}

// Cell colours: the pixel at a cell centre is ChartColorScale's colour for the cell's analytic
// sigma, with the scale built from the analytic values of the computed cells (not read back
// from the chart). Cells away from the boundary and overlay strokes.
TEST(ChartGeometry, CellColourIsTheColourScaleOfTheAnalyticSigma) {
    const Rendered r;
    const IndependentMapping m(r.chart, r.layout.plot);
    std::vector<double> values;
    for (int iy = 0; iy < r.chart.y.count; ++iy)
        for (int ix = 0; ix < r.chart.x.count; ++ix)
            if (ix < kUncomputedX || iy < kUncomputedY)
                values.push_back(syntheticSigma(r.chart.x.value(ix), r.chart.y.value(iy)));
    const ChartColorScale scale(values);
    EXPECT_DOUBLE_EQ(scale.lowest(), r.layout.colorScale.lowest());
    EXPECT_DOUBLE_EQ(scale.highest(), r.layout.colorScale.highest());
    int checked = 0;
    for (int iy = 0; iy < r.chart.y.count; iy += 3)
        for (int ix = 0; ix < r.chart.x.count; ix += 3) {
            if (ix >= kUncomputedX && iy >= kUncomputedY) continue;
            const double x = r.chart.x.value(ix), y = r.chart.y.value(iy);
            // Skip cells within 3 px of the boundary or the overlay curve (vertical distance).
            const double dB = std::abs(m.row(y) - m.row(syntheticBoundaryY(x)));
            const double dO = std::abs(m.row(y) - m.row((std::abs(x - 3.0) + 0.12) / 4.4));
            const double halfCell =
                0.5 * std::abs(m.row(r.chart.y.value(1)) - m.row(r.chart.y.value(0)));
            if (dB < halfCell + 3 || (x > 1.7 && x < 4.3 && dO < halfCell + 3)) continue;
            const QColor expected = scale.color(syntheticSigma(x, y));
            const QRgb got =
                r.image.pixel(static_cast<int>(m.column(x)), static_cast<int>(m.row(y)));
            EXPECT_EQ(qRed(got), expected.red()) << ix << "," << iy;
            EXPECT_EQ(qGreen(got), expected.green()) << ix << "," << iy;
            EXPECT_EQ(qBlue(got), expected.blue()) << ix << "," << iy;
            ++checked;
        }
    EXPECT_GT(checked, 60);
}

// Ticks: each x and y tick sits on the column / row of its value, is labelled with that value,
// the values step by one 1-2-5 step, and its mark is drawn there (dark pixels just outside the
// plot frame within the tick length).
TEST(ChartGeometry, TicksSitWhereTheAxisSays) {
    const Rendered r;
    const IndependentMapping m(r.chart, r.layout.plot);
    auto labelValue = [](QString s) {
        return s.replace(QChar(0x2212), QLatin1Char('-')).toDouble();
    };
    auto isNiceStep = [](double step) {
        const double p = std::pow(10.0, std::floor(std::log10(step)));
        const double f = step / p;
        return std::abs(f - 1) < 1e-9 || std::abs(f - 2) < 1e-9 || std::abs(f - 5) < 1e-9;
    };
    ASSERT_GE(r.layout.xTicks.size(), 3u);
    ASSERT_GE(r.layout.yTicks.size(), 3u);
    for (const auto* ticks : {&r.layout.xTicks, &r.layout.yTicks}) {
        const bool isX = ticks == &r.layout.xTicks;
        const double step = (*ticks)[1].value - (*ticks)[0].value;
        EXPECT_TRUE(isNiceStep(std::abs(step))) << (isX ? "x" : "y") << " step " << step;
        for (std::size_t k = 0; k < ticks->size(); ++k) {
            const ChartTick& t = (*ticks)[k];
            if (k > 0) {
                EXPECT_NEAR(t.value - (*ticks)[k - 1].value, step, 1e-9 * std::abs(step));
            }
            EXPECT_NEAR(t.position, isX ? m.column(t.value) : m.row(t.value), 1e-9);
            EXPECT_NEAR(labelValue(t.label), t.value, 1e-9 * std::max(1.0, std::abs(t.value)))
                << t.label.toStdString();
            // The mark: darkest pixel just outside the frame, on the tick's column / row +/- 1.
            int darkest = 255;
            for (int d = -1; d <= 1; ++d)
                for (int out = 2; out <= static_cast<int>(r.layout.tickLength); ++out) {
                    const int px = isX ? static_cast<int>(std::floor(t.position)) + d
                                       : static_cast<int>(std::floor(r.layout.plot.left())) - out;
                    const int py = isX ? static_cast<int>(std::floor(r.layout.plot.bottom())) + out
                                       : static_cast<int>(std::floor(t.position)) + d;
                    darkest = std::min(darkest, qGray(r.image.pixel(px, py)));
                }
            EXPECT_LT(darkest, 100) << (isX ? "x" : "y") << " tick " << t.label.toStdString();
            // The label is centred on the tick (x) or level with it (y), unless pushed by an edge.
            if (isX && k > 0 && k + 1 < ticks->size()) {
                EXPECT_NEAR(t.labelRect.center().x(), t.position, 1.0) << t.label.toStdString();
            }
            if (!isX) {
                EXPECT_NEAR(t.labelRect.center().y(), t.position, 1.0) << t.label.toStdString();
            }
        }
    }
}

}  // namespace
}  // namespace strutt::ui::test
