#pragma once
// Reading MetaImage volumes (ITK / MetaIO): .mha with the data after the header, .mhd with a detached data file.
#include <filesystem>

#include "core/progress.h"
#include "core/volume.h"
#include "core/io/volume_reader.h"

namespace fp {

/// Reads a MetaImage volume (.mha with ElementDataFile = LOCAL, or .mhd with a detached, possibly zlib-compressed file).
/// Geometry: ElementSpacing (or ElementSize), Offset (or Position, Origin), TransformMatrix (or Rotation,
/// Orientation) read as ITK writes it: numbers 3a..3a+2 are the direction of axis a (ITK's direction matrix,
/// column by column). HeaderSize > 0 is an absolute offset in the data file (as MetaIO seeks it); -1: data at the end.
/// Precondition: options.max_voxels > 0.
/// Throws InputError(file, field, reason) for a missing or malformed field, 2-D, 4-D or multi-channel data, ASCII
/// data, slice lists or file patterns, a claim over options.max_voxels (refused before allocating), or a missing,
/// short or corrupt data file; CancelledError if progress is cancelled.
Volume readMetaImage(const std::filesystem::path& path, const ReadOptions& options = {}, const Progress& progress = {});

}  // namespace fp
