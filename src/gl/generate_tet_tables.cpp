// Build-time generator: writes the tetrahedron tables of core/mesh/tetrahedra_table.h as a GLSL snippet, so the
// compute shader and the CPU reference read one table. Usage: generate_tet_tables OUTPUT.glsl
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/mesh/tetrahedra_table.h"

namespace {

std::string glslArray(const char* name, const std::vector<unsigned>& values, const char* comment)
{
    std::ostringstream out;
    out << "// " << comment << "\n";
    out << "const uint " << name << "[" << values.size() << "] = uint[" << values.size() << "](";
    for (size_t i = 0; i < values.size(); ++i) {
        if (i % 16 == 0) out << "\n    ";
        out << values[i] << "u" << (i + 1 < values.size() ? ", " : "");
    }
    out << ");\n\n";
    return out.str();
}

}  // namespace

int main(int argc, char** argv)
{
    if (argc != 2) {
        std::fprintf(stderr, "usage: generate_tet_tables OUTPUT.glsl\n");
        return 2;
    }
    using namespace fp::tet;
    std::vector<unsigned> corners;
    std::vector<unsigned> case_counts;
    std::vector<unsigned> case_triangles;
    for (int t = 0; t < kTetrahedronCount; ++t) {
        for (uint8_t c : kTetCorners[t]) corners.push_back(c);
        for (int m = 0; m < 16; ++m) {
            const TetCase& tet_case = kCases[t][m];
            case_counts.push_back(tet_case.triangle_count);
            for (const auto& tri : tet_case.triangles)
                case_triangles.push_back(tri[0] | (unsigned{tri[1]} << 8) | (unsigned{tri[2]} << 16));
        }
    }
    std::vector<unsigned> cube_counts;
    for (int code = 0; code < 256; ++code) {
        unsigned count = 0;
        for (int t = 0; t < kTetrahedronCount; ++t) {
            int m = 0;
            for (int i = 0; i < 4; ++i) m |= ((code >> kTetCorners[t][i]) & 1) << i;
            count += kCases[t][m].triangle_count;
        }
        cube_counts.push_back(count);
    }

    std::ofstream out(argv[1], std::ios::binary | std::ios::trunc);
    out << "// Generated from src/core/mesh/tetrahedra_table.h by src/gl/generate_tet_tables.cpp at build time; do not edit.\n"
        << "// Edge codes are owner corner * 8 + edge type, as in fp::tet::encodeEdge.\n\n"
        << "const uint kTetrahedronCount = " << kTetrahedronCount << "u;\n\n"
        << glslArray("kTetCorners", corners, "kTetCorners[tet * 4 + i]: corner i of tetrahedron tet")
        << glslArray("kTetCaseTriangleCount", case_counts, "kTetCaseTriangleCount[tet * 16 + case]: 0, 1 or 2")
        << glslArray("kTetCaseTriangles", case_triangles,
                     "kTetCaseTriangles[(tet * 16 + case) * 2 + k]: edge codes v0 | v1 << 8 | v2 << 16")
        << glslArray("kCubeTriangleCount", cube_counts,
                     "kCubeTriangleCount[cube code]: triangles of all six tetrahedra (bit c = corner c inside)");
    out.close();
    if (!out) {
        std::fprintf(stderr, "generate_tet_tables: cannot write %s\n", argv[1]);
        return 1;
    }
    return 0;
}
