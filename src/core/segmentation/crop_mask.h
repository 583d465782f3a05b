#pragma once
// The region of interest applied to the threshold mask before the connected components: a crop box (voxels
// outside it never print) and scissors cuts (a closed polygon drawn in one slice view, extruded through the
// whole depth along that view's axis; the voxels inside it, or outside it, are removed). One pass over the
// mask: each cut is scan-line filled once in 2-D, then applied slice by slice on every hardware thread.
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/binary_mask.h"
#include "core/progress.h"

namespace fp {

/// An axis-aligned box of voxel indices, inclusive on both ends: voxel (x, y, z) is inside when
/// first[a] <= index[a] <= last[a] on every axis a.
struct CropBox {
    std::array<int64_t, 3> first{0, 0, 0};
    std::array<int64_t, 3> last{0, 0, 0};

    bool operator==(const CropBox&) const = default;
    /// The box covering a whole grid of these dimensions.
    static CropBox whole(const std::array<int64_t, 3>& dims);
    /// True when the box is the whole grid (cropping to it changes nothing).
    bool isWhole(const std::array<int64_t, 3>& dims) const { return *this == whole(dims); }
};

/// The two in-plane axes of a cut extruded along axis: the other two axes in increasing order (u, v).
/// Along z: (x, y); along y: (x, z); along x: (y, z). Precondition: 0 <= axis <= 2.
std::array<int, 2> cutPlaneAxes(int axis);

/// A scissors cut: a closed polygon in the voxel-index coordinates (u, v) of cutPlaneAxes(axis), where voxel
/// (i, j) has its centre at (i, j); a voxel is inside when its centre is (even-odd rule, so a polygon that
/// crosses itself still has a well-defined inside). The polygon may reach beyond the volume.
struct ScissorsCut {
    int axis = 2;                                ///< the axis the polygon is extruded along: 0 x, 1 y, 2 z
    std::vector<std::array<double, 2>> polygon;  ///< at least 3 vertices; the last joins the first
    bool remove_inside = true;                   ///< true: the voxels inside are removed; false: those outside

    bool operator==(const ScissorsCut&) const = default;
};

/// The most vertices a scissors polygon may have (a hand-drawn outline has tens to hundreds).
constexpr size_t kMaxScissorsVertices = 100000;

/// Checks a crop box against a grid. Throws Error (field "crop", naming the axis and the valid range) when an
/// axis's range is reversed or reaches outside 0..dims-1.
void validateCropBox(const CropBox& box, const std::array<int64_t, 3>& dims);

/// Checks a scissors cut. Throws Error (field "scissors") for an axis other than 0..2, fewer than 3 or more than
/// kMaxScissorsVertices vertices, a coordinate that is not finite or beyond ±1e7 voxels, or a polygon that
/// encloses no area.
void validateScissorsCut(const ScissorsCut& cut);

/// Scan-line fills a polygon on a width × height grid of pixel centres (u fastest): 1 where the centre (i, j) is
/// inside by the even-odd rule, else 0. Preconditions: width, height >= 0; the polygon passed
/// validateScissorsCut() (finite coordinates).
std::vector<uint8_t> fillPolygon(const std::vector<std::array<double, 2>>& polygon, int64_t width, int64_t height);

/// Clears every voxel of the mask outside the crop box (none: no crop) or removed by a scissors cut. Returns how
/// many set voxels were cleared. Validates every input first (see above) and throws Error before changing the
/// mask; throws CancelledError if cancelled.
int64_t applyCropMask(BinaryMask& mask, const std::optional<CropBox>& crop, const std::vector<ScissorsCut>& scissors,
                      const Progress& progress = {});

/// The smallest crop box that keeps every set voxel of the mask; none when no voxel is set.
std::optional<CropBox> maskBoundingBox(const BinaryMask& mask);

}  // namespace fp
