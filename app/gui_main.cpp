// strutt: the desktop GUI. strutt [--preset NAME | FILE.json] [--screenshot OUT.png] [--size WxH]
// Hidden: --measure-latency (event-loop gaps of the GUI thread while a 400 x 200 chart runs),
// --measure-drag (live previews while a slider is dragged over the 400 x 200 chart).
#include <QApplication>
#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QImage>
#include <QThreadPool>
#include <QTabWidget>
#include <QTimer>
#include <QSlider>
#include <QWheelEvent>
#include <algorithm>
#include <cstdio>
#include <ctime>
#include <vector>

#include <memory>

#include "strutt/ui/editor/scene_editor.h"
#include "strutt/ui/views/accuracy_view.h"
#include "strutt/ui/window/main_window.h"
#include "strutt/ui/views/mesh_view.h"
#include "strutt/ui/views/modes_view.h"
#include "strutt/ui/views/response_view.h"
#include "strutt/ui/window/result_views.h"
#include "strutt/ui/views/study_view.h"
#include "strutt/ui/views/sweep_view.h"
#include "strutt/ui/stability/stability_chart_view.h"
#include "strutt/ui/stability/stability_tab.h"

namespace {

constexpr int kScreenshotTimeoutMs = 300000;

/// CPU time of the calling thread, ms.
double threadCpuMs() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
}

/// Event-loop gaps of the GUI thread: a 1 ms timer records the time between its ticks, and the
/// GUI thread's CPU time in each gap (a long gap with little CPU: the thread waited for a core).
struct GapRecorder {
    std::vector<double> gaps;  ///< ms
    std::vector<double> ends;  ///< end of each gap, ms since start()
    std::vector<double> cpu;   ///< GUI-thread CPU time in each gap, ms
    QElapsedTimer last;
    QElapsedTimer since;
    double lastCpu = 0.0;
    void start() {
        gaps.clear();
        ends.clear();
        cpu.clear();
        last.invalidate();
        since.start();
    }
    void tick() {
        const double now = threadCpuMs();
        if (last.isValid()) {
            gaps.push_back(static_cast<double>(last.nsecsElapsed()) * 1e-6);
            ends.push_back(static_cast<double>(since.nsecsElapsed()) * 1e-6);
            cpu.push_back(now - lastCpu);
        }
        last.start();
        lastCpu = now;
    }
    /// Prints n, max, p99, p50 and the five largest gaps; returns max.
    double report(const char* what) const {
        std::vector<double> sorted = gaps;
        std::sort(sorted.begin(), sorted.end());
        const auto quantile = [&](double q) {
            return sorted.empty() ? 0.0 : sorted[static_cast<std::size_t>(q * static_cast<double>(sorted.size() - 1))];
        };
        const double max = sorted.empty() ? 0.0 : sorted.back();
        std::printf("%s: %.2f s, event-loop gaps of a 1 ms timer: n = %zu, max = %.2f ms, "
                    "p99 = %.2f ms, p50 = %.2f ms\n",
                    what, static_cast<double>(since.elapsed()) / 1000.0, sorted.size(), max,
                    quantile(0.99), quantile(0.5));
        std::vector<std::size_t> order(gaps.size());
        for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
        std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return gaps[x] > gaps[y]; });
        std::printf("  largest gaps (ms @ ms since start, GUI-thread CPU ms in it):");
        for (std::size_t i = 0; i < std::min<std::size_t>(5, order.size()); ++i)
            std::printf(" %.1f@%.0f(cpu %.1f)", gaps[order[i]], ends[order[i]], cpu[order[i]]);
        std::printf("\n");
        return max;
    }
};

/// The 1 ms timer that feeds a GapRecorder (started by the caller).
QTimer* gapTicker(QApplication& app, GapRecorder* recorder) {
    auto* ticker = new QTimer(&app);
    ticker->setTimerType(Qt::PreciseTimer);
    ticker->setInterval(1);
    QObject::connect(ticker, &QTimer::timeout, &app, [recorder] { recorder->tick(); });
    return ticker;
}

/// Times the paint events of a widget (diagnostics of --measure-latency): the event is
/// delivered from inside the filter so that its duration can be taken.
class PaintTimer : public QObject {
public:
    using QObject::QObject;
    std::vector<std::pair<double, double>> paints;  ///< (ms since start, duration ms)
    QElapsedTimer since;

    void report() const {
        std::printf("  chart view paints (ms @ ms since start):");
        for (const auto& paint : paints) std::printf(" %.1f@%.0f", paint.second, paint.first);
        std::printf("\n");
    }

protected:
    bool eventFilter(QObject* watched, QEvent* event) override {
        if (event->type() != QEvent::Paint || m_inside) return false;
        m_inside = true;
        QElapsedTimer t;
        t.start();
        const double at = static_cast<double>(since.nsecsElapsed()) * 1e-6;
        QCoreApplication::sendEvent(watched, event);
        paints.emplace_back(at, static_cast<double>(t.nsecsElapsed()) * 1e-6);
        m_inside = false;
        return true;
    }

private:
    bool m_inside = false;
};

/// --measure-latency: the window's 400 x 200 chart runs twice in the background, first at
/// start-up (window creation, first paints included), then again as after an edit (the preset
/// reloaded). Each phase lasts until 0.5 s after chartFinished, so the final repaint counts.
/// A third phase zooms the finished chart (20 wheel notches, in then out, 60 ms apart; each step
/// repaints with the previous line layer scaled, then with the exact one) and reports its
/// paints; it does not count for the exit code. Exit code 1 when the rerun's largest gap
/// exceeds 16 ms.
int measureLatency(QApplication& app, strutt::ui::MainWindow& window) {
    auto* recorder = new GapRecorder;
    QTimer* ticker = gapTicker(app, recorder);
    auto* paints = new PaintTimer(&app);
    window.chartView()->viewport()->installEventFilter(paints);  // a QChartView paints its viewport
    const QString preset = QString::fromStdString(window.scene().name);
    int phase = 0;
    int exitCode = 0;
    QObject::connect(&window, &strutt::ui::MainWindow::chartFinished, &app, [&] {
        QTimer::singleShot(500, &app, [&] {
            if (phase == 2) return;
            if (phase == 0) {
                recorder->report("start-up run (window creation included)");
                paints->report();
                phase = 1;
                recorder->start();
                paints->paints.clear();
                paints->since.start();
                window.loadPreset(preset);  // as an edit: the chart reruns in the background
                return;
            }
            const double max = recorder->report("rerun");
            paints->report();
            exitCode = max > 16.0 ? 1 : 0;
            phase = 2;
            recorder->start();
            paints->paints.clear();
            paints->since.start();
            auto* view = window.chartView();
            for (int k = 0; k < 20; ++k)
                QTimer::singleShot(60 * (k + 1), view, [view, k] {
                    const QPointF at = view->chartLayout().plot.center();
                    QWheelEvent e(at, view->viewport()->mapToGlobal(at), QPoint(), QPoint(0, k < 10 ? 120 : -120),
                                  Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
                    QCoreApplication::sendEvent(view->viewport(), &e);
                });
            QTimer::singleShot(60 * 21 + 500, &app, [&] {
                recorder->report("zoom (not in the exit code)");
                paints->report();
                QApplication::exit(exitCode);
            });
        });
    });
    std::printf("chart %d x %d of %s, GUI thread = event loop; %d worker threads\n", 400, 200,
                qPrintable(preset), QThreadPool::globalInstance()->maxThreadCount());
    recorder->start();
    paints->since.start();
    ticker->start();
    const int rc = QApplication::exec();
    delete recorder;
    return rc;
}

/// --measure-drag (issue #15 item 6): after the 400 x 200 chart of start-up, the friction slider
/// is dragged for 2 s (a step of 2 of its 1000 positions every 16 ms, as a mouse at 60 Hz), then
/// released. Reports the live previews (count, the intervals between them, their compute times),
/// the event-loop gaps during the drag and the time from the release to the full chart. Exit
/// code 1 when two previews are more than 33 ms apart (or none is shown).
int measureDrag(QApplication& app, strutt::ui::MainWindow& window) {
    auto* recorder = new GapRecorder;
    QTimer* ticker = gapTicker(app, recorder);
    QSlider* slider = window.sceneEditor()->slider(QStringLiteral("friction.mu"));
    if (slider == nullptr) {
        std::fprintf(stderr, "strutt: --measure-drag needs a scene with a friction slider\n");
        return 2;
    }
    std::vector<double> shownAt, computeMs, stepMs;  // stepMs: GUI time of each slider step
    QElapsedTimer clock;
    double releasedAt = 0.0, fullAt = 0.0;
    int phase = 0, exitCode = 0;
    std::vector<int> cells;
    QObject::connect(&window, &strutt::ui::MainWindow::previewShown, &app, [&](double seconds) {
        shownAt.push_back(static_cast<double>(clock.nsecsElapsed()) * 1e-6);
        computeMs.push_back(seconds * 1e3);
        cells.push_back(window.stabilityTab()->chart().computedCells);
    });
    constexpr int kSteps = 125, kStepMs = 16;
    QObject::connect(&window, &strutt::ui::MainWindow::chartFinished, &app, [&] {
        if (phase == 2) {
            fullAt = static_cast<double>(clock.nsecsElapsed()) * 1e-6;
            phase = 3;
            const double dragEnd = releasedAt;
            std::vector<double> intervals;
            for (std::size_t i = 1; i < shownAt.size(); ++i) intervals.push_back(shownAt[i] - shownAt[i - 1]);
            if (!shownAt.empty()) intervals.push_back(dragEnd - shownAt.back());  // last preview to release
            std::vector<double> sorted = intervals, cost = computeMs;
            std::sort(sorted.begin(), sorted.end());
            std::sort(cost.begin(), cost.end());
            const auto median = [](const std::vector<double>& v) { return v.empty() ? 0.0 : v[v.size() / 2]; };
            const double first = shownAt.empty() ? 0.0 : shownAt.front();
            const double worst = std::max(first, sorted.empty() ? 0.0 : sorted.back());
            std::printf("drag: %d slider steps in %.0f ms; %zu previews shown; first after %.1f ms; "
                        "interval between previews (incl. the last one to the release): median %.1f ms, "
                        "max %.1f ms; preview compute: median %.1f ms, max %.1f ms\n",
                        kSteps, dragEnd, shownAt.size(), first, median(sorted),
                        sorted.empty() ? 0.0 : sorted.back(), median(cost), cost.empty() ? 0.0 : cost.back());
            std::vector<int> sortedCells = cells;
            std::sort(sortedCells.begin(), sortedCells.end());
            if (!sortedCells.empty())
                std::printf("preview cells: first %d, median %d (min %d, max %d)\n", cells.front(),
                            sortedCells[sortedCells.size() / 2], sortedCells.front(), sortedCells.back());
            std::vector<double> steps = stepMs;
            std::sort(steps.begin(), steps.end());
            std::printf("slider step on the GUI thread (the edit and everything it updates at once): median %.1f ms, max %.1f ms\n",
                        median(steps), steps.empty() ? 0.0 : steps.back());
            recorder->report("drag (event loop)");
            std::printf("release to full chart: %.0f ms\n", fullAt - releasedAt);
            exitCode = shownAt.empty() || worst > 33.0 ? 1 : 0;
            QTimer::singleShot(0, &app, [&] { QApplication::exit(exitCode); });
            return;
        }
        if (phase != 0) return;
        phase = 1;
        QTimer::singleShot(500, &app, [&] {
            recorder->start();
            clock.start();
            slider->setSliderDown(true);
            const int start = slider->value() > 500 ? slider->value() - 2 * kSteps : slider->value();
            for (int k = 1; k <= kSteps; ++k)
                QTimer::singleShot(kStepMs * k, slider, [slider, start, k, &stepMs] {
                    QElapsedTimer t;
                    t.start();
                    slider->setValue(start + 2 * k);
                    stepMs.push_back(static_cast<double>(t.nsecsElapsed()) * 1e-6);
                });
            QTimer::singleShot(kStepMs * kSteps + 1, slider, [&, slider] {
                releasedAt = static_cast<double>(clock.nsecsElapsed()) * 1e-6;
                phase = 2;
                slider->setSliderDown(false);
            });
        });
    });
    std::printf("chart %d x %d of %s, previews of at most %d cells; %d worker threads\n", 400, 200,
                window.scene().name.c_str(), strutt::ui::MainWindow::kPreviewCells,
                QThreadPool::globalInstance()->maxThreadCount());
    ticker->start();
    const int rc = QApplication::exec();
    delete recorder;
    return rc;
}

}  // namespace

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("strutt"));
    QApplication::setOrganizationName(QStringLiteral("strutt"));
    QApplication::setApplicationDisplayName(QStringLiteral("Strutt"));
    QGuiApplication::setDesktopFileName(QStringLiteral("io.github.strutt.Strutt"));

    QCommandLineParser parser;
    parser.setApplicationDescription(
        QStringLiteral("Parametric stability of spur gear pairs with tooth friction"));
    parser.addHelpOption();
    const QCommandLineOption presetOption(QStringLiteral("preset"),
                                          QStringLiteral("built-in scene (default liu-parker-sec5)"),
                                          QStringLiteral("NAME"));
    const QCommandLineOption screenshotOption(
        QStringLiteral("screenshot"),
        QStringLiteral("wait for the chart, save the window as PNG and exit"),
        QStringLiteral("OUT.png"));
    QCommandLineOption latencyOption(
        QStringLiteral("measure-latency"),
        QStringLiteral("run a 400 x 200 chart and report the GUI event-loop gaps (exit 1 above 16 ms)"));
    latencyOption.setFlags(QCommandLineOption::HiddenFromHelp);
    QCommandLineOption dragOption(
        QStringLiteral("measure-drag"),
        QStringLiteral("drag the friction slider over a 400 x 200 chart and report the live previews (exit 1 if 33 ms apart)"));
    dragOption.setFlags(QCommandLineOption::HiddenFromHelp);
    const QCommandLineOption tabOption(
        QStringLiteral("tab"),
        QStringLiteral("with --screenshot: the tab to show (stability, response, sweep, mesh, modes, "
                       "accuracy); its result is computed with the tab's defaults first"),
        QStringLiteral("NAME"), QStringLiteral("stability"));
    const QCommandLineOption sizeOption(
        QStringLiteral("size"), QStringLiteral("window size WIDTHxHEIGHT in logical pixels (default 1400x860)"),
        QStringLiteral("WxH"));
    parser.addOption(sizeOption);
    parser.addOption(tabOption);
    parser.addOption(presetOption);
    parser.addOption(screenshotOption);
    parser.addOption(latencyOption);
    parser.addOption(dragOption);
    parser.addPositionalArgument(QStringLiteral("FILE.json"), QStringLiteral("scene file"));
    parser.process(app);

    const QStringList files = parser.positionalArguments();
    if (files.size() > 1 || (files.size() == 1 && parser.isSet(presetOption))) {
        std::fprintf(stderr, "strutt: give either --preset NAME or one FILE.json\n");
        return 2;
    }

    strutt::ui::MainWindow window;
    auto* views = new strutt::ui::ResultViews(&window);  // the result tabs; owned by the window
    const bool batch = parser.isSet(screenshotOption) || parser.isSet(latencyOption) || parser.isSet(dragOption);
    if (parser.isSet(latencyOption) || parser.isSet(dragOption)) window.setChartResolution({400, 200});
    const bool loaded = files.size() == 1
                            ? window.openFile(files.front())
                            : window.loadPreset(parser.isSet(presetOption)
                                                    ? parser.value(presetOption)
                                                    : QStringLiteral("liu-parker-sec5"));
    if (!loaded) {
        std::fprintf(stderr, "strutt: %s\n", qPrintable(window.lastError()));
        return 2;
    }
    if (parser.isSet(sizeOption)) {
        const QStringList wh = parser.value(sizeOption).split(QLatin1Char('x'));
        bool okW = false, okH = false;
        const int w = wh.size() == 2 ? wh[0].toInt(&okW) : 0;
        const int h = wh.size() == 2 ? wh[1].toInt(&okH) : 0;
        if (!okW || !okH || w < 200 || h < 150 || w > 10000 || h > 10000) {
            std::fprintf(stderr, "strutt: --size %s: expected WIDTHxHEIGHT, 200 <= WIDTH <= 10000, 150 <= HEIGHT <= 10000\n",
                         qPrintable(parser.value(sizeOption)));
            return 2;
        }
        window.resize(w, h);
    }
    window.show();
    // A session that crashed left its autosave: offer it (not in the batch modes).
    if (!batch) QTimer::singleShot(0, &window, [&window] { window.offerRecovery(); });
    if (parser.isSet(latencyOption)) return measureLatency(app, window);
    if (parser.isSet(dragOption)) return measureDrag(app, window);

    if (parser.isSet(screenshotOption)) {
        const QString out = parser.value(screenshotOption);
        const QString tab = parser.value(tabOption).toLower();
        const auto shoot = [&window, out] {
            const bool saved = window.grab().save(out, "PNG");
            if (!saved) std::fprintf(stderr, "strutt: cannot write %s\n", qPrintable(out));
            QApplication::exit(saved ? 0 : 1);
        };
        QObject* view = tab == QLatin1String("response") ? static_cast<QObject*>(views->response())
                        : tab == QLatin1String("sweep")  ? static_cast<QObject*>(views->sweep())
                        : tab == QLatin1String("mesh")   ? static_cast<QObject*>(views->mesh())
                        : tab == QLatin1String("modes")  ? static_cast<QObject*>(views->modes())
                        : tab == QLatin1String("accuracy") ? static_cast<QObject*>(views->accuracy())
                        : tab == QLatin1String("study")    ? static_cast<QObject*>(views->study())
                                                           : nullptr;
        if (view == nullptr && tab != QLatin1String("stability")) {
            std::fprintf(stderr, "strutt: --tab %s: must be one of stability, response, sweep, mesh, modes, accuracy, study\n",
                         qPrintable(tab));
            return 2;
        }
        if (view == views->response())
            QObject::connect(views->response(), &strutt::ui::ResponseView::finished, &app, shoot);
        else if (view == views->sweep())
            QObject::connect(views->sweep(), &strutt::ui::SweepView::finished, &app, shoot);
        else if (view == views->accuracy())
            QObject::connect(views->accuracy(), &strutt::ui::AccuracyView::finished, &app, shoot);
        else if (view == views->study())
            QObject::connect(views->study(), &strutt::ui::StudyView::resultChanged, &app, shoot);
        // The stability chart once its boundaries' line layer is ready (StabilityChartView).
        const auto shootChart = [&window, shoot] {
            auto* poll = new QTimer(&window);
            QObject::connect(poll, &QTimer::timeout, &window, [&window, shoot, poll] {
                if (window.chartView()->isPreparing()) return;
                poll->stop();
                shoot();
            });
            poll->start(10);
        };
        QObject::connect(&window, &strutt::ui::MainWindow::chartFinished, &app, [&window, views, view, shoot, shootChart] {
            if (view == nullptr) return shootChart();
            if (view == views->study()) {  // the Study tab's default study of the scene
                window.tabs()->setCurrentWidget(views->tabOf(view));
                if (!views->study()->run()) QApplication::exit(1);
                return;
            }
            window.tabs()->setCurrentWidget(views->tabOf(view));
            views->run(view);
            if (view == views->mesh() || view == views->modes()) shoot();  // synchronous
        });
        QTimer::singleShot(kScreenshotTimeoutMs, &app, [] {
            std::fprintf(stderr, "strutt: the chart did not finish in time\n");
            QApplication::exit(1);
        });
    }
    return QApplication::exec();
}
