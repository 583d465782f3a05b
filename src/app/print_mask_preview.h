#pragma once
// Computes what will print (fp::segmentPrintMask) in the background once the threshold or connectivity has
// settled, and installs it in the document. A change while it runs cancels the run and starts a fresh one.
#include <QObject>
#include <QTimer>

#include <memory>

#include "app/background_task.h"

namespace fp::app {

class ScanDocument;

class PrintMaskPreview : public QObject {
    Q_OBJECT
public:
    /// How long the threshold must stay put before the mask is computed.
    static constexpr int kSettleMs = 40;

    explicit PrintMaskPreview(ScanDocument* document, QObject* parent = nullptr);

    /// True while waiting for the threshold to settle or computing.
    bool busy() const { return m_settle.isActive() || m_task.running(); }

signals:
    /// A one-line, user-facing description of the preview's state ("Finding what will print…", the result).
    void statusChanged(const QString& text);
    /// Nothing would print with the current inputs; message is the core's one-line reason.
    void failed(const QString& message);
    /// busy() changed to false: the document has a mask (or the inputs give nothing to print).
    void idle();

private:
    struct Result;  // filled on the pool thread, read on the GUI thread after succeeded()
    void schedule();
    void startNow();
    void onSucceeded();
    void onEnded();

    ScanDocument* m_document;
    QTimer m_settle;
    BackgroundTask m_task;
    std::shared_ptr<Result> m_result;
    bool m_restart = false;
};

}  // namespace fp::app
