#pragma once
// The flat base drawn over a slice view: the line where the plane crosses the slice, and the side it removes
// dimmed and hatched (the whole slice when the view's slices are parallel to the plane and on the removed side).
#include <QLineF>
#include <QRectF>

#include <optional>

#include "app/base_cut.h"
#include "app/slice_geometry.h"

class QPainter;

namespace fp::app {

/// The colour of the base line (also the panel's swatch).
QColor baseCutColour();

/// Where the plane crosses the slice, in widget pixels, across the volume's extent; empty when the view's
/// slices are parallel to the plane.
std::optional<QLineF> baseCutLine(const SliceGeometry& geometry, const BaseCut& cut);

/// The part of the volume's extent (widget pixels) the cut removes on this view's slice at index slice; empty
/// when nothing of it is removed.
QRectF baseCutRemovedRect(const SliceGeometry& geometry, const BaseCut& cut, int slice);

/// Draws both over the slice.
void paintBaseCut(QPainter& painter, const SliceGeometry& geometry, const BaseCut& cut, int slice);

}  // namespace fp::app
