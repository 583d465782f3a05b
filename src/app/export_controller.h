#pragma once
// The export: fp::buildPrintMesh then fp::exportPrintableStl (or fp::exportPrintable3mf) on a worker thread, with
// per-stage progress and Cancel; the mesh of a current "Check print" is written without building it again, and
// an export asked for while a check of the same inputs runs waits for that check (its progress shown) instead.
// The file goes into folder() under a name from the volume that is not taken yet (scan.stl, scan-2.stl);
// a cancelled export leaves no file. When writing fails (folder not writable, disk full) the mesh is kept so
// the front end can offer Save As and write it elsewhere without recomputing.
#include <QObject>
#include <QString>

#include <memory>
#include <optional>
#include <vector>

#include "app/background_task.h"
#include "app/export_naming.h"
#include "app/surface_extractor_factory.h"
#include "core/pipeline.h"

namespace fp::app {

class PrintCheck;
class ScanDocument;

struct ExportOutcome {
    QString path;                 ///< the STL written
    QString volume_path;
    std::shared_ptr<const fp::TriangleMesh> mesh;
    fp::SegmentationResult segmentation;  ///< mask released; reports only
    bool reused_preview_mask = false;     ///< the preview's segmentation was meshed; no segmentation stage ran
    fp::MeshCheck check;          ///< of the file as a slicer reads it
    fp::SurfaceReport surface;    ///< what extracted the surface
    fp::StageTimings timings;     ///< every stage this export ran, write and verify included
    fp::PrintReport print;        ///< base, frame, support, thin parts, summary of the mesh written
    fp::PipelineOptions options;  ///< what it was made with
    bool reused_check = false;    ///< the mesh of "Check print" was written; no mesh stage ran

    /// Several lines for the result message: path, triangles, print size, mesh check, extractor, stage times.
    QString describe() const;
    /// A few short lines for the side panel: file name, triangles, print size, whether it is printable.
    QString panelText() const;
    /// One line for the status bar: path, triangles, mesh check.
    QString statusLine() const;
    /// "GPU compute shaders" or "CPU reference".
    QString extractorName() const;
    /// The bounding box of the file's mesh: "89.5 × 88.1 × 133.6 mm".
    QString printSize() const;
};

class ExportController : public QObject {
    Q_OBJECT
public:
    ExportController(ScanDocument* document, QObject* parent = nullptr);

    /// Where exports go; starts as defaultExportFolder().
    QString folder() const { return m_folder; }
    void setFolder(const QString& folder) { m_folder = folder; }
    /// The path the next export into folder() would get (for Save As suggestions).
    QString nextPath() const;
    /// The format exports into folder() are written in (a Save As path's extension decides for itself).
    ExportFormat format() const { return m_format; }
    void setFormat(ExportFormat format)
    {
        m_format = format;
        emit formatChanged(format);
    }
    /// Where a checked print comes from: an export whose inputs match its current result writes that mesh, and
    /// one started while it checks the current inputs waits for it. check must outlive this object.
    void setPrintCheck(const PrintCheck* check);

    /// Exporting, or waiting for the print check to end.
    bool running() const { return m_task.running() || m_after_check.has_value(); }
    /// Waiting for the print check of the current inputs (the export then writes its mesh).
    bool waitingForCheck() const { return m_after_check.has_value(); }
    /// Exports the document's volume with its current options: into folder() under a new name, or, given
    /// explicit_path (a Save As choice), exactly there. Meshes the preview's segmentation when the document has
    /// one for these options, else segments first. Precondition: !running() and a volume is loaded.
    void start(const QString& explicit_path = {});
    /// Writes the mesh kept from the last failed write to path. Precondition: canRetryWrite().
    void retryWrite(const QString& path);
    bool canRetryWrite() const { return m_pending != nullptr; }
    /// Stops the export (an export waiting for the check stops waiting; the check itself goes on).
    void cancel();
    /// The extractor choice (tests force the CPU path through $FETALPRINT_EXTRACTOR before construction).
    const SurfaceExtractorFactory& extractors() const { return m_extractors; }

signals:
    void progressed(const QString& stage, double fraction);
    void finished(const fp::app::ExportOutcome& outcome);
    /// The pipeline refused (nothing above the threshold, the mesh failed its check) or a worker error.
    void failed(const QString& message);
    /// The mesh is ready but could not be written to path; canRetryWrite() is true.
    void writeFailed(const QString& path, const QString& message);
    void cancelled();
    /// setFormat() chose the format of the next export.
    void formatChanged(fp::app::ExportFormat format);

public:
    struct Job;  // one export's inputs and outputs, shared with its worker

private:
    void onSucceeded();
    void startNow(const QString& explicit_path);
    void onCheckEnded();

    ScanDocument* m_document;
    QString m_folder;
    ExportFormat m_format = ExportFormat::Stl;
    const PrintCheck* m_check = nullptr;
    SurfaceExtractorFactory m_extractors;
    std::shared_ptr<Job> m_job;      // the running job
    std::shared_ptr<Job> m_pending;  // a built mesh whose write failed
    std::optional<QString> m_after_check;  // start()'s explicit path, while waiting for the print check
    BackgroundTask m_task;           // last: destroyed first, so the worker never outlives what it uses
};

}  // namespace fp::app

Q_DECLARE_METATYPE(fp::app::ExportOutcome)
