#pragma once
// Reading headerless .raw volumes: uint8 samples, x fastest, with the dimensions and spacing given by the user.
#include <filesystem>

#include "core/progress.h"
#include "core/volume.h"
#include "core/io/volume_reader.h"

namespace fp {

/// Reads a headerless uint8 volume using options.raw_dims and options.raw_spacing (a negative spacing flips its axis).
/// Precondition: options.max_voxels > 0.
/// Throws InputError(file, field, reason) if raw_dims is missing, a dim or spacing is invalid, the dims exceed
/// options.max_voxels (refused before allocating), or the file size differs from the dims' product;
/// CancelledError if progress is cancelled.
Volume readRaw(const std::filesystem::path& path, const ReadOptions& options = {}, const Progress& progress = {});

}  // namespace fp
