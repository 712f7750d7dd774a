#include "strutt/ui/jobs/qt_concurrent_executor.h"

#include <QThread>
#include <QtConcurrent/QtConcurrentMap>
#include <numeric>
#include <vector>

namespace strutt::ui {

QtConcurrentExecutor::QtConcurrentExecutor(int threads) {
    m_pool.setMaxThreadCount(threads > 0 ? threads : QThread::idealThreadCount());
}

QtConcurrentExecutor::~QtConcurrentExecutor() { m_pool.waitForDone(); }

void QtConcurrentExecutor::parallelFor(int count, const std::function<void(int)>& body) {
    if (count <= 0) return;
    std::vector<int> indices(static_cast<std::size_t>(count));
    std::iota(indices.begin(), indices.end(), 0);
    QtConcurrent::blockingMap(&m_pool, indices, [&body](int i) { body(i); });
}

int QtConcurrentExecutor::concurrency() const { return m_pool.maxThreadCount(); }

}  // namespace strutt::ui
