#pragma once
// What every fuzz target shares: a per-process scratch folder on tmpfs that inputs are written to (the readers
// take paths), splitting one input into a header and a data file, and reading with a small voxel cap.
// A reader may throw fp::Error (InputError) for a bad input; any other exception escapes and is a finding.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string_view>
#include <utility>

namespace fp::fuzz {

/// Voxel cap for every read: big enough for real structure, small enough that no input allocates much.
inline constexpr int64_t kMaxVoxels = int64_t{1} << 22;

/// Separates the header part from the data-file part in inputs for two-file formats.
inline constexpr std::string_view kSplit = "\n--FP-DATA--\n";

/// The input as bytes.
inline std::string_view bytesOf(const uint8_t* data, size_t size)
{
    return {reinterpret_cast<const char*>(data), size};
}

/// Splits at the first kSplit: (before, after); no separator gives (input, "").
std::pair<std::string_view, std::string_view> splitInput(std::string_view input);

/// Empties this process's scratch folder (fetalprint-fuzz-PID in $FETALPRINT_FUZZ_SCRATCH, else in /dev/shm or
/// the temp dir); removed at a normal exit.
/// Call once per input, before writing its files.
void resetScratchFolder();

/// Writes bytes to a file in the scratch folder and returns its path.
std::filesystem::path writeScratchFile(std::string_view name, std::string_view bytes);

/// Reads the file with fp::readVolume at kMaxVoxels, checks the invariants of what it returns (trap on a
/// violation) and, for tiny volumes, runs the pipeline on it. fp::Error is swallowed; anything else escapes.
void readAndCheck(const std::filesystem::path& path);

}  // namespace fp::fuzz
