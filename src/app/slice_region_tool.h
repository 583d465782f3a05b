#pragma once
// What a slice view shows and does for the print region: the crop box's rectangle in this view (outside dimmed,
// its faces dragged with the left button, corners drag two faces), the scissors cuts drawn in this view, and
// the scissors tool (left clicks add points, double-click or Enter closes the polygon, Backspace removes the
// last point, Esc cancels; a second Esc leaves the tool). Coordinates in the view's (u, v) voxel indices.
#include <QPointF>
#include <QPolygonF>

#include <optional>
#include <vector>

#include "app/slice_geometry.h"
#include "core/segmentation/crop_mask.h"

class QKeyEvent;
class QMouseEvent;
class QPainter;

namespace fp::app {

class RegionEditor;
class SliceView;

class SliceRegionTool {
public:
    /// Pixels from a crop face's line within which the left button grabs it.
    static constexpr double kGrabPx = 6.0;

    explicit SliceRegionTool(SliceView& view) : m_view(view) {}
    void setEditor(RegionEditor* editor) { m_editor = editor; }

    /// Each returns true when it used the event (the view then does nothing else with it).
    bool mousePress(QMouseEvent* event);
    bool mouseMove(QMouseEvent* event);
    bool mouseRelease(QMouseEvent* event);
    bool mouseDoubleClick(QMouseEvent* event);
    bool keyPress(QKeyEvent* event);
    /// Draws over the slice (after the GL pass).
    void paint(QPainter& painter) const;

    /// The polygon being drawn, in the view's voxel coordinates; empty when none.
    const std::vector<QPointF>& pendingPolygon() const { return m_polygon; }

private:
    struct Grab {
        bool u_first = false, u_last = false, v_first = false, v_last = false;
        bool any() const { return u_first || u_last || v_first || v_last; }
    };
    SliceGeometry geometry() const;
    bool ready() const;
    QPointF toVoxel(QPointF widget_pos) const;
    QPointF toWidget(QPointF voxel) const;
    /// The crop box's rectangle in widget pixels (voxel boundaries).
    QRectF cropRect(const fp::CropBox& box) const;
    Grab grabAt(QPointF widget_pos) const;
    void updateHoverCursor(QPointF widget_pos);
    fp::CropBox dragged(QPointF widget_pos) const;
    void closePolygon();
    void paintCrop(QPainter& painter) const;
    void paintCuts(QPainter& painter) const;
    void paintPending(QPainter& painter) const;

    SliceView& m_view;
    RegionEditor* m_editor = nullptr;
    Grab m_grab;
    std::vector<QPointF> m_polygon;
    std::optional<QPointF> m_mouse;  // widget position, for the rubber band
};

}  // namespace fp::app
