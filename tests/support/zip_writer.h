#pragma once
// Writing ZIP archives for tests (Voluson .3dv/.4dv containers and their look-alikes), through minizip.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace fp::test {

/// One file in an archive.
struct ZipMember {
    std::string name;
    std::vector<uint8_t> bytes;
    bool deflate = true;  ///< false: stored uncompressed
};

/// Writes the archive; aborts the test binary on failure.
void writeZip(const std::filesystem::path& path, const std::vector<ZipMember>& members);

}  // namespace fp::test
