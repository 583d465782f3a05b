#include "cli/cli_options.h"

#include <charconv>
#include <cmath>

#include "core/error.h"

namespace fp::cli {
namespace {

long parseInteger(const std::string& option, const std::string& text, long lo, long hi)
{
    long value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size() || value < lo || value > hi)
        throw UsageError(option + ": expected an integer " + std::to_string(lo) + ".." + std::to_string(hi) +
                         ", got \"" + text + "\"");
    return value;
}

double parseNumber(const std::string& option, const std::string& text)
{
    size_t used = 0;
    double value = 0.0;
    try {
        value = std::stod(text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used != text.size() || text.empty() || !std::isfinite(value))
        throw UsageError(option + ": expected a number, got \"" + text + "\"");
    return value;
}

// "PX,PY,PZ,NX,NY,NZ": a point and a non-zero normal, in mm.
CutPlane parseCutPlane(const std::string& option, const std::string& text)
{
    std::array<double, 6> values{};
    size_t start = 0;
    for (size_t k = 0; k < values.size(); ++k) {
        const size_t comma = text.find(',', start);
        const bool last = k + 1 == values.size();
        if ((comma == std::string::npos) != last)
            throw UsageError(option + ": expected six numbers PX,PY,PZ,NX,NY,NZ, got \"" + text + "\"");
        values[k] = parseNumber(option, text.substr(start, last ? std::string::npos : comma - start));
        start = comma + 1;
    }
    if (values[3] == 0.0 && values[4] == 0.0 && values[5] == 0.0)
        throw UsageError(option + ": the normal NX,NY,NZ must not be zero (it points to the side that is kept)");
    return {{values[0], values[1], values[2]}, {values[3], values[4], values[5]}};
}

// "X0,X1,Y0,Y1,Z0,Z1": inclusive voxel index ranges; checked against the volume's dimensions once it is read.
CropBox parseCrop(const std::string& option, const std::string& text)
{
    std::vector<std::string> parts(1);
    for (const char c : text) {
        if (c == ',') parts.emplace_back();
        else parts.back() += c;
    }
    if (parts.size() != 6)
        throw UsageError(option + ": expected X0,X1,Y0,Y1,Z0,Z1 (six voxel indices), got \"" + text + "\"");
    CropBox box;
    for (int a = 0; a < 3; ++a) {
        box.first[a] = parseInteger(option, parts[2 * a], 0, 1 << 20);
        box.last[a] = parseInteger(option, parts[2 * a + 1], 0, 1 << 20);
        if (box.first[a] > box.last[a])
            throw UsageError(option + ": the " + std::string(1, static_cast<char>('x' + a)) + " range " +
                             parts[2 * a] + ".." + parts[2 * a + 1] + " is reversed");
    }
    return box;
}

std::vector<std::string> split(const std::string& text, char separator)
{
    std::vector<std::string> parts(1);
    for (const char c : text) {
        if (c == separator) parts.emplace_back();
        else parts.back() += c;
    }
    return parts;
}

// "AXIS:U1,V1;U2,V2;...[:keep|:remove]": a polygon in the voxel indices (u, v) of the view along AXIS (x, y or z;
// cutPlaneAxes(): along z (x, y), along y (x, z), along x (y, z)), extruded through the whole depth.
ScissorsCut parseScissors(const std::string& option, const std::string& text)
{
    const std::string syntax = option + ": expected AXIS:U1,V1;U2,V2;U3,V3[;...][:keep] (AXIS x, y or z; at least "
                                        "three voxel-index points), got \"" + text + "\"";
    const std::vector<std::string> parts = split(text, ':');
    if (parts.size() < 2 || parts.size() > 3 || parts[0].size() != 1 || parts[0].find_first_of("xyz") != 0)
        throw UsageError(syntax);
    ScissorsCut cut;
    cut.axis = parts[0][0] - 'x';
    if (parts.size() == 3) {
        if (parts[2] != "keep" && parts[2] != "remove")
            throw UsageError(option + ": the last part must be keep (keep what is inside, remove the rest) or remove "
                                      "(the default), got \"" + parts[2] + "\"");
        cut.remove_inside = parts[2] == "remove";
    }
    std::vector<std::string> points = split(parts[1], ';');
    if (!points.empty() && points.back().empty()) points.pop_back();  // a trailing ';'
    for (const std::string& point : points) {
        const std::vector<std::string> uv = split(point, ',');
        if (uv.size() != 2) throw UsageError(syntax);
        cut.polygon.push_back({parseNumber(option, uv[0]), parseNumber(option, uv[1])});
    }
    try {
        validateScissorsCut(cut);
    } catch (const Error& error) {
        throw UsageError(option + ": " + error.reason());
    }
    return cut;
}

class ArgumentCursor {
public:
    explicit ArgumentCursor(const std::vector<std::string>& args) : m_args(args) {}
    bool done() const { return m_next >= m_args.size(); }
    const std::string& take() { return m_args[m_next++]; }
    const std::string& value(const std::string& option)
    {
        if (done()) throw UsageError(option + ": missing value");
        return take();
    }

private:
    const std::vector<std::string>& m_args;
    size_t m_next = 0;
};

}  // namespace

const char* usageText()
{
    return "usage: fetalprint-cli convert INPUT [-t T|auto] [--connectivity 6|18|26] [--no-fill-cavities]\n"
           "                      [--smoothing laplacian|taubin|none] [--iterations N] [--lambda L] [--mu M]\n"
           "                      [--raw-dims X Y Z] [--raw-spacing X Y Z] [--spacing MM] [-o OUT.stl] [-q]\n"
           "                      [--backend auto|cpu|gpu] [--threads N] [--filter median3|median5|gaussian:SIGMA]\n"
           "                      [--frame N] [--average-frames K] [--max-triangles N | --no-decimate] [--max-error-mm E]\n"
           "                      [--size-mm L] [--cut-plane PX,PY,PZ,NX,NY,NZ]\n"
           "                      [--crop X0,X1,Y0,Y1,Z0,Z1] [--scissors AXIS:U,V;U,V;U,V...[:keep]]...\n"
           "                      [--series N|UID] [--volume N]\n"
           "       fetalprint-cli info INPUT [--raw-dims X Y Z] [--raw-spacing X Y Z] [--spacing MM] [--frame N]\n"
           "                      [--series N|UID] [--volume N]\n"
           "\n"
           "convert  threshold the volume, keep the largest connected part (the fetus), fill enclosed cavities,\n"
           "         extract a closed surface (marching tetrahedra), smooth it, check it and write a binary STL.\n"
           "         Defaults: -t auto (Otsu), --connectivity 6, --smoothing laplacian (40 iterations, lambda 0.5;\n"
           "         taubin: 50 iterations, lambda 0.5, mu -0.53), output INPUT-NAME.stl in the current folder.\n"
           "         --backend: where the surface is extracted. gpu: an OpenGL 4.3 compute shader on a headless\n"
           "         context (EGL on a GPU, else OSMesa on the CPU); auto (default): the GPU only when it is real\n"
           "         hardware; cpu: the CPU reference. All give identical meshes; any GPU failure falls back to the CPU.\n"
           "         --threads: at most N threads (default: every core; $FETALPRINT_THREADS); the output is the same.\n"
           "         --filter: speckle filter before the threshold (default none): a 3x3x3 or 5x5x5 median, or a\n"
           "         Gaussian with SIGMA in mm (0 < SIGMA <= 10).\n"
           "         --frame N: the volume to use from a file holding several (Voluson 4D), 0 = the first;\n"
           "         --average-frames K: average K consecutive frames from N (default 1; the fetus may move).\n"
           "         --series N|UID: of a DICOM folder (or archive) holding several series, the one to read: its\n"
           "         index in info's list (0, the default, has the most slices) or its SeriesInstanceUID;\n"
           "         --volume N: of an enhanced multi-frame DICOM file holding several volumes (stacks, time\n"
           "         points), the one to read by its index in info's list (default: the one with the most frames).\n"
           "         -o OUT.3mf writes a 3MF (millimetres, one object named after the file) instead of an STL.\n"
           "         Decimation: a surface whose STL would exceed 50 MB is simplified to fit (quadric edge collapse,\n"
           "         still closed and 2-manifold, no triangle flipped, at most --max-error-mm from the unsimplified\n"
           "         surface, default 0.05). --max-triangles N: at most N triangles (0 = never decimate);\n"
           "         --no-decimate: keep every triangle. When the error bound stops it first, it says so.\n"
           "         --cut-plane: a flat base. Cuts the model by the plane through point P (mm, scan frame) with\n"
           "         normal N, keeps the side N points to and caps the cut flat; where the cut severs pieces (a hand),\n"
           "         keeps the largest. --size-mm: the longest side of the print in mm. With either, the file is in\n"
           "         the printer's frame (base on z = 0 facing down, centred on x = y = 0); without, in the scan's.\n"
           "         A print summary (size, volume, PLA), the overhang needing support and parts thinner than 0.8 mm\n"
           "         at that size are reported.\n"
           "         --crop: keep only the voxels with X0 <= x <= X1, Y0 <= y <= Y1, Z0 <= z <= Z1 (voxel indices,\n"
           "         inclusive; see info for the dimensions), applied before the largest part is chosen.\n"
           "         --scissors AXIS:U1,V1;U2,V2;U3,V3[;...][:keep]: the scissors of the app's slice views. A closed\n"
           "         polygon in the slice view along AXIS (x, y or z), in its voxel indices (along z: U = x, V = y;\n"
           "         along y: x, z; along x: y, z), cut through the whole depth along AXIS: the voxels inside are\n"
           "         removed (:keep removes those outside instead). Repeat it for several cuts; quote the value\n"
           "         (the shell reads ';'), e.g. --scissors 'z:10,10;60,10;60,50;10,50'. With --crop, before the\n"
           "         largest part is chosen.\n"
           "info     print dimensions, spacing, intensity mapping, histogram percentiles, suggested threshold;\n"
           "         the frames, series and volumes a file or folder holds, each with the index that chooses it.\n"
           "\n"
           "Inputs: .mha .mhd .nrrd .nhdr .nii .nii.gz .hdr/.img .vol (GE Kretz) .raw (needs --raw-dims),\n"
           "        DICOM: a folder of slices, an enhanced multi-frame or Voluson 3D file (.dcm or DICM magic),\n"
           "        .3dv/.4dv/.zip: a ZIP holding a .vol or DICOM files (read in memory).\n"
           "Exit codes: 0 ok, 2 usage, 3 input error, 4 output error, 5 mesh check failed, 130 cancelled.\n";
}

CliOptions parseCommandLine(const std::vector<std::string>& args)
{
    CliOptions options;
    if (args.empty() || args[0] == "-h" || args[0] == "--help" || args[0] == "help") return options;
    if (args[0] == "convert") options.command = Command::Convert;
    else if (args[0] == "info") options.command = Command::Info;
    else throw UsageError("unknown command \"" + args[0] + "\" (expected convert or info)");

    const std::vector<std::string> rest(args.begin() + 1, args.end());
    ArgumentCursor cursor(rest);
    bool smoothing_set = false;
    std::optional<int> iterations;
    std::optional<double> lambda;
    std::optional<double> mu;
    while (!cursor.done()) {
        const std::string arg = cursor.take();
        if (arg == "-h" || arg == "--help") {
            options.command = Command::Help;
            return options;
        } else if (arg == "-t" || arg == "--threshold") {
            const std::string& v = cursor.value(arg);
            if (v == "auto") options.pipeline.threshold.reset();
            else options.pipeline.threshold = static_cast<int>(parseInteger(arg, v, 0, 255));
        } else if (arg == "--connectivity") {
            const long c = parseInteger(arg, cursor.value(arg), 6, 26);
            if (c != 6 && c != 18 && c != 26) throw UsageError("--connectivity: expected 6, 18 or 26");
            options.pipeline.connectivity = static_cast<Connectivity>(c);
        } else if (arg == "--no-fill-cavities") {
            options.pipeline.fill_cavities = false;
        } else if (arg == "--smoothing") {
            SmoothingMethod method{};
            const std::string& v = cursor.value(arg);
            if (!parseSmoothingMethod(v, method))
                throw UsageError("--smoothing: expected laplacian, taubin or none, got \"" + v + "\"");
            options.pipeline.smoothing = defaultSmoothing(method);
            smoothing_set = true;
        } else if (arg == "--iterations") {
            iterations = static_cast<int>(parseInteger(arg, cursor.value(arg), 0, 10000));
        } else if (arg == "--lambda") {
            lambda = parseNumber(arg, cursor.value(arg));
            if (*lambda <= 0.0 || *lambda > 1.0) throw UsageError("--lambda: must be in (0, 1]");
        } else if (arg == "--mu") {
            mu = parseNumber(arg, cursor.value(arg));
            if (*mu >= 0.0 || *mu < -1.0) throw UsageError("--mu: must be in [-1, 0)");
        } else if (arg == "--raw-dims") {
            std::array<int64_t, 3> dims{};
            for (auto& d : dims) d = parseInteger(arg, cursor.value(arg), 1, 1 << 20);
            options.read.raw_dims = dims;
        } else if (arg == "--raw-spacing") {
            for (auto& s : options.read.raw_spacing) {
                s = parseNumber(arg, cursor.value(arg));
                if (s <= 0.0) throw UsageError("--raw-spacing: each spacing must be > 0 mm");
            }
        } else if (arg == "--spacing") {
            options.read.scan_conversion_spacing_mm = parseNumber(arg, cursor.value(arg));
            if (options.read.scan_conversion_spacing_mm < 0.05 || options.read.scan_conversion_spacing_mm > 10.0)
                throw UsageError("--spacing: must be 0.05..10 mm");
        } else if (arg == "-o" || arg == "--output") {
            options.output = cursor.value(arg);
        } else if (arg == "--backend") {
            const std::string& v = cursor.value(arg);
            if (v == "auto") options.backend = SurfaceBackend::Auto;
            else if (v == "cpu") options.backend = SurfaceBackend::Cpu;
            else if (v == "gpu") options.backend = SurfaceBackend::Gpu;
            else throw UsageError("--backend: expected auto, cpu or gpu, got \"" + v + "\"");
        } else if (arg == "--threads") {
            options.threads = static_cast<int>(parseInteger(arg, cursor.value(arg), 1, 256));
        } else if (arg == "--filter") {
            const std::string& v = cursor.value(arg);
            const auto filter = parseSpeckleFilter(v);
            if (!filter)
                throw UsageError("--filter: expected median3, median5 or gaussian:SIGMA (SIGMA in mm, 0 < SIGMA <= 10), "
                                 "got \"" + v + "\"");
            options.filter = *filter;
        } else if (arg == "--frame") {
            options.read.frame = parseInteger(arg, cursor.value(arg), 0, 65535);
        } else if (arg == "--series") {
            const std::string& v = cursor.value(arg);
            if (!v.empty() && v.find_first_not_of("0123456789") == std::string::npos) {
                options.read.series = parseInteger(arg, v, 0, 1000000);
            } else {
                if (v.empty() || v.find_first_not_of("0123456789.") != std::string::npos || v.size() > 64)
                    throw UsageError("--series: expected an index N from info's list or a SeriesInstanceUID "
                                     "(digits and dots), got \"" + v + "\"");
                options.read.series_uid = v;
            }
        } else if (arg == "--volume") {
            options.read.volume = parseInteger(arg, cursor.value(arg), 0, 1000000);
        } else if (arg == "--average-frames") {
            options.read.average_frames = parseInteger(arg, cursor.value(arg), 1, 65535);
        } else if (arg == "--max-triangles") {
            options.pipeline.max_triangles = parseInteger(arg, cursor.value(arg), 0, 2'000'000'000);
            if (options.pipeline.max_triangles > 0 && options.pipeline.max_triangles < 4)
                throw UsageError("--max-triangles: a closed surface needs at least 4 triangles (0 = never decimate)");
        } else if (arg == "--no-decimate") {
            options.pipeline.max_triangles = 0;
        } else if (arg == "--max-error-mm") {
            options.pipeline.max_decimation_error = parseNumber(arg, cursor.value(arg));
            if (options.pipeline.max_decimation_error < 0.001 || options.pipeline.max_decimation_error > 10.0)
                throw UsageError("--max-error-mm: must be 0.001..10 mm");
        } else if (arg == "--size-mm") {
            const double size = parseNumber(arg, cursor.value(arg));
            if (size < 1.0 || size > 2000.0) throw UsageError("--size-mm: must be 1..2000 mm");
            options.pipeline.print_size_mm = size;
        } else if (arg == "--cut-plane") {
            options.pipeline.cut_plane = parseCutPlane(arg, cursor.value(arg));
        } else if (arg == "--crop") {
            options.pipeline.crop = parseCrop(arg, cursor.value(arg));
        } else if (arg == "--scissors") {
            options.pipeline.scissors.push_back(parseScissors(arg, cursor.value(arg)));
        } else if (arg == "-q" || arg == "--quiet") {
            options.quiet = true;
        } else if (!arg.empty() && arg[0] == '-' && arg != "-") {
            throw UsageError("unknown option \"" + arg + "\"");
        } else if (options.input.empty()) {
            options.input = arg;
        } else {
            throw UsageError("more than one input given (\"" + options.input.string() + "\" and \"" + arg + "\")");
        }
    }
    if (options.input.empty()) throw UsageError("no INPUT volume given");
    if (options.command == Command::Info && options.output) throw UsageError("info does not write a file (-o)");
    if (options.command == Command::Info && options.pipeline.crop) throw UsageError("--crop applies to convert only");
    if (options.command == Command::Info && !options.pipeline.scissors.empty())
        throw UsageError("--scissors applies to convert only");
    SmoothingOptions& smoothing = options.pipeline.smoothing;
    if ((iterations || lambda || mu) && smoothing_set && smoothing.method == SmoothingMethod::None)
        throw UsageError("--iterations/--lambda/--mu given with --smoothing none");
    if (mu && smoothing.method != SmoothingMethod::Taubin) throw UsageError("--mu applies to --smoothing taubin only");
    if (iterations) smoothing.iterations = *iterations;
    if (lambda) smoothing.lambda = *lambda;
    if (mu) smoothing.mu = *mu;
    if (smoothing.method == SmoothingMethod::Taubin && -smoothing.mu <= smoothing.lambda)
        throw UsageError("--mu: Taubin needs |mu| > lambda to avoid shrinking");
    return options;
}

OutputFormat outputFormatFor(const std::filesystem::path& output)
{
    std::string ext = output.extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext == ".3mf" ? OutputFormat::Threemf : OutputFormat::Stl;
}

std::filesystem::path defaultOutputPath(const std::filesystem::path& input)
{
    // A DICOM folder given as "dir/" is named after dir.
    std::string name = input.has_filename() ? input.filename().string() : input.parent_path().filename().string();
    for (const char* ext : {".nii.gz", ".img.gz", ".mha", ".mhd", ".nrrd", ".nhdr", ".nii", ".hdr", ".img", ".vol",
                            ".raw", ".dcm"}) {
        const std::string e = ext;
        if (name.size() > e.size()) {
            std::string tail = name.substr(name.size() - e.size());
            for (char& c : tail) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
            if (tail == e) {
                name.resize(name.size() - e.size());
                break;
            }
        }
    }
    return std::filesystem::path(name + ".stl");
}

}  // namespace fp::cli
