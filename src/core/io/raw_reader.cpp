#include "core/io/raw_reader.h"

#include <string>

#include "core/io/data_file.h"
#include "core/error.h"
#include "core/io/header_text.h"
#include "core/io/sample_conversion.h"

namespace fp {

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
                             (file_size < static_cast<uint64_t>(voxels) ? " (too short)" : " (too long)"));
    DataFile data;
    data.path = path;
    data.field = "--raw-dims";
    ConvertedSamples converted = convertSamples(readDataFile(data, static_cast<size_t>(voxels), progress), SampleFormat{}, progress);
    volume.voxels = std::move(converted.voxels);
    volume.mapping = std::move(converted.mapping);
    return volume;
}

}  // namespace fp
