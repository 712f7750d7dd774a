// The result views painted and exported (issue #14): each view's picture at 900 x 600 shows
// its result where the plot's value-to-pixel mapping says (colours of known samples, legends
// over no data), and export writes CSV, PNG and SVG atomically, naming the file on failure.
#include <gtest/gtest.h>


#include <QApplication>
#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QImageReader>
#include <QSignalSpy>
#include <QStringList>
#include <QTemporaryDir>
#include <QComboBox>
#include <QTableWidget>
#include <QTest>
#include <QXmlStreamReader>
#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cmath>
#include <map>
#include <numbers>
#include <string>

#include "strutt/model/model.h"
#include "strutt/stability/perturbation.h"
#include "strutt/scene/scene_io.h"
#include "strutt/model/static_analysis.h"
#include "strutt/ui/plots/exportable_view.h"
#include "strutt/response/response.h"
#include "strutt/ui/views/accuracy_view.h"
#include "strutt/ui/views/mesh_view.h"
#include "strutt/ui/views/modes_view.h"
#include "strutt/ui/views/response_view.h"
#include "strutt/ui/views/sweep_view.h"
#include "strutt/ui/plots/plot_view.h"
#include "plots/plot_chart.h"
#include "plots/plot_data.h"
#include "plots/plot_style.h"
#include "strutt/accuracy/work_precision.h"
#include "view_test_support.h"

namespace strutt::ui::test {
namespace {

// ---------------------------------------------------------------- on screen

/// Colour distance (sum of channel differences).
int colourDistance(const QColor& a, const QColor& b) {
    return std::abs(a.red() - b.red()) + std::abs(a.green() - b.green()) + std::abs(a.blue() - b.blue());
}

/// The widget pixel that contains a data value of one of its plots.
QPoint pixelOf(const QWidget& widget, const PlotView& plot, QPointF value) {
    const QPointF q = plot.positionOf(value);
    return plot.viewport()->mapTo(&widget, QPoint(static_cast<int>(std::floor(q.x())), static_cast<int>(std::floor(q.y()))));
}
QColor pixelAt(const QImage& image, const QWidget& widget, const PlotView& plot, QPointF value) {
    return image.pixelColor(pixelOf(widget, plot, value));
}

TEST(ViewWidgets, PaintTheirResultAt900x600) {
    // The widgets (tool rows + plots) as the main window shows them, grabbed offscreen; what they
    // show is checked through the plots' value <-> pixel mapping.
    const Scene table1 = presetScene("liu-parker-table1");
    const Scene sec5 = presetScene("liu-parker-sec5");
    MeshView mesh;
    mesh.setScene(table1);
    ModesView modes;
    modes.setScene(sec5);
    AccuracyView accuracy;
    accuracy.setOptions(quickOptions());
    FloquetSettings inUse;
    inUse.method = Method::Expm;
    inUse.tol = 1e-10;
    accuracy.setSettingInUse(inUse);
    ResponseView response;
    QSignalSpy accuracyDone(&accuracy, &AccuracyView::finished);
    QSignalSpy responseDone(&response, &ResponseView::finished);
    accuracy.start(sec5, 11.4);
    response.showTransient(sec5, 11.4, 40);
    ASSERT_TRUE(accuracyDone.count() > 0 || accuracyDone.wait(kTimeoutMs));
    ASSERT_TRUE(responseDone.count() > 0 || responseDone.wait(kTimeoutMs));
    const std::pair<QWidget*, const char*> widgets[] = {
        {&mesh, "mesh"}, {&modes, "modes"}, {&accuracy, "accuracy"}, {&response, "response"}};
    std::map<std::string, QImage> images;
    for (const auto& [w, name] : widgets) {
        w->resize(900, 600);
        w->show();
        QApplication::processEvents();
        const QImage image = w->grab().toImage();
        EXPECT_EQ(image.size(), QSize(900, 600) * image.devicePixelRatio());
        EXPECT_TRUE(image.save(outputPath(QStringLiteral("views-widget-%1.png").arg(QLatin1String(name)))));
        images[name] = image;
        if (w != &mesh && w != &modes && w != &accuracy) w->hide();
    }

    // Mesh: k1 at samples in double contact, where it lies apart from k2 and from k_m (in single
    // contact the dashed k_m is drawn over it), is drawn in k1's colour (the line is antialiased:
    // nearer to k1's colour than to white and to k2's), and the legend hides no curve point.
    {
        const PlotView& plot = *mesh.plotView(MeshView::Stiffness);
        const auto& samples = mesh.staticResult()->samples;
        double maxK = 0;
        for (const auto& s : samples) maxK = std::max(maxK, s.k1 + s.k2 + s.k3);
        const double factor = detail::unitScale(maxK).factor;
        int checked = 0;
        for (std::size_t i = 0; i < samples.size(); i += 25) {
            const auto& s = samples[i];
            if (!(s.k1 > 0) || !(s.k2 > 0)) continue;
            const QPoint k1 = pixelOf(mesh, plot, QPointF(s.phase, s.k1 / factor));
            if (std::abs(pixelOf(mesh, plot, QPointF(s.phase, s.k2 / factor)).y() - k1.y()) < 6) continue;
            const QColor c = pixelAt(images["mesh"], mesh, plot, QPointF(s.phase, s.k1 / factor));
            EXPECT_LT(colourDistance(c, detail::seriesColor(0)), colourDistance(c, Qt::white)) << "phase " << s.phase;
            EXPECT_LT(colourDistance(c, detail::seriesColor(0)), colourDistance(c, detail::seriesColor(1))) << s.phase;
            ++checked;
        }
        EXPECT_GE(checked, 3);
        const detail::PlotChart& chart = *plot.plotChart();
        ASSERT_FALSE(chart.legendRect().isEmpty());
        for (const QPointF& p : chart.drawnPixels()) EXPECT_FALSE(chart.legendRect().contains(p));
    }
    // Modes: mode 1's y1 component is negative and drawn red, its u component positive, blue.
    {
        const ModalData& md = *modes.modalData();
        ASSERT_LT(md.shapes(2, 0), 0.0);
        double maxAbs = 0;
        for (int d = 0; d < 5; ++d) maxAbs = std::max(maxAbs, std::abs(md.shapes(d, 0)));
        const PlotView& plot = *modes.plotView(0);
        EXPECT_EQ(pixelAt(images["modes"], modes, plot, QPointF(3.0, md.shapes(2, 0) / maxAbs / 2)), QColor(214, 39, 40));
        EXPECT_EQ(pixelAt(images["modes"], modes, plot, QPointF(1.0, md.shapes(0, 0) / maxAbs / 2)), QColor(31, 119, 180));
    }
    // Accuracy: the requested tol's dashed line is the column at x = tol (grey on about half of
    // the plot's height); the setting in use has its black ring (radius 8 px) about its point.
    {
        const PlotView& plot = *accuracy.plotView();
        const detail::PlotChart& chart = *plot.plotChart();
        const QImage& image = images["accuracy"];
        const QPointF top = chart.toValue(chart.plotArea().topLeft()), bottom = chart.toValue(chart.plotArea().bottomLeft());
        const int x = pixelOf(accuracy, plot, QPointF(1e-10, top.y())).x();
        const int y0 = pixelOf(accuracy, plot, QPointF(1e-10, top.y())).y();
        const int y1 = pixelOf(accuracy, plot, QPointF(1e-10, bottom.y())).y();
        int grey = 0;
        for (int y = y0 + 2; y < y1 - 2; ++y) {
            const QColor c = image.pixelColor(x, y);
            grey += std::abs(c.red() - c.blue()) < 12 && c.red() < 200 ? 1 : 0;
        }
        EXPECT_GT(grey, 0.3 * (y1 - y0)) << "tol line at x = " << x;
        const auto& p = accuracy.result()->points[static_cast<std::size_t>(accuracy.markedPoint())];
        const QPoint ring = pixelOf(accuracy, plot, QPointF(std::max(p.error, 1e-16), p.seconds));
        // 16 directions about the point, dark at radius 7..9 px (the ring's antialiased stroke).
        // The method's own curve runs through the point and covers the ring where it crosses it
        // (twice, up to ~2 directions each, wherever its neighbours' timings put it: probing only
        // the 4 axis directions failed ~1 run in 30 when the curve was nearly horizontal).
        int dark = 0;
        for (int k = 0; k < 16; ++k) {
            const double a = 2.0 * std::numbers::pi * k / 16.0;
            bool hit = false;
            for (double rad : {7.0, 8.0, 9.0}) {
                const QPoint d(static_cast<int>(std::lround(rad * std::cos(a))), static_cast<int>(std::lround(rad * std::sin(a))));
                hit = hit || image.pixelColor(ring + d).lightness() < 90;
            }
            dark += hit ? 1 : 0;
        }
        EXPECT_GE(dark, 12) << "ring about (" << ring.x() << ", " << ring.y() << ")";
    }
    // Response: the transient's largest |u| sample (decimation keeps every column's extremes)
    // and the spectrum's largest bin are drawn in the signal's colour where the mapping says.
    {
        const auto& run = *response.run();
        const auto& samples = run.response.samples;
        ASSERT_FALSE(samples.empty());
        // The largest |u| outside the legend box (which is drawn over the curve).
        const detail::PlotChart& tc = *response.timeView()->plotChart();
        const QRectF legend = tc.legendRect().adjusted(-4, -4, 4, 4);
        std::size_t peak = samples.size();
        for (std::size_t i = 0; i < samples.size(); ++i) {
            if (legend.contains(tc.toPixel(samples[i].t, samples[i].x[0]))) continue;
            if (peak == samples.size() || std::abs(samples[i].x[0]) > std::abs(samples[peak].x[0])) peak = i;
        }
        ASSERT_LT(peak, samples.size());
        // Qt Charts strokes a series segment by segment with flat caps, so the pixel of a sharp
        // extreme's vertex is only partly covered: the curve must reach it within one pixel.
        const QPoint at = pixelOf(response, *response.timeView(), QPointF(samples[peak].t, samples[peak].x[0]));
        int best = 1 << 20;
        QColor c;
        for (int dx = -1; dx <= 1; ++dx)
            for (int dy = -1; dy <= 1; ++dy) {
                const QColor q = images["response"].pixelColor(at + QPoint(dx, dy));
                if (colourDistance(q, detail::seriesColor(0)) < best) best = colourDistance(q, detail::seriesColor(0)), c = q;
            }
        EXPECT_LT(colourDistance(c, detail::seriesColor(0)), colourDistance(c, Qt::white)) << "t " << samples[peak].t;
        const QVector<double>& spectrum = run.spectra[0];
        qsizetype bin = 1;
        for (qsizetype j = 1; j < spectrum.size(); ++j)
            if (spectrum[j] > spectrum[bin]) bin = j;
        const QColor s = pixelAt(images["response"], response, *response.spectrumView(),
                                 QPointF(bin * run.resolution, spectrum[bin]));
        EXPECT_LT(colourDistance(s, detail::seriesColor(0)), colourDistance(s, Qt::white)) << "bin " << bin;
    }
    for (QWidget* w : {static_cast<QWidget*>(&mesh), static_cast<QWidget*>(&modes), static_cast<QWidget*>(&accuracy)})
        w->hide();
}

// ---------------------------------------------------------------- export

TEST(ViewExport, RoundTripCsvPngSvg) {
    MeshView view;
    view.setScene(presetScene("liu-parker-table1"));
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    QString error;
    const QString csv = dir.filePath(QStringLiteral("mesh.csv"));
    ASSERT_TRUE(writeExportCsv(csv, view, &error)) << error.toStdString();
    QFile f(csv);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    EXPECT_EQ(QString::fromUtf8(f.readAll()), view.csvText());

    const QString png = dir.filePath(QStringLiteral("mesh.png"));
    ASSERT_TRUE(writeExportPng(png, view, QSize(1234, 777), 192, &error)) << error.toStdString();
    const QImage image(png);
    ASSERT_FALSE(image.isNull());
    EXPECT_EQ(image.size(), QSize(1234, 777));
    EXPECT_NEAR(image.dotsPerMeterX() * 0.0254, 192, 0.5);
    EXPECT_NEAR(image.dotsPerMeterY() * 0.0254, 192, 0.5);
    savePicture(view, QStringLiteral("views-mesh-900.png"));
    EXPECT_TRUE(writeExportPng(outputPath(QStringLiteral("views-mesh-1800x1200-192dpi.png")), view, QSize(1800, 1200), 192));
    EXPECT_TRUE(writeExportPng(outputPath(QStringLiteral("views-mesh-600x400.png")), view, QSize(600, 400), 96));

    const QString svg = dir.filePath(QStringLiteral("mesh.svg"));
    ASSERT_TRUE(writeExportSvg(svg, view, QSize(900, 600), &error)) << error.toStdString();
    QFile s(svg);
    ASSERT_TRUE(s.open(QIODevice::ReadOnly));
    QXmlStreamReader xml(&s);
    int elements = 0;
    bool sawSvg = false;
    while (!xml.atEnd()) {
        if (xml.readNext() == QXmlStreamReader::StartElement) {
            ++elements;
            if (xml.name() == QLatin1String("svg")) sawSvg = true;
        }
    }
    EXPECT_FALSE(xml.hasError()) << xml.errorString().toStdString();
    EXPECT_TRUE(sawSvg);
    EXPECT_GT(elements, 20);
}

TEST(ViewExport, FailedWritesNameTheFileAndKeepTheOldOne) {
    MeshView view;
    view.setScene(presetScene("liu-parker-table1"));
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString missing = dir.filePath(QStringLiteral("no-such-dir/out.csv"));
    QString error;
    EXPECT_FALSE(writeExportCsv(missing, view, &error));
    EXPECT_TRUE(error.contains(missing)) << error.toStdString();
    error.clear();
    EXPECT_FALSE(writeExportPng(dir.filePath(QStringLiteral("no-such-dir/out.png")), view, QSize(200, 100), 96, &error));
    EXPECT_TRUE(error.contains(QStringLiteral("out.png"))) << error.toStdString();
    error.clear();
    EXPECT_FALSE(writeExportSvg(dir.filePath(QStringLiteral("no-such-dir/out.svg")), view, QSize(200, 100), &error));
    EXPECT_TRUE(error.contains(QStringLiteral("out.svg"))) << error.toStdString();

    // An existing file in a read-only directory stays byte-identical.
    const QString sub = dir.filePath(QStringLiteral("ro"));
    ASSERT_TRUE(QDir().mkpath(sub));
    const QString existing = QDir(sub).filePath(QStringLiteral("mesh.csv"));
    {
        QFile f(existing);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write("old contents\n");
    }
    QFile::setPermissions(sub, QFileDevice::ReadOwner | QFileDevice::ExeOwner);
    QFile::setPermissions(existing, QFileDevice::ReadOwner);
    const bool writable = QFileInfo(sub).isWritable();  // root ignores the permissions
    if (!writable) {
        error.clear();
        EXPECT_FALSE(writeExportCsv(existing, view, &error));
        EXPECT_TRUE(error.contains(existing)) << error.toStdString();
        error.clear();
        EXPECT_FALSE(writeExportPng(existing, view, QSize(200, 100), 96, &error));
        EXPECT_TRUE(error.contains(existing)) << error.toStdString();
        EXPECT_FALSE(writeExportSvg(existing, view, QSize(200, 100), &error));
    }
    QFile f(existing);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    EXPECT_EQ(f.readAll(), QByteArray("old contents\n"));
    QFile::setPermissions(existing, QFileDevice::ReadOwner | QFileDevice::WriteOwner);
    QFile::setPermissions(sub, QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner);
    if (writable) {
        // Root ignores permissions: /proc refuses the temporary file even for root, and its
        // existing entry must stay as it was.
        const QString proc = QStringLiteral("/proc/version");
        QFile before(proc);
        ASSERT_TRUE(before.open(QIODevice::ReadOnly));
        const QByteArray old = before.readAll();
        error.clear();
        EXPECT_FALSE(writeExportCsv(proc, view, &error));
        EXPECT_TRUE(error.contains(proc)) << error.toStdString();
        error.clear();
        EXPECT_FALSE(writeExportPng(proc, view, QSize(200, 100), 96, &error));
        EXPECT_TRUE(error.contains(proc)) << error.toStdString();
        EXPECT_FALSE(writeExportSvg(proc, view, QSize(200, 100), &error));
        QFile after(proc);
        ASSERT_TRUE(after.open(QIODevice::ReadOnly));
        EXPECT_EQ(after.readAll(), old);
    }
}

TEST(ViewExport, EmptySizeIsRefused) {
    MeshView view;
    view.setScene(presetScene("liu-parker-table1"));
    EXPECT_TRUE(renderExportImage(view, QSize(0, 10)).isNull());
    QTemporaryDir dir;
    QString error;
    EXPECT_FALSE(writeExportPng(dir.filePath(QStringLiteral("e.png")), view, QSize(0, 10), 96, &error));
    EXPECT_TRUE(error.contains(QStringLiteral("e.png")));
    EXPECT_FALSE(QFileInfo::exists(dir.filePath(QStringLiteral("e.png"))));
}

}  // namespace
}  // namespace strutt::ui::test
