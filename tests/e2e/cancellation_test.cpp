// Cancelling at every stage on the 300³ phantom: the flag is set from the progress callback when the stage is
// first reported; CancelledError must follow within a bound, and the output folder must stay empty.
// One test, so the phantom is generated once per process (ctest runs each test in its own process).
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

#include "core/error.h"
#include "core/io/metaimage_writer.h"
#include "core/pipeline.h"
#include "core/io/volume_reader.h"
#include "phantom/fetal_phantom.h"
#include "support/test_support.h"

namespace {

using Clock = std::chrono::steady_clock;

#ifdef FETALPRINT_SANITIZED_BUILD
constexpr int64_t kPhantomSize = 120;  // ASan + UBSan in Debug run many times slower; the bound stays the same
#else
constexpr int64_t kPhantomSize = 300;
#endif
// A correctness bound (no stage may run on for long after a cancel), not a performance target.
constexpr double kBoundSeconds = 2.0;

// Sets its flag the first time `stage` is reported and remembers when.
class CancelAtStage {
public:
    explicit CancelAtStage(std::string stage) : m_stage(std::move(stage)) {}

    fp::Progress progress()
    {
        return {[this](std::string_view stage, double) {
                    if (!m_set_at && stage == m_stage) {
                        m_set_at = Clock::now();
                        m_flag.store(true);
                    }
                },
                &m_flag};
    }
    const std::optional<Clock::time_point>& setAt() const { return m_set_at; }

private:
    std::string m_stage;
    std::atomic<bool> m_flag{false};
    std::optional<Clock::time_point> m_set_at;
};

bool isEmpty(const std::filesystem::path& dir) { return std::filesystem::directory_iterator(dir) == std::filesystem::directory_iterator(); }

TEST(Cancellation, EveryStageStopsPromptlyAndLeavesNothingBehind)
{
    const fp::Phantom phantom = fp::makeFetalPhantom({kPhantomSize, 1});
    fp::test::TempDir input;
    fp::writeMetaImage(input / "phantom.mha", phantom.volume, true);
    fp::PipelineOptions options;
    options.threshold = phantom.suggested_threshold;
    const fp::PrintMesh full = fp::buildPrintMesh(phantom.volume, options);
    ASSERT_TRUE(full.check.printable()) << full.check.problems();
    fp::test::TempDir output;

    const auto runUntilCancelled = [&](const std::string& stage, const fp::Progress& progress) {
        if (stage == "read") {
            fp::readVolume(input / "phantom.mha", {}, progress);
        } else if (stage == "threshold" || stage == "components" || stage == "cavities") {
            fp::segmentPrintMask(phantom.volume, options, progress);
        } else if (stage == "decimate") {
            fp::PipelineOptions decimating = options;  // whatever the phantom's size, decimation has work to do
            decimating.max_triangles = static_cast<int64_t>(full.mesh.triangles.size() / 2);
            fp::buildPrintMesh(phantom.volume, decimating, progress);
        } else if (stage == "surface" || stage == "smoothing" || stage == "check") {
            fp::buildPrintMesh(phantom.volume, options, progress);
        } else {
            fp::exportPrintableStl(output / "fetus.stl", full.mesh, "cancel test", progress);
        }
    };
    for (const std::string stage :
         {"read", "threshold", "components", "cavities", "surface", "smoothing", "decimate", "check", "write", "verify"}) {
        SCOPED_TRACE(stage);
        CancelAtStage cancel(stage);
        bool cancelled = false;
        try {
            runUntilCancelled(stage, cancel.progress());
        } catch (const fp::CancelledError&) {
            cancelled = true;
            ASSERT_TRUE(cancel.setAt()) << "cancelled before the stage was reported";
            const double seconds = std::chrono::duration<double>(Clock::now() - *cancel.setAt()).count();
            EXPECT_LT(seconds, kBoundSeconds) << "the stage ran on after the cancel";
            std::printf("cancelled at %-10s after %.3f s\n", stage.c_str(), seconds);
        }
        EXPECT_TRUE(cancel.setAt()) << "the stage was never reported";
        EXPECT_TRUE(cancelled) << "finished without noticing the cancel";
        EXPECT_TRUE(isEmpty(output.path())) << "something was left in the output folder";
    }
}

}  // namespace
