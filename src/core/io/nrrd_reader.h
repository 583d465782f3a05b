#pragma once
// Reading NRRD volumes (teem / 3D Slicer): .nrrd with the data after the header's blank line, .nhdr with a data file.
#include <filesystem>

#include "core/progress.h"
#include "core/volume.h"
#include "core/io/volume_reader.h"

namespace fp {

/// Reads a NRRD volume (magic NRRD0001..NRRD0009; raw or gzip encoding; attached or detached single data file).
/// Geometry: space directions + space origin when given (each direction's length is the spacing), else spacings.
/// Coordinates are kept in the file's space (RAS, LPS, scanner-xyz, 3D-right-handed as given; these differ only by
/// a rotation, so a print is never mirrored); in a left-handed space (LAS, 3D-left-handed) x is negated so the
/// result is right-handed. Size-1 non-spatial axes are dropped. byte skip -1 (raw only): data at the end of the file;
/// with gzip, byte skip counts decompressed bytes and may not exceed the data size.
/// Precondition: options.max_voxels > 0.
/// Throws InputError(file, field, reason) for a missing or malformed field, an unsupported type or encoding, 2-D,
/// 4-D or multi-channel data (kinds or a "none" space direction), LIST or formatted multi-file data, a claim over
/// options.max_voxels (refused before allocating), or missing, short or corrupt data; CancelledError if cancelled.
Volume readNrrd(const std::filesystem::path& path, const ReadOptions& options = {}, const Progress& progress = {});

}  // namespace fp
