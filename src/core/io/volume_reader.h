#pragma once
// Reading a volume from any supported file: dispatch by extension (and magic bytes) to one reader per format.
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "core/progress.h"
#include "core/volume.h"

namespace fp {

/// Default cap on the voxel count a header may claim: 2^31 (2 GiB of uint8), well above 1024³.
inline constexpr int64_t kDefaultMaxVoxels = int64_t{1} << 31;

struct ReadOptions {
    /// For headerless .raw files: the dimensions (required) and spacing in mm. Sample type is uint8.
    std::optional<std::array<int64_t, 3>> raw_dims;
    std::array<double, 3> raw_spacing{1.0, 1.0, 1.0};
    /// Headers that claim more voxels (or more decompressed bytes) than this are refused before allocating.
    int64_t max_voxels = kDefaultMaxVoxels;
    /// Output voxel size for formats that must be scan-converted (Kretz .vol), in mm.
    double scan_conversion_spacing_mm = 0.5;
    /// For files holding several volumes (Voluson 4D .vol): the frame to read, 0-based.
    int64_t frame = 0;
    /// Consecutive frames from `frame` to average sample by sample (1: none). Reduces speckle; the fetus moves.
    int64_t average_frames = 1;
    /// For a DICOM folder or archive holding several series: the one to read, by its index in Volume::series
    /// (series with the most slices first, then multi-frame files; none: index 0).
    std::optional<int64_t> series;
    /// ... or by its SeriesInstanceUID (0020,000E); when set it takes precedence over the index.
    std::string series_uid;
    /// For an enhanced multi-frame DICOM file holding several volumes (stacks, time points, repeats): the one to
    /// read, by its index in Volume::volumes (none: the one with the most frames).
    std::optional<int64_t> volume;
};

/// Reads a volume (.mha, .mhd, .nrrd, .nhdr, .nii, .nii.gz, .hdr/.img, .raw, .vol, .dcm or a DICOM file recognised
/// by its "DICM" magic, or a folder of DICOM slices), converting samples to uint8.
/// Throws InputError naming the file, the field and the problem for anything unreadable; never allocates
/// more than the header's (capped) claim; CancelledError if progress is cancelled.
Volume readVolume(const std::filesystem::path& path, const ReadOptions& options = {}, const Progress& progress = {});

/// File-dialog filter patterns for every format readVolume() accepts, e.g. "*.mha *.mhd *.nrrd ...".
const char* volumeFilePatterns();

}  // namespace fp
