#include "core/io/raw_reader.h"

#include <array>
#include <cstdint>
#include <string>

#include "core/io/data_file.h"
#include "core/error.h"
#include "core/io/header_text.h"
#include "core/io/sample_conversion.h"

namespace fp {
namespace {

/// What a file size that does not fit the dims could be instead: more or fewer slices, or 16-bit samples.
std::string sizeHint(const std::array<int64_t, 3>& dims, uint64_t file_size)
{
    const auto slice = static_cast<uint64_t>(dims[0] * dims[1]);
    const auto voxels = slice * static_cast<uint64_t>(dims[2]);
    if (file_size == 2 * voxels)
        return "; exactly 2 bytes per voxel: 16-bit samples, which .raw does not read (save the volume as .mha or "
               ".nrrd, which say their sample type)";
    if (file_size > 0 && file_size % slice == 0)
        return "; that is " + std::to_string(file_size / slice) + " slices of " + std::to_string(dims[0]) + " x " +
               std::to_string(dims[1]) + " (--raw-dims " + std::to_string(dims[0]) + " " + std::to_string(dims[1]) +
               " " + std::to_string(file_size / slice) + "?)";
    return "; not a whole number of " + std::to_string(dims[0]) + " x " + std::to_string(dims[1]) +
           " slices, so the dims are wrong or the file has a header";
}

}  // namespace

Volume readRaw(const std::filesystem::path& path, const ReadOptions& options, const Progress& progress)
{
    const std::string file = path.string();
    progress.report("read", 0.0);
    if (!options.raw_dims) throw InputError(file, "--raw-dims", "headerless .raw needs --raw-dims X Y Z");
    Volume volume;
    volume.dims = *options.raw_dims;
    volume.spacing = options.raw_spacing;
    const int64_t voxels = checkedVoxelCount(volume.dims, options.max_voxels, file, "--raw-dims");
    checkSpacing(volume.spacing, file, "--raw-spacing");
    normalizeAxes(file, "--raw-spacing", volume.spacing, volume.direction);
    const uint64_t file_size = regularFileSize(path, "");
    if (file_size != static_cast<uint64_t>(voxels))
        throw InputError(file, "--raw-dims",
                         std::to_string(volume.dims[0]) + " x " + std::to_string(volume.dims[1]) + " x " +
                             std::to_string(volume.dims[2]) + " uint8 voxels need " + std::to_string(voxels) +
                             " bytes, but the file has " + std::to_string(file_size) +
                             (file_size < static_cast<uint64_t>(voxels) ? " (too short)" : " (too long)") +
                             sizeHint(volume.dims, file_size));
    DataFile data;
    data.path = path;
    data.field = "--raw-dims";
    ConvertedSamples converted = convertSamples(readDataFile(data, static_cast<size_t>(voxels), progress), SampleFormat{}, progress);
    volume.voxels = std::move(converted.voxels);
    volume.mapping = std::move(converted.mapping);
    return volume;
}

}  // namespace fp
