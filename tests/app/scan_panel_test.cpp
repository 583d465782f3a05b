// ScanPanel: a Voluson 4D file shows the frame control ("Volume N of M"), and picking a frame or averaging
// frames gives the document the voxels readVolume() gives for that choice, with the speckle filter still
// applied; a file with one volume hides it; a DICOM folder's reader notes are shown.
#include <QComboBox>
#include <QFileInfo>
#include <QLabel>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTest>

#include <filesystem>

#include "app/elided_label.h"
#include "app/main_window.h"
#include "app/scan_panel.h"
#include "app/translations.h"
#include "app/voxel_source.h"
#include "app_test_support.h"
#include "core/io/volume_reader.h"
#include "core/segmentation/speckle_filter.h"
#include "support/kretz_writer.h"

namespace fp::app::test {
namespace {

constexpr std::array<uint16_t, 3> kDims{24, 20, 16};
constexpr int kFrameCount = 5;

// A Cartesian Voluson 4D file: frame f holds a bright ball of radius 4 + f in speckle-like texture.
QString writeFourD(const QString& folder)
{
    std::vector<std::vector<uint8_t>> frames;
    for (int f = 0; f < kFrameCount; ++f) {
        std::vector<uint8_t> voxels;
        for (int z = 0; z < kDims[2]; ++z)
            for (int y = 0; y < kDims[1]; ++y)
                for (int x = 0; x < kDims[0]; ++x) {
                    const int dx = x - 12, dy = y - 10, dz = z - 8;
                    const bool inside = dx * dx + dy * dy + dz * dz <= (4 + f) * (4 + f);
                    voxels.push_back(static_cast<uint8_t>((inside ? 180 : 30) + (x * 7 + y * 13 + z * 5 + f * 11) % 40));
                }
        frames.push_back(std::move(voxels));
    }
    std::vector<fp::test::KretzItem> items = fp::test::kretzCartesianItems(kDims, 0.5, frames[0]);
    fp::test::addKretzFrames(items, frames);
    const QString path = folder + QStringLiteral("/four-d.vol");
    fp::test::writeKretz(std::filesystem::path(path.toStdString()), items);
    return path;
}

fp::Volume readFrames(const QString& path, int64_t frame, int64_t average = 1)
{
    fp::ReadOptions options;
    options.frame = frame;
    options.average_frames = average;
    return fp::readVolume(path.toStdString(), options);
}

bool waitUntilIdle(VoxelSource& source) { return QTest::qWaitFor([&] { return !source.busy(); }, 60000); }

}  // namespace

class ScanPanelTest : public QObject {
    Q_OBJECT
private slots:
    void aFourDFileShowsTheFrameControlAndEachFrameIsReadAsTheCoreReadsIt()
    {
        TestWindow t;
        MainWindow& w = *t.window;
        QVERIFY(!w.scanPanel()->isEnabled());  // no scan yet
        QTemporaryDir dir;
        const QString path = writeFourD(dir.path());
        QVERIFY(openAndWait(w, path));
        ScanPanel& panel = *w.scanPanel();
        QVERIFY(panel.isEnabled());
        QVERIFY(panel.frameRows()->isVisible());
        QCOMPARE(panel.frameSpin()->value(), 1);
        QCOMPARE(panel.frameSpin()->maximum(), kFrameCount);
        QCOMPARE(w.findChild<QLabel*>(QStringLiteral("frameCountLabel"))->text(), QStringLiteral("of %1").arg(kFrameCount));
        QVERIFY(w.document()->volume()->voxels == readFrames(path, 0).voxels);

        const int threshold = w.document()->threshold() + 3;
        w.document()->setThreshold(threshold);
        panel.frameSpin()->setValue(4);  // "Volume 4 of 5": frame 3
        QVERIFY(w.voxelSource()->busy());
        QVERIFY(waitUntilIdle(*w.voxelSource()));
        QCOMPARE(w.voxelSource()->frame(), 3);
        QCOMPARE(w.document()->volume()->frames.first, 3);
        QVERIFY(w.document()->volume()->voxels == readFrames(path, 3).voxels);
        QCOMPARE(w.document()->threshold(), threshold);  // another moment of the same scan: the choices stay
        QCOMPARE(w.findChild<ElidedLabel*>(QStringLiteral("messageLabel"))->fullText(),
                 QStringLiteral("Volume 4 of 5; speckle filter: off (the scan as read)"));
        QVERIFY(waitForPrintMask(w));

        panel.averageSpin()->setValue(2);  // frames 3 and 4
        QVERIFY(waitUntilIdle(*w.voxelSource()));
        QVERIFY(w.document()->volume()->voxels == readFrames(path, 3, 2).voxels);
        QCOMPARE(w.findChild<QLabel*>(QStringLiteral("frameCountLabel"))->text(), QStringLiteral("to 5 of 5"));
        QCOMPARE(panel.frameSpin()->maximum(), kFrameCount - 1);

        // The filter applies to the frame shown, and stays when another frame is chosen.
        panel.averageSpin()->setValue(1);
        panel.filterCombo()->setCurrentIndex(panel.filterCombo()->findData(static_cast<int>(fp::SpeckleFilterKind::Median3)));
        QVERIFY(waitUntilIdle(*w.voxelSource()));
        panel.frameSpin()->setValue(2);
        QVERIFY(waitUntilIdle(*w.voxelSource()));
        QCOMPARE(w.document()->speckleFilter().kind, fp::SpeckleFilterKind::Median3);
        QVERIFY(w.document()->volume()->voxels == fp::medianFilter(readFrames(path, 1), 1).voxels);
        panel.filterCombo()->setCurrentIndex(panel.filterCombo()->findData(static_cast<int>(fp::SpeckleFilterKind::None)));
        QVERIFY(waitUntilIdle(*w.voxelSource()));
        QVERIFY(w.document()->volume()->voxels == readFrames(path, 1).voxels);
        if (const QString folder = qEnvironmentVariable("FETALPRINT_TEST_SCREENSHOTS"); !folder.isEmpty())
            w.grab().save(folder + QStringLiteral("/scan-panel-4d.png"));

        QVERIFY(openAndWait(w, samplePath()));  // one volume: no frame control
        QVERIFY(!panel.frameRows()->isVisible());
        QVERIFY(!panel.notesLabel()->isVisible());
    }

    // The frame rows and the σ box (the panel at its fullest) fit a small laptop's window, in English and German.
    void theFullPanelFitsInEnglishAndGerman()
    {
        for (const QLocale& locale : {QLocale(QLocale::English), QLocale(QLocale::German, QLocale::Germany)}) {
            QLocale::setDefault(locale);
            QVERIFY(installTranslations(locale) || locale.language() == QLocale::English);
            TestWindow t;
            MainWindow& w = *t.window;
            QTemporaryDir dir;
            QVERIFY(openAndWait(w, writeFourD(dir.path())));
            ScanPanel& panel = *w.scanPanel();
            panel.filterCombo()->setCurrentIndex(panel.filterCombo()->findData(static_cast<int>(fp::SpeckleFilterKind::Gaussian)));
            QVERIFY(waitUntilIdle(*w.voxelSource()));
            QVERIFY(panel.sigmaSpin()->isVisible() && panel.frameRows()->isVisible());
            for (const QSize size : {QSize(1024, 700), QSize(1366, 768)}) {
                w.resize(size);
                QTest::qWait(150);
                const QString where = QStringLiteral("%1 at %2×%3").arg(locale.name()).arg(size.width()).arg(size.height());
                if (const QString folder = qEnvironmentVariable("FETALPRINT_TEST_SCREENSHOTS"); !folder.isEmpty())
                    w.grab().save(folder + QStringLiteral("/scan-panel-%1-%2.png").arg(locale.name()).arg(size.width()));
                const QStringList problems = layoutProblems(w);
                QVERIFY2(problems.isEmpty(), qPrintable(where + QStringLiteral(":\n") + problems.join(u'\n')));
            }
        }
        QLocale::setDefault(QLocale(QLocale::English));
        installTranslations(QLocale(QLocale::English));
    }

    void aDicomFoldersReaderNotesAreShown()
    {
        const QString folder = QStringLiteral(FETALPRINT_SHARED_DATA_DIR "/dicom/ct-head-phantom-axial");
        if (!QFileInfo::exists(folder)) QSKIP("../shared/data/dicom is absent");
        TestWindow t;
        QVERIFY(openAndWait(*t.window, folder, 120000));
        QLabel* notes = t.window->scanPanel()->notesLabel();
        QVERIFY(notes->isVisible());
        QVERIFY2(notes->text().startsWith(QStringLiteral("DICOM folder")), qPrintable(notes->text()));
        QVERIFY(notes->toolTip().contains(QStringLiteral("transfer syntax")));
    }
};

FP_APP_TEST(ScanPanelTest);

}  // namespace fp::app::test

#include "scan_panel_test.moc"
