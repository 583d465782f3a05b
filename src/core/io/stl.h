#pragma once
// Binary STL: 80-byte header, uint32 triangle count, then per triangle a normal, three vertices and a
// uint16 attribute (50 bytes). Little endian, float32, millimetres.
#include <filesystem>
#include <string>

#include "core/io/atomic_file.h"
#include "core/progress.h"
#include "core/mesh/triangle_mesh.h"

namespace fp {

/// The 80-byte header text this program writes ("FetalPrint 0.1.0 binary STL, mm, ...", space padded).
std::string stlHeader(const std::string& description);

/// Writes the mesh as binary STL into an open atomic file (not committed), serialising groups of facets on all
/// cores into one bounded buffer (3.3 MB) and writing each group at once; the bytes do not depend on the threads. Facet normals are computed from
/// the vertices (zero for a degenerate facet); -0.0 coordinates are written as +0.0 so bit-equal means equal.
/// Throws OutputError on write failure, CancelledError if cancelled.
void writeStl(AtomicFile& file, const TriangleMesh& mesh, const std::string& header, const Progress& progress = {});

/// Writes the mesh to path atomically (temporary file, then rename). Throws OutputError, CancelledError.
void writeStl(const std::filesystem::path& path, const TriangleMesh& mesh, const std::string& header,
              const Progress& progress = {});

/// Tells whether the binary STL at path holds exactly the mesh's triangles, in order: its size and count agree
/// with the mesh, and each facet's vertices have the float32 bits of the mesh's (-0 read as +0). Facet normals
/// and attributes are not compared. Reads the file in groups on all cores, with bounded memory.
/// Returns false for a missing, short or different file; throws CancelledError if cancelled.
bool stlMatchesMesh(const std::filesystem::path& path, const TriangleMesh& mesh, const Progress& progress = {});

/// Reads a binary STL as an unwelded mesh (three vertices per triangle, in file order); header text returned
/// in *header when given. Throws InputError if the file is missing, short, or its count disagrees with its size.
TriangleMesh readStl(const std::filesystem::path& path, std::string* header = nullptr);

}  // namespace fp
