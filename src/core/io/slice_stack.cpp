#include "core/io/slice_stack.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.h"

namespace fp {
namespace {

using Vec3 = std::array<double, 3>;

const char* const kOrientationField = "ImageOrientationPatient (0020,0037)";
const char* const kPositionField = "ImagePositionPatient (0020,0032)";

double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 cross(const Vec3& a, const Vec3& b)
{
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }

std::string millimetres(double value)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.3g mm", value);
    return text;
}

// The row and column directions, checked to be unit length and orthogonal (to 1e-3, as scanners round them).
std::pair<Vec3, Vec3> checkedAxes(const SlicePlane& plane, const std::string& file)
{
    const Vec3 row{plane.orientation[0], plane.orientation[1], plane.orientation[2]};
    const Vec3 column{plane.orientation[3], plane.orientation[4], plane.orientation[5]};
    for (double v : plane.orientation) {
        if (!std::isfinite(v)) throw InputError(file, kOrientationField, "holds a value that is not a finite number");
    }
    if (std::abs(std::sqrt(dot(row, row)) - 1.0) > 1e-3 || std::abs(std::sqrt(dot(column, column)) - 1.0) > 1e-3 ||
        std::abs(dot(row, column)) > 1e-3)
        throw InputError(file, kOrientationField, "the row and column directions of " + plane.name +
                                                      " are not two orthogonal unit vectors");
    return {row, column};
}

}  // namespace

SliceStack stackSlices(const std::vector<SlicePlane>& planes, const std::string& file)
{
    if (planes.size() < 2)
        throw InputError(file, kPositionField,
                         "a single 2D slice, not a 3D volume: open the folder that holds every slice of the series");
    const auto [row, column] = checkedAxes(planes.front(), file);
    const Vec3 normal = cross(row, column);
    for (const SlicePlane& plane : planes) {
        const auto [r, c] = checkedAxes(plane, file);
        if (dot(r, row) < 1.0 - 1e-4 || dot(c, column) < 1.0 - 1e-4)
            throw InputError(file, kOrientationField,
                             plane.name + " is oriented differently from " + planes.front().name +
                                 ": the slices do not form one volume (a localizer or several stacks?)");
        for (double v : plane.position) {
            if (!std::isfinite(v))
                throw InputError(file, kPositionField, plane.name + " holds a value that is not a finite number");
        }
    }

    SliceStack stack;
    stack.order.resize(planes.size());
    for (size_t i = 0; i < planes.size(); ++i) stack.order[i] = i;
    std::vector<double> along(planes.size());
    for (size_t i = 0; i < planes.size(); ++i) along[i] = dot(planes[i].position, normal);
    std::stable_sort(stack.order.begin(), stack.order.end(), [&](size_t a, size_t b) { return along[a] < along[b]; });

    const size_t n = planes.size();
    const SlicePlane& first = planes[stack.order.front()];
    const SlicePlane& last = planes[stack.order.back()];
    const double extent = along[stack.order.back()] - along[stack.order.front()];
    stack.slice_spacing = extent / static_cast<double>(n - 1);
    for (size_t k = 1; k < n; ++k) {
        const size_t a = stack.order[k - 1];
        const size_t b = stack.order[k];
        const double gap = along[b] - along[a];
        if (gap < 1e-3)
            throw InputError(file, kPositionField,
                             planes[a].name + " and " + planes[b].name +
                                 " lie at the same position: several images per slice (echoes, phases or times?)");
        stack.spacing_spread = std::max(stack.spacing_spread, std::abs(gap - stack.slice_spacing));
    }
    if (stack.spacing_spread > kSliceSpacingTolerance * stack.slice_spacing + 0.01) {
        double smallest = extent;
        double largest = 0.0;
        size_t at = 1;
        for (size_t k = 1; k < n; ++k) {
            const double gap = along[stack.order[k]] - along[stack.order[k - 1]];
            smallest = std::min(smallest, gap);
            if (gap > largest) {
                largest = gap;
                at = k;
            }
        }
        throw InputError(file, kPositionField,
                         "uneven slice spacing: gaps from " + millimetres(smallest) + " to " + millimetres(largest) +
                             " (largest between " + planes[stack.order[at - 1]].name + " and " +
                             planes[stack.order[at]].name +
                             "; a missing slice?); FetalPrint reads evenly spaced series only");
    }
    // The step from one slice to the next must be along the normal; an in-plane drift is a sheared (tilted) stack.
    const Vec3 drift = sub(last.position, first.position);
    const double in_plane = std::hypot(dot(drift, row), dot(drift, column));
    if (in_plane > 0.01 * extent + 0.01) {
        const double degrees = std::atan2(in_plane, extent) * 180.0 / M_PI;
        char text[64];
        std::snprintf(text, sizeof text, "%.1f", degrees);
        throw InputError(file, kPositionField,
                         std::string("the slices are sheared by ") + text +
                             " degrees against their normal (gantry tilt): FetalPrint does not resample tilted "
                             "series; reconstruct the series without tilt on the scanner");
    }
    stack.origin = first.position;
    for (size_t r = 0; r < 3; ++r) {
        stack.direction[r * 3 + 0] = row[r];
        stack.direction[r * 3 + 1] = column[r];
        stack.direction[r * 3 + 2] = normal[r];
    }
    return stack;
}

}  // namespace fp
