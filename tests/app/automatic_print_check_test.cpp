// AutomaticPrintCheck: with "Automatically" on, the print is checked by itself once the preview's mask is in and
// the settings rest; an export then writes the checked mesh at once, and one asked for while the check runs
// waits for it instead of building the mesh a second time; a change cancels a check that is stale and checks
// the new settings; off, nothing runs by itself; on by default, and the choice is remembered.
#include <QCheckBox>
#include <QDir>
#include <QLabel>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include "app/automatic_print_check.h"
#include "app/export_controller.h"
#include "app/main_window.h"
#include "app/mesh_view.h"
#include "app/print_check.h"
#include "app/print_check_panel.h"
#include "app/scan_document.h"
#include "app_test_support.h"

namespace fp::app::test {

class AutomaticPrintCheckTest : public QObject {
    Q_OBJECT
private slots:
    void init()
    {
        m_window = std::make_unique<TestWindow>();  // automatic off until the test turns it on
        m_window->window->exporter()->setFolder(m_out.path());
        m_check = m_window->window->findChild<PrintCheck*>();
        m_panel = m_window->window->findChild<PrintCheckPanel*>(QStringLiteral("printCheckPanel"));
        QVERIFY(m_check && m_panel);
    }
    void cleanup() { m_window.reset(); }

    void checksByItselfAndTheExportWritesThatMesh()
    {
        QSignalSpy started(m_check, &PrintCheck::started);
        QSignalSpy finished(m_check, &PrintCheck::finished);
        m_window->window->automaticPrintCheck()->setEnabled(true);
        QVERIFY(openAndWait(*m_window->window, writeSmallPhantom(m_scans.path(), QStringLiteral("auto.mha"))));
        QVERIFY(waitForPrintMask(*m_window->window));
        QVERIFY(!finished.isEmpty() || finished.wait(60000));
        QVERIFY(m_check->currentResult());
        QCOMPARE(started.size(), 1);  // once, on the preview's mask
        QVERIFY(m_window->window->meshView()->hasMesh());  // the checked print in the 3D preview
        QVERIFY2(m_panel->stateLabel()->text().contains(QStringLiteral("If you export now")),
                 qPrintable(m_panel->stateLabel()->text()));
        QVERIFY(!m_panel->reportLabel()->text().isEmpty());
        shootWindow(*m_window->window, QStringLiteral("print-check-automatic"), m_panel);

        ExportController* exporter = m_window->window->exporter();
        QSignalSpy exported(exporter, &ExportController::finished);
        exporter->start();
        QVERIFY(exported.wait(60000));
        const auto outcome = exported.first().first().value<ExportOutcome>();
        QVERIFY(outcome.reused_check);  // no mesh stage ran for the export
        QVERIFY(QFileInfo::exists(outcome.path));
        QVERIFY(outcome.check.printable());
        QTest::qWait(3 * AutomaticPrintCheck::kDelayMs);
        QCOMPARE(started.size(), 1);  // the export changed nothing to check again
    }

    void anExportAskedForDuringTheCheckWaitsForIt()
    {
        ExportController* exporter = m_window->window->exporter();
        QSignalSpy started(m_check, &PrintCheck::started);
        bool waited = false;
        // Asked for while the check of these very inputs is running (started() comes from inside start()).
        connect(m_check, &PrintCheck::started, this, [&] {
            if (exporter->running()) return;
            exporter->start();
            waited = exporter->waitingForCheck() && exporter->running();
        });
        QSignalSpy exported(exporter, &ExportController::finished);
        m_window->window->automaticPrintCheck()->setEnabled(true);
        QVERIFY(openAndWait(*m_window->window, writeSmallPhantom(m_scans.path(), QStringLiteral("join.mha"))));
        QVERIFY(exported.wait(60000));
        QVERIFY(waited);
        const auto outcome = exported.first().first().value<ExportOutcome>();
        QVERIFY(outcome.reused_check);  // the check's mesh, not a second build
        QVERIFY(outcome.check.printable());
        QCOMPARE(started.size(), 1);
        QVERIFY(!exporter->running());
    }

    void aChangeCancelsTheStaleCheckAndChecksTheNewSettings()
    {
        ScanDocument& doc = *m_window->window->document();
        QVERIFY(openAndWait(*m_window->window, writeSmallPhantom(m_scans.path(), QStringLiteral("change.mha"))));
        QVERIFY(waitForPrintMask(*m_window->window));
        const int changed_to = doc.threshold() + 10;
        QSignalSpy started(m_check, &PrintCheck::started);
        QSignalSpy cancelled(m_check, &PrintCheck::cancelled);
        // The threshold moves while the first check runs: that check is for inputs the document no longer has.
        connect(m_check, &PrintCheck::started, this, [&] {
            if (started.size() == 1) doc.setThreshold(changed_to);  // the spy (connected first) counted it already
        });
        m_window->window->automaticPrintCheck()->setEnabled(true);
        QVERIFY(QTest::qWaitFor([&] { return m_check->currentResult() != nullptr; }, 60000));
        QCOMPARE(m_check->currentResult()->options.threshold, changed_to);
        QCOMPARE(started.size(), 2);
        QVERIFY(cancelled.size() <= 1);  // cancelled, unless it had already finished when the change came
    }

    void offChecksNothingAndTheChoiceIsRemembered()
    {
        QSignalSpy started(m_check, &PrintCheck::started);
        QVERIFY(openAndWait(*m_window->window, writeSmallPhantom(m_scans.path(), QStringLiteral("off.mha"))));
        QVERIFY(waitForPrintMask(*m_window->window));
        QTest::qWait(3 * AutomaticPrintCheck::kDelayMs);
        QCOMPARE(started.size(), 0);
        QVERIFY(!m_panel->automaticBox()->isChecked());
        QVERIFY(m_panel->stateLabel()->text().startsWith(QStringLiteral("Check print shows")));

        QSignalSpy finished(m_check, &PrintCheck::finished);
        m_panel->automaticBox()->click();  // as the user does
        QVERIFY(m_window->window->automaticPrintCheck()->enabled());
        QCOMPARE(QSettings().value(QStringLiteral("print/automatic_check")).toBool(), true);
        QVERIFY(finished.wait(60000));
        QVERIFY(m_check->currentResult());

        m_panel->automaticBox()->click();
        QCOMPARE(QSettings().value(QStringLiteral("print/automatic_check")).toBool(), false);
    }

    void onByDefault()
    {
        m_window.reset();
        QSettings().remove(QStringLiteral("print/automatic_check"));
        MainWindow window;
        QVERIFY(window.automaticPrintCheck()->enabled());
        const auto* panel = window.findChild<PrintCheckPanel*>(QStringLiteral("printCheckPanel"));
        QVERIFY(panel && panel->automaticBox()->isChecked() && !panel->automaticBox()->isHidden());
    }

private:
    std::unique_ptr<TestWindow> m_window;
    QTemporaryDir m_scans, m_out;
    PrintCheck* m_check = nullptr;
    PrintCheckPanel* m_panel = nullptr;
};

}  // namespace fp::app::test

using fp::app::test::AutomaticPrintCheckTest;
FP_APP_TEST(AutomaticPrintCheckTest);

#include "automatic_print_check_test.moc"
