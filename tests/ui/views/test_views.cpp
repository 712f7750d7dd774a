// Result views of issue #5 (mesh, modes, accuracy, response): their CSV holds exactly the core
// results, background runs finish (QSignalSpy / QTRY_*, never sleep), cancel and the stale-result
// guard hold, and export writes what was asked for, atomically. Each view is also rendered to
// PNG at 900 x 600 into the test output dir (views-*.png) for a look.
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

namespace strutt::ui::test {
namespace {

constexpr int kTimeoutMs = 60000;

QString outputPath(const QString& name) { return QDir(QStringLiteral(STRUTT_TEST_OUTPUT_DIR)).filePath(name); }

/// Rows of one CSV block (up to the first blank line), split at commas.
QVector<QStringList> csvRows(const QString& text, int block = 0) {
    const QStringList blocks = text.split(QStringLiteral("\n\n"));
    QVector<QStringList> rows;
    if (block >= blocks.size()) return rows;
    for (const QString& line : blocks[block].split('\n', Qt::SkipEmptyParts)) rows.push_back(line.split(','));
    return rows;
}

double number(const QString& s) {
    const std::string t = s.toStdString();
    double v = 0;
    const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
    EXPECT_EQ(r.ec, std::errc()) << t;
    return v;
}

void savePicture(const ExportableView& view, const QString& name) {
    QString error;
    EXPECT_TRUE(writeExportPng(outputPath(name), view, QSize(900, 600), 96, &error)) << error.toStdString();
}

// ---------------------------------------------------------------- mesh

TEST(MeshView, CsvEqualsCoreStaticAnalysisForTable1) {
    const Scene scene = presetScene("liu-parker-table1");
    MeshView view;
    EXPECT_FALSE(view.hasExportableResult());
    QSignalSpy changed(&view, &MeshView::resultChanged);
    view.setScene(scene);
    EXPECT_EQ(changed.count(), 1);
    ASSERT_TRUE(view.hasExportableResult()) << view.message().toStdString();
    const StaticResult direct = staticAnalysis(scene, MeshView::kDefaultSamples);
    const auto rows = csvRows(view.csvText(), 0);
    ASSERT_EQ(rows.size(), static_cast<int>(direct.samples.size()) + 1);
    EXPECT_EQ(rows[0].join(','), QStringLiteral("phase,k1,k2,l1,l2,dW_friction,dW_no_bending"));
    for (std::size_t i = 0; i < direct.samples.size(); ++i) {
        const auto& row = rows[static_cast<int>(i) + 1];
        const auto& s = direct.samples[i];
        ASSERT_EQ(row.size(), 7);
        EXPECT_EQ(number(row[0]), s.phase);
        EXPECT_EQ(number(row[1]), s.k1);
        EXPECT_EQ(number(row[2]), s.k2);
        EXPECT_EQ(number(row[3]), s.l1);
        EXPECT_EQ(number(row[4]), s.l2);
        EXPECT_EQ(number(row[5]), s.dWFriction);
        EXPECT_EQ(number(row[6]), s.dWNoBending);
    }
    // Harmonics block: s = 0..count, km equals the core's.
    const MeshHarmonics h = meshHarmonics(GearPairModel(scene), MeshView::kDefaultHarmonics);
    const auto hrows = csvRows(view.csvText(), 1);
    ASSERT_EQ(hrows.size(), h.count() + 2);
    EXPECT_EQ(hrows[0][0], QStringLiteral("s"));
    for (int s = 0; s <= h.count(); ++s) {
        EXPECT_EQ(number(hrows[s + 1][1]), h.km[static_cast<std::size_t>(s)].real());
        EXPECT_EQ(number(hrows[s + 1][2]), h.km[static_cast<std::size_t>(s)].imag());
        EXPECT_EQ(number(hrows[s + 1][7]), std::abs(h.theta[static_cast<std::size_t>(s)]));
    }
    savePicture(view, QStringLiteral("views-mesh-table1.png"));
    view.setScene(presetScene("liu-parker-sec5"));
    savePicture(view, QStringLiteral("views-mesh-sec5.png"));
}

TEST(MeshView, HillSceneHasNoResult) {
    MeshView view;
    view.setScene(presetScene("mathieu"));
    EXPECT_FALSE(view.hasExportableResult());
    EXPECT_FALSE(view.message().isEmpty());
    EXPECT_TRUE(view.csvText().isEmpty());
    EXPECT_FALSE(renderExportImage(view, QSize(300, 200)).isNull());  // the message paints
}

TEST(MeshView, ThreePairsAddK3AndL3Columns) {
    Scene scene = presetScene("liu-parker-table1");
    scene.mesh.contactRatio = 2.4;
    MeshView view;
    view.setScene(scene);
    ASSERT_TRUE(view.hasExportableResult()) << view.message().toStdString();
    ASSERT_EQ(view.staticResult()->pairCount, 3);
    const auto rows = csvRows(view.csvText());
    EXPECT_EQ(rows[0].join(','), QStringLiteral("phase,k1,k2,k3,l1,l2,l3,dW_friction,dW_no_bending"));
    const StaticResult direct = staticAnalysis(scene, MeshView::kDefaultSamples);
    EXPECT_EQ(number(rows[1][3]), direct.samples[0].k3);
    savePicture(view, QStringLiteral("views-mesh-c2.4.png"));
}

// ---------------------------------------------------------------- modes

TEST(ModesView, FrequenciesEqualCoreModalAnalysisForSec5) {
    const Scene scene = presetScene("liu-parker-sec5");
    ModesView view;
    view.setScene(scene);
    ASSERT_TRUE(view.hasExportableResult()) << view.message().toStdString();
    const ModalData md = modalAnalysis(scene);
    const auto rows = csvRows(view.csvText());
    ASSERT_EQ(rows.size(), static_cast<int>(md.frequency.size()) + 1);
    EXPECT_EQ(rows[0].join(','), QStringLiteral("mode,kind,frequency,omega,mesh_energy_fraction,u,x1,y1,x2,y2"));
    for (std::size_t i = 0; i < md.frequency.size(); ++i) {
        const auto& row = rows[static_cast<int>(i) + 1];
        ASSERT_EQ(row.size(), 10);
        EXPECT_EQ(row[1], md.rotational[i] ? QStringLiteral("rotational") : QStringLiteral("translational"));
        EXPECT_EQ(number(row[2]), md.frequency[i]);
        EXPECT_EQ(number(row[3]), md.omega[i]);
        EXPECT_EQ(number(row[4]), md.meshEnergyFraction[i]);
        for (int d = 0; d < 5; ++d) EXPECT_EQ(number(row[5 + d]), md.shapes(d, static_cast<int>(i)));
    }
    // The Sec. 5 preset is fitted to the natural frequencies 1.55, 2.09, 5.70 (rotational).
    EXPECT_NEAR(md.frequency[0], 1.55, 0.01);
    EXPECT_NEAR(md.frequency[2], 5.70, 0.01);
    ASSERT_EQ(view.table()->rowCount(), static_cast<int>(md.frequency.size()));
    savePicture(view, QStringLiteral("views-modes-sec5.png"));
    view.setScene(presetScene("liu-parker-table1"));
    savePicture(view, QStringLiteral("views-modes-table1.png"));
}

// ---------------------------------------------------------------- accuracy

/// Two cheap methods, no repeated timing: a fraction of a second.
WorkPrecisionOptions quickOptions() {
    WorkPrecisionOptions o;
    o.methods = {Method::Expm, Method::Hsu};
    o.includeAuto = false;
    o.minSeconds = 0.0;
    return o;
}

TEST(AccuracyView, FinishesWithTheCoreMethodsAndSettings) {
    const Scene scene = presetScene("liu-parker-sec5");
    AccuracyView view;
    view.setOptions(quickOptions());
    FloquetSettings inUse;
    inUse.method = Method::Expm;
    inUse.tol = 1e-10;
    view.setSettingInUse(inUse);
    QSignalSpy finished(&view, &AccuracyView::finished);
    QSignalSpy failed(&view, &AccuracyView::failed);
    view.start(scene, 11.4);
    EXPECT_TRUE(view.isRunning());
    EXPECT_FALSE(view.hasExportableResult());
    ASSERT_TRUE(finished.wait(kTimeoutMs));
    EXPECT_EQ(failed.count(), 0);
    EXPECT_FALSE(view.isRunning());
    ASSERT_TRUE(view.hasExportableResult());
    const WorkPrecisionResult direct = computeWorkPrecision(periodicSystem(scene, 11.4), quickOptions());
    const auto rows = csvRows(view.csvText());
    ASSERT_EQ(rows.size(), static_cast<int>(direct.points.size()) + 1);
    EXPECT_EQ(rows[0].join(','),
              QStringLiteral("method,setting,error,seconds,error_estimate,radius_error,matrix_products,status"));
    for (std::size_t i = 0; i < direct.points.size(); ++i) {
        const auto& row = rows[static_cast<int>(i) + 1];
        const auto& p = direct.points[i];
        ASSERT_EQ(row.size(), 8);
        EXPECT_EQ(row[0].toStdString(), std::string(methodName(p.method)));
        EXPECT_EQ(row[1].toStdString(), p.setting);
        // Deterministic columns are equal; the error agrees (same computation), the time is measured.
        EXPECT_EQ(number(row[2]), p.error);
        EXPECT_EQ(row[6].toLongLong(), p.matrixProducts);
        EXPECT_EQ(row[7].toStdString(), std::string(statusName(p.status)));
        EXPECT_GT(number(row[3]), 0.0);
    }
    // The setting in use is marked: expm at tol 1e-10.
    const int mark = view.markedPoint();
    ASSERT_GE(mark, 0);
    EXPECT_EQ(direct.points[static_cast<std::size_t>(mark)].method, Method::Expm);
    EXPECT_EQ(direct.points[static_cast<std::size_t>(mark)].setting, "tol=1e-10");
    WorkPrecisionOptions all;  // the picture with every method (no repeated timing)
    all.minSeconds = 0.0;
    view.setOptions(all);
    // Hsu driven by tol alone: the cheapest Hsu point whose true error meets tol is marked.
    FloquetSettings hsu;
    hsu.method = Method::Hsu;
    hsu.tol = 1e-8;
    view.setSettingInUse(hsu);
    {
        const int m = view.markedPoint();
        ASSERT_GE(m, 0);
        const auto& p = view.result()->points[static_cast<std::size_t>(m)];
        EXPECT_EQ(p.method, Method::Hsu);
        EXPECT_LE(p.error, 1e-8);
        for (const auto& q : view.result()->points)
            if (q.method == Method::Hsu && q.error <= 1e-8) {
                EXPECT_GE(q.seconds, p.seconds);
            }
    }
    view.setSettingInUse(inUse);
    view.start(scene, 11.4);
    ASSERT_TRUE(finished.wait(kTimeoutMs));
    savePicture(view, QStringLiteral("views-accuracy-sec5.png"));
}

TEST(AccuracyView, OnlyTheNewestRunIsShownAndCancelDropsIt) {
    const Scene scene = presetScene("liu-parker-sec5");
    AccuracyView view;
    view.setOptions(quickOptions());
    QSignalSpy finished(&view, &AccuracyView::finished);
    view.start(scene, 5.0);   // A
    view.start(scene, 11.4);  // B supersedes A
    ASSERT_TRUE(finished.wait(kTimeoutMs));
    QTRY_COMPARE_WITH_TIMEOUT(view.runsInFlight(), 0, kTimeoutMs);
    EXPECT_EQ(finished.count(), 1);
    EXPECT_EQ(view.resultMeshFrequency(), 11.4);

    view.start(scene, 7.0);
    view.cancel();
    EXPECT_FALSE(view.isRunning());
    QTRY_COMPARE_WITH_TIMEOUT(view.runsInFlight(), 0, kTimeoutMs);
    QCoreApplication::processEvents();
    EXPECT_EQ(finished.count(), 1);
    EXPECT_FALSE(view.hasExportableResult());
}

// ---------------------------------------------------------------- response

QString responseCsv(const ResponseResult& r) {
    QString s = QStringLiteral("t,u,x1,y1,x2,y2");
    for (int i = 0; i < r.pairCount; ++i) s += QStringLiteral(",c%1").arg(i + 1);
    s += QStringLiteral(",delta,mesh_force\n");
    auto num = [](double v) {
        char buf[32];
        const auto res = std::to_chars(buf, buf + sizeof buf, v);
        return QString::fromLatin1(buf, static_cast<int>(res.ptr - buf));
    };
    for (const auto& p : r.samples) {
        s += num(p.t);
        for (double v : p.x) s += ',' + num(v);
        for (int c : p.contact) s += ',' + QString::number(c);
        s += ',' + num(p.delta) + ',' + num(p.meshForce) + '\n';
    }
    return s;
}

TEST(ResponseView, TransientCsvEqualsDirectSimulation) {
    // Table 1 at fm = 2000 Hz: above the f1 resonance the pairs lose contact (shaded).
    const Scene scene = presetScene("liu-parker-table1");
    ResponseView view;
    QSignalSpy finished(&view, &ResponseView::finished);
    view.showTransient(scene, 2000, 60);
    EXPECT_TRUE(view.isRunning());
    ASSERT_TRUE(finished.wait(kTimeoutMs)) << view.message().toStdString();
    ASSERT_TRUE(view.hasExportableResult());
    const ResponseSpec spec = view.specFor(scene, 2000, 60);
    EXPECT_EQ(spec.fm, 2000);
    EXPECT_EQ(spec.periods, 60);
    EXPECT_TRUE(spec.applyLoad.value_or(false));  // as strutt-cli response
    const ResponseResult direct = simulateResponse(scene, spec);
    EXPECT_EQ(view.csvText(), responseCsv(direct));
    EXPECT_EQ(view.run()->response.samples.size(), direct.samples.size());
    EXPECT_EQ(view.run()->response.eventCount, direct.eventCount);
    ASSERT_TRUE(view.run()->floquet.has_value());
    EXPECT_EQ(view.run()->floquet->floquetExponent, computeFloquet(scene, 2000, FloquetSettings{}).floquetExponent);
    // Spectra: one per signal, the mesh harmonic fm on a bin (whole periods).
    ASSERT_EQ(view.run()->spectra.size(), 7);
    EXPECT_GT(view.run()->resolution, 0.0);
    savePicture(view, QStringLiteral("views-response-table1.png"));
    view.setSignal(ResponseView::Signal::MeshForce);
    EXPECT_EQ(view.signalBox()->currentData().toInt(), static_cast<int>(ResponseView::Signal::MeshForce));
    savePicture(view, QStringLiteral("views-response-table1-force.png"));
}

// Unequal surface deviations: the view shades the stretches where one pair is out of contact
// while the other carries the load, in its own colour (white under (200, 200, 255, 120)), and
// only then; its CSV equals the direct simulation.
TEST(ResponseView, PartialContactIsShadedWithUnequalDeviations) {
    Scene scene = presetScene("liu-parker-table1");
    const double dS = scene.load.torque / scene.pinion.baseRadius / scene.mesh.kMean;
    auto partialPixels = [](const Scene& sc, double fm, std::size_t& partialSamples) {
        ResponseView view;
        QSignalSpy finished(&view, &ResponseView::finished);
        view.showTransient(sc, fm, 30);
        EXPECT_TRUE(finished.wait(kTimeoutMs)) << view.message().toStdString();
        const ResponseResult direct = simulateResponse(sc, view.specFor(sc, fm, 30));
        EXPECT_EQ(view.csvText(), responseCsv(direct));
        partialSamples = 0;
        for (const auto& smp : direct.samples)
            if (smp.contactLoss && smp.meshForce != 0.0 &&
                std::find(smp.contact.begin(), smp.contact.end(), -1) == smp.contact.end())
                ++partialSamples;
        const QString file = outputPath(QStringLiteral("views-response-partial-%1.png").arg(sc.mesh.surfaceDeviation.empty() ? 0 : 1));
        EXPECT_TRUE(writeExportPng(file, view, QSize(900, 600), 96));
        const QImage img(file);
        long long n = 0;
        for (int y = 0; y < img.height(); ++y)
            for (int x = 0; x < img.width(); ++x) {
                const QColor c = img.pixelColor(x, y);
                if (std::abs(c.red() - 229) <= 3 && std::abs(c.green() - 229) <= 3 && c.blue() >= 252) ++n;
            }
        return n;
    };
    std::size_t flatSamples = 0, devSamples = 0;
    const long long flat = partialPixels(scene, 2000, flatSamples);
    scene.mesh.surfaceDeviation = {0.5 * dS, -0.2 * dS};
    const long long dev = partialPixels(scene, 2000, devSamples);
    std::printf("[views] partial-contact shading: %lld px (%zu samples) with g_i, %lld px (%zu) without\n", dev,
                devSamples, flat, flatSamples);
    EXPECT_EQ(flatSamples, 0u);
    EXPECT_EQ(flat, 0);
    EXPECT_GT(devSamples, 10u);
    EXPECT_GT(dev, 1000);
}

TEST(ResponseView, GrowthInsideATongueAndStaleGuard) {
    const Scene scene = presetScene("liu-parker-sec5");
    ResponseView view;
    QSignalSpy finished(&view, &ResponseView::finished);
    view.showTransient(scene, 5.0, 30);   // A
    view.showTransient(scene, 11.4, 60);  // B: inside the 2f3 tongue
    ASSERT_TRUE(finished.wait(kTimeoutMs));
    QTRY_COMPARE_WITH_TIMEOUT(view.runsInFlight(), 0, kTimeoutMs);
    EXPECT_EQ(finished.count(), 1);
    ASSERT_TRUE(view.hasExportableResult());
    EXPECT_EQ(view.run()->spec.fm, 11.4);
    ASSERT_TRUE(view.run()->floquet.has_value());
    EXPECT_GT(view.run()->floquet->floquetExponent, 0.0);  // unstable: the envelope grows
    savePicture(view, QStringLiteral("views-response-sec5-tongue.png"));

    view.showTransient(scene, 7.0, 30);
    view.cancel();
    QTRY_COMPARE_WITH_TIMEOUT(view.runsInFlight(), 0, kTimeoutMs);
    QCoreApplication::processEvents();
    EXPECT_EQ(finished.count(), 1);
    EXPECT_FALSE(view.hasExportableResult());
}

TEST(ResponseView, HillSceneFails) {
    ResponseView view;
    QSignalSpy failed(&view, &ResponseView::failed);
    view.showTransient(presetScene("mathieu"), 1.0, 5);
    ASSERT_TRUE(failed.wait(kTimeoutMs));
    EXPECT_FALSE(view.hasExportableResult());
    EXPECT_TRUE(view.message().contains(QStringLiteral("gear-pair")));
}

// ---------------------------------------------------------------- sweep

SweepSpec quickSweep(int count = 4) {
    SweepSpec s;
    s.fmStart = 1600;
    s.fmEnd = 2400;
    s.count = count;
    s.periodsPerSpeed = 24;
    s.measurePeriods = 8;
    return s;
}

TEST(SweepView, CsvEqualsDirectSweepsUpAndDown) {
    const Scene scene = presetScene("liu-parker-table1");
    SweepView view;
    QSignalSpy finished(&view, &SweepView::finished);
    QSignalSpy failed(&view, &SweepView::failed);
    view.startSweep(scene, quickSweep());
    EXPECT_TRUE(view.isRunning());
    ASSERT_TRUE(finished.wait(kTimeoutMs)) << view.message().toStdString();
    EXPECT_EQ(failed.count(), 0);
    ASSERT_TRUE(view.hasExportableResult());
    SweepSpec up = quickSweep(), down = quickSweep();
    up.direction = SweepDirection::Up;
    down.direction = SweepDirection::Down;
    const SweepResult du = runSweep(scene, up), dd = runSweep(scene, down);
    const auto rows = csvRows(view.csvText());
    ASSERT_EQ(rows.size(), static_cast<int>(du.points.size() + dd.points.size()) + 1);
    EXPECT_TRUE(rows[0].join(',').startsWith(QStringLiteral("direction,index,fm,u_rms,")));
    int row = 1;
    for (const auto* sweep : {&du, &dd})
        for (const auto& p : sweep->points) {
            const auto& r = rows[row++];
            EXPECT_EQ(r[0], sweep == &du ? QStringLiteral("up") : QStringLiteral("down"));
            EXPECT_EQ(number(r[2]), p.fm);
            EXPECT_EQ(number(r[3]), p.uRms);
            EXPECT_EQ(number(r[5]), p.uMax);
            EXPECT_EQ(number(r[6]), p.uMin);
            EXPECT_EQ(number(r[7]), p.contactLossFraction);
        }
    // Up visits ascending, down descending.
    EXPECT_LT(number(rows[1][2]), number(rows[2][2]));
    EXPECT_GT(number(rows[5][2]), number(rows[6][2]));
}

TEST(SweepView, CancelAndStaleGuard) {
    const Scene scene = presetScene("liu-parker-table1");
    SweepView view;
    QSignalSpy finished(&view, &SweepView::finished);
    view.startSweep(scene, quickSweep(6));  // A
    view.startSweep(scene, quickSweep(3));  // B supersedes A (A's cancel flag is set)
    ASSERT_TRUE(finished.wait(kTimeoutMs));
    QTRY_COMPARE_WITH_TIMEOUT(view.runsInFlight(), 0, kTimeoutMs);
    EXPECT_EQ(finished.count(), 1);
    ASSERT_TRUE(view.hasExportableResult());
    EXPECT_EQ(view.result()->up.points.size(), 3u);

    SweepSpec longer = quickSweep(40);
    longer.periodsPerSpeed = 400;
    longer.measurePeriods = 100;
    view.startSweep(scene, longer);
    view.cancel();
    EXPECT_FALSE(view.isRunning());
    // The core stops at its cancel flag: the run returns quickly and delivers nothing.
    QTRY_COMPARE_WITH_TIMEOUT(view.runsInFlight(), 0, kTimeoutMs);
    QCoreApplication::processEvents();
    EXPECT_EQ(finished.count(), 1);
    EXPECT_FALSE(view.hasExportableResult());
}

TEST(SweepView, PictureOfAHysteresisSweep) {
    // Table 1 around the f1 resonance (jump near 2000 Hz): both sweeps and the Campbell diagram.
    const Scene scene = presetScene("liu-parker-table1");
    SweepView view;
    QSignalSpy finished(&view, &SweepView::finished);
    QSignalSpy progress(&view, &SweepView::progress);
    SweepSpec spec;
    spec.fmStart = 1200;
    spec.fmEnd = 2800;
    spec.count = 24;
    spec.periodsPerSpeed = 60;
    spec.measurePeriods = 20;
    view.startSweep(scene, spec);
    ASSERT_TRUE(finished.wait(kTimeoutMs));
    ASSERT_TRUE(view.hasExportableResult());
    EXPECT_EQ(view.result()->down.points.size(), 24u);
    EXPECT_GE(progress.count(), 0);  // polled every 100 ms: a fast sweep may finish before the first
    savePicture(view, QStringLiteral("views-sweep-table1.png"));
    view.setCampbellDirection(SweepDirection::Up);
    savePicture(view, QStringLiteral("views-sweep-table1-up.png"));
    EXPECT_TRUE(writeExportPng(outputPath(QStringLiteral("views-sweep-table1-1800x1200-192dpi.png")), view,
                               QSize(1800, 1200), 192));
}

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
        int dark = 0;
        for (const QPoint d : {QPoint(8, 0), QPoint(-8, 0), QPoint(0, 8), QPoint(0, -8)})
            dark += image.pixelColor(ring + d).lightness() < 90 ? 1 : 0;
        EXPECT_GE(dark, 3) << "ring about (" << ring.x() << ", " << ring.y() << ")";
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
