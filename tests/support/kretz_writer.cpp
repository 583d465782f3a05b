#include "support/kretz_writer.h"

#include <bit>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <string_view>

#include "support/test_support.h"

namespace fp::test {
namespace {

void putLe(std::vector<uint8_t>& out, uint64_t value, int bytes)
{
    for (int b = 0; b < bytes; ++b) out.push_back(static_cast<uint8_t>(value >> (8 * b)));
}

std::vector<double> uniformTable(int count, double half)
{
    std::vector<double> table(static_cast<size_t>(count));
    for (int n = 0; n < count; ++n) table[n] = std::numbers::pi / 2 - half + 2.0 * half * n / (count - 1);
    return table;
}

}  // namespace

KretzFan uniformKretzFan(std::array<uint16_t, 3> dims, double resolution_mm, double first_radius_mm, double axis_mm,
                         double theta_half, double phi_half)
{
    KretzFan fan;
    fan.dims = dims;
    fan.resolution_m = resolution_mm / 1000.0;
    fan.offset1 = first_radius_mm / resolution_mm;
    fan.offset2 = -axis_mm / resolution_mm;
    fan.theta_table = uniformTable(dims[1], theta_half);
    fan.phi_table = uniformTable(dims[2], phi_half);
    return fan;
}

std::array<double, 3> kretzSamplePosition(const KretzFan& fan, int i, int j, int k)
{
    const double step = fan.resolution_m * 1000.0;
    const double r = (fan.offset1 + i) * step;
    const double d = -fan.offset2 * step;
    const double theta = fan.theta_table[j] - std::numbers::pi / 2;
    const double phi = fan.phi_table[k] - std::numbers::pi / 2;
    const double x = r * std::sin(theta);
    const double y = -(r * std::cos(theta) - d) * std::sin(phi);
    const double z = d * (1.0 - std::cos(phi)) + r * std::cos(theta) * std::cos(phi);
    return {x, y, z};
}

std::vector<uint8_t> sampleKretzScene(const KretzFan& fan, const std::function<uint8_t(double, double, double)>& scene)
{
    const auto [ni, nj, nk] = fan.dims;
    std::vector<uint8_t> samples;
    samples.reserve(size_t{ni} * nj * nk);
    for (int k = 0; k < nk; ++k)
        for (int j = 0; j < nj; ++j)
            for (int i = 0; i < ni; ++i) {
                const auto p = kretzSamplePosition(fan, i, j, k);
                samples.push_back(scene(p[0], p[1], p[2]));
            }
    return samples;
}

KretzItem kretzU16Item(uint16_t group, uint16_t element, uint16_t value)
{
    KretzItem item{group, element, {}};
    putLe(item.payload, value, 2);
    return item;
}

KretzItem kretzDoubleItem(uint16_t group, uint16_t element, double value)
{
    return kretzDoublesItem(group, element, {value});
}

KretzItem kretzDoublesItem(uint16_t group, uint16_t element, const std::vector<double>& values)
{
    KretzItem item{group, element, {}};
    for (double value : values) putLe(item.payload, std::bit_cast<uint64_t>(value), 8);
    return item;
}

KretzItem kretzBytesItem(uint16_t group, uint16_t element, std::vector<uint8_t> bytes)
{
    return KretzItem{group, element, std::move(bytes)};
}

std::vector<KretzItem> kretzFanItems(const KretzFan& fan, const std::vector<uint8_t>& samples)
{
    return {kretzU16Item(0xC000, 0x0001, fan.dims[0]),
            kretzU16Item(0xC000, 0x0002, fan.dims[1]),
            kretzU16Item(0xC000, 0x0003, fan.dims[2]),
            kretzDoubleItem(0xC100, 0x0001, fan.resolution_m),
            kretzDoubleItem(0xC200, 0x0001, fan.offset1),
            kretzDoubleItem(0xC200, 0x0002, fan.offset2),
            kretzDoublesItem(0xC300, 0x0002, fan.theta_table),
            kretzDoublesItem(0xC300, 0x0001, fan.phi_table),
            kretzBytesItem(0xD000, 0x0001, samples)};
}

std::vector<KretzItem> kretzCartesianItems(std::array<uint16_t, 3> dims, double spacing,
                                           const std::vector<uint8_t>& voxels)
{
    return {kretzU16Item(0xC000, 0x0001, dims[0]), kretzU16Item(0xC000, 0x0002, dims[1]),
            kretzU16Item(0xC000, 0x0003, dims[2]), kretzDoubleItem(0x0010, 0x0022, spacing),
            kretzBytesItem(0xD000, 0x0001, voxels)};
}

void addKretzFrames(std::vector<KretzItem>& items, const std::vector<std::vector<uint8_t>>& frames)
{
    findKretzItem(items, 0xD000, 0x0001).payload = frames.at(0);
    std::vector<uint8_t> all;
    for (const auto& frame : frames) all.insert(all.end(), frame.begin(), frame.end());
    items.push_back(kretzBytesItem(0xD600, 0x0001, std::move(all)));
}

void eraseKretzItem(std::vector<KretzItem>& items, uint16_t group, uint16_t element)
{
    std::erase_if(items, [&](const KretzItem& item) { return item.group == group && item.element == element; });
}

KretzItem& findKretzItem(std::vector<KretzItem>& items, uint16_t group, uint16_t element)
{
    for (auto& item : items)
        if (item.group == group && item.element == element) return item;
    std::fprintf(stderr, "kretz writer: no item %04X,%04X\n", group, element);
    std::abort();
}

std::vector<uint8_t> encodeKretz(const std::vector<KretzItem>& items)
{
    constexpr std::string_view kMagic = "KRETZFILE 1.0   ";
    std::vector<uint8_t> bytes(kMagic.begin(), kMagic.end());
    for (const auto& item : items) {
        putLe(bytes, item.group, 2);
        putLe(bytes, item.element, 2);
        putLe(bytes, item.payload.size(), 4);
        bytes.insert(bytes.end(), item.payload.begin(), item.payload.end());
    }
    return bytes;
}

void writeKretz(const std::filesystem::path& path, const std::vector<KretzItem>& items)
{
    writeFile(path, encodeKretz(items));
}

}  // namespace fp::test
