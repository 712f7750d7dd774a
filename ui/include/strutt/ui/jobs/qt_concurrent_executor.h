#pragma once
// strutt::Executor on a Qt thread pool, for core analyses started from the GUI.

#include <QThreadPool>

#include "strutt/run/executor.h"

namespace strutt::ui {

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
