#include "core/segmentation/crop_mask.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "core/error.h"

namespace {

using Polygon = std::vector<std::array<double, 2>>;

// The textbook crossing test, one point at a time: a ray to +u crosses an odd number of edges from inside.
bool naiveInside(const Polygon& polygon, double x, double y)
{
    bool inside = false;
    for (size_t k = 0; k < polygon.size(); ++k) {
        const auto& a = polygon[k];
        const auto& b = polygon[(k + 1) % polygon.size()];
        if ((a[1] > y) != (b[1] > y) && x < a[0] + (y - a[1]) * (b[0] - a[0]) / (b[1] - a[1])) inside = !inside;
    }
    return inside;
}

Polygon randomPolygon(std::mt19937& rng, double lo, double hi, bool integer_vertices)
{
    std::uniform_int_distribution<int> count(3, 14);
    std::uniform_real_distribution<double> coordinate(lo, hi);
    Polygon polygon(static_cast<size_t>(count(rng)));
    for (auto& p : polygon) {
        p = {coordinate(rng), coordinate(rng)};
        if (integer_vertices) p = {std::round(p[0]), std::round(p[1])};
    }
    return polygon;
}

fp::BinaryMask randomMask(std::mt19937& rng, std::array<int64_t, 3> dims)
{
    fp::BinaryMask mask(dims);
    std::bernoulli_distribution set(0.6);
    for (auto& v : mask.data) v = set(rng) ? 1 : 0;
    return mask;
}

// What the crop and cuts should leave, decided voxel by voxel with naiveInside().
bool naiveKept(const std::array<int64_t, 3>& voxel, const std::optional<fp::CropBox>& crop,
               const std::vector<fp::ScissorsCut>& scissors)
{
    for (int a = 0; a < 3; ++a) {
        if (crop && (voxel[a] < crop->first[a] || voxel[a] > crop->last[a])) return false;
    }
    for (const fp::ScissorsCut& cut : scissors) {
        const auto [u, v] = fp::cutPlaneAxes(cut.axis);
        const bool inside = naiveInside(cut.polygon, static_cast<double>(voxel[u]), static_cast<double>(voxel[v]));
        if (inside == cut.remove_inside) return false;
    }
    return true;
}

void expectMatchesNaive(fp::BinaryMask mask, const std::optional<fp::CropBox>& crop,
                        const std::vector<fp::ScissorsCut>& scissors)
{
    const fp::BinaryMask before = mask;
    const int64_t removed = fp::applyCropMask(mask, crop, scissors);
    int64_t expected_removed = 0;
    for (int64_t z = 0; z < mask.dims[2]; ++z)
        for (int64_t y = 0; y < mask.dims[1]; ++y)
            for (int64_t x = 0; x < mask.dims[0]; ++x) {
                const uint8_t expected = before.at(x, y, z) && naiveKept({x, y, z}, crop, scissors) ? 1 : 0;
                ASSERT_EQ(mask.at(x, y, z), expected) << "voxel " << x << "," << y << "," << z;
                expected_removed += before.at(x, y, z) - expected;
            }
    EXPECT_EQ(removed, expected_removed);
}

TEST(CropMask, FillPolygonMatchesTheCrossingTestOnRandomPolygons)
{
    std::mt19937 rng(7);
    for (int trial = 0; trial < 300; ++trial) {
        const int64_t width = 5 + trial % 23;
        const int64_t height = 4 + trial % 17;
        const bool integer_vertices = trial % 3 == 0;  // vertices and edges exactly on pixel centres
        const Polygon polygon = randomPolygon(rng, -4.0, static_cast<double>(std::max(width, height)) + 4.0,
                                              integer_vertices);
        const std::vector<uint8_t> filled = fp::fillPolygon(polygon, width, height);
        ASSERT_EQ(filled.size(), static_cast<size_t>(width * height));
        for (int64_t j = 0; j < height; ++j)
            for (int64_t i = 0; i < width; ++i)
                ASSERT_EQ(filled[static_cast<size_t>(j * width + i)],
                          naiveInside(polygon, static_cast<double>(i), static_cast<double>(j)) ? 1 : 0)
                    << "trial " << trial << " pixel " << i << "," << j;
    }
}

TEST(CropMask, FillPolygonCoversTheCentresInsideASquare)
{
    const std::vector<uint8_t> filled = fp::fillPolygon({{1.5, 1.5}, {4.5, 1.5}, {4.5, 4.5}, {1.5, 4.5}}, 7, 6);
    for (int64_t j = 0; j < 6; ++j)
        for (int64_t i = 0; i < 7; ++i)
            EXPECT_EQ(filled[static_cast<size_t>(j * 7 + i)], (i >= 2 && i <= 4 && j >= 2 && j <= 4) ? 1 : 0);
}

TEST(CropMask, CropBoxClearsEverythingOutsideIt)
{
    std::mt19937 rng(11);
    const std::array<int64_t, 3> dims{17, 9, 12};
    for (int trial = 0; trial < 20; ++trial) {
        fp::CropBox box;
        for (int a = 0; a < 3; ++a) {
            std::uniform_int_distribution<int64_t> index(0, dims[a] - 1);
            box.first[a] = index(rng);
            box.last[a] = index(rng);
            if (box.first[a] > box.last[a]) std::swap(box.first[a], box.last[a]);
        }
        expectMatchesNaive(randomMask(rng, dims), box, {});
    }
}

TEST(CropMask, ScissorsRemoveThroughTheWholeDepthAlongEachAxis)
{
    std::mt19937 rng(3);
    const std::array<int64_t, 3> dims{14, 11, 9};
    for (int trial = 0; trial < 30; ++trial) {
        fp::ScissorsCut cut;
        cut.axis = trial % 3;
        cut.remove_inside = trial % 2 == 0;
        cut.polygon = randomPolygon(rng, -2.0, 15.0, trial % 4 == 1);
        try {
            fp::validateScissorsCut(cut);
        } catch (const fp::Error&) {
            continue;  // a random polygon on one line
        }
        expectMatchesNaive(randomMask(rng, dims), std::nullopt, {cut});
    }
}

TEST(CropMask, CropAndSeveralCutsCombine)
{
    std::mt19937 rng(5);
    const std::array<int64_t, 3> dims{20, 16, 13};
    std::vector<fp::ScissorsCut> cuts;
    for (int axis = 0; axis < 3; ++axis) {
        cuts.push_back({axis, {{1.2, 1.7}, {12.3, 2.1}, {9.4, 11.8}, {3.3, 9.9}}, true});
        cuts.push_back({axis, {{-3.0, -3.0}, {30.0, -3.0}, {30.0, 10.5}, {-3.0, 10.5}}, false});
    }
    expectMatchesNaive(randomMask(rng, dims), fp::CropBox{{2, 1, 0}, {18, 14, 11}}, cuts);
}

TEST(CropMask, WholeBoxAndNoCutsLeaveTheMaskAlone)
{
    std::mt19937 rng(1);
    fp::BinaryMask mask = randomMask(rng, {6, 5, 4});
    const fp::BinaryMask before = mask;
    EXPECT_EQ(fp::applyCropMask(mask, fp::CropBox::whole(mask.dims), {}), 0);
    EXPECT_EQ(fp::applyCropMask(mask, std::nullopt, {}), 0);
    EXPECT_EQ(mask.data, before.data);
    EXPECT_TRUE(fp::CropBox::whole(mask.dims).isWhole(mask.dims));
    EXPECT_FALSE((fp::CropBox{{0, 0, 1}, {5, 4, 3}}).isWhole(mask.dims));
}

std::string errorOf(const std::optional<fp::CropBox>& crop, const std::vector<fp::ScissorsCut>& scissors)
{
    std::mt19937 rng(2);
    fp::BinaryMask mask = randomMask(rng, {10, 8, 6});
    const fp::BinaryMask before = mask;
    try {
        fp::applyCropMask(mask, crop, scissors);
    } catch (const fp::Error& e) {
        EXPECT_EQ(mask.data, before.data) << "a refused crop must leave the mask untouched";
        EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
        return e.field() + ": " + e.reason();
    }
    return "<no error>";
}

TEST(CropMask, BadBoxesAreRefusedWithTheAxisAndRange)
{
    EXPECT_EQ(errorOf(fp::CropBox{{5, 0, 0}, {2, 7, 5}}, {}),
              "crop: the x range 5..2 is reversed: the first voxel index must not exceed the last");
    EXPECT_EQ(errorOf(fp::CropBox{{0, 0, 0}, {9, 8, 5}}, {}),
              "crop: the y range 0..8 reaches outside the volume, whose y indices are 0..7");
    EXPECT_EQ(errorOf(fp::CropBox{{0, 0, -1}, {9, 7, 5}}, {}),
              "crop: the z range -1..5 reaches outside the volume, whose z indices are 0..5");
}

TEST(CropMask, BadPolygonsAreRefused)
{
    const Polygon triangle{{1, 1}, {5, 1}, {3, 4}};
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_NE(errorOf(std::nullopt, {{3, triangle, true}}).find("scissors: the cut's axis must be 0"), std::string::npos);
    EXPECT_NE(errorOf(std::nullopt, {{2, {{1, 1}, {2, 2}}, true}}).find("at least 3 points, got 2"), std::string::npos);
    EXPECT_NE(errorOf(std::nullopt, {{2, {{1, 1}, {nan, 2}, {3, 1}}, true}}).find("not a finite voxel coordinate"),
              std::string::npos);
    EXPECT_NE(errorOf(std::nullopt, {{2, {{1, 1}, {1e300, 2}, {3, 1}}, true}}).find("within ±1e7"), std::string::npos);
    EXPECT_EQ(errorOf(std::nullopt, {{0, {{1, 1}, {2, 2}, {4, 4}, {1, 1}}, true}}),
              "scissors: the polygon's points lie on one line: it encloses no area");
    EXPECT_NE(errorOf(std::nullopt, {{1, Polygon(fp::kMaxScissorsVertices + 1, {1.0, 2.0}), true}}).find("at most"),
              std::string::npos);
    EXPECT_EQ(errorOf(std::nullopt, {{1, triangle, false}}), "<no error>");
}

TEST(CropMask, BoundingBoxIsTheTightestBoxAroundTheSetVoxels)
{
    std::mt19937 rng(9);
    for (int trial = 0; trial < 20; ++trial) {
        fp::BinaryMask mask({9, 7, 8});
        std::uniform_int_distribution<int> count(0, 6);
        const int n = count(rng);
        fp::CropBox expected{{99, 99, 99}, {-1, -1, -1}};
        for (int i = 0; i < n; ++i) {
            const std::array<int64_t, 3> v{std::uniform_int_distribution<int64_t>(0, 8)(rng),
                                           std::uniform_int_distribution<int64_t>(0, 6)(rng),
                                           std::uniform_int_distribution<int64_t>(0, 7)(rng)};
            mask.set(v[0], v[1], v[2], 1);
            for (int a = 0; a < 3; ++a) {
                expected.first[a] = std::min(expected.first[a], v[a]);
                expected.last[a] = std::max(expected.last[a], v[a]);
            }
        }
        const std::optional<fp::CropBox> box = fp::maskBoundingBox(mask);
        if (n == 0) {
            EXPECT_FALSE(box.has_value());
        } else {
            ASSERT_TRUE(box.has_value());
            EXPECT_EQ(*box, expected) << "trial " << trial;
        }
    }
}

TEST(CropMask, CutPlaneAxesAreTheOtherTwoInOrder)
{
    EXPECT_EQ(fp::cutPlaneAxes(0), (std::array<int, 2>{1, 2}));
    EXPECT_EQ(fp::cutPlaneAxes(1), (std::array<int, 2>{0, 2}));
    EXPECT_EQ(fp::cutPlaneAxes(2), (std::array<int, 2>{0, 1}));
}

}  // namespace
