#pragma once
// The volume's intensity histogram (log counts, 1..255; 0 is "outside the scan" and left out) with the
// threshold marked: bars below it in the fluid blue, a line at it, a small mark at the suggested threshold.
// Clicking or dragging on it sets the threshold.
#include <QWidget>

#include "core/segmentation/threshold.h"

namespace fp::app {

class HistogramWidget : public QWidget {
    Q_OBJECT
public:
    explicit HistogramWidget(QWidget* parent = nullptr);

    void setHistogram(const fp::Histogram& histogram, int suggested_threshold);
    void clear();
    int threshold() const { return m_threshold; }

    QSize sizeHint() const override { return {240, 90}; }
    QSize minimumSizeHint() const override { return {120, 60}; }

public slots:
    void setThreshold(int threshold);

signals:
    /// The user clicked or dragged to this threshold.
    void thresholdPicked(int threshold);

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;

private:
    QRectF plotRect() const;
    int thresholdAt(double x) const;

    fp::Histogram m_histogram{};
    bool m_has_histogram = false;
    int m_suggested = -1;
    int m_threshold = 128;
};

}  // namespace fp::app
