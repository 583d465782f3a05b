// PrintPrepPanel: the crop box typed into the spin boxes (and kept in step with the document), the reset
// button, the cut count, and the print-mask status when the crop leaves nothing to print.
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QPushButton>
#include <QScreen>
#include <QSpinBox>
#include <QTest>

#include "app/main_window.h"
#include "app/print_prep_panel.h"
#include "app/region_editor.h"
#include "app_test_support.h"

namespace fp::app::test {

class PrintPrepPanelTest : public QObject {
    Q_OBJECT
private slots:
    void init()
    {
        m_window = std::make_unique<TestWindow>();
        QVERIFY(openAndWait(*m_window->window, samplePath()));
        QVERIFY(waitForPrintMask(*m_window->window));
    }
    void cleanup() { m_window.reset(); }

    void typedRangesCropThePrint()
    {
        MainWindow& w = *m_window->window;
        PrintPrepPanel* panel = w.printPrepPanel();
        QVERIFY(panel->isEnabled());
        QCOMPARE(panel->lastSpin(2)->maximum(), 127);
        QCOMPARE(panel->lastSpin(2)->value(), 127);
        QVERIFY(!w.findChild<QPushButton*>(QStringLiteral("resetCropButton"))->isEnabled());
        panel->firstSpin(2)->setValue(40);
        panel->firstSpin(2)->setValue(45);  // a second step of the same spin box merges with the first
        panel->lastSpin(2)->setValue(90);
        QVERIFY(w.document()->crop().has_value());
        QCOMPARE(w.document()->crop()->first[2], 45);
        QCOMPARE(w.document()->crop()->last[2], 90);
        QCOMPARE(w.regionEditor()->undoStack()->count(), 2);
        const QString summary = w.findChild<QLabel*>(QStringLiteral("cropSummary"))->text();
        QVERIFY2(summary.contains(QStringLiteral("150.0 × 150.0 × 53.9 mm")), qPrintable(summary));

        QVERIFY(waitForPrintMask(w));
        const fp::BinaryMask& mask = *w.document()->printMask();
        QVERIFY(mask.countSet() > 0);
        for (int64_t z = 0; z < mask.dims[2]; ++z) {
            if (z >= 45 && z <= 90) continue;
            for (int64_t y = 0; y < mask.dims[1]; ++y)
                for (int64_t x = 0; x < mask.dims[0]; ++x) QCOMPARE(mask.at(x, y, z), uint8_t{0});
        }
        if (const QString folder = qEnvironmentVariable("FETALPRINT_TEST_SCREENSHOTS"); !folder.isEmpty())
            w.screen()->grabWindow(0).copy(w.frameGeometry()).save(folder + QStringLiteral("/panel-typed-crop.png"));

        w.regionEditor()->undoStack()->undo();
        QCOMPARE(panel->lastSpin(2)->value(), 127);  // the panel follows the document
        QCOMPARE(panel->firstSpin(2)->value(), 45);
        w.findChild<QPushButton*>(QStringLiteral("resetCropButton"))->click();
        QVERIFY(!w.document()->crop().has_value());
        QCOMPARE(panel->firstSpin(2)->value(), 0);
    }

    void aFirstIndexPastTheLastPushesTheLastAlong()
    {
        PrintPrepPanel* panel = m_window->window->printPrepPanel();
        panel->lastSpin(0)->setValue(50);
        panel->firstSpin(0)->setValue(70);
        QCOMPARE(m_window->window->document()->crop()->first[0], 70);
        QCOMPARE(m_window->window->document()->crop()->last[0], 70);
        QCOMPARE(panel->lastSpin(0)->value(), 70);
    }

    void aCropOfFluidOnlySaysThereIsNothingToPrint()
    {
        MainWindow& w = *m_window->window;
        auto* status = w.findChild<QLabel*>(QStringLiteral("printSummaryLabel"));
        const fp::Volume& volume = *w.document()->volume();
        std::optional<fp::CropBox> fluid;  // a 4³ block of voxels all below the threshold
        for (int64_t z = 0; z + 3 < volume.dims[2] && !fluid; z += 4)
            for (int64_t y = 0; y + 3 < volume.dims[1] && !fluid; y += 4)
                for (int64_t x = 0; x + 3 < volume.dims[0] && !fluid; x += 4) {
                    bool dark = true;
                    for (int64_t i = 0; i < 64 && dark; ++i)
                        dark = volume.at(x + i % 4, y + i / 4 % 4, z + i / 16) < w.document()->threshold();
                    if (dark) fluid = fp::CropBox{{x, y, z}, {x + 3, y + 3, z + 3}};
                }
        QVERIFY(fluid);
        w.regionEditor()->setCrop(*fluid);
        QTRY_VERIFY2_WITH_TIMEOUT(status->text().contains(QLatin1String("Nothing to print is left")), qPrintable(status->text()),
                                  20000);
        QVERIFY2(status->text().contains(QLatin1String("crop box")), qPrintable(status->text()));
    }

    void printedSizeFollowsTheMaskAndTheChosenSize()
    {
        MainWindow& w = *m_window->window;
        auto* label = w.findChild<QLabel*>(QStringLiteral("printedSizeLabel"));
        auto* mode = w.findChild<QComboBox*>(QStringLiteral("printSizeMode"));
        auto* value = w.findChild<QDoubleSpinBox*>(QStringLiteral("printSizeValue"));
        // The extent of what will print, found here voxel by voxel.
        auto extent = [&] {
            const fp::BinaryMask& mask = *w.document()->printMask();
            std::array<int64_t, 3> lo{mask.dims}, hi{-1, -1, -1};
            for (int64_t z = 0; z < mask.dims[2]; ++z)
                for (int64_t y = 0; y < mask.dims[1]; ++y)
                    for (int64_t x = 0; x < mask.dims[0]; ++x)
                        if (mask.at(x, y, z))
                            for (int a = 0; a < 3; ++a) {
                                const int64_t v = a == 0 ? x : a == 1 ? y : z;
                                lo[a] = std::min(lo[a], v);
                                hi[a] = std::max(hi[a], v);
                            }
            std::array<double, 3> mm{};
            for (int a = 0; a < 3; ++a) mm[a] = static_cast<double>(hi[a] - lo[a] + 1) * w.document()->volume()->spacing[a];
            return mm;
        };
        auto text_for = [](const std::array<double, 3>& mm, double scale) {
            return QStringLiteral("%1 × %2 × %3 mm (%4 %)")
                .arg(mm[0] * scale, 0, 'f', 1).arg(mm[1] * scale, 0, 'f', 1).arg(mm[2] * scale, 0, 'f', 1)
                .arg(scale * 100, 0, 'f', 0);
        };
        const std::array<double, 3> whole = extent();
        QVERIFY2(label->text().contains(text_for(whole, 1.0)), qPrintable(label->text()));
        QVERIFY(!value->isEnabled());

        mode->setCurrentIndex(mode->findData(static_cast<int>(PrintSize::Mode::LongestSideMm)));
        emit mode->activated(mode->currentIndex());
        QCOMPARE(w.document()->printSize().mode, PrintSize::Mode::LongestSideMm);
        QCOMPARE(value->value(), 80.0);
        value->setValue(120.0);
        QCOMPARE(w.document()->printSize().value, 120.0);
        const double longest = *std::max_element(whole.begin(), whole.end());
        QVERIFY2(label->text().contains(text_for(whole, 120.0 / longest)), qPrintable(label->text()));
        QCOMPARE(w.document()->pipelineOptions().print_size_mm, std::optional<double>(120.0));  // what the export gets
        if (const QString folder = qEnvironmentVariable("FETALPRINT_TEST_SCREENSHOTS"); !folder.isEmpty())
            w.screen()->grabWindow(0).copy(w.frameGeometry()).save(folder + QStringLiteral("/panel-print-size.png"));

        // Cropping changes what will print, and the printed size follows once the new mask is in.
        w.regionEditor()->setCrop(fp::CropBox{{0, 0, 0}, {127, 127, 70}});
        QVERIFY(label->text().contains(QLatin1String("waiting")));
        QVERIFY(waitForPrintMask(w));
        const std::array<double, 3> cropped = extent();
        QVERIFY(cropped[2] < whole[2]);
        const double cropped_longest = *std::max_element(cropped.begin(), cropped.end());
        QVERIFY2(label->text().contains(text_for(cropped, 120.0 / cropped_longest)), qPrintable(label->text()));

        mode->setCurrentIndex(mode->findData(static_cast<int>(PrintSize::Mode::Percent)));
        emit mode->activated(mode->currentIndex());
        value->setValue(50.0);
        QVERIFY2(label->text().contains(text_for(cropped, 0.5)), qPrintable(label->text()));
        QVERIFY(std::abs(*w.document()->pipelineOptions().print_size_mm - 0.5 * cropped_longest) < 1e-9);
    }

    void cutCountAndClear()
    {
        MainWindow& w = *m_window->window;
        auto* count = w.findChild<QLabel*>(QStringLiteral("cutCountLabel"));
        auto* clear = w.findChild<QPushButton*>(QStringLiteral("clearCutsButton"));
        QVERIFY(!clear->isEnabled());
        QVERIFY(w.regionEditor()->addCut({2, {{0, 0}, {20, 0}, {0, 20}}, true}));
        QVERIFY(w.regionEditor()->addCut({1, {{0, 0}, {20, 0}, {0, 20}}, false}));
        QVERIFY(!w.regionEditor()->addCut({1, {{0, 0}, {20, 0}}, false}));  // two points: refused, nothing pushed
        QVERIFY2(count->text().contains(QLatin1String("2")), qPrintable(count->text()));
        clear->click();
        QVERIFY(w.document()->scissors().empty());
        QCOMPARE(w.regionEditor()->undoStack()->count(), 3);
        w.regionEditor()->undoStack()->undo();
        QCOMPARE(w.document()->scissors().size(), size_t{2});
    }

private:
    std::unique_ptr<TestWindow> m_window;
};

}  // namespace fp::app::test

using fp::app::test::PrintPrepPanelTest;
FP_APP_TEST(PrintPrepPanelTest);

#include "print_prep_panel_test.moc"
