#include "core/io/kretz_reader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "core/error.h"
#include "core/io/volume_reader.h"
#include "support/kretz_writer.h"
#include "support/test_support.h"

namespace {

using fp::test::KretzFan;
using fp::test::KretzItem;
using Point = std::array<double, 3>;

constexpr double kSpacing = 0.5;  // mm, the reader's default output spacing

// Axis behind the probe (D < 0), as in a public reader's test file (offset2 > 0).
KretzFan negativeAxisFan() { return fp::test::uniformKretzFan({160, 121, 111}, 0.25, 30.0, -15.0, 0.45, 0.35); }
// Axis in front of the probe (D > 0).
KretzFan positiveAxisFan() { return fp::test::uniformKretzFan({160, 121, 121}, 0.25, 30.0, 10.0, 0.45, 0.5); }
// Angle tables not centred on π/2: θ from −0.2 to +0.4, φ from −0.1 to +0.3 (centred values).
KretzFan offCentreFan()
{
    KretzFan fan = fp::test::uniformKretzFan({160, 61, 81}, 0.25, 30.0, -15.0, 0.3, 0.2);
    for (double& angle : fan.theta_table) angle += 0.1;
    for (double& angle : fan.phi_table) angle += 0.1;
    return fan;
}

// A tiny valid fan for the error tests.
KretzFan tinyFan() { return fp::test::uniformKretzFan({6, 5, 4}, 0.5, 20.0, -5.0, 0.3, 0.2); }

std::vector<KretzItem> tinyItems()
{
    const KretzFan fan = tinyFan();
    std::vector<uint8_t> samples(size_t{6} * 5 * 4);
    for (size_t n = 0; n < samples.size(); ++n) samples[n] = static_cast<uint8_t>(n);
    return fp::test::kretzFanItems(fan, samples);
}

Point physical(const fp::Volume& volume, int64_t x, int64_t y, int64_t z)
{
    return volume.toPhysical(static_cast<double>(x), static_cast<double>(y), static_cast<double>(z));
}

double distance(const Point& a, const Point& b) { return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]); }

// 200 inside, 0 outside, a linear ramp 1 mm wide centred on the surface (so 100 marks the surface).
uint8_t ramp(double signed_distance_mm)
{
    return static_cast<uint8_t>(std::lround(200.0 * std::clamp(0.5 - signed_distance_mm, 0.0, 1.0)));
}

fp::Volume readScene(const fp::test::TempDir& dir, const KretzFan& fan,
                     const std::function<uint8_t(double, double, double)>& scene)
{
    const auto path = dir / "scene.vol";
    fp::test::writeKretz(path, fp::test::kretzFanItems(fan, fp::test::sampleKretzScene(fan, scene)));
    fp::ReadOptions options;
    options.scan_conversion_spacing_mm = kSpacing;
    return fp::readKretz(path, options);
}

std::array<int64_t, 3> nearestVoxel(const fp::Volume& volume, const Point& p)
{
    std::array<int64_t, 3> index{};
    for (int a = 0; a < 3; ++a) index[a] = std::lround((p[a] - volume.origin[a]) / volume.spacing[a]);
    return index;
}

int valueAt(const fp::Volume& volume, const Point& p)
{
    const auto n = nearestVoxel(volume, p);
    for (int a = 0; a < 3; ++a)
        if (n[a] < 0 || n[a] >= volume.dims[a]) return -1;
    return volume.at(n[0], n[1], n[2]);
}

// Length in mm of the bright run along axis a through the voxel nearest p: the ramp integrates to the chord.
double chordThrough(const fp::Volume& volume, const Point& p, int a)
{
    auto n = nearestVoxel(volume, p);
    double sum = 0.0;
    for (n[a] = 0; n[a] < volume.dims[a]; ++n[a]) sum += volume.at(n[0], n[1], n[2]) / 200.0;
    return sum * volume.spacing[a];
}

struct Blob {
    int64_t count = 0;
    Point centroid{0, 0, 0};
};

// Voxels >= threshold within radius_mm of centre (the whole volume when radius_mm is infinite).
Blob brightVoxels(const fp::Volume& volume, int threshold, const Point& centre = {0, 0, 0},
                  double radius_mm = std::numeric_limits<double>::infinity())
{
    Blob blob;
    for (int64_t z = 0; z < volume.dims[2]; ++z)
        for (int64_t y = 0; y < volume.dims[1]; ++y)
            for (int64_t x = 0; x < volume.dims[0]; ++x) {
                if (volume.at(x, y, z) < threshold) continue;
                const Point p = physical(volume, x, y, z);
                if (distance(p, centre) > radius_mm) continue;
                ++blob.count;
                for (int a = 0; a < 3; ++a) blob.centroid[a] += p[a];
            }
    for (int a = 0; a < 3; ++a) blob.centroid[a] /= std::max<int64_t>(1, blob.count);
    return blob;
}

template <typename Fn>
void expectInputError(const std::filesystem::path& path, const std::string& field_part, Fn&& read)
{
    try {
        read(path);
        ADD_FAILURE() << "no InputError for " << field_part;
    } catch (const fp::InputError& error) {
        EXPECT_NE(error.field().find(field_part), std::string::npos) << error.what();
        EXPECT_EQ(error.file(), path.string());
    }
}

void expectReadError(const std::vector<KretzItem>& items, const std::string& field_part,
                     const fp::ReadOptions& options = {})
{
    fp::test::TempDir dir;
    const auto path = dir / "bad.vol";
    fp::test::writeKretz(path, items);
    expectInputError(path, field_part, [&](const auto& p) { fp::readKretz(p, options); });
    expectInputError(path, field_part, [&](const auto& p) { fp::readKretzGeometry(p, options); });
}

// ---- the toroidal map ----

void checkRoundTrips(double axis_mm)
{
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> radius(1.0, 120.0), angle(-1.4, 1.4);
    int checked = 0;
    for (int n = 0; n < 20000; ++n) {
        const fp::KretzPolar polar{radius(rng), angle(rng), angle(rng)};
        if (std::abs(polar.r * std::cos(polar.theta) - axis_mm) < 1e-3) continue;  // on the rotation axis
        const Point p = fp::kretzToCartesian(polar, axis_mm);
        const auto back = fp::kretzFromCartesian(p, axis_mm);
        ASSERT_TRUE(back.has_value()) << polar.r << " " << polar.theta << " " << polar.phi;
        EXPECT_NEAR(back->r, polar.r, 1e-9 * polar.r);
        EXPECT_NEAR(back->theta, polar.theta, 1e-9);
        EXPECT_NEAR(back->phi, polar.phi, 1e-9);
        ++checked;
    }
    EXPECT_GT(checked, 19000);

    std::uniform_real_distribution<double> lateral(-100.0, 100.0), depth(-50.0, 150.0);
    int inverted = 0;
    for (int n = 0; n < 20000; ++n) {
        const Point p{lateral(rng), lateral(rng), depth(rng)};
        const auto polar = fp::kretzFromCartesian(p, axis_mm);
        if (!polar) continue;
        EXPECT_GT(polar->r, 0.0);
        EXPECT_LT(std::abs(polar->theta), std::numbers::pi / 2);
        EXPECT_LT(std::abs(polar->phi), std::numbers::pi / 2);
        const Point q = fp::kretzToCartesian(*polar, axis_mm);
        EXPECT_LT(distance(p, q), 1e-9 * 200.0) << p[0] << " " << p[1] << " " << p[2];
        ++inverted;
    }
    EXPECT_GT(inverted, 5000);
}

TEST(KretzReader, InverseUndoesForwardWithAxisInFront) { checkRoundTrips(25.0); }
TEST(KretzReader, InverseUndoesForwardWithAxisBehind) { checkRoundTrips(-25.0); }
TEST(KretzReader, InverseUndoesForwardWithAxisInsideTheFan) { checkRoundTrips(60.0); }

TEST(KretzReader, ForwardMapMatchesTheTestWriter)
{
    for (const KretzFan& fan : {negativeAxisFan(), positiveAxisFan()}) {
        const double step = fan.resolution_m * 1000.0;
        for (int i : {0, 57, 159})
            for (int j : {0, 60, 120})
                for (int k : {0, 33, 110}) {
                    const fp::KretzPolar polar{(fan.offset1 + i) * step, fan.theta_table[j] - std::numbers::pi / 2,
                                               fan.phi_table[k] - std::numbers::pi / 2};
                    const Point expected = fp::test::kretzSamplePosition(fan, i, j, k);
                    EXPECT_LT(distance(fp::kretzToCartesian(polar, fan.axisMm()), expected), 1e-9);
                }
    }
}

// ---- scan conversion ----

void checkSpheres(const KretzFan& fan, const std::vector<fp::KretzPolar>& centres)
{
    constexpr double kRadius = 6.0;
    fp::test::TempDir dir;
    for (const auto& polar : centres) {
        const Point c = fp::kretzToCartesian(polar, fan.axisMm());
        SCOPED_TRACE(testing::Message() << "sphere at " << c[0] << ", " << c[1] << ", " << c[2]);
        const fp::Volume volume =
            readScene(dir, fan, [&](double x, double y, double z) { return ramp(distance({x, y, z}, c) - kRadius); });
        const Blob blob = brightVoxels(volume, 100);
        const double volume_mm3 = static_cast<double>(blob.count) * std::pow(kSpacing, 3);
        EXPECT_NEAR(std::cbrt(6.0 * volume_mm3 / std::numbers::pi), 2.0 * kRadius, kSpacing);
        EXPECT_LT(distance(blob.centroid, c), kSpacing);
        for (int a = 0; a < 3; ++a) EXPECT_NEAR(chordThrough(volume, c, a), 2.0 * kRadius, kSpacing) << "axis " << a;
    }
}

const std::vector<fp::KretzPolar> kSphereCentres = {{50, 0, 0}, {42, 0.2, 0.15}, {55, -0.2, -0.2}, {40, 0.1, -0.1}};

TEST(KretzReader, SpheresComeBackRoundWithAxisBehind) { checkSpheres(negativeAxisFan(), kSphereCentres); }
TEST(KretzReader, SpheresComeBackRoundWithAxisInFront) { checkSpheres(positiveAxisFan(), kSphereCentres); }
TEST(KretzReader, SpheresComeBackInPlaceInAnOffCentreFan)
{
    checkSpheres(offCentreFan(), {{50, 0.2, 0.1}, {45, 0.05, 0.15}});
}

// Angles are centred on π/2 (straight ahead), not on the middle of the table: an off-centre fan stays off-centre.
TEST(KretzReader, AnglesAreCentredOnHalfPi)
{
    fp::test::TempDir dir;
    fp::test::writeKretz(dir / "fan.vol", fp::test::kretzFanItems(offCentreFan(), std::vector<uint8_t>(160 * 61 * 81)));
    const fp::KretzGeometry g = fp::readKretzGeometry(dir / "fan.vol");
    EXPECT_NEAR(g.theta_range[0], -0.2, 1e-12);
    EXPECT_NEAR(g.theta_range[1], 0.4, 1e-12);
    EXPECT_NEAR(g.phi_range[0], -0.1, 1e-12);
    EXPECT_NEAR(g.phi_range[1], 0.3, 1e-12);
    const double far = 30.0 + 159 * 0.25;
    const double x_max = g.output_origin[0] + static_cast<double>(g.output_dims[0] - 1) * g.output_spacing_mm;
    const double y_max = g.output_origin[1] + static_cast<double>(g.output_dims[1] - 1) * g.output_spacing_mm;
    EXPECT_NEAR(g.output_origin[0], -far * std::sin(0.2), 1e-9);
    EXPECT_NEAR(x_max, far * std::sin(0.4), kSpacing);
    EXPECT_NEAR(g.output_origin[1], -(far + 15.0) * std::sin(0.3), 0.05);
    EXPECT_NEAR(y_max, (far + 15.0) * std::sin(0.1), kSpacing);
}

// A smooth scene comes back as itself wherever the fan covers it: the interpolation is trilinear in the samples.
TEST(KretzReader, SmoothSceneIsInterpolatedFaithfully)
{
    auto field = [](double x, double y, double z) {
        return 128.0 + 100.0 * std::sin(2 * std::numbers::pi * z / 8) * std::cos(2 * std::numbers::pi * x / 10) *
                           std::cos(2 * std::numbers::pi * y / 12);
    };
    for (const KretzFan& fan : {negativeAxisFan(), positiveAxisFan()}) {
        SCOPED_TRACE(testing::Message() << "D = " << fan.axisMm());
        fp::test::TempDir dir;
        const fp::Volume volume = readScene(
            dir, fan, [&](double x, double y, double z) { return static_cast<uint8_t>(std::lround(field(x, y, z))); });
        const double r_lo = 30.0 + 1.0, r_hi = 30.0 + 159 * 0.25 - 1.0;
        const double theta_edge = 0.45 - 0.02, phi_edge = std::abs(fan.phi_table[0] - std::numbers::pi / 2) - 0.02;
        double sum = 0.0, worst = 0.0;
        int64_t count = 0;
        for (int64_t z = 0; z < volume.dims[2]; ++z)
            for (int64_t y = 0; y < volume.dims[1]; ++y)
                for (int64_t x = 0; x < volume.dims[0]; ++x) {
                    const Point p = physical(volume, x, y, z);
                    const auto polar = fp::kretzFromCartesian(p, fan.axisMm());
                    if (!polar || polar->r < r_lo || polar->r > r_hi || std::abs(polar->theta) > theta_edge ||
                        std::abs(polar->phi) > phi_edge)
                        continue;
                    const double error = std::abs(volume.at(x, y, z) - field(p[0], p[1], p[2]));
                    sum += error;
                    worst = std::max(worst, error);
                    ++count;
                }
        ASSERT_GT(count, 100000);
        EXPECT_LT(sum / static_cast<double>(count), 0.6);
        EXPECT_LT(worst, 4.5);
    }
}

// A corner with three arms of different lengths along +x, +y and +z: any mirroring moves one arm.
void checkCorner(const KretzFan& fan, const Point& c)
{
    auto inBox = [](const Point& p, const Point& lo, const Point& hi) {
        return p[0] >= lo[0] && p[0] <= hi[0] && p[1] >= lo[1] && p[1] <= hi[1] && p[2] >= lo[2] && p[2] <= hi[2];
    };
    auto scene = [&](double x, double y, double z) -> uint8_t {
        const Point p{x - c[0], y - c[1], z - c[2]};
        const bool arm_x = inBox(p, {-1.5, -1.5, -1.5}, {14, 1.5, 1.5});
        const bool arm_y = inBox(p, {-1.5, -1.5, -1.5}, {1.5, 9, 1.5});
        const bool arm_z = inBox(p, {-1.5, -1.5, -1.5}, {1.5, 1.5, 6});
        return arm_x || arm_y || arm_z ? 200 : 0;
    };
    fp::test::TempDir dir;
    const fp::Volume volume = readScene(dir, fan, scene);
    EXPECT_FALSE(volume.mirrored());
    EXPECT_EQ(volume.direction, (std::array<double, 9>{1, 0, 0, 0, 1, 0, 0, 0, 1}));
    auto at = [&](double dx, double dy, double dz) { return valueAt(volume, {c[0] + dx, c[1] + dy, c[2] + dz}); };
    EXPECT_GT(at(0, 0, 0), 150);
    EXPECT_GT(at(12, 0, 0), 150) << "the long arm points to +x";
    EXPECT_LT(at(-12, 0, 0), 20);
    EXPECT_GT(at(0, 7, 0), 150) << "the middle arm points to +y";
    EXPECT_LT(at(0, -7, 0), 20);
    EXPECT_GT(at(0, 0, 4.5), 150) << "the short arm points to +z (deeper)";
    EXPECT_LT(at(0, 0, -4.5), 20);
    const Blob blob = brightVoxels(volume, 100);
    EXPECT_GT(blob.centroid[0] - c[0], 2.0);
    EXPECT_GT(blob.centroid[1] - c[1], 0.5);
    EXPECT_GT(blob.centroid[2] - c[2], 0.1);
}

TEST(KretzReader, CornerKeepsItsHandednessWithAxisBehind) { checkCorner(negativeAxisFan(), {0, 0, 50}); }
TEST(KretzReader, CornerKeepsItsHandednessWithAxisInFront) { checkCorner(positiveAxisFan(), {0, 0, 45}); }

// Pins the convention against the file's own indices: late θ lines at +x, late φ planes at −y, far samples deep.
TEST(KretzReader, LastThetaLinesGoToPlusXAndLastPhiPlanesToMinusY)
{
    for (const KretzFan& fan : {negativeAxisFan(), positiveAxisFan()}) {
        SCOPED_TRACE(testing::Message() << "D = " << fan.axisMm());
        const auto [ni, nj, nk] = fan.dims;
        std::vector<uint8_t> late_theta, late_phi;
        for (int k = 0; k < nk; ++k)
            for (int j = 0; j < nj; ++j)
                for (int i = 0; i < ni; ++i) {
                    late_theta.push_back(j >= 3 * nj / 4 ? 200 : 0);
                    late_phi.push_back(k >= 3 * nk / 4 ? 200 : 0);
                }
        fp::test::TempDir dir;
        fp::test::writeKretz(dir / "theta.vol", fp::test::kretzFanItems(fan, late_theta));
        fp::test::writeKretz(dir / "phi.vol", fp::test::kretzFanItems(fan, late_phi));
        const Blob theta_blob = brightVoxels(fp::readKretz(dir / "theta.vol"), 100);
        const Blob phi_blob = brightVoxels(fp::readKretz(dir / "phi.vol"), 100);
        EXPECT_GT(theta_blob.centroid[0], 10.0);
        EXPECT_NEAR(theta_blob.centroid[1], 0.0, 1.0);
        EXPECT_LT(phi_blob.centroid[1], -10.0);
        EXPECT_NEAR(phi_blob.centroid[0], 0.0, 1.0);
    }
}

TEST(KretzReader, OriginIsTheFanBoundingBoxCorner)
{
    const KretzFan fan = negativeAxisFan();
    fp::test::TempDir dir;
    fp::test::writeKretz(dir / "fan.vol", fp::test::kretzFanItems(fan, std::vector<uint8_t>(160 * 121 * 111, 255)));
    const fp::KretzGeometry geometry = fp::readKretzGeometry(dir / "fan.vol");
    // The far lateral corner sets x, the far φ edge at θ = 0 sets y, the near corners set z (D = −15 mm).
    const double far = 30.0 + 159 * 0.25;
    EXPECT_NEAR(geometry.output_origin[0], -far * std::sin(0.45), 1e-9);
    EXPECT_NEAR(geometry.output_origin[1], -(far + 15.0) * std::sin(0.35), 0.05);
    EXPECT_NEAR(geometry.output_origin[2], -15.0 + (30.0 * std::cos(0.45) + 15.0) * std::cos(0.35), 0.05);
    // The far arc at θ = φ = 0 sets the largest z; the last voxel lies within one voxel of it.
    const double z_max = geometry.output_origin[2] + static_cast<double>(geometry.output_dims[2] - 1) * kSpacing;
    EXPECT_LE(z_max, far + 1e-9);
    EXPECT_GT(z_max, far - kSpacing);
    const fp::Volume volume = fp::readKretz(dir / "fan.vol");
    EXPECT_EQ(volume.dims, geometry.output_dims);
    EXPECT_EQ(volume.origin, geometry.output_origin);
    EXPECT_EQ(volume.spacing, (std::array<double, 3>{kSpacing, kSpacing, kSpacing}));
    // The fan apex is empty; the middle of the fan is full.
    EXPECT_EQ(valueAt(volume, {0, 0, geometry.output_origin[2]}), 0);
    EXPECT_EQ(valueAt(volume, {0, 0, 50}), 255);
}

TEST(KretzReader, DecreasingAngleTablesGiveTheSameVolume)
{
    const KretzFan fan = tinyFan();
    KretzFan reversed = fan;
    std::ranges::reverse(reversed.theta_table);
    std::ranges::reverse(reversed.phi_table);
    std::vector<uint8_t> samples, reversed_samples;
    for (int k = 0; k < 4; ++k)
        for (int j = 0; j < 5; ++j)
            for (int i = 0; i < 6; ++i) {
                samples.push_back(static_cast<uint8_t>(10 * i + 30 * j + 7 * k));
                reversed_samples.push_back(static_cast<uint8_t>(10 * i + 30 * (4 - j) + 7 * (3 - k)));
            }
    fp::test::TempDir dir;
    fp::test::writeKretz(dir / "a.vol", fp::test::kretzFanItems(fan, samples));
    fp::test::writeKretz(dir / "b.vol", fp::test::kretzFanItems(reversed, reversed_samples));
    fp::ReadOptions options;
    options.scan_conversion_spacing_mm = 0.25;
    const fp::Volume a = fp::readKretz(dir / "a.vol", options);
    const fp::Volume b = fp::readKretz(dir / "b.vol", options);
    ASSERT_EQ(a.dims, b.dims);
    int64_t nonzero = 0;
    for (size_t n = 0; n < a.voxels.size(); ++n) {
        EXPECT_LE(std::abs(a.voxels[n] - b.voxels[n]), 1) << n;
        nonzero += a.voxels[n] != 0;
    }
    EXPECT_GT(nonzero, 1000);
}

TEST(KretzReader, DopplerFilteredAndUnknownItemsAreIgnored)
{
    std::vector<KretzItem> items = tinyItems();
    fp::test::TempDir dir;
    fp::test::writeKretz(dir / "plain.vol", items);
    std::vector<KretzItem> extra{fp::test::kretzU16Item(0xC000, 0x0201, 3), fp::test::kretzU16Item(0xC000, 0x0202, 3),
                                 fp::test::kretzU16Item(0xC000, 0x0203, 3),
                                 fp::test::kretzDoubleItem(0xC100, 0x0201, 0.001),
                                 fp::test::kretzBytesItem(0xD000, 0x0201, std::vector<uint8_t>(27, 9)),
                                 fp::test::kretzBytesItem(0xD000, 0x0002, std::vector<uint8_t>(120, 77)),
                                 fp::test::kretzBytesItem(0x0110, 0x0002, {'G', 'E', 0}),
                                 fp::test::kretzBytesItem(0x1234, 0x5678, {})};
    items.insert(items.begin() + 4, extra.begin(), extra.end());
    fp::test::writeKretz(dir / "extra.vol", items);
    EXPECT_EQ(fp::readKretz(dir / "extra.vol").voxels, fp::readKretz(dir / "plain.vol").voxels);
}

TEST(KretzReader, GeometryDescribesTheHeader)
{
    fp::test::TempDir dir;
    fp::test::writeKretz(dir / "tiny.vol", tinyItems());
    fp::ReadOptions options;
    options.scan_conversion_spacing_mm = 0.3;
    const fp::KretzGeometry g = fp::readKretzGeometry(dir / "tiny.vol", options);
    EXPECT_FALSE(g.cartesian);
    EXPECT_EQ(g.sample_dims, (std::array<int64_t, 3>{6, 5, 4}));
    EXPECT_DOUBLE_EQ(g.resolution_mm, 0.5);
    EXPECT_DOUBLE_EQ(g.firstRadiusMm(), 20.0);
    EXPECT_DOUBLE_EQ(g.axisDistanceMm(), -5.0);
    EXPECT_NEAR(g.theta_range[0], -0.3, 1e-12);
    EXPECT_NEAR(g.theta_range[1], 0.3, 1e-12);
    EXPECT_NEAR(g.phi_range[0], -0.2, 1e-12);
    EXPECT_NEAR(g.phi_range[1], 0.2, 1e-12);
    EXPECT_EQ(g.output_spacing_mm, 0.3);
    EXPECT_EQ(fp::readKretz(dir / "tiny.vol", options).dims, g.output_dims);
}

TEST(KretzReader, ReportsProgressAndCancels)
{
    fp::test::TempDir dir;
    fp::test::writeKretz(dir / "tiny.vol", tinyItems());
    fp::ReadOptions options;
    options.scan_conversion_spacing_mm = 0.1;
    std::vector<double> fractions;
    fp::Progress progress{[&](std::string_view stage, double f) {
        EXPECT_EQ(stage, "scan conversion");
        fractions.push_back(f);
    }};
    fp::readKretz(dir / "tiny.vol", options, progress);
    ASSERT_GT(fractions.size(), 10u);
    EXPECT_TRUE(std::ranges::is_sorted(fractions));
    EXPECT_EQ(fractions.back(), 1.0);

    std::atomic<bool> cancel{false};
    int reports = 0;
    fp::Progress cancelling{[&](std::string_view, double) {
                                if (++reports == 3) cancel = true;
                            },
                            &cancel};
    EXPECT_THROW(fp::readKretz(dir / "tiny.vol", options, cancelling), fp::CancelledError);
}

TEST(KretzReader, ReadVolumeDispatchesDotVolHere)
{
    fp::test::TempDir dir;
    fp::test::writeKretz(dir / "scan.vol", tinyItems());
    fp::ReadOptions options;
    options.scan_conversion_spacing_mm = 0.3;
    const fp::Volume volume = fp::readVolume(dir / "scan.vol", options);
    EXPECT_EQ(volume.dims, fp::readKretzGeometry(dir / "scan.vol", options).output_dims);
    EXPECT_EQ(volume.voxels, fp::readKretz(dir / "scan.vol", options).voxels);
}

TEST(KretzReader, BytesInMemoryReadLikeTheFile)
{
    fp::test::TempDir dir;
    fp::ReadOptions options;
    options.scan_conversion_spacing_mm = 0.3;
    std::vector<uint8_t> cartesian(5 * 4 * 3);
    for (size_t n = 0; n < cartesian.size(); ++n) cartesian[n] = static_cast<uint8_t>(7 * n);
    for (const auto& items : {tinyItems(), fp::test::kretzCartesianItems({5, 4, 3}, 0.4, cartesian)}) {
        const std::vector<uint8_t> bytes = fp::test::encodeKretz(items);
        fp::test::writeFile(dir / "scan.vol", bytes);
        const fp::Volume from_file = fp::readKretz(dir / "scan.vol", options);
        const fp::Volume from_memory = fp::readKretzBytes(bytes, "embedded", options);
        EXPECT_EQ(from_memory.dims, from_file.dims);
        EXPECT_EQ(from_memory.spacing, from_file.spacing);
        EXPECT_EQ(from_memory.origin, from_file.origin);
        EXPECT_EQ(from_memory.voxels, from_file.voxels);
    }
}

TEST(KretzReader, BytesInMemoryNameTheirSourceAndSurviveEveryTruncation)
{
    const std::vector<uint8_t> bytes = fp::test::encodeKretz(tinyItems());
    for (size_t length = 0; length < bytes.size(); ++length) {
        try {
            fp::readKretzBytes(std::span(bytes).first(length), "scan.dcm (7FE1,1101)");
            ADD_FAILURE() << "no error at length " << length;
        } catch (const fp::InputError& e) {
            EXPECT_EQ(e.file(), "scan.dcm (7FE1,1101)") << length;
        }
    }
}

// ---- Voluson 4D files: D600,0001 holds every frame ----

// n frames of the tiny fan (120 samples each), frame f's sample v = (v + 37 f) mod 256.
std::vector<std::vector<uint8_t>> tinyFrames(int count)
{
    std::vector<std::vector<uint8_t>> frames(static_cast<size_t>(count), std::vector<uint8_t>(size_t{6} * 5 * 4));
    for (int f = 0; f < count; ++f)
        for (size_t v = 0; v < frames[f].size(); ++v) frames[f][v] = static_cast<uint8_t>((v * 3 + 37 * f) % 256);
    return frames;
}

std::vector<KretzItem> fourDItems(int count)
{
    std::vector<KretzItem> items = tinyItems();
    fp::test::addKretzFrames(items, tinyFrames(count));
    return items;
}

fp::Volume readFrame(const std::vector<uint8_t>& bytes, int64_t frame, int64_t average = 1)
{
    fp::ReadOptions options;
    options.scan_conversion_spacing_mm = 0.3;
    options.frame = frame;
    options.average_frames = average;
    return fp::readKretzBytes(bytes, "4d.vol", options);
}

TEST(KretzReader, FourDFileReadsEachFrameLikeAThreeDFileOfIt)
{
    const auto frames = tinyFrames(5);
    const std::vector<uint8_t> bytes = fp::test::encodeKretz(fourDItems(5));
    fp::test::TempDir dir;
    fp::test::writeFile(dir / "4d.vol", bytes);
    EXPECT_EQ(fp::readKretzGeometry(dir / "4d.vol").frame_count, 5);
    for (int f = 0; f < 5; ++f) {
        SCOPED_TRACE(f);
        std::vector<KretzItem> single = tinyItems();
        fp::test::findKretzItem(single, 0xD000, 0x0001).payload = frames[f];
        const fp::Volume expected = readFrame(fp::test::encodeKretz(single), 0);
        const fp::Volume volume = readFrame(bytes, f);
        EXPECT_EQ(volume.voxels, expected.voxels);
        EXPECT_EQ(volume.dims, expected.dims);
        EXPECT_EQ(volume.frames.count, 5);
        EXPECT_EQ(volume.frames.first, f);
        EXPECT_EQ(volume.frames.averaged, 1);
        EXPECT_EQ(expected.frames.count, 1);
    }
}

TEST(KretzReader, CartesianFourDFramesComeBackByteForByte)
{
    const auto frames = tinyFrames(3);
    std::vector<KretzItem> items = fp::test::kretzCartesianItems({6, 5, 4}, 0.5, frames[0]);
    fp::test::addKretzFrames(items, frames);
    const std::vector<uint8_t> bytes = fp::test::encodeKretz(items);
    for (int f = 0; f < 3; ++f) EXPECT_EQ(readFrame(bytes, f).voxels, frames[f]) << f;
}

TEST(KretzReader, AveragedFramesAreTheRoundedMeanOfConsecutiveFrames)
{
    const auto frames = tinyFrames(6);
    std::vector<KretzItem> items = fp::test::kretzCartesianItems({6, 5, 4}, 0.5, frames[0]);
    fp::test::addKretzFrames(items, frames);
    const std::vector<uint8_t> bytes = fp::test::encodeKretz(items);
    const fp::Volume volume = readFrame(bytes, 2, 3);
    ASSERT_EQ(volume.voxels.size(), frames[0].size());
    for (size_t v = 0; v < volume.voxels.size(); ++v) {
        const double mean = (frames[2][v] + frames[3][v] + frames[4][v]) / 3.0;
        EXPECT_EQ(volume.voxels[v], static_cast<uint8_t>(std::floor(mean + 0.5))) << v;
    }
    EXPECT_EQ(volume.frames.first, 2);
    EXPECT_EQ(volume.frames.averaged, 3);
    EXPECT_EQ(readFrame(bytes, 4, 1).voxels, frames[4]);
}

TEST(KretzReader, FramesTheFileDoesNotHoldAreRefused)
{
    const std::vector<uint8_t> four_d = fp::test::encodeKretz(fourDItems(4));
    const std::vector<uint8_t> three_d = fp::test::encodeKretz(tinyItems());
    auto field = [](const std::vector<uint8_t>& bytes, int64_t frame, int64_t average) {
        return fp::test::inputErrorField([&] { readFrame(bytes, frame, average); });
    };
    EXPECT_EQ(field(four_d, 4, 1), "D600,0001 (4D frames)");
    EXPECT_EQ(field(four_d, 2, 3), "D600,0001 (4D frames)");
    EXPECT_EQ(field(four_d, -1, 1), "frame");
    EXPECT_EQ(field(four_d, 0, 0), "average_frames");
    EXPECT_EQ(field(three_d, 1, 1), "D000,0001 (grey voxels)");
    EXPECT_EQ(field(three_d, 0, 2), "D000,0001 (grey voxels)");
    EXPECT_EQ(field(four_d, 1, 3), "<no error>");
}

TEST(KretzReader, FourDFramesMustBeWholeFrames)
{
    for (size_t bytes : {size_t{0}, size_t{119}, size_t{121}, size_t{359}}) {
        std::vector<KretzItem> items = tinyItems();
        items.push_back(fp::test::kretzBytesItem(0xD600, 0x0001, std::vector<uint8_t>(bytes, 7)));
        const std::vector<uint8_t> file = fp::test::encodeKretz(items);
        EXPECT_EQ(fp::test::inputErrorField([&] { readFrame(file, 0); }), "D600,0001 (4D frames)") << bytes;
    }
}

TEST(KretzReader, EveryTruncationOfAFourDFileIsAnInputError)
{
    const std::vector<uint8_t> bytes = fp::test::encodeKretz(fourDItems(3));
    ASSERT_NO_THROW(readFrame(bytes, 2));
    for (size_t length = 0; length < bytes.size(); ++length)
        EXPECT_THROW(readFrame(std::vector<uint8_t>(bytes.begin(), bytes.begin() + length), 2), fp::InputError)
            << length;
}

TEST(KretzReader, ReadVolumeHonoursTheFrameOption)
{
    fp::test::TempDir dir;
    fp::test::writeKretz(dir / "4d.vol", fourDItems(3));
    fp::ReadOptions options;
    options.scan_conversion_spacing_mm = 0.3;
    options.frame = 2;
    EXPECT_EQ(fp::readVolume(dir / "4d.vol", options).voxels, readFrame(fp::test::encodeKretz(fourDItems(3)), 2).voxels);
}

// ---- already-Cartesian files ----

TEST(KretzReader, CartesianFileLoadsAsIs)
{
    std::vector<uint8_t> voxels(5 * 4 * 3);
    for (size_t n = 0; n < voxels.size(); ++n) voxels[n] = static_cast<uint8_t>(3 * n);
    fp::test::TempDir dir;
    for (const auto& [stored, mm] : {std::pair{0.0004, 0.4}, std::pair{0.4, 0.4}, std::pair{1.2, 1.2}}) {
        SCOPED_TRACE(stored);
        fp::test::writeKretz(dir / "cart.vol", fp::test::kretzCartesianItems({5, 4, 3}, stored, voxels));
        const fp::Volume volume = fp::readKretz(dir / "cart.vol");
        EXPECT_EQ(volume.dims, (std::array<int64_t, 3>{5, 4, 3}));
        for (int a = 0; a < 3; ++a) EXPECT_DOUBLE_EQ(volume.spacing[a], mm);
        EXPECT_EQ(volume.origin, (Point{0, 0, 0}));
        EXPECT_FALSE(volume.mirrored());
        EXPECT_EQ(volume.voxels, voxels);
        EXPECT_TRUE(fp::readKretzGeometry(dir / "cart.vol").cartesian);
    }
}

// ---- untrusted input ----

TEST(KretzReader, EveryTruncationIsAnInputError)
{
    const std::vector<uint8_t> bytes = fp::test::encodeKretz(tinyItems());
    fp::test::TempDir dir;
    const auto path = dir / "cut.vol";
    fp::test::writeFile(path, bytes);
    ASSERT_NO_THROW(fp::readKretz(path));
    for (size_t length = 0; length < bytes.size(); ++length) {
        fp::test::writeFile(path, std::vector<uint8_t>(bytes.begin(), bytes.begin() + length));
        EXPECT_THROW(fp::readKretz(path), fp::InputError) << length;
        EXPECT_THROW(fp::readKretzGeometry(path), fp::InputError) << length;
    }
}

TEST(KretzReader, BadMagicIsRefused)
{
    std::vector<uint8_t> bytes = fp::test::encodeKretz(tinyItems());
    bytes[10] = '2';
    fp::test::TempDir dir;
    fp::test::writeFile(dir / "bad.vol", bytes);
    expectInputError(dir / "bad.vol", "magic", [](const auto& p) { fp::readKretz(p); });
    EXPECT_THROW(fp::readKretz(dir / "missing.vol"), fp::InputError);
}

TEST(KretzReader, ItemLengthPastTheEndIsRefused)
{
    std::vector<uint8_t> bytes = fp::test::encodeKretz(tinyItems());
    const std::vector<uint8_t> tail{0x34, 0x12, 0x78, 0x56, 0xE8, 0x03, 0x00, 0x00, 1, 2, 3};  // 1000 bytes claimed
    bytes.insert(bytes.end(), tail.begin(), tail.end());
    fp::test::TempDir dir;
    fp::test::writeFile(dir / "bad.vol", bytes);
    expectInputError(dir / "bad.vol", "1234,5678", [](const auto& p) { fp::readKretz(p); });
}

TEST(KretzReader, MissingRequiredTagsAreNamed)
{
    const std::pair<uint16_t, uint16_t> required[] = {{0xC000, 0x0001}, {0xC000, 0x0002}, {0xC000, 0x0003},
                                                      {0xC100, 0x0001}, {0xC200, 0x0001}, {0xC200, 0x0002},
                                                      {0xC300, 0x0001}, {0xC300, 0x0002}, {0xD000, 0x0001}};
    for (const auto& [group, element] : required) {
        std::vector<KretzItem> items = tinyItems();
        fp::test::eraseKretzItem(items, group, element);
        char tag[16];
        std::snprintf(tag, sizeof tag, "%04X,%04X", group, element);
        SCOPED_TRACE(tag);
        expectReadError(items, tag);
    }
    std::vector<KretzItem> no_tables = tinyItems();
    fp::test::eraseKretzItem(no_tables, 0xC300, 0x0001);
    fp::test::eraseKretzItem(no_tables, 0xC300, 0x0002);
    expectReadError(no_tables, "C300,0002");
}

TEST(KretzReader, AngleTablesOfTheWrongLengthAreRefused)
{
    std::vector<KretzItem> items = tinyItems();
    fp::test::findKretzItem(items, 0xC300, 0x0002) = fp::test::kretzDoublesItem(0xC300, 0x0002, {1.4, 1.5, 1.6, 1.7});
    expectReadError(items, "C300,0002");
    items = tinyItems();
    fp::test::findKretzItem(items, 0xC300, 0x0001).payload.resize(3 * 8 + 4);
    expectReadError(items, "C300,0001");
}

TEST(KretzReader, DataLengthMustBeTheDimsProduct)
{
    for (size_t length : {size_t{119}, size_t{121}, size_t{0}}) {
        std::vector<KretzItem> items = tinyItems();
        fp::test::findKretzItem(items, 0xD000, 0x0001).payload.resize(length);
        expectReadError(items, "D000,0001");
    }
}

TEST(KretzReader, ZeroDimensionIsRefused)
{
    std::vector<KretzItem> items = tinyItems();
    fp::test::findKretzItem(items, 0xC000, 0x0002) = fp::test::kretzU16Item(0xC000, 0x0002, 0);
    expectReadError(items, "C000,0002");
}

TEST(KretzReader, WrongItemSizesAreRefused)
{
    std::vector<KretzItem> items = tinyItems();
    fp::test::findKretzItem(items, 0xC000, 0x0001).payload.resize(4);
    expectReadError(items, "C000,0001");
    items = tinyItems();
    fp::test::findKretzItem(items, 0xC100, 0x0001).payload.resize(4);
    expectReadError(items, "C100,0001");
}

TEST(KretzReader, BadResolutionIsRefused)
{
    for (double resolution : {0.0, -0.0003, std::nan(""), std::numeric_limits<double>::infinity()}) {
        SCOPED_TRACE(resolution);
        std::vector<KretzItem> items = tinyItems();
        fp::test::findKretzItem(items, 0xC100, 0x0001) = fp::test::kretzDoubleItem(0xC100, 0x0001, resolution);
        expectReadError(items, "C100,0001");
    }
}

TEST(KretzReader, BadOffsetsAreRefused)
{
    std::vector<KretzItem> items = tinyItems();
    fp::test::findKretzItem(items, 0xC200, 0x0001) = fp::test::kretzDoubleItem(0xC200, 0x0001, -3.0);
    expectReadError(items, "C200,0001");
    items = tinyItems();
    fp::test::findKretzItem(items, 0xC200, 0x0002) = fp::test::kretzDoubleItem(0xC200, 0x0002, std::nan(""));
    expectReadError(items, "C200,0002");
}

TEST(KretzReader, NonMonotonicAngleTablesAreRefused)
{
    const std::vector<double> tables[] = {{1.3, 1.5, 1.4, 1.6, 1.7}, {1.3, 1.4, 1.4, 1.6, 1.7}};
    for (const auto& theta : tables) {
        std::vector<KretzItem> items = tinyItems();
        fp::test::findKretzItem(items, 0xC300, 0x0002) = fp::test::kretzDoublesItem(0xC300, 0x0002, theta);
        expectReadError(items, "C300,0002");
    }
    std::vector<KretzItem> items = tinyItems();
    fp::test::findKretzItem(items, 0xC300, 0x0001) = fp::test::kretzDoublesItem(0xC300, 0x0001, {1.4, 1.5, 1.6, 1.5});
    expectReadError(items, "C300,0001");
}

TEST(KretzReader, AnglesOutsideTheFanAreRefused)
{
    for (double bad : {0.0, std::numbers::pi, 4.0, std::nan("")}) {
        std::vector<KretzItem> items = tinyItems();
        fp::test::findKretzItem(items, 0xC300, 0x0002) =
            fp::test::kretzDoublesItem(0xC300, 0x0002, {bad, 1.4, 1.5, 1.6, 1.7});
        expectReadError(items, "C300,0002");
    }
}

TEST(KretzReader, WaveletCompressedFileAsksForReexport)
{
    for (uint16_t element : {uint16_t{0x1000}, uint16_t{0x1100}, uint16_t{0x1200}}) {
        std::vector<KretzItem> items = tinyItems();
        items.insert(items.begin(), fp::test::kretzBytesItem(0x0002, element, {1, 0, 0, 0}));
        fp::test::TempDir dir;
        fp::test::writeKretz(dir / "wavelet.vol", items);
        try {
            fp::readKretz(dir / "wavelet.vol");
            ADD_FAILURE() << "no InputError";
        } catch (const fp::InputError& error) {
            const std::string message = error.what();
            EXPECT_NE(message.find("wavelet"), std::string::npos) << message;
            EXPECT_NE(message.find("4D View"), std::string::npos) << message;
            EXPECT_NE(message.find("None"), std::string::npos) << message;
        }
    }
}

TEST(KretzReader, OutputAboveMaxVoxelsIsRefusedBeforeAllocating)
{
    fp::ReadOptions options;
    options.scan_conversion_spacing_mm = 0.01;
    options.max_voxels = 1000000;
    expectReadError(tinyItems(), "scan_conversion_spacing_mm", options);
    std::vector<uint8_t> voxels(5 * 4 * 3);
    options.max_voxels = 59;
    expectReadError(fp::test::kretzCartesianItems({5, 4, 3}, 0.5, voxels), "D000,0001", options);
}

TEST(KretzReader, BadSpacingOptionIsRefused)
{
    for (double spacing : {0.0, -0.5, std::nan("")}) {
        fp::ReadOptions options;
        options.scan_conversion_spacing_mm = spacing;
        expectReadError(tinyItems(), "scan_conversion_spacing_mm", options);
    }
}

TEST(KretzReader, BadCartesianSpacingIsRefused)
{
    std::vector<uint8_t> voxels(5 * 4 * 3);
    for (double spacing : {0.0, -1.0, std::nan("")})
        expectReadError(fp::test::kretzCartesianItems({5, 4, 3}, spacing, voxels), "0010,0022");
}

}  // namespace
