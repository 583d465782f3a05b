// print_size: the model's extent from the print mask and the scale each size mode gives.
#include <QTest>

#include "app/print_size.h"
#include "app_test_support.h"

namespace fp::app::test {

class PrintSizeTest : public QObject {
    Q_OBJECT
private slots:
    void modelSizeIsTheMaskBoundingBoxTimesTheSpacing()
    {
        fp::BinaryMask mask({10, 8, 6});
        QVERIFY(!modelSizeMm(mask, {1, 1, 1}));
        mask.set(2, 3, 1, 1);
        mask.set(6, 3, 4, 1);
        mask.set(4, 7, 2, 1);
        const auto size = modelSizeMm(mask, {0.5, 2.0, 1.5});
        QVERIFY(size);
        QCOMPARE((*size)[0], 5 * 0.5);  // x 2..6
        QCOMPARE((*size)[1], 5 * 2.0);  // y 3..7
        QCOMPARE((*size)[2], 4 * 1.5);  // z 1..4
    }

    void eachModeGivesItsScale()
    {
        const std::array<double, 3> model{40.0, 160.0, 80.0};
        QCOMPARE(printScale({PrintSize::Mode::ScanSize, 37.0}, model), 1.0);
        QCOMPARE(printScale({PrintSize::Mode::Percent, 25.0}, model), 0.25);
        QCOMPARE(printScale({PrintSize::Mode::LongestSideMm, 80.0}, model), 0.5);
    }
};

}  // namespace fp::app::test

using fp::app::test::PrintSizeTest;
FP_APP_TEST(PrintSizeTest);

#include "print_size_test.moc"
