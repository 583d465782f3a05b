#pragma once
// Where the shown voxels come from, for the open scan: which series of a DICOM folder or archive, which volume of
// an enhanced multi-frame DICOM file, which volume of a 4D file (and how many consecutive ones averaged) and which
// speckle filter. A change re-reads the frame and filters off the GUI thread (progress,
// Cancel; the newest request wins), then installs the result with ScanDocument::setVoxels(), so the slices, the
// "will print" preview and the export all use the filtered voxels. The voxels as read are kept, so "Off" gives
// them back without reading again.
#include <QObject>
#include <QString>

#include <cstdint>
#include <memory>

#include "core/segmentation/speckle_filter.h"
#include "core/volume.h"

namespace fp::app {

class BackgroundTask;
class ScanDocument;

/// True when a and b filter alike (σ compared only for the Gaussian).
bool sameSpeckleFilter(const fp::SpeckleFilter& a, const fp::SpeckleFilter& b);

class VoxelSource : public QObject {
    Q_OBJECT
public:
    explicit VoxelSource(ScanDocument* document, QObject* parent = nullptr);

    /// Volumes in the open file (1 for a 3D file or none open).
    int64_t frameCount() const { return m_frames.count; }
    /// The frame asked for (0-based) and how many consecutive ones from it are averaged; the shown ones once
    /// the work ends.
    int64_t frame() const { return m_want_frames.first; }
    int64_t averagedFrames() const { return m_want_frames.averaged; }
    /// The filter asked for (the shown one once the work ends; ScanDocument::speckleFilter() is the shown one).
    const fp::SpeckleFilter& filter() const { return m_want_filter; }
    /// The frames and the filter of the voxels the document shows.
    const fp::FrameSelection& shownFrames() const { return m_frames; }
    fp::SpeckleFilter shownFilter() const;
    /// The series of the open DICOM folder or archive (empty when it holds one) and the one asked for, an index
    /// into it (the shown one once the work ends).
    const fp::ChoiceList& seriesChoices() const;
    int64_t series() const { return m_want_series; }
    /// The volumes of the open enhanced multi-frame DICOM file (empty when it holds one) and the one asked for
    /// (-1 while another series is read: its reader's default).
    const fp::ChoiceList& volumeChoices() const;
    int64_t volume() const { return m_want_volume; }
    /// The voxels as read, before the filter; null before a scan is open.
    std::shared_ptr<const fp::Volume> original() const { return m_original; }
    /// The file's reader notes (DICOM series chosen, others in the folder, …), one line each.
    const std::vector<std::string>& readerNotes() const;

    bool busy() const;
    BackgroundTask* task() const { return m_task; }

    /// Shows frame (clamped to the file's) averaged over `average` consecutive frames (clamped so they fit).
    /// Ignored for files with a single volume.
    void setFrame(int64_t frame, int64_t average = 1);
    /// Shows series `index` of seriesChoices() (its reader's default volume, the first frame), with the filter.
    /// Ignored when out of range. Another grid is installed as a new scan (ScanDocument::setVolume: cursor, crop,
    /// cuts and base cut reset) but the threshold stays; the same grid like another frame (setVoxels).
    void setSeries(int64_t index);
    /// Shows volume `index` of volumeChoices() (the first frame), as setSeries() does. Ignored when out of range.
    void setVolume(int64_t index);
    void setFilter(const fp::SpeckleFilter& filter);
    /// Stops the work; the voxels shown stay, and the request goes back to them.
    void cancel();

signals:
    /// A new scan was opened, or the request or the shown voxels changed: controls resync.
    void changed();
    /// Another series or volume of the file is about to be installed: the document still shows the previous one.
    void aboutToReplaceScan();
    /// Another series or volume of the file was installed (after volumeChanged() or voxelsChanged()).
    void scanReplaced();
    /// Busy or not any more.
    void busyChanged(bool busy);
    /// Reading or filtering failed: message is the one-line reason; the voxels shown stay.
    void failed(const QString& message);

private:
    struct Result;
    void onScanOpened();
    void startOrRestart();
    void startNow();
    void onSucceeded();
    void backToShown();
    void install(const Result& result);
    bool wantsShownChoice() const;

    ScanDocument* m_document;
    BackgroundTask* m_task;
    std::shared_ptr<const fp::Volume> m_original;  // the shown frame(s) as read
    fp::FrameSelection m_frames;                   // of m_original
    fp::FrameSelection m_want_frames;
    fp::SpeckleFilter m_want_filter;
    int64_t m_want_series = 0;
    int64_t m_want_volume = 0;
    bool m_restart = false;
    bool m_installing = false;  // the document's volumeChanged() is ours: not a scan opened
    quint64 m_scan_serial = 0;  // increases with every scan opened: late results of the previous one are dropped
    std::shared_ptr<Result> m_result;
};

}  // namespace fp::app
