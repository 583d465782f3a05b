// fetalprint-phantom: writes the synthetic fetal ultrasound phantom (and optionally its truth mask) as .mha.
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <new>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "core/error.h"
#include "core/io/metaimage_writer.h"
#include "phantom/fetal_phantom.h"

namespace {

constexpr const char* kUsage =
    "usage: fetalprint-phantom [--size N] [--seed S] -o OUT.mha [--truth TRUTH.mha] [--raw]\n"
    "\n"
    "Writes a synthetic fetal 3-D ultrasound volume (N x N x N uint8 voxels over a 150 mm field of view)\n"
    "as a MetaImage file, zlib-compressed unless --raw.\n"
    "  --size N         voxels per axis, 8 to 1024 (default 128)\n"
    "  --seed S         speckle and debris seed, 0 to 2^64-1 (default 1)\n"
    "  -o, --output     the volume to write\n"
    "  --truth PATH     also write the truth mask (0/1: the fetus with its cavities filled)\n"
    "  --raw            store the voxels uncompressed\n"
    "Exit codes (as fetalprint-cli): 0 ok, 2 usage, 4 output error, 1 out of memory.\n";

constexpr int kExitUsage = 2;
constexpr int kExitOutput = 4;
constexpr int kExitOutOfMemory = 1;
constexpr int64_t kMinSize = 8;
constexpr int64_t kMaxSize = 1024;

struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct Arguments {
    fp::PhantomOptions phantom;
    std::filesystem::path output;
    std::optional<std::filesystem::path> truth;
    bool compress = true;
    bool help = false;
};

template <typename T>
T parseNumber(std::string_view option, std::string_view text)
{
    T value{};
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc{} || end != text.data() + text.size())
        throw UsageError(std::string(option) + " expects a whole number, got \"" + std::string(text) + "\"");
    return value;
}

Arguments parseArguments(int argc, char** argv)
{
    Arguments args;
    for (int i = 1; i < argc; ++i) {
        std::string_view arg = argv[i];
        std::optional<std::string_view> inline_value;
        if (arg.starts_with("--") && arg.find('=') != std::string_view::npos) {
            inline_value = arg.substr(arg.find('=') + 1);
            arg = arg.substr(0, arg.find('='));
        }
        const auto value = [&]() -> std::string_view {
            if (inline_value) return *inline_value;
            if (i + 1 >= argc) throw UsageError(std::string(arg) + " needs a value");
            return argv[++i];
        };
        if (arg == "-h" || arg == "--help") {
            args.help = true;
        } else if (arg == "--size") {
            args.phantom.size = parseNumber<int64_t>(arg, value());
            if (args.phantom.size < kMinSize || args.phantom.size > kMaxSize)
                throw UsageError("--size must be between 8 and 1024, got " + std::to_string(args.phantom.size));
        } else if (arg == "--seed") {
            args.phantom.seed = parseNumber<uint64_t>(arg, value());
        } else if (arg == "-o" || arg == "--output") {
            args.output = value();
        } else if (arg == "--truth") {
            args.truth = std::filesystem::path(value());
        } else if (arg == "--raw") {
            if (inline_value) throw UsageError("--raw takes no value");
            args.compress = false;
        } else {
            throw UsageError("unknown option \"" + std::string(arg) + "\"");
        }
    }
    if (!args.help && args.output.empty()) throw UsageError("no output file (-o OUT.mha)");
    return args;
}

std::string formatNumber(double value)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.7g", value);
    return text;
}

void reportWritten(const std::filesystem::path& path, const std::string& what)
{
    std::error_code ec;
    const auto bytes = std::filesystem::file_size(path, ec);
    std::printf("wrote %s: %s, %llu bytes\n", path.c_str(), what.c_str(), static_cast<unsigned long long>(bytes));
}

int run(const Arguments& args)
{
    const fp::Phantom phantom = fp::makeFetalPhantom(args.phantom);
    const fp::Volume& volume = phantom.volume;
    const std::string geometry = std::to_string(volume.dims[0]) + "^3 voxels of " + formatNumber(volume.spacing[0]) +
                                 " mm" + (args.compress ? ", zlib" : ", uncompressed");

    fp::writeMetaImage(args.output, volume, args.compress);
    reportWritten(args.output, "phantom, seed " + std::to_string(args.phantom.seed) + ", " + geometry +
                                   ", suggested threshold " + std::to_string(phantom.suggested_threshold));
    if (args.truth) {
        fp::Volume truth = volume;
        truth.voxels.assign(phantom.truth_mask.begin(), phantom.truth_mask.end());
        fp::writeMetaImage(*args.truth, truth, args.compress);
        reportWritten(*args.truth,
                      "truth mask (0/1), " + formatNumber(phantom.truth_volume_mm3) + " mm^3, " + geometry);
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv)
{
    Arguments args;
    try {
        args = parseArguments(argc, argv);
    } catch (const UsageError& error) {
        std::fprintf(stderr, "fetalprint-phantom: %s (see --help)\n", error.what());
        return kExitUsage;
    }
    if (args.help) {
        std::fputs(kUsage, stdout);
        return 0;
    }
    try {
        return run(args);
    } catch (const fp::Error& error) {
        std::fprintf(stderr, "fetalprint-phantom: %s\n", error.what());
        return kExitOutput;
    } catch (const std::bad_alloc&) {
        std::fprintf(stderr, "fetalprint-phantom: out of memory\n");
        return kExitOutOfMemory;
    }
}
