// HistogramWidget: clicking picks a threshold; the window keeps slider, spin box and histogram in step.
#include <QPushButton>
#include <QSignalSpy>
#include <QSlider>
#include <QSpinBox>
#include <QTest>

#include "app/histogram_widget.h"
#include "app/main_window.h"
#include "app_test_support.h"

namespace fp::app::test {

class HistogramWidgetTest : public QObject {
    Q_OBJECT
private slots:
    void clickPicksTheThresholdUnderTheMouse()
    {
        HistogramWidget histogram;
        histogram.resize(264, 90);
        fp::Histogram h{};
        h.fill(10);
        histogram.setHistogram(h, 90);
        histogram.show();
        QVERIFY(QTest::qWaitForWindowExposed(&histogram));
        QSignalSpy picked(&histogram, &HistogramWidget::thresholdPicked);
        QTest::mouseClick(&histogram, Qt::LeftButton, {}, QPoint(4 + 128, 40));  // half-way along the plot
        QCOMPARE(picked.size(), 1);
        QVERIFY(std::abs(picked.front().at(0).toInt() - 128) <= 1);
    }

    void controlsStayInStep()
    {
        TestWindow t;
        MainWindow& w = *t.window;
        QVERIFY(openAndWait(w, samplePath()));
        auto* spin = w.findChild<QSpinBox*>(QStringLiteral("thresholdSpin"));
        auto* slider = w.findChild<QSlider*>(QStringLiteral("thresholdSlider"));
        auto* histogram = w.findChild<HistogramWidget*>(QStringLiteral("histogram"));
        QCOMPARE(spin->value(), w.document()->suggestedThreshold());  // starts at the suggested threshold
        slider->setValue(140);
        QCOMPARE(spin->value(), 140);
        QCOMPARE(histogram->threshold(), 140);
        QCOMPARE(w.document()->threshold(), 140);
        w.findChild<QPushButton*>(QStringLiteral("autoThresholdButton"))->click();
        QCOMPARE(spin->value(), w.document()->suggestedThreshold());
    }
};

}  // namespace fp::app::test

using fp::app::test::HistogramWidgetTest;
FP_APP_TEST(HistogramWidgetTest);

#include "histogram_widget_test.moc"
