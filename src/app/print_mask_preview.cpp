#include "app/print_mask_preview.h"

#include "app/scan_document.h"
#include "app/user_messages.h"

namespace fp::app {
namespace {

QString describe(const PrintMaskSummary& s, const fp::Volume& volume)
{
    const double voxel_mm3 = volume.spacing[0] * volume.spacing[1] * volume.spacing[2];
    QString text = QObject::tr("Will print one piece of %1 cm³.").arg(s.kept_voxels * voxel_mm3 / 1000.0, 0, 'f', 1);
    const int64_t others = s.component_count - 1;
    if (others > 0)
        text += QLatin1Char(' ') + QObject::tr("%1 other %2 above the threshold left out (%3 cm³).")
                                       .arg(others)
                                       .arg(others == 1 ? QObject::tr("piece") : QObject::tr("pieces"))
                                       .arg(s.discarded_voxels * voxel_mm3 / 1000.0, 0, 'f', 1);
    if (s.region_removed_voxels > 0)
        text += QLatin1Char(' ') + QObject::tr("The crop box and scissors cut away %1 cm³.")
                                       .arg(s.region_removed_voxels * voxel_mm3 / 1000.0, 0, 'f', 1);
    return text;
}

}  // namespace

struct PrintMaskPreview::Result {
    std::shared_ptr<const fp::Volume> volume;
    std::shared_ptr<const fp::SegmentationResult> segmentation;
    PrintMaskSummary summary;
};

PrintMaskPreview::PrintMaskPreview(ScanDocument* document, QObject* parent)
    : QObject(parent), m_document(document), m_task(this)
{
    m_settle.setSingleShot(true);
    m_settle.setInterval(kSettleMs);
    connect(&m_settle, &QTimer::timeout, this, &PrintMaskPreview::startNow);
    connect(&m_task, &BackgroundTask::succeeded, this, &PrintMaskPreview::onSucceeded);
    connect(&m_task, &BackgroundTask::failed, this, [this](const QString& message, bool) {
        emit statusChanged(nothingToPrintReason(message));
        emit failed(message);
    });
    connect(&m_task, &BackgroundTask::ended, this, &PrintMaskPreview::onEnded);
    connect(document, &ScanDocument::volumeChanged, this, &PrintMaskPreview::schedule);
    connect(document, &ScanDocument::voxelsChanged, this, &PrintMaskPreview::schedule);
    connect(document, &ScanDocument::thresholdChanged, this, &PrintMaskPreview::schedule);
    connect(document, &ScanDocument::regionChanged, this, &PrintMaskPreview::schedule);
    connect(document, &ScanDocument::optionsChanged, this, [this] {
        if (!m_document->printMask()) schedule();  // smoothing changes do not drop the mask
    });
}

void PrintMaskPreview::schedule()
{
    if (!m_document->hasVolume()) return;
    if (m_task.running()) {
        m_task.cancel();
        m_restart = true;
    }
    m_settle.start();
    emit statusChanged(tr("Finding what will print…"));
}

void PrintMaskPreview::startNow()
{
    if (m_task.running()) {  // the cancelled run has not ended yet; onEnded() restarts
        m_restart = true;
        return;
    }
    m_restart = false;
    const fp::PipelineOptions options = m_document->pipelineOptions();
    auto result = std::make_shared<Result>();
    result->volume = m_document->volume();
    result->summary.volume_generation = m_document->volumeGeneration();
    result->summary.connectivity = options.connectivity;
    result->summary.options = options;
    result->summary.region_generation = m_document->regionGeneration();
    m_result = result;
    const fp::Histogram histogram = m_document->histogram();  // computed once per volume, not per preview
    m_task.start([result, options, histogram](const fp::Progress& progress) {
        fp::SegmentationResult segmentation = fp::segmentPrintMask(*result->volume, options, progress, &histogram);
        result->summary.threshold = segmentation.threshold;
        result->summary.kept_voxels = segmentation.components.kept_voxels;
        result->summary.component_count = segmentation.components.component_count;
        result->summary.discarded_voxels = segmentation.components.discarded_voxels;
        result->summary.cavity_voxels_filled = segmentation.cavity_voxels_filled;
        result->summary.region_removed_voxels = segmentation.region_removed_voxels;
        result->segmentation = std::make_shared<const fp::SegmentationResult>(std::move(segmentation));
    });
}

void PrintMaskPreview::onSucceeded()
{
    const std::shared_ptr<Result> result = std::exchange(m_result, nullptr);
    if (!result) return;
    m_document->setPrintMask(result->segmentation, result->summary);
    if (m_document->printSegmentationFor(result->summary.options) == result->segmentation) emit statusChanged(describe(result->summary, *result->volume));
}

void PrintMaskPreview::onEnded()
{
    m_result.reset();
    if (m_restart && !m_settle.isActive()) startNow();
    if (!busy()) emit idle();
}

}  // namespace fp::app
