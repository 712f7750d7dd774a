#include "strutt/ui/stability/chart_job_runner.h"

#include <QFutureWatcher>
#include <QThreadPool>
#include <QtConcurrent/QtConcurrentRun>
#include <atomic>
#include <exception>
#include <memory>
#include <utility>

#include "strutt/ui/jobs/qt_concurrent_executor.h"

namespace strutt::ui {

ChartJobRunner::ChartJobRunner(QObject* parent)
    : QObject(parent), m_executor(std::make_unique<QtConcurrentExecutor>()) {}

ChartJobRunner::~ChartJobRunner() {
    m_stop.request_stop();
    ++m_generation;
    // Runs hold a pointer to m_executor and post to this object: wait for all of them. Queued
    // deliveries still pending die with this object (it is their context).
    for (auto& run : m_inFlight) run.future.waitForFinished();
}

void ChartJobRunner::start(strutt::Scene scene, strutt::ChartSpec spec) {
    m_stop.request_stop();
    m_stop = std::stop_source();
    const quint64 generation = ++m_generation;
    m_running = true;

    auto lastProgress = std::make_shared<std::atomic<int>>(-1);
    ChartRunControl control;
    control.stop = m_stop.get_token();
    control.executor = m_executor.get();
    // Worker threads: post to this object's thread; the generation check there drops stale ones.
    control.progress = [this, generation, lastProgress](double fraction) {
        const int percent = static_cast<int>(fraction * 100.0);
        if (lastProgress->exchange(percent) == percent) return;
        QMetaObject::invokeMethod(
            this,
            [this, generation, fraction] {
                if (generation == m_generation && m_running) emit progress(fraction);
            },
            Qt::QueuedConnection);
    };
    control.partial = [this, generation](const StabilityChart& chart) {
        // The copy is made here, on the worker; the GUI thread only passes the pointer on.
        auto shared = std::make_shared<const StabilityChart>(chart);
        QMetaObject::invokeMethod(
            this,
            [this, generation, shared = std::move(shared)] {
                if (generation != m_generation || !m_running) return;
                emit partialReady(*shared);
                if (generation == m_generation && m_running) emit partialReadyShared(shared);
            },
            Qt::QueuedConnection);
    };

    QFuture<Outcome> future = QtConcurrent::run(
        QThreadPool::globalInstance(),
        [scene = std::move(scene), spec = std::move(spec), control = std::move(control)] {
            lowerCurrentThreadToBackground();
            Outcome outcome;
            try {
                outcome.chart = std::make_shared<const StabilityChart>(computeStabilityChart(scene, spec, control));
                // The heat map too, so that the GUI thread only blits it (issue #5).
                if (!control.stop.stop_requested())
                    outcome.cellImage = std::make_shared<const ChartCellImage>(StabilityChartRenderer::buildCellImage(
                        *outcome.chart, ChartRenderOptions::Quantity::FloquetExponent, false));
            } catch (const std::exception& e) {
                outcome.error = QString::fromStdString(e.what());
                if (outcome.error.isEmpty()) outcome.error = QStringLiteral("chart failed");
            }
            return outcome;
        });
    m_inFlight.push_back({generation, future});

    auto* watcher = new QFutureWatcher<Outcome>(this);
    connect(watcher, &QFutureWatcher<Outcome>::finished, this, [this, watcher, generation] {
        const Outcome outcome = watcher->future().result();
        forget(generation);
        watcher->deleteLater();
        deliver(generation, outcome);
    });
    watcher->setFuture(future);
}

void ChartJobRunner::cancel() {
    m_stop.request_stop();
    ++m_generation;
    m_running = false;
}

void ChartJobRunner::deliver(quint64 generation, const Outcome& outcome) {
    if (generation != m_generation || !m_running) return;
    m_running = false;
    if (outcome.error.isEmpty() && outcome.chart) {
        const std::shared_ptr<const StabilityChart> chart = outcome.chart;  // outlives the slots
        emit finished(*chart);
        if (generation == m_generation) emit finishedShared(chart);  // unless a slot restarted
        if (generation == m_generation) emit finishedResult(ChartResult{chart, outcome.cellImage});
    } else if (outcome.error.isEmpty()) {
        emit failed(QStringLiteral("chart failed"));
    } else
        emit failed(outcome.error);
}

void ChartJobRunner::forget(quint64 generation) {
    m_inFlight.removeIf([generation](const Run& run) { return run.generation == generation; });
}

}  // namespace strutt::ui
