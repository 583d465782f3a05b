#include "fuzz_support.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>

#include "core/error.h"
#include "core/pipeline.h"
#include "core/io/volume_reader.h"

namespace fp::fuzz {
namespace {

// Tiny volumes also go through the pipeline, so geometry the readers accept is fuzzed downstream too.
constexpr int64_t kPipelineVoxels = 4096;

void check(bool condition)
{
    if (!condition) __builtin_trap();
}

// FETALPRINT_FUZZ_SCRATCH (set by scripts/fuzz.sh, which removes it afterwards) or /dev/shm, then one folder
// per process.
std::filesystem::path scratchRoot()
{
    // The pid zero-padded: a path whose length changes from run to run changes the coverage of code that walks
    // it, and with it which inputs a fixed seed keeps.
    char pid[24];
    std::snprintf(pid, sizeof pid, "%010ld", static_cast<long>(::getpid()));
    const std::string name = std::string("fetalprint-fuzz-") + pid;
    if (const char* parent = std::getenv("FETALPRINT_FUZZ_SCRATCH"); parent != nullptr && *parent != '\0')
        return std::filesystem::path(parent) / name;
    std::error_code ec;
    const std::filesystem::path shm = "/dev/shm";
    const std::filesystem::path base = std::filesystem::is_directory(shm, ec) ? shm : std::filesystem::temp_directory_path();
    return base / name;
}

void removeScratchRoot()
{
    std::error_code ec;
    std::filesystem::remove_all(scratchRoot(), ec);
}

void checkVolume(const Volume& volume)
{
    for (const int64_t d : volume.dims) check(d >= 1 && d <= kMaxVoxels);
    check(volume.voxelCount() <= kMaxVoxels);
    check(volume.voxels.size() == static_cast<size_t>(volume.voxelCount()));
    for (const double s : volume.spacing) check(std::isfinite(s) && s > 0.0);
    for (const double o : volume.origin) check(std::isfinite(o));
    for (const double d : volume.direction) check(std::isfinite(d));
    check(std::isfinite(volume.mapping.offset) && std::isfinite(volume.mapping.scale) && volume.mapping.scale != 0.0);
}

}  // namespace

std::pair<std::string_view, std::string_view> splitInput(std::string_view input)
{
    // memmem, not string_view::find: libFuzzer hooks memmem and learns the separator from it.
    const void* at = ::memmem(input.data(), input.size(), kSplit.data(), kSplit.size());
    if (at == nullptr) return {input, {}};
    const size_t pos = static_cast<size_t>(static_cast<const char*>(at) - input.data());
    return {input.substr(0, pos), input.substr(pos + kSplit.size())};
}

namespace {

const std::filesystem::path& scratchFolder()
{
    static const std::filesystem::path root = [] {
        std::atexit(removeScratchRoot);
        return scratchRoot();
    }();
    return root;
}

}  // namespace

void resetScratchFolder()
{
    std::error_code ec;
    std::filesystem::remove_all(scratchFolder(), ec);
    std::filesystem::create_directories(scratchFolder());
}

std::filesystem::path writeScratchFile(std::string_view name, std::string_view bytes)
{
    const std::filesystem::path path = scratchFolder() / name;
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out) std::abort();  // the harness itself failed: not a finding in the reader
    return path;
}

void readAndCheck(const std::filesystem::path& path)
{
    ReadOptions options;
    options.max_voxels = kMaxVoxels;
    Volume volume;
    try {
        volume = readVolume(path, options);
    } catch (const Error&) {
        return;
    }
    checkVolume(volume);
    if (volume.voxelCount() > kPipelineVoxels) return;
    try {
        const PrintMesh result = buildPrintMesh(volume, {});
        check(result.check.triangle_count == static_cast<int64_t>(result.mesh.triangles.size()));
    } catch (const Error&) {
    }
}

}  // namespace fp::fuzz
