#pragma once
// The pipeline's stages, in the order they run, with the one name each has in progress reports, timings and
// front ends (CLI stage table, app progress bars). Every stage report uses stageName(); nothing repeats it.
#include <array>
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fp {

/// The stages in run order. Not every run has every stage (no filter chosen, no cut plane, a reused mask).
enum class Stage : uint8_t {
    Read,        ///< reading and converting the file to uint8
    Filter,      ///< speckle filter (median, Gaussian), optional
    Threshold,   ///< voxels at or above the threshold, inside the crop box, outside scissors cuts
    Components,  ///< keep the largest connected component
    Cavities,    ///< fill enclosed cavities
    Surface,     ///< marching tetrahedra (CPU reference or compute shader)
    Smoothing,   ///< Laplacian / Taubin with the print-safety pass
    Cut,         ///< flat base: plane cut and cap, optional
    Frame,       ///< print frame: scale to the print size, base on z = 0, optional
    Decimate,    ///< simplification to a triangle budget, optional
    Check,       ///< strict mesh check of the in-memory mesh
    Write,       ///< serialising the file (STL or 3MF) to a temporary
    Verify,      ///< reading the temporary back as a slicer does, checking it, fsync and rename
};

inline constexpr int kStageCount = static_cast<int>(Stage::Verify) + 1;

/// Every stage in run order.
inline constexpr std::array<Stage, kStageCount> kAllStages = {
    Stage::Read,    Stage::Filter, Stage::Threshold, Stage::Components, Stage::Cavities,
    Stage::Surface, Stage::Smoothing, Stage::Cut,    Stage::Frame,      Stage::Decimate,
    Stage::Check,   Stage::Write,  Stage::Verify};

/// The stage's name in progress reports and timings: "read", "filter", "threshold", … (lower case, one word).
constexpr std::string_view stageName(Stage stage)
{
    constexpr std::array<std::string_view, kStageCount> names = {
        "read", "filter", "threshold", "components", "cavities", "surface", "smoothing",
        "cut",  "frame",  "decimate",  "check",      "write",    "verify"};
    return names[static_cast<size_t>(stage)];
}

/// The stage a progress report names; nullopt for a name that is not a stage (e.g. "scan conversion").
constexpr std::optional<Stage> stageFromName(std::string_view name)
{
    for (const Stage stage : kAllStages)
        if (stageName(stage) == name) return stage;
    return std::nullopt;
}

/// How long one stage took.
struct StageTiming {
    Stage stage = Stage::Read;
    double seconds = 0.0;
};

/// The stages a run went through, in the order they ran.
using StageTimings = std::vector<StageTiming>;

/// Seconds spent in stage (summed if it ran more than once); 0 when it did not run.
inline double stageSeconds(const StageTimings& timings, Stage stage)
{
    double seconds = 0.0;
    for (const StageTiming& timing : timings)
        if (timing.stage == stage) seconds += timing.seconds;
    return seconds;
}

/// True when stage appears in timings.
inline bool ranStage(const StageTimings& timings, Stage stage)
{
    for (const StageTiming& timing : timings)
        if (timing.stage == stage) return true;
    return false;
}

/// Sum of every stage's seconds.
inline double totalSeconds(const StageTimings& timings)
{
    double seconds = 0.0;
    for (const StageTiming& timing : timings) seconds += timing.seconds;
    return seconds;
}

/// The stage table every front end shows (CLI summary, app details): one "  name  seconds s" line per stage
/// that ran, in stage order (repeated stages summed), then the total.
std::string stageTable(const StageTimings& timings);

/// Measures consecutive stages: each finish() records the time since construction or the previous finish().
class StageClock {
public:
    explicit StageClock(StageTimings& timings) : m_timings(timings) {}
    void finish(Stage stage)
    {
        const auto now = std::chrono::steady_clock::now();
        m_timings.push_back({stage, std::chrono::duration<double>(now - m_start).count()});
        m_start = now;
    }
    /// Starts the next stage's clock now (time since the last finish() is not counted).
    void restart() { m_start = std::chrono::steady_clock::now(); }

private:
    StageTimings& m_timings;
    std::chrono::steady_clock::time_point m_start = std::chrono::steady_clock::now();
};

}  // namespace fp
