#pragma once
// 3MF (3D Manufacturing Format, core specification 1.x): a zip package (through zlib's minizip) holding
// [Content_Types].xml, _rels/.rels and 3D/3dmodel.model with one mesh object in millimetres and one build item.
// The format PrusaSlicer, Cura and Bambu Studio open natively; unlike STL it is indexed and compressed.
#include <filesystem>
#include <string>

#include "core/io/atomic_file.h"
#include "core/progress.h"
#include "core/mesh/triangle_mesh.h"

namespace fp {

/// Writes the mesh as a 3MF package into an open atomic file (not committed): unit "millimeter", one object
/// named name (XML-escaped; control characters dropped), one build item, vertex coordinates as the shortest
/// decimal that reads back to the same float32. Deterministic bytes (fixed zip timestamps).
/// Throws OutputError on write failure, CancelledError if cancelled (reports as stage "write").
void writeThreemf(AtomicFile& file, const TriangleMesh& mesh, const std::string& name, const Progress& progress = {});

struct ThreemfModel {
    TriangleMesh mesh;
    std::string unit;  ///< the model's unit attribute ("millimeter" when absent, as the specification says)
    std::string name;  ///< the first object's name, unescaped
};

/// Reads back a 3MF package this writer wrote (its 3D/3dmodel.model part, first mesh object, no components
/// or transforms), to verify a written file. Throws InputError when the file is not a zip, the model part is
/// missing or over 4 GiB, or a vertex or triangle is malformed or out of range.
ThreemfModel readThreemf(const std::filesystem::path& path);

}  // namespace fp
