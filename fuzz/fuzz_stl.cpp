// Fuzzes the binary STL reader and what export runs on the file it reads back: weld by position, mesh check.
#include <cmath>

#include "core/error.h"
#include "core/mesh/mesh_check.h"
#include "core/io/stl.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    fp::fuzz::resetScratchFolder();
    const auto path = fp::fuzz::writeScratchFile("mesh.stl", fp::fuzz::bytesOf(data, size));
    fp::TriangleMesh mesh;
    std::string header;
    try {
        mesh = fp::readStl(path, &header);
    } catch (const fp::Error&) {
        return 0;
    }
    if (header.size() != 80 || mesh.vertices.size() != 3 * mesh.triangles.size()) __builtin_trap();
    const fp::TriangleMesh welded = fp::weldByPosition(mesh);
    if (welded.triangles.size() != mesh.triangles.size() || welded.vertices.size() > mesh.vertices.size())
        __builtin_trap();
    const fp::MeshCheck check = fp::checkMesh(welded);
    if (check.triangle_count != static_cast<int64_t>(mesh.triangles.size())) __builtin_trap();
    (void)check.printable();
    (void)check.summary();
    return 0;
}
