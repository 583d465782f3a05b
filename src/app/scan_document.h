#pragma once
// The document: the loaded volume and everything the views and the export agree on (threshold, pipeline
// options, the cursor that links the three slice views, the print mask once computed, the last exported mesh).
// Views read it and call its setters; it never touches GL or widgets.
#include <QObject>
#include <QString>

#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "app/base_cut.h"
#include "app/print_size.h"
#include "core/binary_mask.h"
#include "core/pipeline.h"
#include "core/segmentation/speckle_filter.h"
#include "core/segmentation/threshold.h"
#include "core/mesh/triangle_mesh.h"
#include "core/volume.h"

namespace fp::app {

/// A voxel index (x, y, z).
using Voxel = std::array<int, 3>;

/// The slice views by the axis their slices are normal to: sagittal slices have constant x, coronal constant y,
/// axial constant z (voxel-grid axes; the direction matrix does not rotate the display).
enum class SliceAxis { Sagittal = 0, Coronal = 1, Axial = 2 };

/// What the print-mask preview computed and for which inputs (so a late result for old inputs is ignored).
struct PrintMaskSummary {
    quint64 volume_generation = 0;
    fp::PipelineOptions options;  ///< what the mask was segmented with (sameSegmentationInputs() decides reuse)
    int threshold = 0;
    fp::Connectivity connectivity = fp::Connectivity::Six;
    int64_t kept_voxels = 0;
    int64_t component_count = 0;
    int64_t discarded_voxels = 0;
    int64_t cavity_voxels_filled = 0;
    quint64 region_generation = 0;  ///< ScanDocument::regionGeneration() of the crop and cuts it honours
    int64_t region_removed_voxels = 0;  ///< voxels at or above the threshold the crop and cuts removed
};

class ScanDocument : public QObject {
    Q_OBJECT
public:
    explicit ScanDocument(QObject* parent = nullptr);

    bool hasVolume() const { return m_volume != nullptr; }
    /// The loaded volume (shared with workers, which keep it alive while they run); null before the first load.
    std::shared_ptr<const fp::Volume> volume() const { return m_volume; }
    /// Increases with every setVolume(): the views re-upload their 3-D texture only when it changes.
    quint64 volumeGeneration() const { return m_volume_generation; }
    QString path() const { return m_path; }
    const fp::Histogram& histogram() const { return m_histogram; }
    int suggestedThreshold() const { return m_suggested_threshold; }

    /// The speckle filter the shown voxels were made with (None: as read); set by setVoxels().
    const fp::SpeckleFilter& speckleFilter() const { return m_speckle_filter; }

    int threshold() const { return m_threshold; }
    fp::Connectivity connectivity() const { return m_options.connectivity; }
    fp::SmoothingOptions smoothing() const { return m_options.smoothing; }
    /// The options an export runs with: the current threshold, connectivity and smoothing.
    fp::PipelineOptions pipelineOptions() const;

    /// The crop box (empty: the whole volume) and the scissors cuts, applied before the largest piece is chosen.
    const std::optional<fp::CropBox>& crop() const { return m_options.crop; }
    const std::vector<fp::ScissorsCut>& scissors() const { return m_options.scissors; }
    /// The box clamped into a grid (each range at least one voxel); one covering the whole grid becomes none.
    static std::optional<fp::CropBox> clampedCrop(std::optional<fp::CropBox> crop, const std::array<int64_t, 3>& dims);
    /// Increases with every change of the crop box or the cuts.
    quint64 regionGeneration() const { return m_region_generation; }

    /// The size the model prints at (kept when another scan is opened).
    const PrintSize& printSize() const { return m_print_size; }
    /// The flat base (pipelineOptions().cut_plane follows it); empty: no cut. Dropped when another scan is opened.
    const std::optional<BaseCut>& baseCut() const { return m_base_cut; }

    /// The voxel the three views meet at; each view shows the slice through it.
    Voxel cursor() const { return m_cursor; }
    int slice(SliceAxis axis) const { return m_cursor[static_cast<int>(axis)]; }
    int sliceCount(SliceAxis axis) const;

    /// What will print under the current threshold and connectivity; null while (re)computing.
    std::shared_ptr<const fp::BinaryMask> printMask() const;
    /// The segmentation behind printMask(), when it was made for this volume with options that give the same
    /// mask (fp::sameSegmentationInputs); null otherwise. An export meshes it instead of segmenting again.
    std::shared_ptr<const fp::SegmentationResult> printSegmentationFor(const fp::PipelineOptions& options) const;
    quint64 printMaskGeneration() const { return m_print_mask_generation; }
    const PrintMaskSummary& printMaskSummary() const { return m_print_mask_summary; }

    /// The mesh of the last export (millimetres), empty before one; the 3D preview draws it.
    std::shared_ptr<const fp::TriangleMesh> mesh() const { return m_mesh; }

public slots:
    /// Replaces the volume: resets the threshold to the suggested one, the cursor to the centre, drops mask and mesh.
    /// filter: the speckle filter the voxels were made with (None: as read).
    /// Precondition: volume is non-null with every dimension > 0.
    void setVolume(const QString& path, std::shared_ptr<const fp::Volume> volume, const fp::SpeckleFilter& filter = {});
    /// Replaces the voxels of the open scan with others on the same grid (another 4D frame, a speckle filter):
    /// keeps the path, threshold, cursor, crop and cuts; recomputes the histogram; drops the print mask; keeps the
    /// mesh (an export made before is then out of date). Precondition: a volume is loaded and voxels is non-null
    /// with its dims.
    void setVoxels(std::shared_ptr<const fp::Volume> voxels, const fp::SpeckleFilter& filter);
    /// Clamped to 0..255.
    void setThreshold(int threshold);
    void setConnectivity(fp::Connectivity connectivity);
    void setSmoothing(const fp::SmoothingOptions& smoothing);
    /// Clamped into the volume; ignored without one.
    void setCursor(const Voxel& cursor);
    void setSlice(SliceAxis axis, int index);
    /// Stored clampedCrop(crop). Ignored without a volume.
    void setCrop(std::optional<fp::CropBox> crop);
    /// Precondition: every cut passes fp::validateScissorsCut(). Ignored without a volume.
    void setScissors(std::vector<fp::ScissorsCut> scissors);
    void setPrintSize(const PrintSize& size);
    /// The depth is clamped into the volume. Ignored without a volume.
    void setBaseCut(std::optional<BaseCut> cut);
    /// Installs the segmentation computed for summary's inputs; ignored if the volume or any option that changes
    /// the mask has changed since.
    void setPrintMask(std::shared_ptr<const fp::SegmentationResult> segmentation, const PrintMaskSummary& summary);
    void setMesh(std::shared_ptr<const fp::TriangleMesh> mesh);

signals:
    void volumeChanged();
    /// setVoxels() replaced the voxels (volumeGeneration() increased); volumeChanged() is not emitted for it.
    void voxelsChanged();
    void thresholdChanged(int threshold);
    /// Connectivity or smoothing changed.
    void optionsChanged();
    void cursorChanged(const fp::app::Voxel& cursor);
    /// The crop box or the scissors cuts changed (the print mask is dropped and recomputed).
    void regionChanged();
    void printSizeChanged();
    void baseCutChanged();
    /// The print mask was installed or dropped (printMask() may now be null).
    void printMaskChanged();
    void meshChanged();

private:
    void dropPrintMask();

    std::shared_ptr<const fp::Volume> m_volume;
    quint64 m_volume_generation = 0;
    QString m_path;
    fp::Histogram m_histogram{};
    int m_suggested_threshold = 128;
    int m_threshold = 128;
    fp::SpeckleFilter m_speckle_filter;
    fp::PipelineOptions m_options;
    Voxel m_cursor{0, 0, 0};
    quint64 m_region_generation = 0;
    PrintSize m_print_size;
    std::optional<BaseCut> m_base_cut;
    std::shared_ptr<const fp::SegmentationResult> m_print_segmentation;
    quint64 m_print_mask_generation = 0;
    PrintMaskSummary m_print_mask_summary;
    std::shared_ptr<const fp::TriangleMesh> m_mesh;
};

}  // namespace fp::app

Q_DECLARE_METATYPE(fp::app::Voxel)
