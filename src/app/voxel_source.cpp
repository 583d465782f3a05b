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

// Same voxel positions in space: the crop box, cuts and cursor of one mean the same for the other.
bool sameGrid(const fp::Volume& a, const fp::Volume& b)
{
    return a.dims == b.dims && a.spacing == b.spacing && a.origin == b.origin && a.direction == b.direction;
}

const fp::ChoiceList kNoChoice;

// True when the reader read the option described by line (empty: none was named).
bool sameChoice(const fp::ChoiceList& read, const std::string& line)
{
    if (line.empty()) return true;
    return !read.options.empty() && read.options[static_cast<size_t>(read.chosen)] == line;
}

}  // namespace

bool sameSpeckleFilter(const fp::SpeckleFilter& a, const fp::SpeckleFilter& b)
{
    return a.kind == b.kind && (a.kind != fp::SpeckleFilterKind::Gaussian || a.sigma_mm == b.sigma_mm);
}

struct VoxelSource::Result {
    quint64 scan_serial = 0;
    fp::FrameSelection frames;  // asked for
    int64_t series = 0;
    int64_t volume = 0;  // -1: the reader's default
    std::string series_line;  // the reader's line for the series asked for (empty: none named)
    std::string volume_line;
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

const fp::ChoiceList& VoxelSource::seriesChoices() const { return m_original ? m_original->series : kNoChoice; }

const fp::ChoiceList& VoxelSource::volumeChoices() const { return m_original ? m_original->volumes : kNoChoice; }

fp::SpeckleFilter VoxelSource::shownFilter() const { return m_document->speckleFilter(); }

bool VoxelSource::busy() const { return m_task->running(); }

void VoxelSource::onScanOpened()
{
    if (m_installing) return;  // another series or volume of the open scan, installed by install()
    m_restart = false;
    if (m_task->running()) m_task->cancel();
    ++m_scan_serial;
    m_original = m_document->volume();
    m_frames = m_original ? m_original->frames : fp::FrameSelection{};
    m_want_frames = m_frames;
    m_want_filter = {};
    m_want_series = seriesChoices().chosen;
    m_want_volume = volumeChoices().chosen;
    emit changed();
}

void VoxelSource::setSeries(int64_t index)
{
    if (index < 0 || index >= static_cast<int64_t>(seriesChoices().options.size()) || index == m_want_series) return;
    m_want_series = index;
    if (index == seriesChoices().chosen) {  // back to the one shown
        m_want_volume = volumeChoices().chosen;
        m_want_frames = m_frames;
    } else {
        m_want_volume = -1;
        m_want_frames.first = 0;
        m_want_frames.averaged = 1;
    }
    startOrRestart();
}

void VoxelSource::setVolume(int64_t index)
{
    // The volumes listed are those of the series shown: none to choose while another series is asked for.
    if (m_want_series != seriesChoices().chosen) return;
    if (index < 0 || index >= static_cast<int64_t>(volumeChoices().options.size()) || index == m_want_volume) return;
    m_want_volume = index;
    m_want_frames.first = 0;
    m_want_frames.averaged = 1;
    startOrRestart();
}

bool VoxelSource::wantsShownChoice() const
{
    return m_want_series == seriesChoices().chosen && m_want_volume == volumeChoices().chosen;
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
    const bool same_voxels = sameFrames(m_want_frames, m_frames) && wantsShownChoice();
    if (same_voxels && sameSpeckleFilter(m_want_filter, m_document->speckleFilter())) return;
    auto result = std::make_shared<Result>();
    result->scan_serial = m_scan_serial;
    result->filter = m_want_filter;
    result->frames = m_want_frames;
    result->series = m_want_series;
    result->volume = m_want_volume;
    if (same_voxels) result->original = m_original;
    m_result = result;
    fp::ReadOptions options;
    options.frame = m_want_frames.first;
    options.average_frames = m_want_frames.averaged;
    // Every read names the series and volume shown or asked for: the reader's default may be another one.
    if (!seriesChoices().options.empty()) {
        options.series = m_want_series;
        result->series_line = seriesChoices().options[static_cast<size_t>(m_want_series)];
    }
    if (m_want_volume >= 0 && !volumeChoices().options.empty()) {
        options.volume = m_want_volume;
        result->volume_line = volumeChoices().options[static_cast<size_t>(m_want_volume)];
    }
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
    if (!sameFrames(result->frames, m_want_frames) || !sameSpeckleFilter(result->filter, m_want_filter) ||
        result->series != m_want_series || result->volume != m_want_volume)
        return;
    // The series and volumes are named by index: a folder changed since it was opened may list others at it.
    if (!sameChoice(result->original->series, result->series_line) || !sameChoice(result->original->volumes, result->volume_line)) {
        backToShown();
        emit failed(tr("The folder or file has changed since it was opened; open it again to choose from what it holds now."));
        return;
    }
    const bool other_choice = !wantsShownChoice();
    if (!other_choice && result->original->dims != m_document->volume()->dims) {  // a 4D file's frames share one grid
        backToShown();
        emit failed(tr("That volume has another size than the one shown, so it cannot replace it."));
        return;
    }
    if (other_choice) emit aboutToReplaceScan();
    install(*result);
    if (other_choice) emit scanReplaced();
    emit changed();
}

void VoxelSource::install(const Result& result)
{
    m_original = result.original;
    m_frames = m_original->frames;
    m_want_frames = m_frames;
    m_want_series = seriesChoices().chosen;
    m_want_volume = volumeChoices().chosen;
    if (sameGrid(*result.shown, *m_document->volume())) {
        m_document->setVoxels(result.shown, result.filter);
        return;
    }
    // Another grid: what was placed on the old one cannot carry over, but the threshold chosen stays.
    const int threshold = m_document->threshold();
    const QString path = m_document->path();
    m_installing = true;
    m_document->setVolume(path, result.shown, result.filter);
    m_installing = false;
    m_document->setThreshold(threshold);
}

void VoxelSource::backToShown()
{
    m_want_frames = m_frames;
    m_want_filter = m_document->speckleFilter();
    m_want_series = seriesChoices().chosen;
    m_want_volume = volumeChoices().chosen;
    emit changed();
}

}  // namespace fp::app
