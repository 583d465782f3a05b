// The messages the user reads: one plain line saying what happened and what to do, the technical detail
// (file, field, value) only under Details; an empty file, a text file named .nii, a missing file, a missing
// export folder (not "not writable"), and the success message with the print size and the print check.
#include <QAction>
#include <QDir>
#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include "app/export_controller.h"
#include "app/main_window.h"
#include "app/user_messages.h"
#include "app_test_support.h"

namespace fp::app::test {
namespace {

void writeFile(const QString& path, const QByteArray& bytes)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(bytes);
}

// A plain message: one paragraph, no header field names or byte counts from the reader.
void expectPlain(const QString& text)
{
    QVERIFY2(!text.contains(u'\n'), qPrintable(text));
    for (const char* technical : {"ElementDataFile", "sizeof_hdr", "bytes", "Euler", "field", "llvmpipe"})
        QVERIFY2(!text.contains(QLatin1String(technical)), qPrintable(text));
}

}  // namespace

class UserMessagesTest : public QObject {
    Q_OBJECT
private:
    // Opens path in a window that already has a scan; returns the error text and details shown.
    std::pair<QString, QString> openError(const QString& path)
    {
        TestWindow t;
        QTemporaryDir dir;
        if (!openAndWait(*t.window, writeSmallPhantom(dir.path(), QStringLiteral("good.mha")))) return {};
        QSignalSpy failed(t.window.get(), &MainWindow::loadFailed);
        t.window->openFile(path);
        if (!failed.wait(20000) || t.dialogs->error_texts.size() != 1) return {};
        const QString all = t.dialogs->errors.front();
        return {t.dialogs->error_texts.front(), all.section(QStringLiteral("\n\n"), 1)};
    }

private slots:
    void emptyFileSaysItIsEmpty()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("empty.mha"));
        writeFile(path, {});
        const auto [text, details] = openError(path);
        expectPlain(text);
        QVERIFY2(text.contains(QStringLiteral("empty.mha is empty")) && text.contains(QStringLiteral("copy it")),
                 qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("good.mha stays open")), qPrintable(text));
        QVERIFY2(details.contains(path) && details.contains(QStringLiteral("ElementDataFile")), qPrintable(details));
    }

    void wrongFormatSaysWhatToExport()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("notes.nii"));
        writeFile(path, "this is not a scan\n");
        const auto [text, details] = openError(path);
        expectPlain(text);
        QVERIFY2(text.contains(QStringLiteral("notes.nii is damaged")) && text.contains(QStringLiteral("NIfTI")),
                 qPrintable(text));
        QVERIFY2(details.contains(QStringLiteral("sizeof_hdr")), qPrintable(details));

        const QString unknown = dir.filePath(QStringLiteral("photo.jpg"));
        writeFile(unknown, QByteArray(400, 'x'));
        const UserMessage m = openFailedMessage(unknown, QStringLiteral("photo.jpg: unknown file type \".jpg\""), {});
        expectPlain(m.text);
        QVERIFY2(m.text.contains(QStringLiteral("not a scan FetalPrint can read")), qPrintable(m.text));
    }

    void missingFileSaysNotFound()
    {
        QTemporaryDir dir;
        const auto [text, details] = openError(dir.filePath(QStringLiteral("gone.nrrd")));
        expectPlain(text);
        QVERIFY2(text.contains(QStringLiteral("gone.nrrd was not found")), qPrintable(text));
    }

    void folderWithoutAScanSaysSo()  // File → Open DICOM Folder… (and a dropped folder) read the folder itself
    {
        TestWindow t;
        MainWindow& w = *t.window;
        QTemporaryDir dir;
        QVERIFY(QDir(dir.path()).mkdir(QStringLiteral("series")));
        t.dialogs->folder_answer = dir.filePath(QStringLiteral("series"));
        QSignalSpy failed(&w, &MainWindow::loadFailed);
        w.findChild<QAction*>(QStringLiteral("openFolderAction"))->trigger();
        QVERIFY(failed.wait(20000));
        QCOMPARE(failed.front().at(0).toString(), t.dialogs->folder_answer);
        expectPlain(t.dialogs->error_texts.front());
        QVERIFY2(t.dialogs->error_texts.front().contains(QStringLiteral("The folder series")),
                 qPrintable(t.dialogs->error_texts.front()));
    }

    void missingExportFolderIsNotCalledUnwritable()
    {
        QTemporaryDir dir;
        const QString missing = dir.filePath(QStringLiteral("usb-stick"));
        const QString problem = folderProblem(missing);
        QVERIFY2(problem.contains(QStringLiteral("does not exist")) && !problem.contains(QStringLiteral("writable")),
                 qPrintable(problem));
        QVERIFY(folderProblem(dir.path()).isEmpty());

        TestWindow t;
        MainWindow& w = *t.window;
        QVERIFY(openAndWait(w, writeSmallPhantom(dir.path(), QStringLiteral("scan.mha"))));
        w.exporter()->setFolder(missing);
        w.startExport();  // declined Save As: nothing starts
        QCOMPARE(t.dialogs->save_as_reasons.size(), 1);
        QVERIFY2(t.dialogs->save_as_reasons.front().contains(QStringLiteral("does not exist")),
                 qPrintable(t.dialogs->save_as_reasons.front()));
        QVERIFY(!w.exporter()->running());
    }

    void successSaysWhereSizeAndCheckWithNumbersUnderDetails()
    {
        TestWindow t;
        MainWindow& w = *t.window;
        QTemporaryDir dir, out;
        QVERIFY(openAndWait(w, writeSmallPhantom(dir.path(), QStringLiteral("scan.mha"))));
        w.exporter()->setFolder(out.path());
        QSignalSpy finished(&w, &MainWindow::exportFinished);
        w.startExport();
        QVERIFY(finished.wait(60000));
        QCOMPARE(t.dialogs->result_texts.size(), 1);
        const QString text = t.dialogs->result_texts.front();
        expectPlain(text);
        QVERIFY2(text.contains(QDir::toNativeSeparators(out.path())) && text.contains(QStringLiteral(" mm")) &&
                     text.contains(QStringLiteral("passed the print check")) && !text.contains(QStringLiteral("triangles")),
                 qPrintable(text));
        const QString all = t.dialogs->results.front();
        QVERIFY2(all.contains(QStringLiteral("triangles")) && all.contains(QStringLiteral("Surface extracted by")),
                 qPrintable(all));
    }

    void nothingToPrintIsSaidPlainly()
    {
        const QString technical = QStringLiteral("threshold: no voxel is at or above the threshold 250; choose a lower "
                                                 "threshold (the brightest voxel is 200)");
        const UserMessage m = exportFailedMessage(technical);
        expectPlain(m.text);
        QVERIFY2(m.text.contains(QStringLiteral("lower it")), qPrintable(m.text));
        QCOMPARE(m.details, technical);
    }
};

}  // namespace fp::app::test

using fp::app::test::UserMessagesTest;
FP_APP_TEST(UserMessagesTest);

#include "user_messages_test.moc"
