// Stability chart rendering: colours, boundaries, colour bar, text layout, PNG/SVG export and
// a control image with a pixel tolerance.
#include <gtest/gtest.h>

#include <QByteArray>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QPainter>
#include <QSvgRenderer>
#include <QTemporaryDir>
#include <QXmlStreamReader>
#include <algorithm>
#include <iostream>
#include <memory>

#include "strutt/ui/stability/chart_export.h"
#include "strutt/ui/stability/stability_chart_renderer.h"
#include "synthetic_chart.h"

namespace strutt::ui::test {
namespace {

/// Control-image comparison: a pixel matches when no channel differs by more than this...
constexpr int kPixelTolerance = 16;
/// ...and at least this fraction of the compared pixels must match.
constexpr double kMatchingFraction = 0.995;

QRgb pixelAt(const QImage& image, const QPointF& p) {
    return image.pixel(static_cast<int>(std::floor(p.x())), static_cast<int>(std::floor(p.y())));
}

QPointF cellCentre(const ChartLayout& layout, const StabilityChart& chart, int ix, int iy) {
    return layout.toPixel(chart.x.value(ix), chart.y.value(iy));
}

ChartLayout layoutFor(const StabilityChart& chart, const ChartRenderOptions& options, const QImage& image) {
    return StabilityChartRenderer().layout(QRectF(QPointF(0, 0), QSizeF(options.size)), chart, options, &image);
}

TEST(ChartRender, ImageHasRequestedSizeAndResolution) {
    ChartRenderOptions o = syntheticOptions();
    o.size = QSize(640, 420);
    o.dpi = 120;
    const QImage image = renderChartImage(syntheticChart(), o);
    ASSERT_FALSE(image.isNull());
    EXPECT_EQ(image.size(), QSize(640, 420));
    EXPECT_NEAR(image.dotsPerMeterX() * 0.0254, 120.0, 0.1);
}

TEST(ChartRender, UnstableCellsRedStableBlueUncomputedGrey) {
    const StabilityChart chart = syntheticChart();
    const ChartRenderOptions o = syntheticOptions();
    const QImage image = renderChartImage(chart, o);
    const ChartLayout layout = layoutFor(chart, o, image);
    int unstable = 0, stable = 0, grey = 0;
    for (int iy = 0; iy < chart.y.count; ++iy)
        for (int ix = 0; ix < chart.x.count; ++ix) {
            const QPointF c = cellCentre(layout, chart, ix, iy);
            const QRgb p = pixelAt(image, c);
            const double s = syntheticSigma(chart.x.value(ix), chart.y.value(iy));
            // Away from the boundary and the overlay curve, which are drawn over the cells.
            if (std::abs(chart.y.value(iy) - syntheticBoundaryY(chart.x.value(ix))) < 0.04) continue;
            if (chart.y.value(iy) < 0.1 && std::abs(chart.x.value(ix) - 3) < 1.3) continue;
            if (std::any_of(layout.overlayLabels.begin(), layout.overlayLabels.end(),
                            [&c](const ChartTextBox& b) { return b.rect.adjusted(-2, -2, 2, 2).contains(c); }))
                continue;
            if (!chart.at(ix, iy).computed) {
                EXPECT_LE(std::abs(qRed(p) - qBlue(p)), 4) << ix << "," << iy;
                EXPECT_GT(qGray(p), 150) << ix << "," << iy;
                ++grey;
            } else if (s > 0.02) {
                EXPECT_GT(qRed(p), qBlue(p) + 40) << ix << "," << iy << " sigma " << s;
                ++unstable;
            } else if (s < -0.02) {
                EXPECT_GT(qBlue(p), qRed(p) + 40) << ix << "," << iy << " sigma " << s;
                ++stable;
            }
        }
    EXPECT_GT(unstable, 20);
    EXPECT_GT(stable, 500);
    EXPECT_EQ(grey, (40 - kUncomputedX) * (30 - kUncomputedY));
}

TEST(ChartRender, PreviewFillBorrowsTheNearestComputedColour) {
    const StabilityChart chart = syntheticChart();
    ChartRenderOptions o = syntheticOptions();
    o.overlays.clear();
    o.previewFill = true;
    const QImage image = renderChartImage(chart, o);
    const ChartLayout layout = layoutFor(chart, o, image);
    for (int iy = kUncomputedY; iy < chart.y.count; ++iy)
        for (int ix = kUncomputedX; ix < chart.x.count; ++ix) {
            // Sample a pixel between the hatch lines: the brightest of a small neighbourhood is
            // still blue (the neighbouring computed cells are stable).
            const QRgb p = pixelAt(image, cellCentre(layout, chart, ix, iy));
            EXPECT_GT(qBlue(p), qRed(p) + 40) << ix << "," << iy;
        }
}

TEST(ChartRender, BoundaryPixelsAreDark) {
    const StabilityChart chart = syntheticChart();
    const ChartRenderOptions o = syntheticOptions();
    const QImage image = renderChartImage(chart, o);
    const ChartLayout layout = layoutFor(chart, o, image);
    for (double x : {2.2, 2.5, 2.8, 3.3, 3.6, 3.9}) {
        const QPointF p = layout.toPixel(x, syntheticBoundaryY(x));
        int darkest = 255;
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) darkest = std::min(darkest, qGray(pixelAt(image, p + QPointF(dx, dy))));
        EXPECT_LT(darkest, 60) << "boundary at x = " << x;
    }
}

TEST(ChartRender, ColourBarOnTheRightFromBlueToRed) {
    const StabilityChart chart = syntheticChart();
    const ChartRenderOptions o = syntheticOptions();
    const QImage image = renderChartImage(chart, o);
    const ChartLayout layout = layoutFor(chart, o, image);
    ASSERT_GT(layout.colorBar.width(), 8);
    EXPECT_GT(layout.colorBar.left(), 0.8 * image.width());
    EXPECT_GT(layout.colorBar.left(), layout.plot.right());
    EXPECT_LT(layout.colorBar.right(), image.width());
    const double x = layout.colorBar.center().x();
    const QRgb top = pixelAt(image, {x, layout.colorBar.top() + 2});
    const QRgb bottom = pixelAt(image, {x, layout.colorBar.bottom() - 2});
    const QRgb zero = pixelAt(image, {x, layout.barPosition(0.0)});
    EXPECT_GT(qRed(top), qBlue(top) + 40);
    EXPECT_GT(qBlue(bottom), qRed(bottom) + 40);
    EXPECT_GT(std::min({qRed(zero), qGreen(zero), qBlue(zero)}), 235);
    // Ticks in real units, including 0 and both signs, top to bottom decreasing.
    ASSERT_GE(layout.barTicks.size(), 3u);
    bool hasZero = false, hasNegative = false, hasPositive = false;
    for (const ChartTick& t : layout.barTicks) {
        hasZero |= t.value == 0.0 && t.label == QLatin1String("0");
        hasNegative |= t.value < 0 && t.label.startsWith(QChar(0x2212));
        hasPositive |= t.value > 0;
    }
    EXPECT_TRUE(hasZero && hasNegative && hasPositive);
}

TEST(ChartRender, TextBoxesDoNotOverlapAndStayInside) {
    const StabilityChart chart = syntheticChart();
    for (const QSize size : {QSize(900, 600), QSize(480, 320), QSize(1600, 500)}) {
        ChartRenderOptions o = syntheticOptions();
        o.size = size;
        const QImage image = renderChartImage(chart, o);
        const ChartLayout layout = layoutFor(chart, o, image);
        const std::vector<QRectF> boxes = layout.textRects();
        EXPECT_GE(boxes.size(), 10u);
        const QRectF frame(QPointF(0, 0), QSizeF(size));
        for (std::size_t i = 0; i < boxes.size(); ++i) {
            EXPECT_TRUE(frame.contains(boxes[i])) << i;
            for (std::size_t j = i + 1; j < boxes.size(); ++j)
                EXPECT_FALSE(boxes[i].intersects(boxes[j])) << size.width() << ": " << i << " vs " << j;
        }
        ASSERT_GE(layout.xTicks.size(), 3u);
        ASSERT_GE(layout.yTicks.size(), 3u);
    }
}

TEST(ChartRender, DegenerateChartsAndSizesRender) {
    StabilityChart failed = syntheticChart();
    for (ChartCell& c : failed.cells) c.floquetExponent = c.logSpectralRadius = std::nan("");
    StabilityChart neutral = syntheticChart();
    for (ChartCell& c : neutral.cells) c.verdict = Verdict::Marginal;
    StabilityChart huge = syntheticChart();
    for (ChartCell& c : huge.cells) c.floquetExponent *= 1e300;
    StabilityChart descending = syntheticChart();
    std::swap(descending.x.min, descending.x.max);
    StabilityChart single = syntheticChart();
    single.x.count = single.y.count = 1;
    for (const StabilityChart& chart : {StabilityChart{}, failed, neutral, huge, descending, single})
        for (const QSize size : {QSize(900, 600), QSize(120, 80), QSize(1, 1)}) {
            ChartRenderOptions o = syntheticOptions();
            o.size = size;
            const QImage image = renderChartImage(chart, o);
            EXPECT_EQ(image.size(), size);
        }
    // All cells failed: grey, cross-hatched (no colour).
    const ChartRenderOptions o = syntheticOptions();
    const QImage image = renderChartImage(failed, o);
    const QRgb p = pixelAt(image, cellCentre(layoutFor(failed, o, image), failed, 5, 20));
    EXPECT_LE(std::abs(qRed(p) - qBlue(p)), 4);
}

TEST(ChartRender, PngRoundTripIsExact) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const StabilityChart chart = syntheticChart();
    const ChartRenderOptions o = syntheticOptions();
    const QString file = dir.filePath(QStringLiteral("chart.png"));
    QString error;
    ASSERT_TRUE(writeChartPng(file, chart, o, &error)) << error.toStdString();
    const QImage expected = renderChartImage(chart, o).convertToFormat(QImage::Format_RGB32);
    const QImage read = QImage(file).convertToFormat(QImage::Format_RGB32);
    ASSERT_EQ(read.size(), expected.size());
    EXPECT_TRUE(read == expected);
}

TEST(ChartRender, WriteFailuresReportTheFile) {
    const QString file = QStringLiteral("/nonexistent-dir-for-strutt/chart.png");
    QString error;
    EXPECT_FALSE(writeChartPng(file, syntheticChart(), syntheticOptions(), &error));
    EXPECT_TRUE(error.contains(file)) << error.toStdString();
    error.clear();
    EXPECT_FALSE(writeChartSvg(QStringLiteral("/nonexistent-dir-for-strutt/chart.svg"), syntheticChart(),
                               syntheticOptions(), &error));
    EXPECT_FALSE(error.isEmpty());
    ChartRenderOptions empty = syntheticOptions();
    empty.size = QSize(0, 10);
    EXPECT_FALSE(writeChartPng(QDir::temp().filePath(QStringLiteral("strutt-empty.png")), syntheticChart(), empty, &error));
    EXPECT_TRUE(error.contains(QLatin1String("empty"))) << error.toStdString();
}

TEST(ChartRender, SvgIsValidXmlWithOneShapePerCell) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const StabilityChart chart = syntheticChart();
    const ChartRenderOptions o = syntheticOptions();
    const QString file = dir.filePath(QStringLiteral("chart.svg"));
    ChartRenderOptions escaped = o;  // markup characters in title and labels stay valid XML
    escaped.title = QStringLiteral("Tongue <2f> & \"friends\"");
    escaped.xLabel = QStringLiteral("f < g & h");
    QString error;
    ASSERT_TRUE(writeChartSvg(file, chart, escaped, &error)) << error.toStdString();
    {
        QFile f(file);
        ASSERT_TRUE(f.open(QIODevice::ReadOnly));
        QXmlStreamReader xml(f.readAll());
        while (!xml.atEnd()) xml.readNext();
        EXPECT_FALSE(xml.hasError()) << xml.errorString().toStdString();
    }
    ASSERT_TRUE(writeChartSvg(file, chart, o, &error)) << error.toStdString();
    QFile f(file);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QByteArray svg = f.readAll();
    EXPECT_TRUE(svg.contains("<svg"));
    QXmlStreamReader xml(svg);
    int shapes = 0, elements = 0;
    QString root;
    while (!xml.atEnd()) {
        if (xml.readNext() != QXmlStreamReader::StartElement) continue;
        if (elements++ == 0) root = xml.name().toString();
        if (xml.name() == QLatin1String("path") || xml.name() == QLatin1String("rect")) ++shapes;
    }
    EXPECT_FALSE(xml.hasError()) << xml.errorString().toStdString();
    EXPECT_EQ(root, QStringLiteral("svg"));
    EXPECT_GT(shapes, static_cast<int>(chart.cells.size()) / 2);

    // The SVG shows the same picture: rendered back, cell centres match the PNG.
    QSvgRenderer renderer(svg);
    ASSERT_TRUE(renderer.isValid());
    QImage back(o.size, QImage::Format_RGB32);
    back.fill(Qt::white);
    {
        QPainter p(&back);
        renderer.render(&p, QRectF(QPointF(0, 0), QSizeF(o.size)));
    }
    const QImage png = renderChartImage(chart, o);
    const ChartLayout layout = layoutFor(chart, o, png);
    int mismatches = 0;
    for (int iy = 0; iy < chart.y.count; ++iy)
        for (int ix = 0; ix < chart.x.count; ++ix) {
            const QPointF c = cellCentre(layout, chart, ix, iy);
            if (maxChannelDifference(pixelAt(png, c), pixelAt(back, c)) > kPixelTolerance) ++mismatches;
        }
    // A few centres lie under boundary or overlay lines, which anti-alias differently.
    EXPECT_LT(mismatches, 25);
}

QImage paintWith(const StabilityChartRenderer& renderer, const StabilityChart& chart,
                 const ChartRenderOptions& o) {
    QImage image(o.size, QImage::Format_RGB32);
    image.fill(Qt::white);
    QPainter p(&image);
    renderer.paint(p, QRectF(QPointF(0, 0), QSizeF(o.size)), chart, o);
    return image;
}

// The heat map is an image of one pixel per cell, built once and re-blitted: repeated paints of
// the same chart (also zoomed) reuse it, a different chart or colouring rebuilds it.
TEST(ChartRender, CellImageIsCachedUntilTheChartChanges) {
    const StabilityChart chart = syntheticChart();
    ChartRenderOptions o = syntheticOptions();
    const StabilityChartRenderer renderer;
    EXPECT_EQ(renderer.cellImageBuilds(), 0);
    const QImage first = paintWith(renderer, chart, o);
    EXPECT_EQ(renderer.cellImageBuilds(), 1);
    const QImage second = paintWith(renderer, chart, o);
    EXPECT_EQ(renderer.cellImageBuilds(), 1);  // nothing changed: no re-render
    EXPECT_TRUE(first == second);
    EXPECT_TRUE(first == renderChartImage(chart, o).convertToFormat(QImage::Format_RGB32));

    ChartRenderOptions zoomed = o;  // a zoom or a different size only re-blits
    zoomed.viewRange = {2.0, 4.0, 0.05, 0.2};
    zoomed.size = QSize(700, 500);
    EXPECT_TRUE(paintWith(renderer, chart, zoomed) == renderChartImage(chart, zoomed).convertToFormat(QImage::Format_RGB32));
    EXPECT_EQ(renderer.cellImageBuilds(), 1);

    StabilityChart changed = chart;  // other cell storage: rebuilt
    for (ChartCell& c : changed.cells) c.floquetExponent = -std::abs(c.floquetExponent) - 0.01;
    const QImage third = paintWith(renderer, changed, o);
    EXPECT_EQ(renderer.cellImageBuilds(), 2);
    EXPECT_FALSE(third == first);
    EXPECT_TRUE(third == renderChartImage(changed, o).convertToFormat(QImage::Format_RGB32));

    o.quantity = ChartRenderOptions::Quantity::SpectralRadius;  // other colouring: rebuilt
    paintWith(renderer, changed, o);
    EXPECT_EQ(renderer.cellImageBuilds(), 3);
    paintWith(renderer, changed, o);
    EXPECT_EQ(renderer.cellImageBuilds(), 3);
    renderer.invalidateCache();  // cells changed in place
    paintWith(renderer, changed, o);
    EXPECT_EQ(renderer.cellImageBuilds(), 4);
}

// A cell image built elsewhere (the chart job's worker) is used as it is: the picture equals the
// renderer's own, and the renderer builds nothing. Counts that do not fit are refused.
TEST(ChartRender, AdoptedCellImageIsUsedWithoutABuild) {
    const StabilityChart chart = syntheticChart();
    const ChartRenderOptions o = syntheticOptions();
    const StabilityChartRenderer own;
    const QImage expected = paintWith(own, chart, o);
    ASSERT_TRUE(own.cellImage());
    auto built = std::make_shared<const ChartCellImage>(
        StabilityChartRenderer::buildCellImage(chart, o.quantity, o.previewFill));
    EXPECT_TRUE(built->image == own.cellImage()->image);
    EXPECT_TRUE(built->grey == own.cellImage()->grey);

    const StabilityChartRenderer renderer;
    renderer.adoptCellImage(chart, built);
    EXPECT_TRUE(paintWith(renderer, chart, o) == expected);
    EXPECT_EQ(renderer.cellImageBuilds(), 0);
    EXPECT_EQ(renderer.cellImage(), built);

    StabilityChart other = syntheticChart();
    other.x.count = 20;
    other.cells.resize(20 * 30);
    const StabilityChartRenderer refusing;
    refusing.adoptCellImage(other, built);
    EXPECT_FALSE(refusing.cellImage());
}

// The line layer (boundaries and overlays stroked into a transparent image off the GUI thread)
// blits to the picture the direct strokes give, within 2 of 255 per channel (premultiplied
// rounding), and is used only for the layout it was made for.
TEST(ChartRender, LineLayerBlitsTheDirectlyStrokedLines) {
    const StabilityChart chart = syntheticChart();
    ChartRenderOptions o = syntheticOptions();
    const QImage direct = paintWith(StabilityChartRenderer(), chart, o);
    QImage device(o.size, QImage::Format_RGB32);
    const ChartLayout layout = layoutFor(chart, o, device);
    auto layer = std::make_shared<const ChartLineLayer>(StabilityChartRenderer::buildLineLayer(layout, chart, o));
    ASSERT_FALSE(layer->image.isNull());
    // From the whole pixel at or before the plot's corner (Qt Charts' plot area is fractional).
    EXPECT_EQ(layer->image.size(), QSize(static_cast<int>(std::ceil(layout.plot.right() - std::floor(layout.plot.left()))),
                                         static_cast<int>(std::ceil(layout.plot.bottom() - std::floor(layout.plot.top())))));
    EXPECT_TRUE(StabilityChartRenderer::lineLayerFits(*layer, layout, chart, o, 1.0));

    const StabilityChartRenderer renderer;
    renderer.adoptLineLayer(layer);
    const QImage blitted = paintWith(renderer, chart, o);
    EXPECT_EQ(renderer.lineLayerBlits(), 1);
    EXPECT_EQ(renderer.directLinePaints(), 0);
    int worst = 0;
    long long dark = 0;
    for (int y = 0; y < direct.height(); ++y)
        for (int x = 0; x < direct.width(); ++x) {
            worst = std::max(worst, maxChannelDifference(direct.pixel(x, y), blitted.pixel(x, y)));
            dark += qGray(blitted.pixel(x, y)) < 60 ? 1 : 0;
        }
    EXPECT_LE(worst, 2);
    EXPECT_GT(dark, 200);  // the lines are there

    ChartRenderOptions zoomed = o;  // another range, overlays or chart: stroked directly
    zoomed.viewRange = {2.0, 4.0, 0.05, 0.2};
    EXPECT_TRUE(paintWith(renderer, chart, zoomed) == renderChartImage(chart, zoomed).convertToFormat(QImage::Format_RGB32));
    ChartRenderOptions noOverlays = o;
    noOverlays.overlays.clear();
    EXPECT_FALSE(StabilityChartRenderer::lineLayerFits(*layer, layout, chart, noOverlays, 1.0));
    const StabilityChart copy = chart;
    EXPECT_FALSE(StabilityChartRenderer::lineLayerFits(*layer, layout, copy, o, 1.0));
    EXPECT_EQ(renderer.lineLayerBlits(), 1);
    EXPECT_EQ(renderer.directLinePaints(), 1);

    ChartRenderOptions step = o;  // a zoom step (factor 1 / 0.85): the layer scaled, no strokes
    const ChartViewRange e = layout.extent;
    const double cx = 0.5 * (e.xMin + e.xMax), cy = 0.5 * (e.yMin + e.yMax);
    step.viewRange = {cx - 0.425 * e.width(), cx + 0.425 * e.width(), cy - 0.425 * e.height(), cy + 0.425 * e.height()};
    const QImage scaled = paintWith(renderer, chart, step);
    EXPECT_EQ(renderer.approximateLinePaints(), 1);
    EXPECT_EQ(renderer.directLinePaints(), 1);
    long long scaledDark = 0;
    const QImage steppedDirect = renderChartImage(chart, step).convertToFormat(QImage::Format_RGB32);
    long long directDark = 0;
    for (int y = 0; y < scaled.height(); ++y)
        for (int x = 0; x < scaled.width(); ++x) {
            scaledDark += qGray(scaled.pixel(x, y)) < 60 ? 1 : 0;
            directDark += qGray(steppedDirect.pixel(x, y)) < 60 ? 1 : 0;
        }
    EXPECT_GT(scaledDark, directDark / 2);  // the lines are there, about as many
}

// Every cell is one crisp block: at a deep zoom each visible cell is a single colour up to its
// edges (nearest-neighbour scaling, no smoothing between cells).
TEST(ChartRender, ZoomedCellsStayCrisp) {
    const StabilityChart chart = syntheticChart();
    ChartRenderOptions o = syntheticOptions();
    o.overlays.clear();
    o.drawBoundaries = false;
    o.viewRange = {chart.x.value(9), chart.x.value(13), chart.y.value(4), chart.y.value(8)};
    const QImage image = renderChartImage(chart, o);
    const ChartLayout layout = layoutFor(chart, o, image);
    const double halfW = 0.5 * std::abs(layout.toPixelX(chart.x.value(1)) - layout.toPixelX(chart.x.value(0)));
    const double halfH = 0.5 * std::abs(layout.toPixelY(chart.y.value(1)) - layout.toPixelY(chart.y.value(0)));
    ASSERT_GT(halfW, 20);
    ASSERT_GT(halfH, 20);
    const QPointF c = cellCentre(layout, chart, 11, 6);
    const QRgb centre = pixelAt(image, c);
    for (const QPointF d : {QPointF(halfW - 1.5, 0), QPointF(-halfW + 1.5, 0), QPointF(0, halfH - 1.5),
                            QPointF(0, -halfH + 1.5), QPointF(halfW - 1.5, halfH - 1.5)})
        EXPECT_EQ(pixelAt(image, c + d), centre) << d.x() << "," << d.y();
    // Just across the edge: the neighbour's own colour, not a blend.
    EXPECT_EQ(pixelAt(image, c + QPointF(halfW + 1.5, 0)), pixelAt(image, cellCentre(layout, chart, 12, 6)));
    EXPECT_EQ(pixelAt(image, c - QPointF(0, halfH + 1.5)), pixelAt(image, cellCentre(layout, chart, 11, 7)));
}

// Control image. The comparison covers the heat map (with its frame) and the colour bar only:
// every text box (title, axis labels, tick labels, colour-bar labels) lies outside those and the
// overlay labels inside the plot are masked out, because glyph rasterisation differs between
// FreeType versions and font configurations. The geometry still depends on font *metrics*
// (margins are computed from them): if the fonts on a machine differ in metrics, this test fails
// loudly with the fraction and a diff image; regenerate with STRUTT_UPDATE_CONTROL_IMAGES=1 and
// look at the new image before committing it.
TEST(ChartRender, MatchesControlImage) {
    const StabilityChart chart = syntheticChart();
    const ChartRenderOptions o = syntheticOptions();
    const QImage image = renderChartImage(chart, o);
    const QString control = QStringLiteral(STRUTT_TEST_DATA_DIR "/chart_control.png");
    if (qEnvironmentVariable("STRUTT_UPDATE_CONTROL_IMAGES") == QLatin1String("1")) {
        QString error;
        ASSERT_TRUE(writeChartPng(control, chart, o, &error)) << error.toStdString();
        std::cout << "[ control  ] wrote " << control.toStdString() << '\n';
    }
    ASSERT_TRUE(QFileInfo::exists(control))
        << control.toStdString() << " is missing; create it with STRUTT_UPDATE_CONTROL_IMAGES=1";
    const QImage expected = QImage(control).convertToFormat(QImage::Format_RGB32);
    ASSERT_EQ(expected.size(), image.size());

    const ChartLayout layout = layoutFor(chart, o, image);
    const QRectF plot = layout.plot.adjusted(-1, -1, 1, 1), bar = layout.colorBar.adjusted(-1, -1, 1, 1);
    std::vector<QRectF> masked;
    for (const ChartTextBox& b : layout.overlayLabels) masked.push_back(b.rect.adjusted(-2, -2, 2, 2));
    QImage diff(image.size(), QImage::Format_RGB32);
    diff.fill(Qt::white);
    long long compared = 0, matching = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            const QPointF c(x + 0.5, y + 0.5);
            if (!plot.contains(c) && !bar.contains(c)) continue;
            if (std::any_of(masked.begin(), masked.end(), [&c](const QRectF& r) { return r.contains(c); })) continue;
            ++compared;
            const int d = maxChannelDifference(image.pixel(x, y), expected.pixel(x, y));
            if (d <= kPixelTolerance) ++matching;
            else diff.setPixel(x, y, qRgb(255, 0, 0));
        }
    ASSERT_GT(compared, image.width() * image.height() / 2);
    const double fraction = static_cast<double>(matching) / static_cast<double>(compared);
    if (fraction < kMatchingFraction) {
        const QString out = QStringLiteral(STRUTT_TEST_OUTPUT_DIR "/chart_control_diff.png");
        diff.save(out);
        image.save(QStringLiteral(STRUTT_TEST_OUTPUT_DIR "/chart_control_actual.png"));
        ADD_FAILURE() << "only " << 100 * fraction << " % of " << compared
                      << " pixels match the control image; differences in " << out.toStdString();
    }
}

}  // namespace
}  // namespace strutt::ui::test
