#include "app/base_cut_overlay.h"

#include <QCoreApplication>
#include <QPainter>

namespace fp::app {
namespace {

const QColor kRemovedShade(0, 0, 0, 120);

// The volume's extent in widget pixels (voxel boundaries).
QRectF volumeRect(const SliceGeometry& g)
{
    return QRectF(g.widgetPos({0.0, 0.0}), g.widgetPos({g.planeSizeMm().width(), g.planeSizeMm().height()})).normalized();
}

// The plane's position in mm from the volume's corner along the axis (voxel centres sit half a voxel in).
double planeMm(const SliceGeometry& g, const BaseCut& cut)
{
    const auto a = static_cast<size_t>(cut.axis);
    return (baseCutSlice(cut, g.spacing) + 0.5) * g.spacing[a];
}

}  // namespace

QColor baseCutColour() { return QColor(0xf8, 0xf8, 0xf8); }  // apart from the views' identity colours

std::optional<QLineF> baseCutLine(const SliceGeometry& g, const BaseCut& cut)
{
    if (cut.axis == g.axes.n) return std::nullopt;
    const QSizeF plane = g.planeSizeMm();
    const double at = planeMm(g, cut);
    if (cut.axis == g.axes.u) return QLineF(g.widgetPos({at, 0.0}), g.widgetPos({at, plane.height()}));
    return QLineF(g.widgetPos({0.0, at}), g.widgetPos({plane.width(), at}));
}

QRectF baseCutRemovedRect(const SliceGeometry& g, const BaseCut& cut, int slice)
{
    const QRectF all = volumeRect(g);
    if (cut.axis == g.axes.n) return baseCutRemoves(cut, g.spacing, slice) ? all : QRectF();
    const QSizeF plane = g.planeSizeMm();
    const double at = planeMm(g, cut);
    // The removed side in plane mm, then in pixels (the v axis may run up the view).
    QPointF a, b;
    if (cut.axis == g.axes.u) {
        a = g.widgetPos({cut.keep_upper ? 0.0 : at, 0.0});
        b = g.widgetPos({cut.keep_upper ? at : plane.width(), plane.height()});
    } else {
        a = g.widgetPos({0.0, cut.keep_upper ? 0.0 : at});
        b = g.widgetPos({plane.width(), cut.keep_upper ? at : plane.height()});
    }
    return QRectF(a, b).normalized().intersected(all);
}

void paintBaseCut(QPainter& painter, const SliceGeometry& g, const BaseCut& cut, int slice)
{
    const QColor colour = baseCutColour();
    const QRectF removed = baseCutRemovedRect(g, cut, slice);
    if (!removed.isEmpty()) {
        painter.fillRect(removed, kRemovedShade);
        QColor hatch = colour;
        hatch.setAlpha(90);
        painter.fillRect(removed, QBrush(hatch, Qt::BDiagPattern));
    }
    const std::optional<QLineF> line = baseCutLine(g, cut);
    painter.setPen(colour);
    if (!line) {
        if (!removed.isEmpty())
            painter.drawText(removed.adjusted(8, 8, -8, -24), Qt::AlignHCenter | Qt::AlignTop | Qt::TextWordWrap,
                             QCoreApplication::translate("fp::app::SliceView", "This slice is cut away by the flat base"));
        return;
    }
    painter.setPen(QPen(colour, 2.0));
    painter.drawLine(*line);
    // A short label on the kept side of the line's start, so the eye finds the base.
    const QString text = QCoreApplication::translate("fp::app::SliceView", "flat base");
    const QPointF start = line->p1().y() < line->p2().y() || line->p1().x() < line->p2().x() ? line->p1() : line->p2();
    const QRectF all = volumeRect(g);
    QPointF at = start;
    if (cut.axis == g.axes.u) at += QPointF(4, 14);
    else at += QPointF(4, removed.top() < start.y() - 1 ? 14 : -4);
    if (all.contains(at)) painter.drawText(at, text);
}

}  // namespace fp::app
