#include "app/scan_document.h"

#include <algorithm>

namespace fp::app {

ScanDocument::ScanDocument(QObject* parent) : QObject(parent) { qRegisterMetaType<fp::app::Voxel>(); }

fp::PipelineOptions ScanDocument::pipelineOptions() const
{
    fp::PipelineOptions options = m_options;
    options.threshold = m_threshold;
    if (m_base_cut && m_volume) options.cut_plane = cutPlaneFor(*m_base_cut, *m_volume);
    // The print size as the pipeline takes it: the longest side in mm (a percentage of the model's own longest
    // side, from the print mask, once that is known).
    if (m_print_size.mode == PrintSize::Mode::LongestSideMm) {
        options.print_size_mm = m_print_size.value;
    } else if (m_print_size.mode == PrintSize::Mode::Percent && m_volume) {
        if (const auto mask = printMask()) {
            if (const auto model = modelSizeMm(*mask, m_volume->spacing))
                options.print_size_mm = printScale(m_print_size, *model) * std::max({(*model)[0], (*model)[1], (*model)[2]});
        }
    }
    return options;
}

int ScanDocument::sliceCount(SliceAxis axis) const
{
    return m_volume ? static_cast<int>(m_volume->dims[static_cast<int>(axis)]) : 0;
}

void ScanDocument::setVolume(const QString& path, std::shared_ptr<const fp::Volume> volume, const fp::SpeckleFilter& filter)
{
    Q_ASSERT(volume && volume->voxelCount() > 0);
    m_volume = std::move(volume);
    ++m_volume_generation;
    m_path = path;
    m_histogram = fp::computeHistogram(*m_volume);
    m_suggested_threshold = fp::suggestThreshold(m_histogram);
    m_threshold = m_suggested_threshold;
    m_speckle_filter = filter;
    for (int a = 0; a < 3; ++a) m_cursor[a] = static_cast<int>(m_volume->dims[a] / 2);
    m_options.crop.reset();
    m_options.scissors.clear();
    ++m_region_generation;
    m_base_cut.reset();
    dropPrintMask();
    m_mesh.reset();
    emit volumeChanged();
    emit thresholdChanged(m_threshold);
    emit cursorChanged(m_cursor);
    emit regionChanged();
    emit baseCutChanged();
    emit printMaskChanged();
    emit meshChanged();
}

void ScanDocument::setVoxels(std::shared_ptr<const fp::Volume> voxels, const fp::SpeckleFilter& filter)
{
    Q_ASSERT(m_volume && voxels && voxels->dims == m_volume->dims);
    m_volume = std::move(voxels);
    ++m_volume_generation;
    m_speckle_filter = filter;
    m_histogram = fp::computeHistogram(*m_volume);
    m_suggested_threshold = fp::suggestThreshold(m_histogram);
    dropPrintMask();
    emit voxelsChanged();
    emit printMaskChanged();
}

void ScanDocument::setThreshold(int threshold)
{
    threshold = std::clamp(threshold, 0, 255);
    if (threshold == m_threshold) return;
    m_threshold = threshold;
    dropPrintMask();
    emit thresholdChanged(m_threshold);
    emit printMaskChanged();
}

void ScanDocument::setConnectivity(fp::Connectivity connectivity)
{
    if (connectivity == m_options.connectivity) return;
    m_options.connectivity = connectivity;
    dropPrintMask();
    emit optionsChanged();
    emit printMaskChanged();
}

void ScanDocument::setSmoothing(const fp::SmoothingOptions& smoothing)
{
    const fp::SmoothingOptions& s = m_options.smoothing;
    if (smoothing.method == s.method && smoothing.iterations == s.iterations && smoothing.lambda == s.lambda &&
        smoothing.mu == s.mu)
        return;
    m_options.smoothing = smoothing;
    emit optionsChanged();
}

void ScanDocument::setCursor(const Voxel& cursor)
{
    if (!m_volume) return;
    Voxel clamped;
    for (int a = 0; a < 3; ++a) clamped[a] = std::clamp(cursor[a], 0, static_cast<int>(m_volume->dims[a]) - 1);
    if (clamped == m_cursor) return;
    m_cursor = clamped;
    emit cursorChanged(m_cursor);
}

void ScanDocument::setSlice(SliceAxis axis, int index)
{
    Voxel cursor = m_cursor;
    cursor[static_cast<int>(axis)] = index;
    setCursor(cursor);
}

std::optional<fp::CropBox> ScanDocument::clampedCrop(std::optional<fp::CropBox> crop, const std::array<int64_t, 3>& dims)
{
    if (!crop) return crop;
    for (int a = 0; a < 3; ++a) {
        crop->first[a] = std::clamp<int64_t>(crop->first[a], 0, dims[a] - 1);
        crop->last[a] = std::clamp<int64_t>(crop->last[a], crop->first[a], dims[a] - 1);
    }
    if (crop->isWhole(dims)) crop.reset();
    return crop;
}

void ScanDocument::setCrop(std::optional<fp::CropBox> crop)
{
    if (!m_volume) return;
    crop = clampedCrop(crop, m_volume->dims);
    if (crop == m_options.crop) return;
    m_options.crop = crop;
    ++m_region_generation;
    dropPrintMask();
    emit regionChanged();
    emit printMaskChanged();
}

void ScanDocument::setScissors(std::vector<fp::ScissorsCut> scissors)
{
    if (!m_volume || scissors == m_options.scissors) return;
    m_options.scissors = std::move(scissors);
    ++m_region_generation;
    dropPrintMask();
    emit regionChanged();
    emit printMaskChanged();
}

void ScanDocument::setPrintSize(const PrintSize& size)
{
    if (size == m_print_size) return;
    m_print_size = size;
    emit printSizeChanged();
}

void ScanDocument::setBaseCut(std::optional<BaseCut> cut)
{
    if (!m_volume) return;
    if (cut) {
        cut->axis = std::clamp(cut->axis, 0, 2);
        cut->depth_mm = std::clamp(cut->depth_mm, 0.0, baseCutMaxDepthMm(cut->axis, *m_volume));
    }
    if (cut == m_base_cut) return;
    m_base_cut = cut;
    emit baseCutChanged();
}

std::shared_ptr<const fp::BinaryMask> ScanDocument::printMask() const
{
    if (!m_print_segmentation) return nullptr;
    return {m_print_segmentation, &m_print_segmentation->mask};  // shares ownership with the segmentation
}

std::shared_ptr<const fp::SegmentationResult> ScanDocument::printSegmentationFor(const fp::PipelineOptions& options) const
{
    if (!m_print_segmentation || m_print_mask_summary.volume_generation != m_volume_generation ||
        !fp::sameSegmentationInputs(m_print_mask_summary.options, options))
        return nullptr;
    return m_print_segmentation;
}

void ScanDocument::setPrintMask(std::shared_ptr<const fp::SegmentationResult> segmentation,
                                const PrintMaskSummary& summary)
{
    if (!m_volume || summary.volume_generation != m_volume_generation ||
        !fp::sameSegmentationInputs(summary.options, pipelineOptions()))
        return;
    if (!segmentation || segmentation->mask.dims != m_volume->dims) return;
    m_print_segmentation = std::move(segmentation);
    m_print_mask_summary = summary;
    ++m_print_mask_generation;
    emit printMaskChanged();
}

void ScanDocument::setMesh(std::shared_ptr<const fp::TriangleMesh> mesh)
{
    m_mesh = std::move(mesh);
    emit meshChanged();
}

void ScanDocument::dropPrintMask()
{
    if (m_print_segmentation) ++m_print_mask_generation;
    m_print_segmentation.reset();
    m_print_mask_summary = {};
}

}  // namespace fp::app
