#include "app/voxel_source.h"

#include <QFile>

#include <algorithm>

#include "app/background_task.h"
#include "app/scan_document.h"
#include "core/io/volume_reader.h"

namespace fp::app {
namespace {

bool sameFrames(const fp::FrameSelection& a, const fp::FrameSelection& b)
{
    return a.first == b.first && a.averaged == b.averaged;
}

}  // namespace

bool sameSpeckleFilter(const fp::SpeckleFilter& a, const fp::SpeckleFilter& b)
{
    return a.kind == b.kind && (a.kind != fp::SpeckleFilterKind::Gaussian || a.sigma_mm == b.sigma_mm);
}

struct VoxelSource::Result {
    quint64 scan_serial = 0;
    fp::FrameSelection frames;  // asked for
    fp::SpeckleFilter filter;
    std::shared_ptr<const fp::Volume> original;  // null: read the frames asked for
    std::shared_ptr<const fp::Volume> shown;
};

VoxelSource::VoxelSource(ScanDocument* document, QObject* parent)
    : QObject(parent), m_document(document), m_task(new BackgroundTask(this))
{
    connect(document, &ScanDocument::volumeChanged, this, &VoxelSource::onScanOpened);
    connect(m_task, &BackgroundTask::succeeded, this, &VoxelSource::onSucceeded);
    connect(m_task, &BackgroundTask::failed, this, [this](const QString& message, bool) {
        if (m_restart) return;  // a newer request runs next
        backToShown();
        emit failed(message);
    });
    connect(m_task, &BackgroundTask::ended, this, [this] {
        m_result.reset();
        if (std::exchange(m_restart, false)) {
            startNow();
            if (m_task->running()) return;
        }
        emit busyChanged(false);
        emit changed();
    });
}

const std::vector<std::string>& VoxelSource::readerNotes() const
{
    static const std::vector<std::string> kNone;
    return m_original ? m_original->notes : kNone;
}

fp::SpeckleFilter VoxelSource::shownFilter() const { return m_document->speckleFilter(); }

bool VoxelSource::busy() const { return m_task->running(); }

void VoxelSource::onScanOpened()
{
    m_restart = false;
    if (m_task->running()) m_task->cancel();
    ++m_scan_serial;
    m_original = m_document->volume();
    m_frames = m_original ? m_original->frames : fp::FrameSelection{};
    m_want_frames = m_frames;
    m_want_filter = {};
    emit changed();
}

void VoxelSource::setFrame(int64_t frame, int64_t average)
{
    if (!m_original || m_frames.count <= 1) return;
    average = std::clamp<int64_t>(average, 1, m_frames.count);
    frame = std::clamp<int64_t>(frame, 0, m_frames.count - average);
    if (frame == m_want_frames.first && average == m_want_frames.averaged) return;
    m_want_frames.first = frame;
    m_want_frames.averaged = average;
    startOrRestart();
}

void VoxelSource::setFilter(const fp::SpeckleFilter& filter)
{
    if (!m_original || sameSpeckleFilter(filter, m_want_filter)) return;
    m_want_filter = filter;
    startOrRestart();
}

void VoxelSource::cancel()
{
    if (!m_task->running()) return;
    m_restart = false;
    m_task->cancel();
    backToShown();
}

void VoxelSource::startOrRestart()
{
    emit changed();
    if (m_task->running()) {  // the newest request wins: it starts when the cancelled work has ended
        m_restart = true;
        m_task->cancel();
        return;
    }
    startNow();
}

void VoxelSource::startNow()
{
    if (sameFrames(m_want_frames, m_frames) && sameSpeckleFilter(m_want_filter, m_document->speckleFilter())) return;
    auto result = std::make_shared<Result>();
    result->scan_serial = m_scan_serial;
    result->filter = m_want_filter;
    result->frames = m_want_frames;
    if (sameFrames(m_want_frames, m_frames)) result->original = m_original;
    m_result = result;
    fp::ReadOptions options;
    options.frame = m_want_frames.first;
    options.average_frames = m_want_frames.averaged;
    const std::string path = QFile::encodeName(m_document->path()).toStdString();
    m_task->start([result, options, path](const fp::Progress& progress) {
        if (!result->original) result->original = std::make_shared<const fp::Volume>(fp::readVolume(path, options, progress));
        result->shown = result->filter.kind == fp::SpeckleFilterKind::None
                            ? result->original
                            : std::make_shared<const fp::Volume>(fp::applySpeckleFilter(*result->original, result->filter, progress));
    });
    emit busyChanged(true);
}

void VoxelSource::onSucceeded()
{
    const std::shared_ptr<Result> result = std::exchange(m_result, nullptr);
    if (!result || result->scan_serial != m_scan_serial || !m_document->hasVolume()) return;
    // Work that finished as it was cancelled or replaced: what is asked for now wins.
    if (!sameFrames(result->frames, m_want_frames) || !sameSpeckleFilter(result->filter, m_want_filter)) return;
    if (result->original->dims != m_document->volume()->dims) {  // a 4D file's frames share one grid
        backToShown();
        emit failed(tr("That volume has another size than the one shown, so it cannot replace it."));
        return;
    }
    m_original = result->original;
    m_frames = m_original->frames;
    m_document->setVoxels(result->shown, result->filter);
    emit changed();
}

void VoxelSource::backToShown()
{
    m_want_frames = m_frames;
    m_want_filter = m_document->speckleFilter();
    emit changed();
}

}  // namespace fp::app
