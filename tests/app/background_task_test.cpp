// BackgroundTask: results, errors and cancellation arrive on the GUI thread.
#include <QSignalSpy>
#include <QTest>
#include <QThread>

#include <atomic>
#include <stdexcept>

#include "app/background_task.h"
#include "app_test_support.h"
#include "core/error.h"

namespace fp::app::test {

class BackgroundTaskTest : public QObject {
    Q_OBJECT
private slots:
    void successReportsProgressOnTheGuiThread()
    {
        BackgroundTask task;
        QThread* gui = QThread::currentThread();
        QThread* seen = nullptr;
        connect(&task, &BackgroundTask::progressed, this, [&](const QString&, double) { seen = QThread::currentThread(); });
        QSignalSpy succeeded(&task, &BackgroundTask::succeeded);
        QSignalSpy ended(&task, &BackgroundTask::ended);
        task.start([](const fp::Progress& p) { p.report("stage", 0.5); });
        QVERIFY(task.running());
        QVERIFY(ended.wait(5000));
        QCOMPARE(succeeded.size(), 1);
        QCOMPARE(seen, gui);
        QVERIFY(!task.running());
    }

    void inputErrorsAreFlagged()
    {
        BackgroundTask task;
        QSignalSpy failed(&task, &BackgroundTask::failed);
        task.start([](const fp::Progress&) { throw fp::InputError("a.mha", "DimSize", "needs three numbers"); });
        QVERIFY(failed.wait(5000));
        QCOMPARE(failed.front().at(0).toString(), QStringLiteral("a.mha: DimSize: needs three numbers"));
        QCOMPARE(failed.front().at(1).toBool(), true);
    }

    void cancelStopsAtTheNextReport()
    {
        BackgroundTask task;
        std::atomic<bool> go{false};
        QSignalSpy cancelled(&task, &BackgroundTask::cancelled);
        task.start([&go](const fp::Progress& p) {
            while (!go) QThread::msleep(1);
            p.report("stage", 0.1);  // throws CancelledError
            throw std::logic_error("not cancelled");
        });
        task.cancel();
        go = true;
        QVERIFY(cancelled.wait(5000));
    }
};

}  // namespace fp::app::test

using fp::app::test::BackgroundTaskTest;
FP_APP_TEST(BackgroundTaskTest);

#include "background_task_test.moc"
