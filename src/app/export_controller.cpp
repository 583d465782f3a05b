#include "app/export_controller.h"

#include <QDir>
#include <QFileInfo>
#include <QLocale>

#include <chrono>
#include <vector>

#include "app/export_naming.h"
#include "app/scan_document.h"
#include "core/error.h"

namespace fp::app {

struct ExportController::Job {
    // Inputs, fixed when the job starts.
    std::shared_ptr<const fp::Volume> volume;
    fp::PipelineOptions options;
    QString volume_path;
    QString folder;
    QString explicit_path;
    fp::SurfaceExtractor extractor;
    // Outputs.
    ExportOutcome outcome;
    fp::TriangleMesh mesh;  // until written
    bool built = false;
    QString write_error;
};

namespace {

using Clock = std::chrono::steady_clock;

// Times the "write" and "verify" stages of exportPrintableStl by when their first reports arrive.
void writeTimed(const fp::Progress& progress, const QString& path,
                const fp::TriangleMesh& mesh, const std::string& description, ExportOutcome& outcome)
{
    std::vector<fp::StageTiming> stages;
    Clock::time_point stage_start = Clock::now();
    auto close_stage = [&] {
        if (!stages.empty())
            stages.back().seconds = std::chrono::duration<double>(Clock::now() - stage_start).count();
    };
    fp::Progress timed = progress;
    timed.on_progress = [&](std::string_view stage, double fraction) {
        if (stages.empty() || stages.back().stage != stage) {
            close_stage();
            stages.push_back({std::string(stage), 0.0});
            stage_start = Clock::now();
        }
        if (progress.on_progress) progress.on_progress(stage, fraction);
    };
    timed.report("write", 0.0);
    outcome.check = fp::exportPrintableStl(path.toStdString(), mesh, description, timed);
    close_stage();
    outcome.timings.insert(outcome.timings.end(), stages.begin(), stages.end());
}

std::string stlDescription(const ExportController::Job& job)
{
    return QFileInfo(job.volume_path).fileName().toStdString() + ", threshold " + std::to_string(*job.options.threshold);
}

QString stageList(const std::vector<fp::StageTiming>& timings)
{
    QStringList parts;
    double total = 0;
    for (const auto& t : timings) {
        parts << QStringLiteral("%1 %2 s").arg(QString::fromStdString(t.stage)).arg(t.seconds, 0, 'f', 2);
        total += t.seconds;
    }
    return QObject::tr("%1; total %2 s").arg(parts.join(QStringLiteral(", "))).arg(total, 0, 'f', 1);
}

}  // namespace

QString ExportOutcome::extractorName() const
{
    return extractor.name == "gpu" ? QObject::tr("GPU compute shaders") : QObject::tr("CPU reference");
}

QString ExportOutcome::describe() const
{
    const QLocale locale;
    QString extractor_text = extractorName();
    if (!extractor.skip_reason.empty())
        extractor_text += QStringLiteral(" (%1)").arg(QString::fromStdString(extractor.skip_reason));
    else if (!extractor.renderer.empty())
        extractor_text += QStringLiteral(" (%1)").arg(QString::fromStdString(extractor.renderer));
    if (!extractor.fallback_reason.empty())
        extractor_text += QObject::tr(" — the GPU extractor failed: %1").arg(QString::fromStdString(extractor.fallback_reason));
    return QObject::tr("Saved %1\n\n"
                       "%2 triangles; print size %3\n"
                       "Mesh check: %4\n"
                       "Surface extracted by: %5\n"
                       "Stage times: %6")
        .arg(QDir::toNativeSeparators(path))
        .arg(locale.toString(static_cast<qlonglong>(check.triangle_count)))
        .arg(printSize())
        .arg(QString::fromStdString(check.summary()))
        .arg(extractor_text)
        .arg(stageList(timings));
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
    return uniqueExportPath(m_folder, exportFileBase(m_document->path()));
}

void ExportController::start(const QString& explicit_path)
{
    Q_ASSERT(!running() && m_document->hasVolume());
    m_pending.reset();
    auto job = std::make_shared<Job>();
    job->volume = m_document->volume();
    job->options = m_document->pipelineOptions();
    job->volume_path = m_document->path();
    job->folder = m_folder;
    job->explicit_path = explicit_path;
    auto run = std::make_shared<ExtractorRun>();
    job->extractor = m_extractors.make(run);
    m_job = job;
    m_task.start([job, run](const fp::Progress& progress) {
        fp::PrintMesh print = fp::buildPrintMesh(*job->volume, job->options, progress, job->extractor, "gpu");
        print.segmentation.mask = {};  // the export keeps reports, not the voxels
        job->outcome.volume_path = job->volume_path;
        job->outcome.segmentation = std::move(print.segmentation);
        job->outcome.extractor = *run;
        job->outcome.timings = std::move(print.timings);
        job->mesh = std::move(print.mesh);
        job->built = true;
        // Named only now, just before writing, so a file that appeared meanwhile is not replaced.
        job->outcome.path = job->explicit_path.isEmpty()
                                ? uniqueExportPath(job->folder, exportFileBase(job->volume_path))
                                : job->explicit_path;
        try {
            writeTimed(progress, job->outcome.path, job->mesh, stlDescription(*job), job->outcome);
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
    std::erase_if(job->outcome.timings, [](const fp::StageTiming& t) { return t.stage == "write" || t.stage == "verify"; });
    m_job = job;
    m_task.start([job](const fp::Progress& progress) {
        try {
            writeTimed(progress, job->outcome.path, job->mesh, stlDescription(*job), job->outcome);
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
