#pragma once
// Where a slice of the volume sits in a slice view: the slice plane's physical extent (from the voxel
// spacing, so the aspect ratio is true) fitted into the widget, then zoomed and panned. Pure math: the view
// uses it for mouse picking and to build the fragment shader's pixel-to-texture matrix; tests use it to find
// where a voxel is drawn.
#include <QMatrix4x4>
#include <QPointF>
#include <QSizeF>

#include <array>
#include <cstdint>
#include <optional>

#include "app/scan_document.h"

namespace fp::app {

/// The in-plane axes of a view: u runs left to right, v top to bottom when v_down, else bottom to top.
struct SliceAxes {
    int u = 0;
    int v = 1;
    int n = 2;  ///< the axis the slices are normal to
    bool v_down = true;
};

/// Axial: x right, y down. Coronal: x right, z up. Sagittal: y right, z up.
SliceAxes sliceAxes(SliceAxis axis);

struct SliceGeometry {
    static constexpr double kMargin = 0.96;  ///< at zoom 1 the plane fills this fraction of the tighter side

    SliceAxes axes;
    std::array<int64_t, 3> dims{1, 1, 1};
    std::array<double, 3> spacing{1, 1, 1};
    QSizeF widget{1, 1};    ///< logical pixels
    double zoom = 1.0;      ///< 1 = fit
    QPointF pan_mm{0, 0};   ///< how far the plane is moved right and down, in mm

    /// The plane's size in mm (u extent, v extent).
    QSizeF planeSizeMm() const;
    double pixelsPerMm() const;
    /// Widget position (logical px, origin top-left) to mm along (u, v) from the volume's voxel-0 corner.
    QPointF planeMm(QPointF widget_pos) const;
    /// The inverse of planeMm().
    QPointF widgetPos(QPointF plane_mm) const;
    /// The voxel under a widget position on the given slice; empty outside the volume.
    std::optional<Voxel> voxelAt(QPointF widget_pos, int slice) const;
    /// Where the centre of a voxel is drawn (its u and v; its n is ignored).
    QPointF widgetPosOf(const Voxel& voxel) const;
    /// Maps (gl_FragCoord.x, gl_FragCoord.y, 0, 1) (framebuffer pixels, origin bottom-left) to 3-D texture
    /// coordinates (s, t, r) in [0, 1] inside the volume, with r (or whichever is n) at the slice's centre.
    QMatrix4x4 fragmentToTexture(double device_pixel_ratio, int slice) const;
    /// The pan that keeps plane point plane_mm under widget_pos at the current zoom (zooming about the mouse).
    QPointF panKeeping(QPointF plane_mm, QPointF widget_pos) const;
};

}  // namespace fp::app
