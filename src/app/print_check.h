#pragma once
// "Check print": the mesh stages of an export (fp::buildPrintMesh, or fp::meshPrintMask on the preview's
// mask) run on a worker without writing, so the print summary, the support estimate and the thin parts are
// known before the user saves. The result is kept with the inputs it was made for; an export with the same
// inputs writes it instead of building the mesh again.
#include <QObject>
#include <QString>

#include <memory>

#include "app/background_task.h"
#include "core/pipeline.h"

namespace fp::app {

class ScanDocument;
class SurfaceExtractorFactory;

/// Whether two exports with these options give the same print (same mask, smoothing, cut, size, decimation).
bool samePrint(const fp::PipelineOptions& a, const fp::PipelineOptions& b);

/// At scan size the pipeline leaves the mesh in the scan's frame and skips the thin-part search; the mesh is
/// then printed as it is, so search it there (limits in printed mm, which are the scan's). No-op when the
/// pipeline searched already. Throws CancelledError.
void findScanSizeThinParts(fp::PrintMesh& print, const fp::Progress& progress);

/// A checked print and what it was made from.
struct CheckedPrint {
    quint64 volume_generation = 0;
    fp::PipelineOptions options;
    fp::PrintMesh print;  ///< mesh in the frame it will be written in; segmentation without its mask
};

class PrintCheck : public QObject {
    Q_OBJECT
public:
    /// extractors must outlive this object (the ExportController's).
    PrintCheck(ScanDocument* document, const SurfaceExtractorFactory& extractors, QObject* parent = nullptr);

    bool running() const { return m_task.running(); }
    /// Running, for the document's current volume and options (its result will be current when it ends).
    bool runningForCurrentInputs() const;
    /// Checks the document's print with its current options (emits started()). Precondition: !running() and a
    /// volume is loaded.
    void start();
    void cancel() { m_task.cancel(); }
    /// The last check, or null before one (and after another scan is opened).
    std::shared_ptr<const CheckedPrint> result() const { return m_result; }
    /// The last check when it was made for the document's current volume and options; else null.
    std::shared_ptr<const CheckedPrint> currentResult() const;

signals:
    /// A check began (asked for, or by AutomaticPrintCheck).
    void started();
    void progressed(const QString& stage, double fraction);
    void finished();
    /// The pipeline refused (nothing to print, the cut plane misses the model) or a worker error.
    void failed(const QString& message);
    void cancelled();

private:
    /// print was made for the document's current volume and options.
    bool forCurrentInputs(const CheckedPrint& print) const;

    struct Job;
    ScanDocument* m_document;
    const SurfaceExtractorFactory& m_extractors;
    std::shared_ptr<Job> m_job;
    std::shared_ptr<const CheckedPrint> m_result;
    BackgroundTask m_task;  // last: destroyed first
};

}  // namespace fp::app
