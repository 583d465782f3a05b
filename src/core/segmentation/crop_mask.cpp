#include "core/segmentation/crop_mask.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "core/error.h"
#include "core/parallel_for.h"

namespace fp {
namespace {

// Further out than any scan (10 million voxels); keeps the scan-line arithmetic far from overflow.
constexpr double kMaxCoordinate = 1e7;

const char* axisLetter(int axis) { return axis == 0 ? "x" : axis == 1 ? "y" : "z"; }

// The polygon's vertices all lie on one line (or on one point): it has no inside.
bool collinear(const std::vector<std::array<double, 2>>& polygon)
{
    const auto& p0 = polygon.front();
    size_t k = 1;
    while (k < polygon.size() && polygon[k] == p0) ++k;
    if (k == polygon.size()) return true;
    const double dx = polygon[k][0] - p0[0];
    const double dy = polygon[k][1] - p0[1];
    for (const auto& p : polygon) {
        const double ex = p[0] - p0[0];
        const double ey = p[1] - p0[1];
        const double cross = dx * ey - dy * ex;
        if (std::abs(cross) > 1e-12 * std::hypot(dx, dy) * std::hypot(ex, ey)) return false;
    }
    return true;
}

// Which voxels of a 2-D grid the cuts along one axis keep (1) or remove (0); empty when no cut is along it.
std::vector<uint8_t> keptByCuts(const std::vector<ScissorsCut>& scissors, int axis, const std::array<int64_t, 3>& dims)
{
    std::vector<uint8_t> kept;
    const auto [u, v] = cutPlaneAxes(axis);
    for (const ScissorsCut& cut : scissors) {
        if (cut.axis != axis) continue;
        std::vector<uint8_t> inside = fillPolygon(cut.polygon, dims[u], dims[v]);
        if (kept.empty()) kept.assign(inside.size(), 1);
        const uint8_t removed = cut.remove_inside ? 1 : 0;
        for (size_t i = 0; i < kept.size(); ++i) kept[i] &= static_cast<uint8_t>(inside[i] != removed);
    }
    return kept;
}

int64_t countSet(const uint8_t* data, size_t n)
{
    int64_t count = 0;
    for (size_t i = 0; i < n; ++i) count += data[i];
    return count;
}

}  // namespace

CropBox CropBox::whole(const std::array<int64_t, 3>& dims)
{
    return {{0, 0, 0}, {dims[0] - 1, dims[1] - 1, dims[2] - 1}};
}

std::array<int, 2> cutPlaneAxes(int axis)
{
    assert(axis >= 0 && axis <= 2);
    return axis == 0 ? std::array<int, 2>{1, 2} : axis == 1 ? std::array<int, 2>{0, 2} : std::array<int, 2>{0, 1};
}

void validateCropBox(const CropBox& box, const std::array<int64_t, 3>& dims)
{
    for (int a = 0; a < 3; ++a) {
        const std::string range = std::to_string(box.first[a]) + ".." + std::to_string(box.last[a]);
        if (box.first[a] > box.last[a])
            throw Error("", "crop", std::string("the ") + axisLetter(a) + " range " + range +
                                        " is reversed: the first voxel index must not exceed the last");
        if (box.first[a] < 0 || box.last[a] >= dims[a])
            throw Error("", "crop", std::string("the ") + axisLetter(a) + " range " + range +
                                        " reaches outside the volume, whose " + axisLetter(a) + " indices are 0.." +
                                        std::to_string(dims[a] - 1));
    }
}

void validateScissorsCut(const ScissorsCut& cut)
{
    if (cut.axis < 0 || cut.axis > 2)
        throw Error("", "scissors", "the cut's axis must be 0 (x), 1 (y) or 2 (z), got " + std::to_string(cut.axis));
    if (cut.polygon.size() < 3)
        throw Error("", "scissors", "a cut needs a closed polygon of at least 3 points, got " +
                                        std::to_string(cut.polygon.size()));
    if (cut.polygon.size() > kMaxScissorsVertices)
        throw Error("", "scissors", "a cut's polygon may have at most " + std::to_string(kMaxScissorsVertices) +
                                        " points, got " + std::to_string(cut.polygon.size()));
    for (const auto& p : cut.polygon) {
        for (const double c : p) {
            if (!(std::abs(c) <= kMaxCoordinate))
            {
                char text[32];
                std::snprintf(text, sizeof text, "%g", c);
                throw Error("", "scissors", std::string("a polygon point lies at ") + text +
                                                ", not a finite voxel coordinate within ±1e7");
            }
        }
    }
    if (collinear(cut.polygon)) throw Error("", "scissors", "the polygon's points lie on one line: it encloses no area");
}

std::vector<uint8_t> fillPolygon(const std::vector<std::array<double, 2>>& polygon, int64_t width, int64_t height)
{
    assert(width >= 0 && height >= 0);
    std::vector<uint8_t> inside(static_cast<size_t>(width * height), 0);
    std::vector<double> crossings;
    const size_t n = polygon.size();
    for (int64_t j = 0; j < height; ++j) {
        const double y = static_cast<double>(j);
        crossings.clear();
        for (size_t k = 0; k < n; ++k) {
            const auto& a = polygon[k];
            const auto& b = polygon[(k + 1) % n];
            // Half-open in y, so a vertex on the row counts once for the edges that pass it.
            if ((a[1] > y) != (b[1] > y)) crossings.push_back(a[0] + (y - a[1]) * (b[0] - a[0]) / (b[1] - a[1]));
        }
        std::sort(crossings.begin(), crossings.end());
        // Even-odd: centre i is inside when an odd number of crossings lie at or left of it.
        uint8_t* row = inside.data() + static_cast<size_t>(j * width);
        for (size_t c = 0; c + 1 < crossings.size(); c += 2) {
            const double from = std::clamp(std::ceil(crossings[c]), 0.0, static_cast<double>(width));
            const double to = std::clamp(std::ceil(crossings[c + 1]), 0.0, static_cast<double>(width));
            if (to > from) std::memset(row + static_cast<size_t>(from), 1, static_cast<size_t>(to - from));
        }
    }
    return inside;
}

int64_t applyCropMask(BinaryMask& mask, const std::optional<CropBox>& crop, const std::vector<ScissorsCut>& scissors,
                      const Progress& progress)
{
    const auto dims = mask.dims;
    if (crop) validateCropBox(*crop, dims);
    for (const ScissorsCut& cut : scissors) validateScissorsCut(cut);
    if ((!crop || crop->isWhole(dims)) && scissors.empty()) return 0;
    progress.report("threshold", 1.0);  // honours a cancel requested while the threshold ran

    const CropBox box = crop ? *crop : CropBox::whole(dims);
    const std::vector<uint8_t> keep_x = keptByCuts(scissors, 0, dims);  // over (y, z)
    const std::vector<uint8_t> keep_y = keptByCuts(scissors, 1, dims);  // over (x, z)
    const std::vector<uint8_t> keep_z = keptByCuts(scissors, 2, dims);  // over (x, y)
    const size_t nx = static_cast<size_t>(dims[0]);
    const size_t slice = nx * static_cast<size_t>(dims[1]);
    std::vector<int64_t> removed(static_cast<size_t>(dims[2]), 0);

    auto clip_slice = [&](int64_t z) {
        uint8_t* s = mask.data.data() + static_cast<size_t>(z) * slice;
        const int64_t before = countSet(s, slice);
        if (z < box.first[2] || z > box.last[2]) {
            std::memset(s, 0, slice);
        } else {
            for (int64_t y = 0; y < dims[1]; ++y) {
                uint8_t* row = s + static_cast<size_t>(y) * nx;
                const bool row_cut = !keep_x.empty() && keep_x[static_cast<size_t>(z * dims[1] + y)] == 0;
                if (y < box.first[1] || y > box.last[1] || row_cut) {
                    std::memset(row, 0, nx);
                    continue;
                }
                std::memset(row, 0, static_cast<size_t>(box.first[0]));
                std::memset(row + box.last[0] + 1, 0, nx - static_cast<size_t>(box.last[0] + 1));
                if (!keep_z.empty()) {
                    const uint8_t* k = keep_z.data() + static_cast<size_t>(y) * nx;
                    for (int64_t x = box.first[0]; x <= box.last[0]; ++x) row[x] &= k[x];
                }
                if (!keep_y.empty()) {
                    const uint8_t* k = keep_y.data() + static_cast<size_t>(z) * nx;
                    for (int64_t x = box.first[0]; x <= box.last[0]; ++x) row[x] &= k[x];
                }
            }
        }
        removed[static_cast<size_t>(z)] = before - countSet(s, slice);
    };
    const int64_t min_slices = std::max<int64_t>(1, int64_t{1 << 16} / std::max<int64_t>(1, static_cast<int64_t>(slice)));
    parallelFor(dims[2], [&](int64_t begin, int64_t end) {
        for (int64_t z = begin; z < end; ++z) clip_slice(z);
    }, min_slices);
    progress.report("threshold", 1.0);
    int64_t total = 0;
    for (const int64_t r : removed) total += r;
    return total;
}

std::optional<CropBox> maskBoundingBox(const BinaryMask& mask)
{
    std::optional<CropBox> box;
    const int64_t nx = mask.dims[0];
    for (int64_t z = 0; z < mask.dims[2]; ++z)
        for (int64_t y = 0; y < mask.dims[1]; ++y) {
            const uint8_t* row = mask.data.data() + mask.index(0, y, z);
            const uint8_t* first = std::find(row, row + nx, uint8_t{1});
            if (first == row + nx) continue;
            const int64_t x0 = first - row;
            int64_t x1 = nx - 1;
            while (row[x1] == 0) --x1;
            if (!box) box = CropBox{{x0, y, z}, {x1, y, z}};
            box->first = {std::min(box->first[0], x0), std::min(box->first[1], y), box->first[2]};
            box->last = {std::max(box->last[0], x1), std::max(box->last[1], y), z};
        }
    return box;
}

}  // namespace fp
