#pragma once
// Writing a volume as a single-file MetaImage (.mha): text header, then the uint8 voxels, optionally zlib.
#include <filesystem>

#include "core/volume.h"

namespace fp {

/// Writes the volume as a .mha file (ElementType MET_UCHAR, ElementDataFile LOCAL), replacing any file there.
/// The header carries DimSize, ElementSpacing, Offset (= origin) and TransformMatrix in the ITK convention
/// (the direction of axis 0, then of axis 1, then of axis 2, i.e. the columns of Volume::direction in turn).
/// compress: store the voxels as one zlib stream (CompressedData True, CompressedDataSize in bytes).
/// Precondition: every dim > 0 and volume.voxels.size() == volume.voxelCount().
/// Atomic (through AtomicFile): a temporary file in the same folder is renamed over path once complete; on any
/// failure (folder missing, disk full, rename refused) path is left as it was, no temporary file remains, and
/// OutputError(path, "", reason) is thrown.
void writeMetaImage(const std::filesystem::path& path, const Volume& volume, bool compress);

}  // namespace fp
