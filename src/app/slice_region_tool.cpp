#include "app/slice_region_tool.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

#include "app/region_editor.h"
#include "app/scan_document.h"
#include "app/slice_view.h"

namespace fp::app {
namespace {

const QColor kCropColour(0x5c, 0xc8, 0xff);
const QColor kCutColour(0xff, 0x5a, 0x5a);
const QColor kPendingColour(0xff, 0xdc, 0x3c);
const QColor kOutsideShade(0, 0, 0, 130);

}  // namespace

SliceGeometry SliceRegionTool::geometry() const { return m_view.sliceGeometry(); }

bool SliceRegionTool::ready() const
{
    return m_editor && m_view.document() && m_view.document()->hasVolume();
}

QPointF SliceRegionTool::toVoxel(QPointF widget_pos) const
{
    const SliceGeometry g = geometry();
    const QPointF mm = g.planeMm(widget_pos);
    return {mm.x() / g.spacing[g.axes.u] - 0.5, mm.y() / g.spacing[g.axes.v] - 0.5};
}

QPointF SliceRegionTool::toWidget(QPointF voxel) const
{
    const SliceGeometry g = geometry();
    return g.widgetPos({(voxel.x() + 0.5) * g.spacing[g.axes.u], (voxel.y() + 0.5) * g.spacing[g.axes.v]});
}

QRectF SliceRegionTool::cropRect(const fp::CropBox& box) const
{
    const SliceGeometry g = geometry();
    const int u = g.axes.u;
    const int v = g.axes.v;
    const QPointF a = g.widgetPos({box.first[u] * g.spacing[u], box.first[v] * g.spacing[v]});
    const QPointF b = g.widgetPos({(box.last[u] + 1) * g.spacing[u], (box.last[v] + 1) * g.spacing[v]});
    return QRectF(a, b).normalized();
}

SliceRegionTool::Grab SliceRegionTool::grabAt(QPointF p) const
{
    Grab grab;
    if (!ready() || m_editor->tool() != RegionEditor::Tool::Navigate) return grab;
    const SliceGeometry g = geometry();
    const QRectF r = cropRect(m_editor->currentCrop());
    const bool within_x = p.x() > r.left() - kGrabPx && p.x() < r.right() + kGrabPx;
    const bool within_y = p.y() > r.top() - kGrabPx && p.y() < r.bottom() + kGrabPx;
    const double to_left = std::abs(p.x() - r.left());
    const double to_right = std::abs(p.x() - r.right());
    const double to_top = std::abs(p.y() - r.top());
    const double to_bottom = std::abs(p.y() - r.bottom());
    if (within_y && std::min(to_left, to_right) < kGrabPx) (to_left <= to_right ? grab.u_first : grab.u_last) = true;
    if (within_x && std::min(to_top, to_bottom) < kGrabPx) {
        const bool top = to_top <= to_bottom;
        // The first v index is at the top when v runs down the view, else at the bottom.
        (top == g.axes.v_down ? grab.v_first : grab.v_last) = true;
    }
    return grab;
}

fp::CropBox SliceRegionTool::dragged(QPointF widget_pos) const
{
    const SliceGeometry g = geometry();
    const int u = g.axes.u;
    const int v = g.axes.v;
    const QPointF mm = g.planeMm(widget_pos);
    auto boundary = [&](double along_mm, int axis) {  // the voxel boundary nearest the mouse, 0..dims
        return static_cast<int64_t>(std::clamp(std::round(along_mm / g.spacing[axis]), 0.0, double(g.dims[axis])));
    };
    fp::CropBox box = m_editor->currentCrop();
    if (m_grab.u_first) box.first[u] = std::min(boundary(mm.x(), u), box.last[u]);
    if (m_grab.u_last) box.last[u] = std::clamp(boundary(mm.x(), u) - 1, box.first[u], g.dims[u] - 1);
    if (m_grab.v_first) box.first[v] = std::min(boundary(mm.y(), v), box.last[v]);
    if (m_grab.v_last) box.last[v] = std::clamp(boundary(mm.y(), v) - 1, box.first[v], g.dims[v] - 1);
    return box;
}

void SliceRegionTool::updateHoverCursor(QPointF widget_pos)
{
    if (!ready()) return;
    if (m_editor->tool() == RegionEditor::Tool::Scissors) {
        m_view.setCursor(Qt::CrossCursor);
        return;
    }
    const Grab g = m_grab.any() ? m_grab : grabAt(widget_pos);
    const bool horizontal = g.u_first || g.u_last;
    const bool vertical = g.v_first || g.v_last;
    if (horizontal && vertical) {
        const QRectF r = cropRect(m_editor->currentCrop());
        const bool left = std::abs(widget_pos.x() - r.left()) < std::abs(widget_pos.x() - r.right());
        const bool top = std::abs(widget_pos.y() - r.top()) < std::abs(widget_pos.y() - r.bottom());
        m_view.setCursor(left == top ? Qt::SizeFDiagCursor : Qt::SizeBDiagCursor);
    } else if (horizontal) {
        m_view.setCursor(Qt::SizeHorCursor);
    } else if (vertical) {
        m_view.setCursor(Qt::SizeVerCursor);
    } else if (m_view.cursor().shape() != Qt::ClosedHandCursor) {
        m_view.unsetCursor();
    }
}

bool SliceRegionTool::mousePress(QMouseEvent* event)
{
    if (!ready() || event->button() != Qt::LeftButton) return false;
    if (m_editor->tool() == RegionEditor::Tool::Scissors) {
        m_polygon.push_back(toVoxel(event->position()));
        m_mouse = event->position();
        m_view.update();
        return true;
    }
    m_grab = grabAt(event->position());
    if (!m_grab.any()) return false;
    m_editor->beginCropDrag();
    return true;
}

bool SliceRegionTool::mouseMove(QMouseEvent* event)
{
    if (!ready()) return false;
    m_mouse = event->position();
    if (!m_polygon.empty()) m_view.update();
    if (m_grab.any()) {
        m_editor->dragCrop(dragged(event->position()));
        return true;
    }
    updateHoverCursor(event->position());
    return false;
}

bool SliceRegionTool::mouseRelease(QMouseEvent* event)
{
    if (!ready() || event->button() != Qt::LeftButton) return false;
    if (m_grab.any()) {
        m_editor->dragCrop(dragged(event->position()));
        m_editor->endCropDrag();
        m_grab = {};
        updateHoverCursor(event->position());
        return true;
    }
    return m_editor->tool() == RegionEditor::Tool::Scissors;
}

bool SliceRegionTool::mouseDoubleClick(QMouseEvent* event)
{
    if (!ready() || event->button() != Qt::LeftButton || m_editor->tool() != RegionEditor::Tool::Scissors)
        return false;
    m_polygon.push_back(toVoxel(event->position()));  // dropped by closePolygon() when the press already added it
    closePolygon();
    return true;
}

bool SliceRegionTool::keyPress(QKeyEvent* event)
{
    if (!ready() || m_editor->tool() != RegionEditor::Tool::Scissors) return false;
    switch (event->key()) {
    case Qt::Key_Return:
    case Qt::Key_Enter: closePolygon(); return true;
    case Qt::Key_Backspace:
        if (!m_polygon.empty()) m_polygon.pop_back();
        m_view.update();
        return true;
    case Qt::Key_Escape:
        if (m_polygon.empty()) m_editor->setTool(RegionEditor::Tool::Navigate);
        m_polygon.clear();
        m_view.update();
        return true;
    default: return false;
    }
}

void SliceRegionTool::closePolygon()
{
    fp::ScissorsCut cut;
    cut.axis = geometry().axes.n;
    cut.remove_inside = m_editor->removeInside();
    for (const QPointF& p : m_polygon) {
        const std::array<double, 2> point{p.x(), p.y()};
        if (cut.polygon.empty() || cut.polygon.back() != point) cut.polygon.push_back(point);
    }
    m_polygon.clear();
    m_editor->addCut(cut);  // a polygon of under 3 distinct points, or on one line, is dropped
    m_view.update();
}

void SliceRegionTool::paint(QPainter& painter) const
{
    if (!ready()) return;
    painter.setRenderHint(QPainter::Antialiasing);
    paintCrop(painter);
    paintCuts(painter);
    paintPending(painter);
}

void SliceRegionTool::paintCrop(QPainter& painter) const
{
    const SliceGeometry g = geometry();
    const fp::CropBox box = m_editor->currentCrop();
    const QRectF r = cropRect(box);
    const bool cropped = m_view.document()->crop().has_value();
    const int slice = m_view.document()->slice(m_view.axis());
    const bool slice_outside = slice < box.first[g.axes.n] || slice > box.last[g.axes.n];
    if (slice_outside) {
        painter.fillRect(m_view.rect(), kOutsideShade);
        painter.setPen(kCropColour);
        painter.drawText(m_view.rect().adjusted(8, 8, -8, -8), Qt::AlignHCenter | Qt::AlignBottom,
                         SliceView::tr("This slice is outside the crop box"));
    } else if (cropped) {
        QPainterPath outside;
        outside.setFillRule(Qt::OddEvenFill);
        outside.addRect(QRectF(m_view.rect()));
        outside.addRect(r);
        painter.fillPath(outside, kOutsideShade);
    }
    QPen pen(kCropColour, cropped ? 1.5 : 1.0, cropped ? Qt::SolidLine : Qt::DashLine);
    painter.setPen(pen);
    painter.setBrush(Qt::NoBrush);
    painter.drawRect(r);
    painter.setBrush(kCropColour);
    const double h = 3.5;  // the face handles: a small square at the middle of each edge
    for (const QPointF c : {QPointF(r.left(), r.center().y()), QPointF(r.right(), r.center().y()),
                            QPointF(r.center().x(), r.top()), QPointF(r.center().x(), r.bottom())})
        painter.drawRect(QRectF(c.x() - h, c.y() - h, 2 * h, 2 * h));
}

void SliceRegionTool::paintCuts(QPainter& painter) const
{
    const int n = geometry().axes.n;
    for (const fp::ScissorsCut& cut : m_view.document()->scissors()) {
        if (cut.axis != n) continue;
        QPolygonF outline;
        for (const auto& p : cut.polygon) outline << toWidget({p[0], p[1]});
        QColor fill = kCutColour;
        fill.setAlpha(cut.remove_inside ? 40 : 0);
        painter.setPen(QPen(kCutColour, 1.5, cut.remove_inside ? Qt::SolidLine : Qt::DashLine));
        painter.setBrush(fill);
        painter.drawPolygon(outline);
    }
}

void SliceRegionTool::paintPending(QPainter& painter) const
{
    if (m_polygon.empty()) return;
    QPolygonF line;
    for (const QPointF& p : m_polygon) line << toWidget(p);
    if (m_mouse) line << *m_mouse;
    painter.setPen(QPen(kPendingColour, 1.5));
    painter.setBrush(Qt::NoBrush);
    painter.drawPolyline(line);
    painter.setPen(QPen(kPendingColour, 1.0, Qt::DashLine));
    painter.drawLine(line.back(), line.front());
    painter.setPen(Qt::NoPen);
    painter.setBrush(kPendingColour);
    for (const QPointF& p : m_polygon) painter.drawEllipse(toWidget(p), 3.0, 3.0);
}

}  // namespace fp::app
