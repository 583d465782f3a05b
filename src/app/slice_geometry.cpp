#include "app/slice_geometry.h"

#include <algorithm>
#include <cmath>

namespace fp::app {

SliceAxes sliceAxes(SliceAxis axis)
{
    switch (axis) {
    case SliceAxis::Axial: return {0, 1, 2, true};
    case SliceAxis::Coronal: return {0, 2, 1, false};
    case SliceAxis::Sagittal: return {1, 2, 0, false};
    }
    return {};
}

QSizeF SliceGeometry::planeSizeMm() const
{
    return {static_cast<double>(dims[axes.u]) * spacing[axes.u], static_cast<double>(dims[axes.v]) * spacing[axes.v]};
}

double SliceGeometry::pixelsPerMm() const
{
    const QSizeF plane = planeSizeMm();
    return std::min(widget.width() / plane.width(), widget.height() / plane.height()) * kMargin * zoom;
}

QPointF SliceGeometry::planeMm(QPointF widget_pos) const
{
    const QSizeF plane = planeSizeMm();
    const double s = pixelsPerMm();
    const double from_left = (widget_pos.x() - widget.width() / 2) / s + plane.width() / 2 - pan_mm.x();
    const double from_top = (widget_pos.y() - widget.height() / 2) / s + plane.height() / 2 - pan_mm.y();
    return {from_left, axes.v_down ? from_top : plane.height() - from_top};
}

QPointF SliceGeometry::widgetPos(QPointF plane_mm) const
{
    const QSizeF plane = planeSizeMm();
    const double s = pixelsPerMm();
    const double from_top = axes.v_down ? plane_mm.y() : plane.height() - plane_mm.y();
    return {(plane_mm.x() - plane.width() / 2 + pan_mm.x()) * s + widget.width() / 2,
            (from_top - plane.height() / 2 + pan_mm.y()) * s + widget.height() / 2};
}

std::optional<Voxel> SliceGeometry::voxelAt(QPointF widget_pos, int slice) const
{
    const QPointF mm = planeMm(widget_pos);
    const double iu = std::floor(mm.x() / spacing[axes.u]);
    const double iv = std::floor(mm.y() / spacing[axes.v]);
    if (iu < 0 || iv < 0 || iu >= static_cast<double>(dims[axes.u]) || iv >= static_cast<double>(dims[axes.v]))
        return std::nullopt;
    Voxel voxel{};
    voxel[axes.u] = static_cast<int>(iu);
    voxel[axes.v] = static_cast<int>(iv);
    voxel[axes.n] = slice;
    return voxel;
}

QPointF SliceGeometry::widgetPosOf(const Voxel& voxel) const
{
    return widgetPos({(voxel[axes.u] + 0.5) * spacing[axes.u], (voxel[axes.v] + 0.5) * spacing[axes.v]});
}

QMatrix4x4 SliceGeometry::fragmentToTexture(double device_pixel_ratio, int slice) const
{
    const QSizeF plane = planeSizeMm();
    const double slice_coord = (slice + 0.5) / static_cast<double>(dims[axes.n]);
    auto texture_at = [&](double fx, double fy) {
        const QPointF mm = planeMm({fx / device_pixel_ratio, widget.height() - fy / device_pixel_ratio});
        QVector3D t;
        t[axes.u] = static_cast<float>(mm.x() / plane.width());
        t[axes.v] = static_cast<float>(mm.y() / plane.height());
        t[axes.n] = static_cast<float>(slice_coord);
        return t;
    };
    const QVector3D origin = texture_at(0, 0);
    const QVector3D ex = texture_at(1, 0) - origin;
    const QVector3D ey = texture_at(0, 1) - origin;
    QMatrix4x4 m;  // identity, then columns 0, 1 and 3 replaced; column 2 (z of gl_FragCoord) unused
    m.setColumn(0, QVector4D(ex, 0));
    m.setColumn(1, QVector4D(ey, 0));
    m.setColumn(2, QVector4D(0, 0, 0, 0));
    m.setColumn(3, QVector4D(origin, 1));
    return m;
}

QPointF SliceGeometry::panKeeping(QPointF plane_mm, QPointF widget_pos) const
{
    SliceGeometry unpanned = *this;
    unpanned.pan_mm = {0, 0};
    const QPointF at = unpanned.widgetPos(plane_mm);
    const double s = pixelsPerMm();
    return {(widget_pos.x() - at.x()) / s, (widget_pos.y() - at.y()) / s};
}

}  // namespace fp::app
