#pragma once
// strutt::Executor on a Qt thread pool, for core analyses started from the GUI.

#include <QThreadPool>

#include "strutt/run/executor.h"

namespace strutt::ui {

/// The scheduling weight of the computing threads against the GUI thread (issue #14: the
/// event loop keeps its frame while a chart computes on every core). Linux: the nice value of
/// the calling thread is raised to kBackgroundNice, once per thread (threads of the pools are
/// reused, and only background work runs on them); elsewhere nothing. The workers still take
/// every cycle the GUI thread does not use; against other programs they get a smaller share.
inline constexpr int kBackgroundNice = 5;
void lowerCurrentThreadToBackground();

/// Runs parallelFor bodies with QtConcurrent::blockingMap on its own QThreadPool (not the global
/// one, which runs the jobs themselves, so a job waiting for its cells never starves the pool).
/// Thread-safe: several jobs may call parallelFor concurrently.
class QtConcurrentExecutor final : public strutt::Executor {
public:
    /// threads <= 0: QThread::idealThreadCount().
    explicit QtConcurrentExecutor(int threads = 0);
    ~QtConcurrentExecutor() override;

    void parallelFor(int count, const std::function<void(int)>& body) override;
    [[nodiscard]] int concurrency() const override;

private:
    QThreadPool m_pool;
};

}  // namespace strutt::ui
