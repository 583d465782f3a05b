#pragma once
// Reading NIfTI-1 volumes: .nii, .nii.gz, and .hdr + .img (or .img.gz) pairs, including Analyze 7.5 pairs.
#include <filesystem>

#include "core/progress.h"
#include "core/volume.h"
#include "core/io/volume_reader.h"

namespace fp {

/// Reads a NIfTI-1 volume in either byte order (.nii, .nii.gz bounded by the header's size, .hdr/.img, .img.gz).
/// Geometry: sform (srow_x/y/z split into direction, spacing and origin) when sform_code > 0, else the qform
/// quaternion (qfac = pixdim[0]) when qform_code > 0, else pixdim alone; coordinates stay in NIfTI's RAS+ space.
/// A negative pixdim is made positive with its axis flipped. scl_slope (0 or non-finite: none) and scl_inter are
/// applied before the uint8 mapping. A header without NIfTI magic opened as .hdr is read as Analyze 7.5 (pixdim
/// geometry, no rescale).
/// Precondition: options.max_voxels > 0.
/// Throws InputError(file, field, reason) for NIfTI-2, a malformed field, 2-D, 4-D, multi-component, RGB or complex
/// data, a claim over options.max_voxels (refused before allocating), or a missing, short or corrupt image;
/// CancelledError if progress is cancelled.
Volume readNifti(const std::filesystem::path& path, const ReadOptions& options = {}, const Progress& progress = {});

}  // namespace fp
