#pragma once
// One core call run off the GUI thread with a cancel flag and coalesced progress; every signal arrives on the
// GUI thread. The document and controllers own one task per kind of work (load, print-mask preview, export).
#include <QFutureWatcher>
#include <QObject>
#include <QString>

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>

#include "core/progress.h"

namespace fp::app {

class BackgroundTask : public QObject {
    Q_OBJECT
public:
    /// The work: runs on a pool thread, reports through the given Progress, returns normally or throws.
    using Work = std::function<void(const fp::Progress&)>;

    explicit BackgroundTask(QObject* parent = nullptr);
    /// Cancels the work and waits for it, so nothing it captured outlives the owner.
    ~BackgroundTask() override;

    /// Starts the work. Precondition: !running().
    void start(Work work);
    /// Asks the running work to stop at its next progress report (it then emits cancelled()).
    void cancel();
    bool running() const { return m_running; }

    /// progressed() is emitted at most once per this interval (the latest report wins).
    static constexpr int kProgressIntervalMs = 30;
    /// Blocks until the work ends (tests, shutdown); signals still arrive through the event loop.
    void waitForFinished();

signals:
    /// The stage the work is in and how far through it (0..1); coalesced, so intermediate values may be skipped.
    void progressed(const QString& stage, double fraction);
    void succeeded();
    /// The work threw: message is the exception's one-line what(); input_error: it was an fp::InputError.
    void failed(const QString& message, bool input_error);
    void cancelled();
    /// After succeeded(), failed() or cancelled(): the task can be started again.
    void ended();

private:
    struct Shared;  // what the pool thread and the GUI thread both touch
    void deliverProgress(const std::shared_ptr<Shared>& shared);
    void onFinished();

    QFutureWatcher<void> m_watcher;
    std::shared_ptr<Shared> m_shared;
    bool m_running = false;
};

}  // namespace fp::app
