#include "app/background_task.h"

#include <QMetaObject>
#include <QPointer>
#include <QTimer>
#include <QtConcurrent/QtConcurrentRun>

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cerrno>
#include <new>

#include "core/error.h"

namespace fp::app {

enum class Outcome { Succeeded, Failed, InputFailed, Cancelled };

namespace {

// The core's stages use every core; the GUI thread must still win them when it has work (painting, input), so
// workers run at a lower scheduling priority. On Linux the nice value is per thread and the threads the core
// starts inherit it. Background pool threads only ever run such work, so the value is never raised again.
void lowerThisThreadsPriority()
{
    constexpr int kWorkerNice = 10;
    const auto tid = static_cast<id_t>(::syscall(SYS_gettid));
    errno = 0;
    const int current = ::getpriority(PRIO_PROCESS, tid);
    if (errno == 0 && current < kWorkerNice) ::setpriority(PRIO_PROCESS, tid, kWorkerNice);
}

}  // namespace

struct BackgroundTask::Shared {
    std::atomic<bool> cancel{false};
    std::mutex mutex;
    QString stage;        // latest report, guarded by mutex
    double fraction = 0.0;
    bool delivery_pending = false;  // a delivery is queued or the GUI is in its quiet interval after one
    bool newer_report = false;      // a report arrived during the quiet interval
    Outcome outcome = Outcome::Succeeded;
    QString message;
};

BackgroundTask::BackgroundTask(QObject* parent) : QObject(parent)
{
    connect(&m_watcher, &QFutureWatcher<void>::finished, this, &BackgroundTask::onFinished);
}

BackgroundTask::~BackgroundTask()
{
    if (m_shared) m_shared->cancel.store(true);
    m_watcher.waitForFinished();
}

void BackgroundTask::start(Work work)
{
    Q_ASSERT(!m_running);
    m_running = true;
    auto shared = std::make_shared<Shared>();
    m_shared = shared;
    QPointer<BackgroundTask> self(this);
    fp::Progress progress;
    progress.cancel = &shared->cancel;
    progress.on_progress = [shared, self](std::string_view stage, double fraction) {
        std::lock_guard lock(shared->mutex);
        shared->stage = QString::fromUtf8(stage.data(), static_cast<qsizetype>(stage.size()));
        shared->fraction = fraction;
        if (shared->delivery_pending) {
            shared->newer_report = true;
            return;
        }
        shared->delivery_pending = true;
        QMetaObject::invokeMethod(
            self.data(), [self, shared] { if (self) self->deliverProgress(shared); }, Qt::QueuedConnection);
    };
    m_watcher.setFuture(QtConcurrent::run([shared, progress, work = std::move(work)] {
        lowerThisThreadsPriority();
        try {
            work(progress);
            shared->outcome = Outcome::Succeeded;
        } catch (const fp::CancelledError&) {
            shared->outcome = Outcome::Cancelled;
        } catch (const fp::InputError& e) {
            shared->outcome = Outcome::InputFailed;
            shared->message = QString::fromStdString(e.what());
        } catch (const std::bad_alloc&) {
            shared->outcome = Outcome::Failed;
            shared->message = QStringLiteral("not enough memory for this volume");
        } catch (const std::exception& e) {
            shared->outcome = Outcome::Failed;
            shared->message = QString::fromStdString(e.what());
        }
    }));
}

void BackgroundTask::cancel()
{
    if (m_running && m_shared) m_shared->cancel.store(true);
}

void BackgroundTask::waitForFinished() { m_watcher.waitForFinished(); }

void BackgroundTask::deliverProgress(const std::shared_ptr<Shared>& shared)
{
    if (shared != m_shared) return;  // a report from work that has already ended
    QString stage;
    double fraction = 0.0;
    {
        std::lock_guard lock(shared->mutex);
        stage = shared->stage;
        fraction = shared->fraction;
        shared->newer_report = false;
    }
    emit progressed(stage, fraction);
    // At most one delivery per interval: each can repaint the window, which is slow on a software renderer, and
    // back-to-back deliveries would starve the GUI's timers and input.
    QTimer::singleShot(kProgressIntervalMs, this, [this, shared] {
        bool deliver_again = false;
        {
            std::lock_guard lock(shared->mutex);
            deliver_again = shared->newer_report;
            if (!deliver_again) shared->delivery_pending = false;
        }
        if (deliver_again) deliverProgress(shared);
    });
}

void BackgroundTask::onFinished()
{
    if (!m_running) return;
    const std::shared_ptr<Shared> shared = std::exchange(m_shared, nullptr);
    m_running = false;
    switch (shared->outcome) {
    case Outcome::Succeeded: emit succeeded(); break;
    case Outcome::Cancelled: emit cancelled(); break;
    case Outcome::InputFailed: emit failed(shared->message, true); break;
    case Outcome::Failed: emit failed(shared->message, false); break;
    }
    emit ended();
}

}  // namespace fp::app
