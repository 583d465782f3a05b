#include "app/export_controller.h"

#include <QDir>
#include <QFileInfo>
#include <QLocale>

#include <vector>

#include "app/export_naming.h"
#include "app/print_check.h"
#include "app/print_report_text.h"
#include "app/scan_document.h"
#include "core/error.h"

namespace fp::app {

struct ExportController::Job {
    // Inputs, fixed when the job starts.
    std::shared_ptr<const fp::Volume> volume;
    std::shared_ptr<const fp::SegmentationResult> segmentation;  // the preview's, when it matches the options
    fp::PipelineOptions options;
    QString volume_path;
    QString folder;
    QString explicit_path;
    QString extension;
    fp::SurfaceExtractor extractor;
    std::shared_ptr<const CheckedPrint> checked;  // a current "Check print": written as it is
    // Outputs.
    ExportOutcome outcome;
    fp::TriangleMesh mesh;  // until written
    fp::MeshCheck mesh_check;  // the check stage's, reused by the verify when the file holds exactly this mesh
    bool built = false;
    QString write_error;
};

namespace {

// Writes and verifies the STL or 3MF (by the path's extension), adding the write and verify stages to the outcome.
void writeChecked(const fp::Progress& progress, const QString& path, const fp::TriangleMesh& mesh,
                  const fp::MeshCheck& mesh_check, const std::string& description, ExportOutcome& outcome)
{
    fp::ExportReport report =
        exportFormatOf(path) == ExportFormat::Threemf
            ? fp::exportPrintable3mf(path.toStdString(), mesh, QFileInfo(path).completeBaseName().toStdString(), progress)
            : fp::exportPrintableStl(path.toStdString(), mesh, description, progress, &mesh_check);
    outcome.check = report.check;
    outcome.timings.insert(outcome.timings.end(), report.timings.begin(), report.timings.end());
}

std::string stlDescription(const ExportController::Job& job)
{
    return QFileInfo(job.volume_path).fileName().toStdString() + ", threshold " + std::to_string(*job.options.threshold);
}

}  // namespace

QString ExportOutcome::extractorName() const
{
    return surface.extractor == "gpu" ? QObject::tr("GPU compute shaders") : QObject::tr("CPU reference");
}

QString ExportOutcome::describe() const
{
    const QLocale locale;
    QString extractor_text = extractorName();
    if (!surface.skip_reason.empty())
        extractor_text += QStringLiteral(" (%1)").arg(QString::fromStdString(surface.skip_reason));
    else if (!surface.renderer.empty())
        extractor_text += QStringLiteral(" (%1)").arg(QString::fromStdString(surface.renderer));
    if (!surface.fallback_reason.empty())
        extractor_text += QObject::tr(" — the GPU extractor failed: %1").arg(QString::fromStdString(surface.fallback_reason));
    const SummaryFile file{exportFormatOf(path), QFileInfo(path).size()};
    const QString summary = (printSummaryLines(print, file) + thinPartLines(print, 10)).join(u'\n');
    return QObject::tr("Saved %1\n\n"
                       "%2 triangles; print size %3\n"
                       "Mesh check: %4\n"
                       "Surface extracted by: %5\n"
                       "Stage times:\n%6")
               .arg(QDir::toNativeSeparators(path))
               .arg(locale.toString(static_cast<qlonglong>(check.triangle_count)))
               .arg(printSize())
               .arg(QString::fromStdString(check.summary()))
               .arg(extractor_text)
               .arg(QString::fromStdString(fp::stageTable(timings))) +
           QObject::tr("\nPrint summary:\n%1").arg(summary);
}

QString ExportOutcome::panelText() const
{
    const QLocale locale;
    return QObject::tr("Saved %1\n%2 triangles, %3\n%4")
        .arg(QFileInfo(path).fileName())
        .arg(locale.toString(static_cast<qlonglong>(check.triangle_count)))
        .arg(printSize())
        .arg(check.printable() ? QObject::tr("Closed and printable (1 shell).") : QString::fromStdString(check.problems()));
}

QString ExportOutcome::statusLine() const
{
    const QLocale locale;
    return QObject::tr("Saved %1 — %2 triangles — %3")
        .arg(QDir::toNativeSeparators(path))
        .arg(locale.toString(static_cast<qlonglong>(check.triangle_count)))
        .arg(QString::fromStdString(check.summary()));
}

QString ExportOutcome::printSize() const
{
    return QObject::tr("%1 × %2 × %3 mm")
        .arg(check.max[0] - check.min[0], 0, 'f', 1)
        .arg(check.max[1] - check.min[1], 0, 'f', 1)
        .arg(check.max[2] - check.min[2], 0, 'f', 1);
}

ExportController::ExportController(ScanDocument* document, QObject* parent)
    : QObject(parent), m_document(document), m_folder(defaultExportFolder()), m_task(this)
{
    qRegisterMetaType<fp::app::ExportOutcome>();
    connect(&m_task, &BackgroundTask::progressed, this, &ExportController::progressed);
    connect(&m_task, &BackgroundTask::succeeded, this, &ExportController::onSucceeded);
    connect(&m_task, &BackgroundTask::failed, this, [this](const QString& message, bool) {
        m_job.reset();
        emit failed(message);
    });
    connect(&m_task, &BackgroundTask::cancelled, this, [this] {
        m_job.reset();
        emit cancelled();
    });
}

QString ExportController::nextPath() const
{
    return uniqueExportPath(m_folder, exportFileBase(m_document->path()), exportExtension(m_format));
}

void ExportController::setPrintCheck(const PrintCheck* check)
{
    Q_ASSERT(!m_check);
    m_check = check;
    connect(check, &PrintCheck::progressed, this, [this](const QString& stage, double fraction) {
        if (m_after_check) emit progressed(stage, fraction);
    });
    connect(check, &PrintCheck::finished, this, &ExportController::onCheckEnded);
    connect(check, &PrintCheck::cancelled, this, &ExportController::onCheckEnded);
    connect(check, &PrintCheck::failed, this, [this](const QString& message) {
        if (!m_after_check) return;
        m_after_check.reset();
        emit failed(message);  // the same inputs: the export would fail the same way
    });
}

void ExportController::onCheckEnded()
{
    if (!m_after_check) return;
    const QString path = *std::exchange(m_after_check, std::nullopt);
    if (!m_document->hasVolume()) {
        emit cancelled();
        return;
    }
    // Finished: its mesh is current and is written. Cancelled (from its panel, or for inputs that changed): the
    // export builds the mesh for the inputs as they are now.
    startNow(path);
}

void ExportController::cancel()
{
    if (m_after_check) {
        m_after_check.reset();
        emit cancelled();
        return;
    }
    m_task.cancel();
}

void ExportController::start(const QString& explicit_path)
{
    Q_ASSERT(!running() && m_document->hasVolume());
    m_pending.reset();
    if (m_check && m_check->runningForCurrentInputs()) {
        m_after_check = explicit_path;  // the check is building this very mesh
        return;
    }
    startNow(explicit_path);
}

void ExportController::startNow(const QString& explicit_path)
{
    auto job = std::make_shared<Job>();
    job->volume = m_document->volume();
    job->options = m_document->pipelineOptions();
    job->segmentation = m_document->printSegmentationFor(job->options);
    job->volume_path = m_document->path();
    job->folder = m_folder;
    job->explicit_path = explicit_path;
    job->extension = exportExtension(m_format);
    job->checked = m_check ? m_check->currentResult() : nullptr;
    if (!job->checked) job->extractor = m_extractors.make();
    m_job = job;
    m_task.start([job](const fp::Progress& progress) {
        fp::PrintMesh print;
        if (job->checked) {
            print = job->checked->print;  // a copy: the check keeps its own for the next export
            print.timings.clear();         // this export ran no mesh stage
            job->checked.reset();
            job->segmentation.reset();
            job->outcome.reused_check = true;
        } else {
            print = job->segmentation
                        ? fp::meshPrintMask(*job->volume, *job->segmentation, job->options, progress, job->extractor)
                        : fp::buildPrintMesh(*job->volume, job->options, progress, job->extractor);
            findScanSizeThinParts(print, progress);
        }
        job->outcome.reused_preview_mask = job->segmentation != nullptr;
        job->segmentation.reset();  // the document keeps its own; the worker lets go of the voxels
        job->outcome.volume_path = job->volume_path;
        job->outcome.segmentation = std::move(print.segmentation);
        job->outcome.surface = print.surface;
        job->outcome.timings = std::move(print.timings);
        job->outcome.print = std::move(print.print);
        job->outcome.options = job->options;
        job->mesh = std::move(print.mesh);
        job->mesh_check = print.check;
        job->built = true;
        // Named only now, just before writing, so a file that appeared meanwhile is not replaced.
        job->outcome.path = job->explicit_path.isEmpty()
                                ? uniqueExportPath(job->folder, exportFileBase(job->volume_path), job->extension)
                                : job->explicit_path;
        try {
            writeChecked(progress, job->outcome.path, job->mesh, job->mesh_check, stlDescription(*job),
                         job->outcome);
        } catch (const fp::OutputError& e) {
            job->write_error = QString::fromStdString(e.what());
        }
    });
}

void ExportController::retryWrite(const QString& path)
{
    Q_ASSERT(!running() && m_pending);
    auto job = std::exchange(m_pending, nullptr);
    job->outcome.path = path;
    job->write_error.clear();
    // The stage times of the failed write are dropped; the pipeline's are kept.
    std::erase_if(job->outcome.timings, [](const fp::StageTiming& t) {
        return t.stage == fp::Stage::Write || t.stage == fp::Stage::Verify;
    });
    m_job = job;
    m_task.start([job](const fp::Progress& progress) {
        try {
            writeChecked(progress, job->outcome.path, job->mesh, job->mesh_check, stlDescription(*job),
                         job->outcome);
        } catch (const fp::OutputError& e) {
            job->write_error = QString::fromStdString(e.what());
        }
    });
}

void ExportController::onSucceeded()
{
    const std::shared_ptr<Job> job = std::exchange(m_job, nullptr);
    if (!job) return;
    if (!job->write_error.isEmpty()) {
        m_pending = job;
        const QString path = job->outcome.path, error = job->write_error;  // copies: a retry changes the job
        emit writeFailed(path, error);
        return;
    }
    job->outcome.mesh = std::make_shared<const fp::TriangleMesh>(std::move(job->mesh));
    emit finished(job->outcome);
}

}  // namespace fp::app
