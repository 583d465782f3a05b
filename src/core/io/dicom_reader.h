#pragma once
// Reading DICOM: a folder of slices (grouped by series, stacked along the slice normal), an enhanced multi-frame
// file (geometry from the per-frame functional groups), or a GE Voluson 3D DICOM (the Kretz file it carries).
// Volumes keep DICOM's patient frame (LPS: +x to the patient's left, +y to the back, +z to the head).
#include <filesystem>

#include "core/io/volume_reader.h"
#include "core/progress.h"
#include "core/volume.h"

namespace fp {

/// True when the file should be read as DICOM: a ".dcm" name or "DICM" at byte offset 128.
/// Never throws; false for folders and unreadable paths.
bool isDicomFile(const std::filesystem::path& path);

/// Reads a DICOM volume from a folder or a file, converting samples (after RescaleSlope/Intercept) to uint8.
/// Folder: non-DICOM files and non-image DICOM files are skipped; of several series the one with the most slices
/// is read. File: an enhanced multi-frame volume (of several volumes in it, the one with most frames), a Voluson
/// file's Kretz volume, or one slice of a series (its series is then read from the file's folder).
/// Volume::notes says what was chosen and derived (series, slice count, spacing, rescale, transfer syntax).
/// Throws InputError(file, field, reason) for a 2D picture or cine loop, a non-image file, missing or undecodable
/// pixel data, a truncated or corrupt file, uneven slice spacing, gantry tilt, or a volume above
/// options.max_voxels (before allocating it); CancelledError if cancelled.
Volume readDicom(const std::filesystem::path& path, const ReadOptions& options = {}, const Progress& progress = {});

}  // namespace fp
