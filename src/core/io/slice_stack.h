#pragma once
// Stacking 2-D DICOM slices (or the frames of an enhanced multi-frame file) into one volume: order along the
// slice normal, spacing from the positions, and the checks that keep the geometry honest (no duplicate positions,
// even spacing, no shear from a tilted gantry, one orientation).
#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace fp {

/// One slice's plane, in DICOM patient coordinates (LPS, mm).
struct SlicePlane {
    std::array<double, 3> position{};     ///< ImagePositionPatient: centre of the first pixel
    std::array<double, 6> orientation{};  ///< ImageOrientationPatient: row direction, then column direction
    std::string name;                     ///< the file (or "frame N") named in errors
};

/// How the slices stack: their order and the volume geometry (Volume's conventions: direction columns = axes).
struct SliceStack {
    std::vector<size_t> order;               ///< indices into the input, by increasing position along the normal
    std::array<double, 3> origin{};          ///< position of the first slice in that order
    std::array<double, 9> direction{};       ///< row-major; columns: row direction, column direction, normal
    double slice_spacing = 0.0;              ///< mm, mean distance between neighbours along the normal
    double spacing_spread = 0.0;             ///< mm, largest deviation of one gap from the mean
};

/// Largest relative deviation of a slice gap from the mean gap that still counts as even spacing.
inline constexpr double kSliceSpacingTolerance = 0.01;

/// Orders the slices along the normal row × column of the first slice's orientation and derives the geometry.
/// Preconditions: planes is not empty.
/// Throws InputError(file, "ImageOrientationPatient (0020,0037)", ...) for an orientation that is not two unit,
/// orthogonal vectors or that differs between slices; InputError(file, "ImagePositionPatient (0020,0032)", ...)
/// for a single slice, two slices at the same position, uneven spacing (more than kSliceSpacingTolerance of the
/// mean, plus 0.01 mm), or slices sheared against the normal (gantry tilt), naming the slices involved.
SliceStack stackSlices(const std::vector<SlicePlane>& planes, const std::string& file);

}  // namespace fp
