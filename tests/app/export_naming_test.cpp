// Export file names: from the volume's name and the date, never an existing file.
#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include "app/export_naming.h"
#include "app_test_support.h"

namespace fp::app::test {

class ExportNamingTest : public QObject {
    Q_OBJECT
private slots:
    void baseNameDropsVolumeExtensions()
    {
        QCOMPARE(exportBaseName(QStringLiteral("/a/scan.mha")), QStringLiteral("scan"));
        QCOMPARE(exportBaseName(QStringLiteral("/a/scan.nii.gz")), QStringLiteral("scan"));
        QCOMPARE(exportBaseName(QStringLiteral("/a/Scan.NRRD")), QStringLiteral("Scan"));
        QCOMPARE(exportBaseName(QStringLiteral("/a/week.20.vol")), QStringLiteral("week.20"));
        QCOMPARE(exportBaseName(QStringLiteral("/a/noextension")), QStringLiteral("noextension"));
    }

    void fileBaseAddsTheDate()
    {
        QCOMPARE(exportFileBase(QStringLiteral("/a/scan.nii.gz"), QDate(2026, 3, 7)), QStringLiteral("scan-2026-03-07"));
        QCOMPARE(exportFileBase(QStringLiteral("/a/week.20.vol"), QDate(2027, 12, 31)),
                 QStringLiteral("week.20-2027-12-31"));
    }

    void uniquePathAddsASuffix()
    {
        QTemporaryDir dir;
        const QDir d(dir.path());
        QCOMPARE(uniqueExportPath(dir.path(), QStringLiteral("scan")), d.filePath(QStringLiteral("scan.stl")));
        for (const char* name : {"scan.stl", "scan-2.stl"}) {
            QFile f(d.filePath(QString::fromLatin1(name)));
            QVERIFY(f.open(QIODevice::WriteOnly));
        }
        QCOMPARE(uniqueExportPath(dir.path(), QStringLiteral("scan")), d.filePath(QStringLiteral("scan-3.stl")));
    }

    void writableFolder()
    {
        QTemporaryDir dir;
        QVERIFY(folderIsWritable(dir.path()));
        QVERIFY(!folderIsWritable(dir.filePath(QStringLiteral("missing"))));
        QVERIFY(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).isEmpty());  // the probe cleans up
    }
};

}  // namespace fp::app::test

using fp::app::test::ExportNamingTest;
FP_APP_TEST(ExportNamingTest);

#include "export_naming_test.moc"
