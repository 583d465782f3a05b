#pragma once
// Command-line parsing for fetalprint-cli, separate from main() so it can be tested.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/pipeline.h"
#include "core/io/volume_reader.h"
#include "core/segmentation/speckle_filter.h"

namespace fp::cli {

enum class Command { Convert, Info, Help };

/// Where the surface is extracted (--backend): auto = the GPU only on a hardware renderer, else the CPU.
enum class SurfaceBackend { Auto, Cpu, Gpu };

/// The file format written: chosen by the output's extension (.3mf, else STL).
enum class OutputFormat { Stl, Threemf };

/// Exit codes: distinct per failure class so scripts can tell them apart.
enum ExitCode : int {
    kExitOk = 0,
    kExitUsage = 2,
    kExitInput = 3,
    kExitOutput = 4,
    kExitMeshCheck = 5,
    kExitCancelled = 130,
};

struct CliOptions {
    Command command = Command::Help;
    std::filesystem::path input;
    std::optional<std::filesystem::path> output;
    ReadOptions read;
    PipelineOptions pipeline;
    SpeckleFilter filter;  ///< --filter: applied between reading and the pipeline
    SurfaceBackend backend = SurfaceBackend::Auto;
    int threads = 0;  ///< --threads; 0 = the default (every core, or $FETALPRINT_THREADS)
    bool quiet = false;
};

/// Thrown for a bad command line; what() is the one-line message shown before the usage hint.
class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// Parses argv (without argv[0]). Throws UsageError with a one-line reason.
CliOptions parseCommandLine(const std::vector<std::string>& args);

/// The usage text.
const char* usageText();

/// The format the output path's extension asks for: .3mf (any case) is 3MF, anything else binary STL.
OutputFormat outputFormatFor(const std::filesystem::path& output);

/// Default output: the input's file name with its volume extension(s) replaced by .stl, in the current folder.
std::filesystem::path defaultOutputPath(const std::filesystem::path& input);

}  // namespace fp::cli
