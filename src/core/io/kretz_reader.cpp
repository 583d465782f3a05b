#include "core/io/kretz_reader.h"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <limits>
#include <numbers>
#include <string>
#include <thread>

#include "core/error.h"
#include "core/parallel_for.h"

namespace fp {
namespace {

constexpr std::string_view kMagic = "KRETZFILE 1.0   ";
constexpr uint64_t kItemHeaderBytes = 8;
constexpr double kHalfPi = std::numbers::pi / 2.0;

struct Tag {
    uint16_t group;
    uint16_t element;
    const char* what;
    bool is(uint16_t g, uint16_t e) const { return group == g && element == e; }
};

constexpr Tag kDims[3] = {{0xC000, 0x0001, "dimension I (radial samples)"},
                          {0xC000, 0x0002, "dimension J (theta lines)"},
                          {0xC000, 0x0003, "dimension K (phi planes)"}};
constexpr Tag kResolution{0xC100, 0x0001, "radial resolution"};
constexpr Tag kOffset1{0xC200, 0x0001, "offset1"};
constexpr Tag kOffset2{0xC200, 0x0002, "offset2"};
constexpr Tag kPhiTable{0xC300, 0x0001, "phi angle table"};
constexpr Tag kThetaTable{0xC300, 0x0002, "theta angle table"};
constexpr Tag kGreyVoxels{0xD000, 0x0001, "grey voxels"};
constexpr Tag kFrames{0xD600, 0x0001, "4D frames"};
constexpr Tag kCartesianSpacing{0x0010, 0x0022, "Cartesian spacing"};
constexpr uint16_t kWaveletGroup = 0x0002;
constexpr uint16_t kWaveletElements[3] = {0x1000, 0x1100, 0x1200};

std::string tagText(uint16_t group, uint16_t element)
{
    char text[16];
    std::snprintf(text, sizeof text, "%04X,%04X", group, element);
    return text;
}

std::string fieldOf(const Tag& tag) { return tagText(tag.group, tag.element) + " (" + tag.what + ")"; }

std::string number(double value)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", value);
    return text;
}

/// Everything the item scan found, still unvalidated.
struct RawHeader {
    std::array<std::optional<uint16_t>, 3> dims;
    std::optional<double> resolution_m, offset1, offset2, cartesian_spacing;
    std::optional<std::vector<double>> theta, phi;
    std::optional<uint64_t> voxel_offset, voxel_bytes;
    std::optional<uint64_t> frames_offset, frames_bytes;
};

/// Walks the tagged items of a Kretz file held on disk (read piecewise) or in memory (a whole file).
class ItemScanner {
public:
    explicit ItemScanner(const std::filesystem::path& path) : m_file(path.string())
    {
        std::error_code ec;
        m_size = std::filesystem::file_size(path, ec);
        if (ec) fail("", "cannot read the file size: " + ec.message());
        m_in.emplace(path, std::ios::binary);
        if (!*m_in) fail("", "cannot open the file");
    }

    ItemScanner(std::span<const uint8_t> bytes, std::string name)
        : m_file(std::move(name)), m_bytes(bytes), m_size(bytes.size())
    {
    }

    RawHeader scan()
    {
        if (m_size < kMagic.size())
            fail("magic", "file is " + std::to_string(m_size) + " bytes, too short for a Kretz file");
        if (read(kMagic.size()) != std::vector<uint8_t>(kMagic.begin(), kMagic.end()))
            fail("magic", "not a Kretz file (does not start with \"KRETZFILE 1.0\")");
        RawHeader header;
        uint64_t pos = kMagic.size();
        m_pos = pos;
        while (pos < m_size) {
            if (m_size - pos < kItemHeaderBytes)
                fail("item at byte " + std::to_string(pos), "truncated item header (" + std::to_string(m_size - pos) +
                                                                " of 8 bytes)");
            const std::vector<uint8_t> head = read(kItemHeaderBytes);
            const uint16_t group = le16(head.data());
            const uint16_t element = le16(head.data() + 2);
            const uint64_t length = le32(head.data() + 4);
            pos += kItemHeaderBytes;
            if (length > m_size - pos)
                fail(tagText(group, element), "item claims " + std::to_string(length) + " bytes but only " +
                                                  std::to_string(m_size - pos) + " remain in the file");
            m_pos = pos;
            takeItem(header, group, element, pos, length);
            pos += length;
            m_pos = pos;
        }
        return header;
    }

    /// count bytes at offset, typically voxels found by scan(), read once the header has been validated.
    std::vector<uint8_t> readAt(uint64_t offset, uint64_t count)
    {
        m_pos = offset;
        return read(count);
    }

    [[noreturn]] void fail(const std::string& field, const std::string& reason) const
    {
        throw InputError(m_file, field, reason);
    }

private:
    void takeItem(RawHeader& header, uint16_t group, uint16_t element, uint64_t pos, uint64_t length)
    {
        if (group == kWaveletGroup && std::ranges::find(kWaveletElements, element) != std::end(kWaveletElements))
            fail(tagText(group, element), "the file is wavelet-compressed (GE's proprietary compression, which no "
                                          "open reader decodes); open it in GE 4D View and save it again as .vol "
                                          "with \"Wavelet compression\" set to None");
        for (int a = 0; a < 3; ++a)
            if (kDims[a].is(group, element)) header.dims[a] = readU16(kDims[a], length);
        if (kResolution.is(group, element)) header.resolution_m = readDouble(kResolution, length);
        if (kOffset1.is(group, element)) header.offset1 = readDouble(kOffset1, length);
        if (kOffset2.is(group, element)) header.offset2 = readDouble(kOffset2, length);
        if (kCartesianSpacing.is(group, element)) header.cartesian_spacing = readSpacing(length);
        if (kThetaTable.is(group, element)) header.theta = readDoubles(kThetaTable, length);
        if (kPhiTable.is(group, element)) header.phi = readDoubles(kPhiTable, length);
        if (kGreyVoxels.is(group, element)) {
            header.voxel_offset = pos;
            header.voxel_bytes = length;
        }
        if (kFrames.is(group, element)) {
            header.frames_offset = pos;
            header.frames_bytes = length;
        }
    }

    uint16_t readU16(const Tag& tag, uint64_t length)
    {
        if (length != 2) fail(fieldOf(tag), "expected a 2-byte uint16, got " + std::to_string(length) + " bytes");
        return le16(read(2).data());
    }

    double readDouble(const Tag& tag, uint64_t length)
    {
        if (length != 8) fail(fieldOf(tag), "expected an 8-byte double, got " + std::to_string(length) + " bytes");
        return std::bit_cast<double>(le64(read(8).data()));
    }

    double readSpacing(uint64_t length)
    {
        if (length == 4) return std::bit_cast<float>(static_cast<uint32_t>(le32(read(4).data())));
        if (length != 8)
            fail(fieldOf(kCartesianSpacing), "expected an 8-byte double, got " + std::to_string(length) + " bytes");
        return std::bit_cast<double>(le64(read(8).data()));
    }

    std::vector<double> readDoubles(const Tag& tag, uint64_t length)
    {
        if (length % 8 != 0 || length > 8 * uint64_t{65535})
            fail(fieldOf(tag), std::to_string(length) + " bytes is not a table of at most 65535 doubles");
        const std::vector<uint8_t> bytes = read(length);
        std::vector<double> values(length / 8);
        for (size_t n = 0; n < values.size(); ++n) values[n] = std::bit_cast<double>(le64(bytes.data() + 8 * n));
        return values;
    }

    /// The next count bytes at the read position, which then moves past them.
    std::vector<uint8_t> read(uint64_t count)
    {
        if (count > m_size || m_pos > m_size - count)
            fail("", "cannot read " + std::to_string(count) + " bytes at byte " + std::to_string(m_pos) +
                         " (the file changed or is unreadable)");
        std::vector<uint8_t> bytes(count);
        if (m_in) {
            m_in->clear();
            m_in->seekg(static_cast<std::streamoff>(m_pos));
            m_in->read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(count));
            if (static_cast<uint64_t>(m_in->gcount()) != count)
                fail("", "cannot read " + std::to_string(count) + " bytes (the file changed or is unreadable)");
        } else {
            std::copy_n(m_bytes.begin() + static_cast<ptrdiff_t>(m_pos), count, bytes.begin());
        }
        m_pos += count;
        return bytes;
    }

    static uint16_t le16(const uint8_t* p) { return static_cast<uint16_t>(p[0] | (p[1] << 8)); }
    static uint64_t le32(const uint8_t* p)
    {
        return uint64_t{p[0]} | (uint64_t{p[1]} << 8) | (uint64_t{p[2]} << 16) | (uint64_t{p[3]} << 24);
    }
    static uint64_t le64(const uint8_t* p) { return le32(p) | (le32(p + 4) << 32); }

    std::string m_file;
    std::optional<std::ifstream> m_in;  ///< set when reading from disk
    std::span<const uint8_t> m_bytes;   ///< the whole file when reading from memory
    uint64_t m_size = 0;
    uint64_t m_pos = 0;  ///< the next byte read() returns
};

/// The sweep half of the inverse map: φ and r·cos θ from (y, z), on the branch |φ| < π/2, r·cos θ > 0.
/// With u = r·cos θ − D: z − D = u·cos φ and −y = u·sin φ, so φ = atan(−y / (z − D)) and u = sign(z − D)·|(z − D, y)|;
/// the other branch (−u, φ ± π) has |φ| > π/2. Then (x, r·cos θ) gives r = |(x, r·cos θ)| and θ = atan(x / r·cos θ).
struct Sweep {
    double phi;
    double fan_z;  ///< r·cos θ
};

std::optional<Sweep> invertSweep(double y, double z, double axis_mm)
{
    const double w = z - axis_mm;
    if (w == 0.0) return std::nullopt;  // φ = ±π/2
    const double fan_z = std::copysign(std::hypot(w, y), w) + axis_mm;
    if (!(fan_z > 0.0)) return std::nullopt;  // |θ| >= π/2: behind the probe
    return Sweep{std::atan(-y / w), fan_z};
}

/// Fractional position of value in a strictly monotonic table (either direction), or −1 outside its range.
double fractionalIndex(std::span<const double> table, double value)
{
    const bool increasing = table.back() > table.front();
    const double lo = increasing ? table.front() : table.back();
    const double hi = increasing ? table.back() : table.front();
    if (!(value >= lo && value <= hi)) return -1.0;
    const auto above = increasing ? std::upper_bound(table.begin(), table.end(), value)
                                  : std::upper_bound(table.begin(), table.end(), value, std::greater<>{});
    const ptrdiff_t n = std::clamp<ptrdiff_t>(above - table.begin() - 1, 0, std::ssize(table) - 2);
    const double t = (value - table[n]) / (table[n + 1] - table[n]);
    return static_cast<double>(n) + std::clamp(t, 0.0, 1.0);
}

/// Centred angles from a file table: finite, inside (0, π), strictly monotonic; throws otherwise.
std::vector<double> centredAngles(const ItemScanner& scanner, const Tag& tag, const std::vector<double>& table,
                                  int64_t expected)
{
    if (std::ssize(table) != expected)
        scanner.fail(fieldOf(tag), "has " + std::to_string(table.size()) + " angles but the volume has " +
                                       std::to_string(expected) + " along that axis");
    std::vector<double> centred(table.size());
    for (size_t n = 0; n < table.size(); ++n) {
        if (!(table[n] > 0.0 && table[n] < std::numbers::pi))
            scanner.fail(fieldOf(tag), "angle " + std::to_string(n) + " is " + number(table[n]) +
                                           " rad, outside (0, pi)");
        centred[n] = table[n] - kHalfPi;
    }
    const bool increasing = centred[1] > centred[0];
    for (size_t n = 1; n < centred.size(); ++n)
        if (increasing ? !(centred[n] > centred[n - 1]) : !(centred[n] < centred[n - 1]))
            scanner.fail(fieldOf(tag), "angles are not strictly monotonic at entry " + std::to_string(n));
    return centred;
}

void requireVoxelLimit(const ItemScanner& scanner, const std::string& field, const std::string& what,
                       const std::array<int64_t, 3>& dims, int64_t max_voxels)
{
    const double count = static_cast<double>(dims[0]) * static_cast<double>(dims[1]) * static_cast<double>(dims[2]);
    if (count > static_cast<double>(max_voxels))
        scanner.fail(field, what + " " + std::to_string(dims[0]) + "x" + std::to_string(dims[1]) + "x" +
                                std::to_string(dims[2]) + " exceeds the limit of " + std::to_string(max_voxels) +
                                " voxels");
}

/// The fan's bounding box from the forward map on every boundary sample; sets the output grid.
void computeOutputGrid(const ItemScanner& scanner, KretzGeometry& g, const ReadOptions& options)
{
    const double h = options.scan_conversion_spacing_mm;
    if (!(h > 0.0 && std::isfinite(h)))
        scanner.fail("scan_conversion_spacing_mm", "must be a positive number of mm, got " + number(h));
    const auto [ni, nj, nk] = g.sample_dims;
    const double d = g.axisDistanceMm();
    std::array<double, 3> lo{HUGE_VAL, HUGE_VAL, HUGE_VAL};
    std::array<double, 3> hi{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
    auto add = [&](int64_t i, int64_t j, int64_t k) {
        const double r = g.firstRadiusMm() + static_cast<double>(i) * g.resolution_mm;
        const auto p = kretzToCartesian({r, g.theta[j], g.phi[k]}, d);
        for (int a = 0; a < 3; ++a) {
            lo[a] = std::min(lo[a], p[a]);
            hi[a] = std::max(hi[a], p[a]);
        }
    };
    for (int64_t k = 0; k < nk; ++k)
        for (int64_t j = 0; j < nj; ++j) {
            add(0, j, k);
            add(ni - 1, j, k);
        }
    for (int64_t k = 0; k < nk; ++k)
        for (int64_t i = 0; i < ni; ++i) {
            add(i, 0, k);
            add(i, nj - 1, k);
        }
    for (int64_t j = 0; j < nj; ++j)
        for (int64_t i = 0; i < ni; ++i) {
            add(i, j, 0);
            add(i, j, nk - 1);
        }
    for (int a = 0; a < 3; ++a) {
        const double steps = std::floor((hi[a] - lo[a]) / h + 1e-9);
        if (!std::isfinite(steps) || steps > 1e9)
            scanner.fail(fieldOf(kResolution), "the fan's extent is not a sane size (" + number(hi[a] - lo[a]) +
                                                   " mm) at " + number(h) + " mm spacing");
        g.output_dims[a] = static_cast<int64_t>(steps) + 1;
        g.output_origin[a] = lo[a];
    }
    g.output_spacing_mm = h;
    requireVoxelLimit(scanner, "scan_conversion_spacing_mm",
                      "scan conversion at " + number(h) + " mm would give", g.output_dims, options.max_voxels);
}

KretzGeometry validate(const ItemScanner& scanner, const RawHeader& raw, const ReadOptions& options)
{
    KretzGeometry g;
    for (int a = 0; a < 3; ++a) {
        if (!raw.dims[a]) scanner.fail(fieldOf(kDims[a]), "required tag is missing");
        if (*raw.dims[a] == 0) scanner.fail(fieldOf(kDims[a]), "dimension is 0");
        g.sample_dims[a] = *raw.dims[a];
    }
    if (!raw.voxel_bytes) scanner.fail(fieldOf(kGreyVoxels), "required tag is missing");
    const int64_t count = g.sample_dims[0] * g.sample_dims[1] * g.sample_dims[2];
    if (static_cast<uint64_t>(count) != *raw.voxel_bytes)
        scanner.fail(fieldOf(kGreyVoxels), "holds " + std::to_string(*raw.voxel_bytes) + " bytes but I*J*K = " +
                                               std::to_string(count));
    requireVoxelLimit(scanner, fieldOf(kGreyVoxels), "the sample grid", g.sample_dims, options.max_voxels);
    if (raw.frames_bytes) {
        const uint64_t frame_bytes = static_cast<uint64_t>(count);
        if (*raw.frames_bytes == 0 || *raw.frames_bytes % frame_bytes != 0)
            scanner.fail(fieldOf(kFrames), "holds " + std::to_string(*raw.frames_bytes) +
                                               " bytes, not a whole number of frames of I*J*K = " +
                                               std::to_string(count) + " samples");
        g.frame_count = static_cast<int64_t>(*raw.frames_bytes / frame_bytes);
    }

    if (!raw.theta && !raw.phi && raw.cartesian_spacing) {
        const double s = *raw.cartesian_spacing;
        if (!(s > 0.0 && std::isfinite(s)))
            scanner.fail(fieldOf(kCartesianSpacing), "must be a positive number, got " + number(s));
        // The tag's unit is not documented; real spacings are 0.1–2 mm, so a value below 0.01 must be metres.
        g.cartesian = true;
        g.cartesian_spacing_mm = s < 0.01 ? s * 1000.0 : s;
        g.output_dims = g.sample_dims;
        g.output_spacing_mm = g.cartesian_spacing_mm;
        return g;
    }
    if (!raw.theta) scanner.fail(fieldOf(kThetaTable), "required tag is missing (and no Cartesian spacing 0010,0022)");
    if (!raw.phi) scanner.fail(fieldOf(kPhiTable), "required tag is missing");
    if (!raw.resolution_m) scanner.fail(fieldOf(kResolution), "required tag is missing");
    if (!raw.offset1) scanner.fail(fieldOf(kOffset1), "required tag is missing");
    if (!raw.offset2) scanner.fail(fieldOf(kOffset2), "required tag is missing");
    const double resolution_m = *raw.resolution_m;
    if (!(resolution_m > 0.0 && std::isfinite(resolution_m)))
        scanner.fail(fieldOf(kResolution), "must be a positive number of metres, got " + number(resolution_m));
    if (!(*raw.offset1 >= 0.0 && std::isfinite(*raw.offset1)))
        scanner.fail(fieldOf(kOffset1), "must be a finite number >= 0, got " + number(*raw.offset1));
    if (!std::isfinite(*raw.offset2)) scanner.fail(fieldOf(kOffset2), "must be finite, got " + number(*raw.offset2));
    for (int a = 0; a < 3; ++a)
        if (g.sample_dims[a] < 2) scanner.fail(fieldOf(kDims[a]), "a scanned volume needs at least 2 samples");

    g.resolution_mm = resolution_m * 1000.0;
    g.offset1 = *raw.offset1;
    g.offset2 = *raw.offset2;
    g.theta = centredAngles(scanner, kThetaTable, *raw.theta, g.sample_dims[1]);
    g.phi = centredAngles(scanner, kPhiTable, *raw.phi, g.sample_dims[2]);
    g.theta_range = {std::min(g.theta.front(), g.theta.back()), std::max(g.theta.front(), g.theta.back())};
    g.phi_range = {std::min(g.phi.front(), g.phi.back()), std::max(g.phi.front(), g.phi.back())};
    computeOutputGrid(scanner, g, options);
    return g;
}

/// θ index as a function of s = tan θ = x / (r cos θ), tabulated densely so the inner loop needs no atan.
struct ThetaLookup {
    double s_lo = 0.0;
    double s_hi = 0.0;
    double steps_per_s = 0.0;
    std::vector<float> index;

    explicit ThetaLookup(std::span<const double> theta, double theta_lo, double theta_hi)
        : s_lo(std::tan(theta_lo)), s_hi(std::tan(theta_hi))
    {
        const size_t n = std::max<size_t>(4096, 16 * theta.size());
        index.resize(n);
        steps_per_s = static_cast<double>(n - 1) / (s_hi - s_lo);
        for (size_t m = 0; m < n; ++m) {
            const double s = s_lo + static_cast<double>(m) / steps_per_s;
            const double angle = std::clamp(std::atan(s), theta_lo, theta_hi);
            index[m] = static_cast<float>(fractionalIndex(theta, angle));
        }
    }

    /// Fractional θ index, or −1 outside the fan.
    float at(double s) const
    {
        if (!(s >= s_lo && s <= s_hi)) return -1.0f;
        const double t = (s - s_lo) * steps_per_s;
        const size_t m = std::min(static_cast<size_t>(t), index.size() - 2);
        const float f = static_cast<float>(t - static_cast<double>(m));
        return index[m] + f * (index[m + 1] - index[m]);
    }
};

/// Scan-converts output slice z = kz (one slab): per row the φ part of the inverse, per voxel the fan part.
void convertSlice(const KretzGeometry& g, const ThetaLookup& lookup, std::span<const uint8_t> samples, int64_t kz,
                  uint8_t* slice)
{
    const auto [ni, nj, nk] = g.sample_dims;
    const int64_t nx = g.output_dims[0];
    const int64_t ny = g.output_dims[1];
    const double h = g.output_spacing_mm;
    const double d = g.axisDistanceMm();
    const double inv_r = 1.0 / g.resolution_mm;
    const float max_i = static_cast<float>(ni - 1);
    const float max_j = static_cast<float>(nj - 1);
    const size_t stride_j = static_cast<size_t>(ni);
    const size_t stride_k = static_cast<size_t>(ni * nj);
    const double z = g.output_origin[2] + static_cast<double>(kz) * h;
    for (int64_t ky = 0; ky < ny; ++ky) {
        const auto sweep = invertSweep(g.output_origin[1] + static_cast<double>(ky) * h, z, d);
        if (!sweep) continue;
        const double fk = fractionalIndex(g.phi, sweep->phi);
        if (fk < 0.0) continue;
        const double c = sweep->fan_z;
        const int64_t k0 = std::min<int64_t>(static_cast<int64_t>(fk), nk - 2);
        const float tk = static_cast<float>(fk - static_cast<double>(k0));
        const uint8_t* plane = samples.data() + static_cast<size_t>(k0) * stride_k;
        const double inv_c = 1.0 / c;
        const double c2 = c * c;
        uint8_t* row = slice + ky * nx;
        for (int64_t kx = 0; kx < nx; ++kx) {
            const double x = g.output_origin[0] + static_cast<double>(kx) * h;
            const float fj = lookup.at(x * inv_c);
            if (fj < 0.0f) continue;
            const float fi = static_cast<float>(std::sqrt(x * x + c2) * inv_r - g.offset1);
            if (!(fi >= 0.0f && fi <= max_i)) continue;
            const float fj_clamped = std::min(fj, max_j);
            const size_t i0 = std::min(static_cast<size_t>(fi), stride_j - 2);
            const size_t j0 = std::min(static_cast<size_t>(fj_clamped), static_cast<size_t>(nj - 2));
            const float ti = fi - static_cast<float>(i0);
            const float tj = fj_clamped - static_cast<float>(j0);
            const uint8_t* p = plane + j0 * stride_j + i0;
            const uint8_t* q = p + stride_k;
            auto lerp = [](float a, float b, float t) { return a + t * (b - a); };
            const float a0 = lerp(lerp(p[0], p[1], ti), lerp(p[stride_j], p[stride_j + 1], ti), tj);
            const float a1 = lerp(lerp(q[0], q[1], ti), lerp(q[stride_j], q[stride_j + 1], ti), tj);
            row[kx] = static_cast<uint8_t>(lerp(a0, a1, tk) + 0.5f);
        }
    }
}

Volume cartesianVolume(const KretzGeometry& g, std::vector<uint8_t> voxels)
{
    Volume volume;
    volume.dims = g.sample_dims;
    volume.spacing = {g.cartesian_spacing_mm, g.cartesian_spacing_mm, g.cartesian_spacing_mm};
    volume.voxels.assign(voxels.begin(), voxels.end());  // a copy: the scanner's frame buffers are std::vector
    return volume;
}

}  // namespace

std::array<double, 3> kretzToCartesian(const KretzPolar& polar, double axis_mm)
{
    const double fan_z = polar.r * std::cos(polar.theta);
    const double u = fan_z - axis_mm;  // signed distance from the rotation axis inside the fan plane
    return {polar.r * std::sin(polar.theta), -u * std::sin(polar.phi), axis_mm + u * std::cos(polar.phi)};
}

std::optional<KretzPolar> kretzFromCartesian(const std::array<double, 3>& xyz, double axis_mm)
{
    const auto sweep = invertSweep(xyz[1], xyz[2], axis_mm);
    if (!sweep) return std::nullopt;
    return KretzPolar{std::hypot(xyz[0], sweep->fan_z), std::atan(xyz[0] / sweep->fan_z), sweep->phi};
}

KretzGeometry readKretzGeometry(const std::filesystem::path& path, const ReadOptions& options)
{
    ItemScanner scanner(path);
    return validate(scanner, scanner.scan(), options);
}

Volume scanConvertKretz(const KretzGeometry& geometry, std::span<const uint8_t> samples, const Progress& progress)
{
    const auto& g = geometry;
    assert(!g.cartesian);
    assert(std::ssize(samples) == g.sample_dims[0] * g.sample_dims[1] * g.sample_dims[2]);
    progress.report("scan conversion", 0.0);
    Volume volume;
    volume.dims = g.output_dims;
    volume.spacing = {g.output_spacing_mm, g.output_spacing_mm, g.output_spacing_mm};
    volume.origin = g.output_origin;
    volume.voxels.assign(static_cast<size_t>(volume.voxelCount()), 0);

    const ThetaLookup lookup(g.theta, g.theta_range[0], g.theta_range[1]);
    const int64_t slices = g.output_dims[2];
    const size_t slice_size = static_cast<size_t>(g.output_dims[0] * g.output_dims[1]);
    std::atomic<int64_t> next{0};
    std::atomic<int64_t> done{0};
    auto convertNext = [&]() {
        const int64_t kz = next.fetch_add(1);
        if (kz >= slices) return false;
        convertSlice(g, lookup, samples, kz, volume.voxels.data() + static_cast<size_t>(kz) * slice_size);
        done.fetch_add(1);
        return true;
    };
    {
        // Slices are dealt out one at a time; only this thread reports, so callbacks need not be thread-safe.
        const int64_t helpers = std::min<int64_t>(threadLimit(), slices) - 1;
        std::vector<std::jthread> workers;
        for (int64_t t = 0; t < helpers; ++t)
            workers.emplace_back([&](std::stop_token stop) {
                while (!stop.stop_requested() && !progress.cancelled() && convertNext()) {
                }
            });
        while (convertNext())
            progress.report("scan conversion", static_cast<double>(done) / static_cast<double>(slices));
    }  // joins the workers, also when report() throws
    progress.report("scan conversion", 1.0);
    return volume;
}

namespace {

/// The frames options ask for, checked against what the file holds.
FrameSelection chooseFrames(const ItemScanner& scanner, const KretzGeometry& g, const ReadOptions& options)
{
    if (options.frame < 0) scanner.fail("frame", "must be 0 or more, got " + std::to_string(options.frame));
    if (options.average_frames < 1)
        scanner.fail("average_frames", "must be 1 or more, got " + std::to_string(options.average_frames));
    const FrameSelection chosen{g.frame_count, options.frame, options.average_frames};
    if (chosen.first + chosen.averaged <= g.frame_count) return chosen;
    const std::string asked = chosen.averaged == 1 ? "frame " + std::to_string(chosen.first)
                                                   : "frames " + std::to_string(chosen.first) + ".." +
                                                         std::to_string(chosen.first + chosen.averaged - 1);
    if (g.frame_count == 1)
        scanner.fail(fieldOf(kGreyVoxels), asked + " asked for, but the file holds one volume (no 4D frames " +
                                               tagText(kFrames.group, kFrames.element) + ")");
    scanner.fail(fieldOf(kFrames), asked + " asked for, but the file holds " + std::to_string(g.frame_count) +
                                       " frames (0.." + std::to_string(g.frame_count - 1) + ")");
}

/// The chosen frame's samples, or the rounded mean of the chosen run of frames.
std::vector<uint8_t> readFrames(ItemScanner& scanner, const RawHeader& raw, const FrameSelection& chosen,
                                const Progress& progress)
{
    const uint64_t frame_bytes = *raw.voxel_bytes;
    if (!raw.frames_offset) return scanner.readAt(*raw.voxel_offset, frame_bytes);
    auto frameAt = [&](int64_t frame) {
        return scanner.readAt(*raw.frames_offset + static_cast<uint64_t>(frame) * frame_bytes, frame_bytes);
    };
    if (chosen.averaged == 1) return frameAt(chosen.first);
    std::vector<uint32_t> sum(frame_bytes, 0);
    for (int64_t n = 0; n < chosen.averaged; ++n) {
        progress.report("reading frames", static_cast<double>(n) / static_cast<double>(chosen.averaged));
        const std::vector<uint8_t> frame = frameAt(chosen.first + n);
        for (size_t v = 0; v < frame.size(); ++v) sum[v] += frame[v];
    }
    progress.report("reading frames", 1.0);
    const auto count = static_cast<uint32_t>(chosen.averaged);
    std::vector<uint8_t> mean(frame_bytes);
    for (size_t v = 0; v < mean.size(); ++v) mean[v] = static_cast<uint8_t>((sum[v] + count / 2) / count);
    return mean;
}

Volume readScanned(ItemScanner& scanner, const ReadOptions& options, const Progress& progress)
{
    const RawHeader raw = scanner.scan();
    const KretzGeometry geometry = validate(scanner, raw, options);
    const FrameSelection chosen = chooseFrames(scanner, geometry, options);
    std::vector<uint8_t> samples = readFrames(scanner, raw, chosen, progress);
    Volume volume = geometry.cartesian ? cartesianVolume(geometry, std::move(samples))
                                       : scanConvertKretz(geometry, samples, progress);
    volume.frames = chosen;
    return volume;
}

}  // namespace

Volume readKretz(const std::filesystem::path& path, const ReadOptions& options, const Progress& progress)
{
    ItemScanner scanner(path);
    return readScanned(scanner, options, progress);
}

Volume readKretzBytes(std::span<const uint8_t> bytes, const std::string& name, const ReadOptions& options,
                      const Progress& progress)
{
    ItemScanner scanner(bytes, name);
    return readScanned(scanner, options, progress);
}

}  // namespace fp
