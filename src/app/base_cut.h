#pragma once
// The flat base as the app offers it: a plane parallel to one slice view's slices, at a depth in mm along that
// view's axis, keeping one side. Pure math between that choice, the core's fp::CutPlane (the scan's mm frame)
// and the slice views; and the choice remembered per scan.
#include <QString>

#include <optional>

#include "core/binary_mask.h"
#include "core/mesh/plane_cut.h"
#include "core/volume.h"

namespace fp::app {

struct BaseCut {
    int axis = 2;            ///< the voxel axis the plane is normal to (0 x: sagittal, 1 y: coronal, 2 z: axial)
    double depth_mm = 0.0;   ///< where along that axis: slice index × spacing, 0 at the scan's first slice
    bool keep_upper = true;  ///< keep the slices past the plane (higher indices); false: those before it

    bool operator==(const BaseCut&) const = default;
};

/// The deepest plane: (dims - 1) × spacing along cut.axis. Precondition: a volume with dims > 0.
double baseCutMaxDepthMm(int axis, const fp::Volume& volume);

/// The plane's position as a (fractional) slice index along cut.axis.
double baseCutSlice(const BaseCut& cut, const std::array<double, 3>& spacing);

/// Whether a voxel centre at index i along cut.axis is removed by the cut.
bool baseCutRemoves(const BaseCut& cut, const std::array<double, 3>& spacing, double index);

/// The plane in the scan's mm frame, as fp::PipelineOptions::cut_plane takes it (through the middle of the
/// volume; normal along the axis' direction, towards the kept side).
fp::CutPlane cutPlaneFor(const BaseCut& cut, const fp::Volume& volume);

/// A first plane for axis: a tenth into what will print from the low side (mask given), else a tenth into the
/// volume; keeps the upper side.
BaseCut defaultBaseCut(int axis, const fp::Volume& volume, const fp::BinaryMask* mask);

/// The base cut remembered for a scan's content key: nullopt when none was remembered, an empty optional inside
/// when the scan was last exported without one.
std::optional<std::optional<BaseCut>> recallBaseCut(const QString& key);
/// Remembers cut (or no cut) for key; keeps the most recent kMaxRememberedScans scans.
void rememberBaseCut(const QString& key, const std::optional<BaseCut>& cut);

}  // namespace fp::app
