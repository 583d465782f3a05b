#include "app/histogram_widget.h"

#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace fp::app {
namespace {

const QColor kPanel(0x16, 0x17, 0x1a);
const QColor kBar(0x9a, 0xa0, 0xa8);
const QColor kFluidBar(0x3a, 0x78, 0xf0);
const QColor kThresholdLine(0xff, 0xb0, 0x3a);

}  // namespace

HistogramWidget::HistogramWidget(QWidget* parent) : QWidget(parent)
{
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
    setCursor(Qt::SizeHorCursor);
    setToolTip(tr("Intensity histogram (log scale). Click or drag to set the threshold."));
}

void HistogramWidget::setHistogram(const fp::Histogram& histogram, int suggested_threshold)
{
    m_histogram = histogram;
    m_has_histogram = true;
    m_suggested = suggested_threshold;
    update();
}

void HistogramWidget::clear()
{
    m_has_histogram = false;
    m_suggested = -1;
    update();
}

void HistogramWidget::setThreshold(int threshold)
{
    threshold = std::clamp(threshold, 0, 255);
    if (threshold == m_threshold) return;
    m_threshold = threshold;
    update();
}

QRectF HistogramWidget::plotRect() const { return QRectF(rect()).adjusted(4, 4, -4, -14); }

int HistogramWidget::thresholdAt(double x) const
{
    const QRectF plot = plotRect();
    return std::clamp(static_cast<int>(std::lround((x - plot.left()) / plot.width() * 256.0)), 0, 255);
}

void HistogramWidget::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    p.fillRect(rect(), kPanel);
    const QRectF plot = plotRect();
    const double bin_width = plot.width() / 256.0;
    if (m_has_histogram) {
        double peak = 1.0;
        for (int i = 1; i < 256; ++i) peak = std::max(peak, std::log1p(static_cast<double>(m_histogram[i])));
        for (int i = 1; i < 256; ++i) {
            const double h = std::log1p(static_cast<double>(m_histogram[i])) / peak * plot.height();
            p.fillRect(QRectF(plot.left() + i * bin_width, plot.bottom() - h, std::max(1.0, bin_width), h),
                       i < m_threshold ? kFluidBar : kBar);
        }
    }
    p.setRenderHint(QPainter::Antialiasing);
    const double tx = plot.left() + m_threshold * bin_width;
    p.setPen(QPen(kThresholdLine, 2));
    p.drawLine(QPointF(tx, plot.top()), QPointF(tx, plot.bottom()));
    if (m_suggested >= 0) {  // a small triangle under the axis: where "Auto" puts the threshold
        const double sx = plot.left() + (m_suggested + 0.5) * bin_width;
        QPainterPath mark;
        mark.moveTo(sx, plot.bottom() + 2);
        mark.lineTo(sx - 4, plot.bottom() + 9);
        mark.lineTo(sx + 4, plot.bottom() + 9);
        mark.closeSubpath();
        p.fillPath(mark, QColor(0xd0, 0xd4, 0xda));
    }
    p.setPen(QColor(0x80, 0x86, 0x8e));
    QFont small = font();
    small.setPointSizeF(small.pointSizeF() * 0.8);
    p.setFont(small);
    p.drawText(QRectF(plot.left(), plot.bottom() + 1, plot.width(), 13), Qt::AlignLeft | Qt::AlignVCenter,
               QStringLiteral("1"));
    p.drawText(QRectF(plot.left(), plot.bottom() + 1, plot.width(), 13), Qt::AlignRight | Qt::AlignVCenter,
               QStringLiteral("255"));
    if (!m_has_histogram)
        p.drawText(plot, Qt::AlignCenter, tr("no scan"));
}

void HistogramWidget::mousePressEvent(QMouseEvent* event)
{
    if (event->button() != Qt::LeftButton || !m_has_histogram) return;
    emit thresholdPicked(thresholdAt(event->position().x()));
}

void HistogramWidget::mouseMoveEvent(QMouseEvent* event)
{
    if (!(event->buttons() & Qt::LeftButton) || !m_has_histogram) return;
    emit thresholdPicked(thresholdAt(event->position().x()));
}

}  // namespace fp::app
