// End to end on real DICOM (../shared/data/dicom): the CT phantom's skull becomes one clean printable shell, and
// the command line says what the DICOM reader did.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/io/volume_reader.h"
#include "core/mesh/mesh_check.h"
#include "core/pipeline.h"
#include "support/test_support.h"

namespace {

std::filesystem::path ctSeries() { return fp::test::sharedDataDir() / "dicom" / "ct-head-phantom-axial"; }

// Every 4 x 4 in-plane block becomes its brightest voxel: thin bone survives, the test stays a few seconds.
fp::Volume shrinkInPlane(const fp::Volume& volume, int64_t factor)
{
    fp::Volume out = volume;
    out.dims = {volume.dims[0] / factor, volume.dims[1] / factor, volume.dims[2]};
    out.spacing = {volume.spacing[0] * factor, volume.spacing[1] * factor, volume.spacing[2]};
    out.voxels.assign(static_cast<size_t>(out.voxelCount()), 0);
    for (int64_t z = 0; z < out.dims[2]; ++z) {
        for (int64_t y = 0; y < out.dims[1]; ++y) {
            for (int64_t x = 0; x < out.dims[0]; ++x) {
                uint8_t v = 0;
                for (int64_t dy = 0; dy < factor; ++dy) {
                    for (int64_t dx = 0; dx < factor; ++dx) v = std::max(v, volume.at(x * factor + dx, y * factor + dy, z));
                }
                out.voxels[out.index(x, y, z)] = v;
            }
        }
    }
    return out;
}

TEST(DicomEndToEnd, CtPhantomSkullConvertsToOneCleanShell)
{
    FP_REQUIRE_SHARED_DATA();
    const fp::Volume ct = shrinkInPlane(fp::readVolume(ctSeries()), 4);
    fp::PipelineOptions options;
    // Bone: 300 HU and above (the phantom's shell is about 700 HU; the head holder and table are below).
    options.threshold = static_cast<int>(std::lround((300.0 - ct.mapping.offset) * ct.mapping.scale));
    const fp::PrintMesh result = fp::buildPrintMesh(ct, options);
    EXPECT_TRUE(result.check.printable()) << result.check.problems();
    EXPECT_EQ(result.check.shell_count, 1);
    // The skull, not a fragment: head-sized across, in the LPS frame the reader keeps.
    std::array<float, 3> low{1e9f, 1e9f, 1e9f};
    std::array<float, 3> high{-1e9f, -1e9f, -1e9f};
    for (const auto& v : result.mesh.vertices) {
        for (int a = 0; a < 3; ++a) {
            low[a] = std::min(low[a], v[a]);
            high[a] = std::max(high[a], v[a]);
        }
    }
    EXPECT_GT(high[0] - low[0], 100.0f);
    EXPECT_GT(high[1] - low[1], 100.0f);
    EXPECT_GT(result.check.volume_mm3, 50e3);  // a shell of bone, well over 50 cm3
}

TEST(DicomEndToEnd, InfoOnAFolderSaysWhatTheReaderDid)
{
    FP_REQUIRE_SHARED_DATA();
    const std::string command = std::string(FETALPRINT_CLI_PATH) + " info '" + ctSeries().string() + "' -q 2>&1";
    std::string output;
    std::FILE* pipe = ::popen(command.c_str(), "r");
    ASSERT_NE(pipe, nullptr);
    std::array<char, 4096> buffer{};
    size_t n = 0;
    while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) output.append(buffer.data(), n);
    EXPECT_EQ(::pclose(pipe), 0) << output;
    for (const char* line : {"reader: DICOM folder: series 201 \"STD BRAIN 5MM\" (CT), 28 slices",
                             "reader: transfer syntax: Explicit VR Little Endian (1.2.840.10008.1.2.1)",
                             "reader: slice spacing 5 mm, from ImagePositionPatient",
                             "reader: rescale: value = 1 * stored + -1024", "dimensions: 512 x 512 x 28 voxels"})
        EXPECT_NE(output.find(line), std::string::npos) << line << "\n" << output;
}

}  // namespace
