#include "strutt/ui/jobs/qt_concurrent_executor.h"

#include <QThread>
#include <QtConcurrent/QtConcurrentMap>
#include <numeric>
#include <vector>

#if defined(__linux__)
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

namespace strutt::ui {

void lowerCurrentThreadToBackground() {
#if defined(__linux__)
    thread_local bool lowered = false;
    if (lowered) return;
    lowered = true;
    // Per-thread nice (Linux: PRIO_PROCESS with a thread id). Raising it needs no privilege;
    // a failure leaves the thread as it was.
    const auto tid = static_cast<id_t>(::syscall(SYS_gettid));
    const int now = ::getpriority(PRIO_PROCESS, tid);
    if (now < kBackgroundNice) (void)::setpriority(PRIO_PROCESS, tid, kBackgroundNice);
#endif
}

QtConcurrentExecutor::QtConcurrentExecutor(int threads) {
    m_pool.setMaxThreadCount(threads > 0 ? threads : QThread::idealThreadCount());
}

QtConcurrentExecutor::~QtConcurrentExecutor() { m_pool.waitForDone(); }

void QtConcurrentExecutor::parallelFor(int count, const std::function<void(int)>& body) {
    if (count <= 0) return;
    std::vector<int> indices(static_cast<std::size_t>(count));
    std::iota(indices.begin(), indices.end(), 0);
    lowerCurrentThreadToBackground();  // the calling thread takes part in the map
    QtConcurrent::blockingMap(&m_pool, indices, [&body](int i) {
        lowerCurrentThreadToBackground();
        body(i);
    });
}

int QtConcurrentExecutor::concurrency() const { return m_pool.maxThreadCount(); }

}  // namespace strutt::ui
