// Paint and interaction costs of the Response and Sweep tabs (issue #14, docs/PERFORMANCE.md
// "Response and Sweep views"), offscreen at 900 x 600, with only the views' public API so that
// the same program measures the QPainter views (before) and the Qt Charts views (after):
//   response/paint      one full render of the Response view (transient + spectrum) holding a
//                       10^5-sample transient (Table 1 at fm = 2000 Hz, 200 periods x 500
//                       samples: contact loss, so the shading is drawn too);
//   response/mouse_move one mouse move over the transient plot, with the repaint it causes
//                       (the event loop is run to completion after each move);
//   response/wheel_zoom one wheel notch (in, then out) over the transient plot, with its repaint;
//   sweep/paint         one full render of the Sweep view holding a 101-speed sweep up and down
//                       (Table 1, 1101 ... 2569 Hz, 300 periods per speed: the GUI's defaults,
//                       as /work/before/sweep.png), Campbell diagram included.
#include <benchmark/benchmark.h>

#include <QApplication>
#include <QImage>
#include <QMouseEvent>
#include <QPainter>
#include <QSignalSpy>
#include <QWheelEvent>

#include "strutt/scene/scene_io.h"
#include "strutt/ui/views/response_view.h"
#include "strutt/ui/views/sweep_view.h"

namespace {

using namespace strutt;

constexpr QSize kSize(900, 600);

ui::ResponseView& responseView() {
    static ui::ResponseView* view = [] {
        auto* v = new ui::ResponseView;
        ResponseSpec t = v->specTemplate();
        t.samplesPerPeriod = 500;
        v->setSpecTemplate(t);
        QSignalSpy done(v, &ui::ResponseView::finished);
        v->showTransient(presetScene("liu-parker-table1"), 2000, 200);
        done.wait(600000);
        v->resize(kSize);
        v->show();
        QCoreApplication::processEvents();
        return v;
    }();
    return *view;
}

ui::SweepView& sweepView() {
    static ui::SweepView* view = [] {
        auto* v = new ui::SweepView;
        SweepSpec s;
        s.fmStart = 1101;
        s.fmEnd = 2569;
        s.count = 101;
        s.periodsPerSpeed = 300;
        QSignalSpy done(v, &ui::SweepView::finished);
        v->startSweep(presetScene("liu-parker-table1"), s);
        done.wait(600000);
        v->resize(kSize);
        v->show();
        QCoreApplication::processEvents();
        return v;
    }();
    return *view;
}

void renderWidget(QWidget& w, benchmark::State& state) {
    QImage image(w.size(), QImage::Format_RGB32);
    for (auto _ : state) {
        image.fill(Qt::white);
        w.render(&image);
        benchmark::DoNotOptimize(image.constBits());
    }
}

/// The widget under a point of the transient plot (the canvas before, the chart's viewport after).
QWidget* transientPlot(ui::ResponseView& v) {
    QWidget* w = v.childAt(QPoint(kSize.width() / 2, kSize.height() / 3));
    return w != nullptr ? w : &v;
}

void responsePaint(benchmark::State& state) {
    auto& v = responseView();
    state.counters["samples"] = v.run() ? static_cast<double>(v.run()->response.samples.size()) : 0.0;
    renderWidget(v, state);
}

void responseMouseMove(benchmark::State& state) {
    auto& v = responseView();
    QWidget* target = transientPlot(v);
    const QPointF a(target->width() * 0.4, target->height() * 0.4), b(target->width() * 0.6, target->height() * 0.5);
    bool flip = false;
    for (auto _ : state) {
        const QPointF p = flip ? a : b;
        flip = !flip;
        QMouseEvent move(QEvent::MouseMove, p, target->mapToGlobal(p), Qt::NoButton, Qt::NoButton, Qt::NoModifier);
        QCoreApplication::sendEvent(target, &move);
        QCoreApplication::processEvents();
    }
}

void responseWheelZoom(benchmark::State& state) {
    auto& v = responseView();
    QWidget* target = transientPlot(v);
    const QPointF p(target->width() * 0.5, target->height() * 0.5);
    bool in = true;
    for (auto _ : state) {
        QWheelEvent wheel(p, target->mapToGlobal(p), QPoint(), QPoint(0, in ? 120 : -120), Qt::NoButton, Qt::NoModifier,
                          Qt::NoScrollPhase, false);
        in = !in;
        QCoreApplication::sendEvent(target, &wheel);
        QCoreApplication::processEvents();
    }
}

void sweepPaint(benchmark::State& state) {
    auto& v = sweepView();
    state.counters["speeds"] = v.result() ? static_cast<double>(v.result()->down.points.size()) : 0.0;
    renderWidget(v, state);
}

}  // namespace

BENCHMARK(responsePaint)->Name("response/paint")->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(responseMouseMove)->Name("response/mouse_move")->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(responseWheelZoom)->Name("response/wheel_zoom")->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(sweepPaint)->Name("sweep/paint")->Unit(benchmark::kMillisecond)->MinTime(1.0);

int main(int argc, char** argv) {
    qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
