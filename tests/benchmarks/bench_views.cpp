// Paint cost of the Mesh, Modes and Accuracy tabs (issue #14): one export paint into a 900 x 600
// image (the path PNG export and strutt-cli take) and one on-screen repaint of the widget
// (grab(): what a resize or an expose costs). docs/PERFORMANCE.md, "Result views: paint cost".
#include <benchmark/benchmark.h>

#include <QApplication>
#include <QEventLoop>
#include <QImage>
#include <QPainter>
#include <QTimer>
#include <memory>

#include "strutt/scene/scene_io.h"
#include "strutt/ui/views/accuracy_view.h"
#include "strutt/ui/views/mesh_view.h"
#include "strutt/ui/views/modes_view.h"
#include "plots/plot_chart.h"

namespace {

using strutt::ui::AccuracyView;
using strutt::ui::ExportableView;
using strutt::ui::MeshView;
using strutt::ui::ModesView;

QApplication& app() {
    static int argc = 1;
    static char name[] = "strutt_bench_views";
    static char* argv[] = {name, nullptr};
    static auto* a = [] {
        qputenv("QT_QPA_PLATFORM", "offscreen");
        return new QApplication(argc, argv);
    }();
    return *a;
}

void paintExportOnce(const ExportableView& view, QImage& image) {
    image.fill(Qt::white);
    QPainter p(&image);
    view.paintExport(p, QRectF(0, 0, image.width(), image.height()));
}

void benchExport(benchmark::State& state, const ExportableView& view) {
    QImage image(900, 600, QImage::Format_RGB32);
    for (auto _ : state) {
        paintExportOnce(view, image);
        benchmark::DoNotOptimize(image.constBits());
    }
}

void benchScreen(benchmark::State& state, QWidget& widget) {
    widget.resize(900, 600);
    widget.show();
    QApplication::processEvents();
    for (auto _ : state) {
        QPixmap pixmap = widget.grab();
        benchmark::DoNotOptimize(pixmap.cacheKey());
    }
    widget.hide();
}

std::unique_ptr<MeshView> meshView(const char* preset) {
    app();
    auto view = std::make_unique<MeshView>();
    view->setScene(strutt::presetScene(preset));
    return view;
}

/// The Accuracy tab with every method's sweep at the Sec. 5 operating point (no repeated timing).
AccuracyView& accuracyView() {
    app();
    static AccuracyView* view = [] {
        auto* v = new AccuracyView;
        strutt::WorkPrecisionOptions options;
        options.minSeconds = 0.0;
        v->setOptions(options);
        strutt::FloquetSettings inUse;
        inUse.tol = 1e-10;
        v->setSettingInUse(inUse);
        QEventLoop loop;
        QObject::connect(v, &AccuracyView::finished, &loop, &QEventLoop::quit);
        QObject::connect(v, &AccuracyView::failed, &loop, &QEventLoop::quit);
        QTimer::singleShot(120000, &loop, &QEventLoop::quit);
        v->start(strutt::presetScene("liu-parker-sec5"), 11.4);
        loop.exec();
        return v;
    }();
    return *view;
}

void BM_MeshExportTable1(benchmark::State& state) {
    benchExport(state, *meshView("liu-parker-table1"));
}
BENCHMARK(BM_MeshExportTable1)->Unit(benchmark::kMillisecond);

/// What the export spends on building the four charts (no layout, no paint).
void BM_MeshBuildChartsTable1(benchmark::State& state) {
    auto view = meshView("liu-parker-table1");
    for (auto _ : state)
        for (int p = 0; p < MeshView::PanelCount; ++p)
            benchmark::DoNotOptimize(view->buildChart(static_cast<MeshView::Panel>(p)));
}
BENCHMARK(BM_MeshBuildChartsTable1)->Unit(benchmark::kMillisecond);

void BM_MeshExportFzg(benchmark::State& state) {
    benchExport(state, *meshView("fzg-type-c"));
}
BENCHMARK(BM_MeshExportFzg)->Unit(benchmark::kMillisecond);

void BM_MeshScreenTable1(benchmark::State& state) {
    benchScreen(state, *meshView("liu-parker-table1"));
}
BENCHMARK(BM_MeshScreenTable1)->Unit(benchmark::kMillisecond);

void BM_ModesExportSec5(benchmark::State& state) {
    app();
    ModesView view;
    view.setScene(strutt::presetScene("liu-parker-sec5"));
    benchExport(state, view);
}
BENCHMARK(BM_ModesExportSec5)->Unit(benchmark::kMillisecond);

void BM_AccuracyExportSec5(benchmark::State& state) {
    benchExport(state, accuracyView());
}
BENCHMARK(BM_AccuracyExportSec5)->Unit(benchmark::kMillisecond);

void BM_AccuracyScreenSec5(benchmark::State& state) {
    benchScreen(state, accuracyView());
}
BENCHMARK(BM_AccuracyScreenSec5)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
