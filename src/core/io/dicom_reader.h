#pragma once
// Reading DICOM: a folder of slices (grouped by series, stacked along the slice normal), an enhanced multi-frame
// file (geometry from the per-frame functional groups), or a GE Voluson 3D DICOM (the Kretz file it carries).
// Volumes keep DICOM's patient frame (LPS: +x to the patient's left, +y to the back, +z to the head).
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/io/volume_reader.h"
#include "core/progress.h"
#include "core/volume.h"

namespace fp {

/// True when the file should be read as DICOM: a ".dcm" name or "DICM" at byte offset 128.
/// Never throws; false for folders and unreadable paths.
bool isDicomFile(const std::filesystem::path& path);

/// Reads a DICOM volume from a folder or a file, converting samples (after RescaleSlope/Intercept) to uint8.
/// Folder: non-DICOM files and non-image DICOM files are skipped; its series (and multi-frame files) are listed in
/// Volume::series, the series with the most slices first, and options.series / series_uid picks one (default: the
/// first). File: an enhanced multi-frame volume (of several volumes in it, options.volume or the one with most
/// frames; all listed in Volume::volumes), a Voluson file's Kretz volume, or one slice of a series (its series is
/// then read from the file's folder). MONOCHROME1 is inverted after the rescale so bright is high signal.
/// Volume::notes says what was chosen and derived (series, slice count, spacing, rescale, transfer syntax).
/// Throws InputError(file, field, reason) for a 2D picture or cine loop, a non-image file, missing or undecodable
/// pixel data, a truncated or corrupt file, uneven slice spacing, gantry tilt, a volume above options.max_voxels
/// (before allocating it), or a series or volume choice that does not exist (listing those that do);
/// CancelledError if cancelled.
Volume readDicom(const std::filesystem::path& path, const ReadOptions& options = {}, const Progress& progress = {});

/// One DICOM file of a set (a folder's files, a ZIP archive's entries): its name in errors and notes, and how to
/// get its bytes (called for its header and again for its pixels; may throw InputError or CancelledError).
struct DicomSource {
    std::string name;
    std::function<std::vector<uint8_t>()> load;
};

/// The most bytes one DICOM file may have under these options: max_voxels float64 samples plus 64 MiB of headers.
uint64_t maxDicomFileBytes(const ReadOptions& options);

/// Reads a volume from a set of DICOM files exactly as readDicom() reads a folder (grouping, choice, notes).
/// set_name names the set in errors (e.g. the archive's path), kind in notes (e.g. "ZIP archive"); non_dicom counts
/// files already skipped as not DICOM.
/// Throws as readDicom(); InputError(set_name, "", ...) when no file is a DICOM image.
Volume readDicomSet(const std::string& set_name, const std::string& kind, const std::vector<DicomSource>& files,
                    int64_t non_dicom, const ReadOptions& options = {}, const Progress& progress = {});

}  // namespace fp
