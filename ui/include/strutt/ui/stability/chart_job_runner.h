#pragma once
// Runs computeStabilityChart off the GUI thread and delivers its results on the GUI thread.

#include <QFuture>
#include <QList>
#include <QMetaType>
#include <QObject>
#include <QString>
#include <memory>
#include <stop_token>

#include "strutt/stability/chart.h"
#include "strutt/scene/scene.h"
#include "strutt/ui/stability/stability_chart_renderer.h"

namespace strutt::ui {

class QtConcurrentExecutor;

/// A finished chart with its heat-map image, both made on the worker thread: showing it costs
/// the GUI thread no colour mapping (StabilityChartView::setChart adopts the image).
struct ChartResult {
    std::shared_ptr<const strutt::StabilityChart> chart;
    /// StabilityChartRenderer::buildCellImage(*chart, sigma, no preview fill): the colouring of
    /// a finished chart on the Stability tab.
    std::shared_ptr<const ChartCellImage> cellImage;
};

/// One stability chart job at a time: start() snapshots the scene and spec by value, requests
/// the previous run to stop and runs the new one on QThreadPool::globalInstance() (cells on a
/// QtConcurrentExecutor). Results of superseded or cancelled runs are dropped by a generation
/// counter, so after start() or cancel() only the newest run's signals arrive. Signals are
/// emitted on the thread that owns the runner (the GUI thread). The destructor requests a stop
/// and waits for every run still in flight. GUI thread only.
class ChartJobRunner : public QObject {
    Q_OBJECT

public:
    explicit ChartJobRunner(QObject* parent = nullptr);
    ~ChartJobRunner() override;

    /// Starts a run; an invalid spec or scene ends in failed() (asynchronously).
    void start(strutt::Scene scene, strutt::ChartSpec spec);
    /// Stops the current run; none of its signals is delivered afterwards.
    void cancel();
    /// True from start() until the current run's finished() or failed() (or cancel()).
    [[nodiscard]] bool isRunning() const { return m_running; }
    /// Runs not yet returned from their worker, including superseded and cancelled ones; when 0,
    /// every result has been delivered or dropped.
    [[nodiscard]] int runsInFlight() const { return static_cast<int>(m_inFlight.size()); }
    /// Increases with every start() and cancel().
    [[nodiscard]] quint64 generation() const { return m_generation; }

signals:
    /// The coarse preview of the current run (uncomputed cells have computed = false).
    void partialReady(const strutt::StabilityChart& chart);
    void finished(const strutt::StabilityChart& chart);
    /// The same results, shared (emitted right after partialReady / finished, with the same
    /// chart): keeping the pointer costs no copy of the cells on the GUI thread. Connect to one
    /// of the two forms, not both.
    void partialReadyShared(std::shared_ptr<const strutt::StabilityChart> chart);
    void finishedShared(std::shared_ptr<const strutt::StabilityChart> chart);
    /// The finished chart again (emitted right after finishedShared, same chart) with its cell
    /// image built on the worker.
    void finishedResult(const strutt::ui::ChartResult& result);
    /// Fraction done of the current run, in [0, 1].
    void progress(double fraction);
    void failed(const QString& message);

private:
    struct Outcome {
        std::shared_ptr<const strutt::StabilityChart> chart;  ///< made on the worker thread
        std::shared_ptr<const ChartCellImage> cellImage;      ///< likewise
        QString error;  ///< non-empty: the run threw
    };

    void deliver(quint64 generation, const Outcome& outcome);
    void forget(quint64 generation);

    std::unique_ptr<QtConcurrentExecutor> m_executor;
    std::stop_source m_stop;
    quint64 m_generation = 0;
    bool m_running = false;
    struct Run {
        quint64 generation = 0;
        QFuture<Outcome> future;
    };
    QList<Run> m_inFlight;
};

}  // namespace strutt::ui

Q_DECLARE_METATYPE(strutt::StabilityChart)
Q_DECLARE_METATYPE(std::shared_ptr<const strutt::StabilityChart>)
Q_DECLARE_METATYPE(strutt::ui::ChartResult)
