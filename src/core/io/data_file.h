#pragma once
// Where a volume's samples live (a file, an offset, an encoding) and reading exactly the claimed bytes from there,
// so every reader checks sizes, decompresses with a bound and reports progress the same way.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "core/huge_page_allocator.h"
#include "core/progress.h"

namespace fp {

enum class DataEncoding { Raw, Zlib, Gzip };

/// The location of a volume's samples.
struct DataFile {
    std::filesystem::path path;  ///< the file holding the samples (the header file itself for attached data)
    std::string field;           ///< header field named in errors about the data, e.g. "ElementDataFile"
    int64_t offset = 0;          ///< byte offset of the data; -1: the samples are the file's last bytes (Raw only)
    int64_t line_skip = 0;       ///< text lines to skip at `offset` before the data (NRRD "line skip")
    DataEncoding encoding = DataEncoding::Raw;
    std::optional<uint64_t> compressed_size;  ///< compressed bytes when the header says; else up to the end of the file
    uint64_t byte_skip = 0;  ///< bytes to skip after the line skip; for compressed data, decompressed bytes to discard
};

/// The size in bytes of a regular file.
/// Throws InputError(path, field, ...) if it is missing or is a directory, device, pipe or other non-regular file.
uint64_t regularFileSize(const std::filesystem::path& path, const std::string& field);

/// Opens a regular file for binary reading.
/// Throws InputError(path, field, ...) as regularFileSize() does, or if it cannot be opened.
std::ifstream openRegularFile(const std::filesystem::path& path, const std::string& field);

/// Reads exactly `size` sample bytes from where `data` says, decompressing if needed; reports "read" from 0 to 0.5.
/// Precondition: offset >= -1, line_skip >= 0; offset -1 only with Raw (line_skip and byte_skip then unused).
/// Throws InputError(data.path, data.field, ...) if the file is missing or too short, a line skip runs past its end,
/// or the compressed stream is corrupt, short or longer than `size`; CancelledError if cancelled.
/// Never allocates more than `size` bytes plus fixed-size buffers.
LargeVector<uint8_t> readDataFile(const DataFile& data, size_t size, const Progress& progress);

}  // namespace fp
