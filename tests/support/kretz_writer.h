#pragma once
// Writing synthetic GE Kretz .vol files for tests: a toroidal fan, an analytic scene sampled in it, and the
// tagged items that carry both. The forward map here is written independently of the reader's.
#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <vector>

namespace fp::test {

/// One tagged item: uint16 group, uint16 element, then the payload (its length is written for you).
struct KretzItem {
    uint16_t group = 0;
    uint16_t element = 0;
    std::vector<uint8_t> payload;
};

/// A toroidal sample geometry in the file's own terms.
struct KretzFan {
    std::array<uint16_t, 3> dims{0, 0, 0};  ///< I radial samples, J θ lines, K φ planes
    double resolution_m = 0.0;              ///< radial step in metres
    double offset1 = 0.0;                   ///< first radius in radial steps
    double offset2 = 0.0;                   ///< minus the rotation-axis distance in radial steps
    std::vector<double> theta_table;        ///< J file angles, radians (π/2 = straight ahead)
    std::vector<double> phi_table;          ///< K file angles, radians

    /// Rotation-axis distance D in mm.
    double axisMm() const { return -offset2 * resolution_m * 1000.0; }
};

/// A fan with uniform angle tables π/2 ± theta_half and π/2 ± phi_half. first_radius_mm = offset1·R, axis_mm = D.
KretzFan uniformKretzFan(std::array<uint16_t, 3> dims, double resolution_mm, double first_radius_mm, double axis_mm,
                         double theta_half, double phi_half);

/// Position in mm of sample (i, j, k): x = r sin θ, y = −(r cos θ − D) sin φ, z = D(1 − cos φ) + r cos θ cos φ.
std::array<double, 3> kretzSamplePosition(const KretzFan& fan, int i, int j, int k);

/// scene(x, y, z) evaluated at every sample position, I fastest, then J, then K.
std::vector<uint8_t> sampleKretzScene(const KretzFan& fan, const std::function<uint8_t(double, double, double)>& scene);

KretzItem kretzU16Item(uint16_t group, uint16_t element, uint16_t value);
KretzItem kretzDoubleItem(uint16_t group, uint16_t element, double value);
KretzItem kretzDoublesItem(uint16_t group, uint16_t element, const std::vector<double>& values);
KretzItem kretzBytesItem(uint16_t group, uint16_t element, std::vector<uint8_t> bytes);

/// The grey-volume items of a toroidal file (dims, resolution, offsets, tables), voxels last.
std::vector<KretzItem> kretzFanItems(const KretzFan& fan, const std::vector<uint8_t>& samples);
/// The items of an already-Cartesian file: dims, spacing tag 0010,0022 (as given), voxels last.
std::vector<KretzItem> kretzCartesianItems(std::array<uint16_t, 3> dims, double spacing,
                                           const std::vector<uint8_t>& voxels);

/// Makes items (from kretzFanItems or kretzCartesianItems) a Voluson 4D file: D000,0001 becomes frames[0] and
/// a D600,0001 item holding every frame one after another is appended. Each frame must have I·J·K samples.
void addKretzFrames(std::vector<KretzItem>& items, const std::vector<std::vector<uint8_t>>& frames);

/// Removes every item with this tag.
void eraseKretzItem(std::vector<KretzItem>& items, uint16_t group, uint16_t element);
/// The first item with this tag; aborts the test binary when there is none.
KretzItem& findKretzItem(std::vector<KretzItem>& items, uint16_t group, uint16_t element);

/// The file bytes: the 16-byte magic, then each item as group, element, uint32 length, payload (little endian).
std::vector<uint8_t> encodeKretz(const std::vector<KretzItem>& items);
/// encodeKretz() written to path.
void writeKretz(const std::filesystem::path& path, const std::vector<KretzItem>& items);

}  // namespace fp::test
