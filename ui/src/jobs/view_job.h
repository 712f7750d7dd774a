#pragma once
// One background computation at a time for a result view (QtConcurrent on the global thread
// pool, QFutureWatcher back on the GUI thread) with a generation-based stale-result guard: after
// start() or cancel() only the newest run's result reaches `done`. The core functions the views
// run (simulateResponse, computeWorkPrecision) take no stop token, so a cancelled or superseded
// run finishes in the background and its result is dropped; the work lambda owns copies of its
// inputs and never touches the view. GUI thread only.

#include <QFutureWatcher>
#include <QObject>
#include <QString>
#include <QThreadPool>
#include <QtConcurrent/QtConcurrentRun>
#include <exception>
#include <functional>
#include <optional>
#include <utility>

#include "strutt/ui/jobs/qt_concurrent_executor.h"

namespace strutt::ui::detail {

template <class Result>
class ViewJob {
public:
    struct Outcome {
        std::optional<Result> result;
        QString error;  ///< non-empty: the work threw
    };

    /// context: the view; it owns this object and the watchers (results die with it).
    explicit ViewJob(QObject* context) : m_context(context) {}
    ViewJob(const ViewJob&) = delete;
    ViewJob& operator=(const ViewJob&) = delete;

    /// Runs work() (-> Result, may throw) in the background; done(outcome) on the GUI thread
    /// unless superseded or cancelled first. Returns the run's generation.
    quint64 start(std::function<Result()> work, std::function<void(const Outcome&)> done) {
        const quint64 generation = ++m_generation;
        m_running = true;
        ++m_inFlight;
        QFuture<Outcome> future = QtConcurrent::run(QThreadPool::globalInstance(), [work = std::move(work)] {
            lowerCurrentThreadToBackground();
            Outcome outcome;
            try {
                outcome.result = work();
            } catch (const std::exception& e) {
                outcome.error = QString::fromStdString(e.what());
                if (outcome.error.isEmpty()) outcome.error = QStringLiteral("computation failed");
            } catch (...) {
                outcome.error = QStringLiteral("computation failed");
            }
            return outcome;
        });
        auto* watcher = new QFutureWatcher<Outcome>(m_context);
        QObject::connect(watcher, &QFutureWatcher<Outcome>::finished, m_context,
                         [this, watcher, generation, done = std::move(done)] {
                             const Outcome outcome = watcher->future().result();
                             watcher->deleteLater();
                             --m_inFlight;
                             if (generation != m_generation || !m_running) return;
                             m_running = false;
                             done(outcome);
                         });
        watcher->setFuture(future);
        return generation;
    }

    /// Drops the current run's result (it still finishes in the background).
    void cancel() {
        ++m_generation;
        m_running = false;
    }
    [[nodiscard]] bool isRunning() const { return m_running; }
    [[nodiscard]] quint64 generation() const { return m_generation; }
    /// Runs whose worker has not returned yet (superseded and cancelled ones included).
    [[nodiscard]] int inFlight() const { return m_inFlight; }

private:
    QObject* m_context;
    quint64 m_generation = 0;
    bool m_running = false;
    int m_inFlight = 0;
};

}  // namespace strutt::ui::detail
