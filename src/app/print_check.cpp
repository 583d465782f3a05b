#include "app/print_check.h"

#include "app/scan_document.h"
#include "app/surface_extractor_factory.h"
#include "core/mesh/thin_parts.h"

namespace fp::app {

bool samePrint(const fp::PipelineOptions& a, const fp::PipelineOptions& b)
{
    return fp::sameSegmentationInputs(a, b) && a.smoothing.method == b.smoothing.method &&
           a.smoothing.iterations == b.smoothing.iterations && a.smoothing.lambda == b.smoothing.lambda &&
           a.smoothing.mu == b.smoothing.mu && a.print_size_mm == b.print_size_mm && a.cut_plane == b.cut_plane &&
           a.max_triangles == b.max_triangles && a.max_decimation_error == b.max_decimation_error;
}

void findScanSizeThinParts(fp::PrintMesh& print, const fp::Progress& progress)
{
    if (print.print.thin_parts_checked || print.mesh.empty()) return;
    fp::StageClock clock(print.timings);
    for (const fp::ThinPart& part : fp::findThinParts(print.mesh, fp::PrintOptions{}.thin_parts, progress))
        print.print.thin_parts.push_back({part, part.centroid_mm});
    print.print.thin_parts_checked = true;
    clock.finish(fp::Stage::Frame);  // the search reports progress as the frame stage: its time is counted there
}

struct PrintCheck::Job {
    std::shared_ptr<const fp::Volume> volume;
    std::shared_ptr<const fp::SegmentationResult> segmentation;
    fp::SurfaceExtractor extractor;
    std::shared_ptr<CheckedPrint> result;
};

PrintCheck::PrintCheck(ScanDocument* document, const SurfaceExtractorFactory& extractors, QObject* parent)
    : QObject(parent), m_document(document), m_extractors(extractors), m_task(this)
{
    connect(&m_task, &BackgroundTask::progressed, this, &PrintCheck::progressed);
    connect(&m_task, &BackgroundTask::succeeded, this, [this] {
        const std::shared_ptr<Job> job = std::exchange(m_job, nullptr);
        if (!job) return;
        m_result = job->result;
        emit finished();
    });
    connect(&m_task, &BackgroundTask::failed, this, [this](const QString& message, bool) {
        m_job.reset();
        emit failed(message);
    });
    connect(&m_task, &BackgroundTask::cancelled, this, [this] {
        m_job.reset();
        emit cancelled();
    });
    connect(document, &ScanDocument::volumeChanged, this, [this] {
        m_task.cancel();
        m_result.reset();
    });
}

void PrintCheck::start()
{
    Q_ASSERT(!running() && m_document->hasVolume());
    auto job = std::make_shared<Job>();
    job->volume = m_document->volume();
    job->result = std::make_shared<CheckedPrint>();
    job->result->volume_generation = m_document->volumeGeneration();
    job->result->options = m_document->pipelineOptions();
    job->segmentation = m_document->printSegmentationFor(job->result->options);
    job->extractor = m_extractors.make();
    m_job = job;
    m_task.start([job](const fp::Progress& progress) {
        const fp::PipelineOptions& options = job->result->options;
        job->result->print =
            job->segmentation ? fp::meshPrintMask(*job->volume, *job->segmentation, options, progress, job->extractor)
                              : fp::buildPrintMesh(*job->volume, options, progress, job->extractor);
        job->segmentation.reset();
        findScanSizeThinParts(job->result->print, progress);
    });
    emit started();
}

bool PrintCheck::forCurrentInputs(const CheckedPrint& print) const
{
    return m_document->hasVolume() && print.volume_generation == m_document->volumeGeneration() &&
           samePrint(print.options, m_document->pipelineOptions());
}

bool PrintCheck::runningForCurrentInputs() const { return running() && m_job && forCurrentInputs(*m_job->result); }

std::shared_ptr<const CheckedPrint> PrintCheck::currentResult() const
{
    return m_result && forCurrentInputs(*m_result) ? m_result : nullptr;
}

}  // namespace fp::app
