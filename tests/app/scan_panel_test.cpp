// ScanPanel: a Voluson 4D file shows the frame control ("Volume N of M"), and picking a frame or averaging
// frames gives the document the voxels readVolume() gives for that choice, with the speckle filter still
// applied; a file with one volume hides it; a DICOM folder's reader notes are shown. A DICOM folder with two
// series and an enhanced file with two volumes list them, and the one chosen is read as the core reads it.
#include <QComboBox>
#include <QFileInfo>
#include <QLabel>
#include <QPushButton>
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
#include "support/dicom_writer.h"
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

int16_t ramp(int column, int row, int slice) { return static_cast<int16_t>(100 * slice + 10 * row + 3 * column); }

std::vector<std::array<double, 3>> axialPositions(int count, double step)
{
    std::vector<std::array<double, 3>> positions;
    for (int k = 0; k < count; ++k) positions.push_back({-10.0, 20.0, step * k});
    return positions;
}

// A folder with series 1 (3 slices of 6×5, "small") and series 2 (5 slices of 8×7, "large"); the reader lists the
// one with the most slices first. Returns the folder.
QString writeTwoSeries(const QString& parent)
{
    const std::filesystem::path folder = std::filesystem::path(parent.toStdString()) / "study";
    fp::test::DicomTestImage small;
    small.series_description = "small";
    fp::test::writeDicomSeries(folder, small, axialPositions(3, 1.0), ramp);
    fp::test::DicomTestImage large;
    large.series_uid = "1.2.826.0.1.3680043.9.7777.2";
    large.sop_instance_uid = "1.2.826.0.1.3680043.9.7777.2.1";
    large.series_number = 2;
    large.series_description = "large";
    large.rows = 8;
    large.columns = 7;
    const std::filesystem::path other = std::filesystem::path(parent.toStdString()) / "other";
    fp::test::writeDicomSeries(other, large, axialPositions(5, 2.0), ramp);
    for (const auto& entry : std::filesystem::directory_iterator(other))  // slice000.dcm of both would collide
        std::filesystem::copy_file(entry.path(), folder / ("b-" + entry.path().filename().string()));
    return QString::fromStdString(folder.string());
}

// An enhanced multi-frame file holding two volumes (time points) of 3 and 4 frames.
QString writeTwoVolumes(const QString& parent)
{
    fp::test::DicomTestImage image;
    image.sop_class_uid = "1.2.840.10008.5.1.4.1.1.4.1";  // Enhanced MR
    image.modality = "MR";
    for (uint32_t t = 1; t <= 2; ++t)
        for (int k = 0; k < (t == 1 ? 3 : 4); ++k) image.frames.push_back({{0, 0, 2.0 * k}, "1", t});
    for (size_t f = 0; f < image.frames.size(); ++f)
        for (int i = 0; i < image.rows * image.columns; ++i) image.samples.push_back(static_cast<int16_t>(20 * f + i));
    const QString path = parent + QStringLiteral("/two-volumes.dcm");
    fp::test::writeDicom(std::filesystem::path(path.toStdString()), image);
    return path;
}

fp::Volume readChoice(const QString& path, std::optional<int64_t> series, std::optional<int64_t> volume = {})
{
    fp::ReadOptions options;
    options.series = series;
    options.volume = volume;
    return fp::readVolume(path.toStdString(), options);
}

QStringList itemTexts(const QComboBox& combo)
{
    QStringList texts;
    for (int i = 0; i < combo.count(); ++i) texts << combo.itemText(i);
    return texts;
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
        QVERIFY(!panel.seriesCombo()->isVisible() && !panel.volumeCombo()->isVisible());
        QVERIFY(!panel.notesLabel()->isVisible());
    }

    // The frame rows and the σ box (the panel at its fullest), and the series row, fit a small laptop's window, in
    // English and German.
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
            const auto checkLayout = [&](const QString& what) {
                for (const QSize size : {QSize(1024, 700), QSize(1366, 768)}) {
                    w.resize(size);
                    QTest::qWait(150);
                    const QString where =
                        QStringLiteral("%1, %2 at %3×%4").arg(what, locale.name()).arg(size.width()).arg(size.height());
                    if (const QString folder = qEnvironmentVariable("FETALPRINT_TEST_SCREENSHOTS"); !folder.isEmpty())
                        w.grab().save(folder + QStringLiteral("/scan-panel-%1-%2-%3.png").arg(what, locale.name()).arg(size.width()));
                    const QStringList problems = layoutProblems(w);
                    QVERIFY2(problems.isEmpty(), qPrintable(where + QStringLiteral(":\n") + problems.join(u'\n')));
                }
            };
            checkLayout(QStringLiteral("4d"));
            if (QTest::currentTestFailed()) break;
            QVERIFY(openAndWait(w, writeTwoSeries(dir.path())));  // the series row
            QVERIFY(panel.seriesCombo()->isVisible());
            checkLayout(QStringLiteral("series"));
            if (QTest::currentTestFailed()) break;
        }
        QLocale::setDefault(QLocale(QLocale::English));
        installTranslations(QLocale(QLocale::English));
    }

    void aDicomFolderWithTwoSeriesListsThemAndReadsTheOneChosen()
    {
        TestWindow t;
        MainWindow& w = *t.window;
        QTemporaryDir dir;
        const QString folder = writeTwoSeries(dir.path());
        const fp::Volume large = readChoice(folder, {});
        QCOMPARE(large.series.options.size(), size_t{2});
        QVERIFY(openAndWait(w, folder));
        ScanPanel& panel = *w.scanPanel();
        QVERIFY(panel.seriesCombo()->isVisible());
        QVERIFY(!panel.volumeCombo()->isVisible() && !panel.frameRows()->isVisible());
        QCOMPARE(itemTexts(*panel.seriesCombo()),
                 (QStringList{QStringLiteral("Series 2 \"large\" (CT), 5 slices"), QStringLiteral("Series 1 \"small\" (CT), 3 slices")}));
        QCOMPARE(panel.seriesCombo()->itemData(1, Qt::ToolTipRole).toString(), QString::fromStdString(large.series.options[1]));
        QCOMPARE(panel.seriesCombo()->currentIndex(), static_cast<int>(large.series.chosen));  // the reader's default
        QCOMPARE(w.document()->volume()->dims, large.dims);
        shootWindow(w, QStringLiteral("scan-panel-series"), panel.seriesCombo());
        w.resize(1024, 700);
        QTest::qWait(150);
        const QStringList problems = layoutProblems(w);
        QVERIFY2(problems.isEmpty(), qPrintable(problems.join(u'\n')));

        // The filter chosen applies to the series chosen next; the threshold stays; the crop, on the other grid, goes.
        panel.filterCombo()->setCurrentIndex(panel.filterCombo()->findData(static_cast<int>(fp::SpeckleFilterKind::Median3)));
        QVERIFY(waitUntilIdle(*w.voxelSource()));
        const int threshold = w.document()->threshold() + 5;
        w.document()->setThreshold(threshold);
        w.document()->setCrop(fp::CropBox{{1, 1, 1}, {5, 6, 3}});
        QVERIFY(w.document()->crop());
        panel.seriesCombo()->setCurrentIndex(1);
        QVERIFY(w.voxelSource()->busy());
        QVERIFY(waitUntilIdle(*w.voxelSource()));
        const fp::Volume small = readChoice(folder, 1);
        QCOMPARE(w.document()->volume()->dims, small.dims);
        QCOMPARE(w.document()->volume()->dims, (std::array<int64_t, 3>{5, 6, 3}));
        QCOMPARE(w.document()->speckleFilter().kind, fp::SpeckleFilterKind::Median3);
        QVERIFY(w.document()->volume()->voxels == fp::medianFilter(small, 1).voxels);
        QCOMPARE(w.document()->threshold(), threshold);
        QVERIFY(!w.document()->crop());
        QCOMPARE(w.document()->path(), folder);
        QCOMPARE(panel.seriesCombo()->currentIndex(), 1);
        QCOMPARE(panel.filterCombo()->currentData().toInt(), static_cast<int>(fp::SpeckleFilterKind::Median3));
        QVERIFY2(panel.notesLabel()->text().contains(QStringLiteral("series 1 \"small\" (CT), 3 slices")),
                 qPrintable(panel.notesLabel()->text()));
        QCOMPARE(w.findChild<ElidedLabel*>(QStringLiteral("messageLabel"))->fullText(),
                 QStringLiteral("Series 1 \"small\" (CT), 3 slices (2 of 2 series); speckle filter: median 3×3×3"));
        QVERIFY(waitForPrintMask(w));

        // When the folder has changed (series 2 deleted) the index names another series: refused, and said why; the
        // series shown stays.
        for (const auto& entry : std::filesystem::directory_iterator(folder.toStdString()))
            if (entry.path().filename().string().starts_with("b-")) std::filesystem::remove(entry.path());
        const quint64 generation = w.document()->volumeGeneration();
        panel.seriesCombo()->setCurrentIndex(0);
        QVERIFY(waitUntilIdle(*w.voxelSource()));
        QCOMPARE(w.document()->volumeGeneration(), generation);
        QCOMPARE(w.document()->volume()->dims, small.dims);
        QCOMPARE(panel.seriesCombo()->currentIndex(), 1);
        const QString message = w.findChild<ElidedLabel*>(QStringLiteral("messageLabel"))->fullText();
        QVERIFY2(message.startsWith(QStringLiteral("The scan could not be filtered or read again")) &&
                     message.contains(QStringLiteral("changed since it was opened")),
                 qPrintable(message));
    }

    void anotherSeriesCanBeCancelledAndTheNewestChoiceWins()
    {
        TestWindow t;
        MainWindow& w = *t.window;
        QTemporaryDir dir;
        const QString folder = writeTwoSeries(dir.path());
        QVERIFY(openAndWait(w, folder));
        ScanPanel& panel = *w.scanPanel();
        const quint64 generation = w.document()->volumeGeneration();
        const auto large_dims = w.document()->volume()->dims;
        panel.seriesCombo()->setCurrentIndex(1);
        QVERIFY(panel.cancelButton()->isVisible());
        panel.cancelButton()->click();
        QVERIFY(waitUntilIdle(*w.voxelSource()));
        QCOMPARE(w.document()->volumeGeneration(), generation);
        QCOMPARE(w.document()->volume()->dims, large_dims);
        QCOMPARE(panel.seriesCombo()->currentIndex(), 0);

        // The filter chosen while the other series is read applies to it.
        panel.seriesCombo()->setCurrentIndex(1);
        panel.filterCombo()->setCurrentIndex(panel.filterCombo()->findData(static_cast<int>(fp::SpeckleFilterKind::Median3)));
        QVERIFY(waitUntilIdle(*w.voxelSource()));
        QCOMPARE(panel.seriesCombo()->currentIndex(), 1);
        QCOMPARE(w.document()->speckleFilter().kind, fp::SpeckleFilterKind::Median3);
        QVERIFY(w.document()->volume()->voxels == fp::medianFilter(readChoice(folder, 1), 1).voxels);
    }

    // What is remembered for a folder is what was chosen for the series it opens with, not for another one.
    void theChoicesRememberedAreThoseOfTheSeriesOpened()
    {
        TestWindow t;
        MainWindow& w = *t.window;
        QTemporaryDir dir;
        const QString folder = writeTwoSeries(dir.path());
        QVERIFY(openAndWait(w, folder));
        const int opened_threshold = w.document()->threshold() - 7;
        w.document()->setThreshold(opened_threshold);  // still waiting to be remembered when the series changes
        w.scanPanel()->seriesCombo()->setCurrentIndex(1);
        QVERIFY(waitUntilIdle(*w.voxelSource()));
        QCOMPARE(w.document()->threshold(), opened_threshold);
        w.document()->setThreshold(opened_threshold + 20);
        QTest::qWait(700);  // past the delay after which a choice is remembered
        QVERIFY(openAndWait(w, samplePath()));
        QVERIFY(openAndWait(w, folder));
        QCOMPARE(w.scanPanel()->seriesCombo()->currentIndex(), 0);
        QCOMPARE(w.document()->threshold(), opened_threshold);
    }

    void anEnhancedFileWithTwoVolumesListsThemAndReadsTheOneChosen()
    {
        TestWindow t;
        MainWindow& w = *t.window;
        QTemporaryDir dir;
        const QString path = writeTwoVolumes(dir.path());
        const fp::Volume longest = readChoice(path, {});
        QVERIFY(openAndWait(w, path));
        ScanPanel& panel = *w.scanPanel();
        QVERIFY(panel.volumeCombo()->isVisible());
        QVERIFY(!panel.seriesCombo()->isVisible());
        QCOMPARE(itemTexts(*panel.volumeCombo()), (QStringList{QStringLiteral("3 frames, stack \"1\", time point 1"),
                                                              QStringLiteral("4 frames, stack \"1\", time point 2")}));
        QCOMPARE(panel.volumeCombo()->currentIndex(), static_cast<int>(longest.volumes.chosen));
        QCOMPARE(w.document()->volume()->dims, longest.dims);
        QCOMPARE(longest.dims[2], 4);

        panel.volumeCombo()->setCurrentIndex(0);
        QVERIFY(waitUntilIdle(*w.voxelSource()));
        const fp::Volume first = readChoice(path, {}, 0);
        QCOMPARE(w.document()->volume()->dims, first.dims);
        QCOMPARE(first.dims[2], 3);
        QVERIFY(w.document()->volume()->voxels == first.voxels);
        QCOMPARE(panel.volumeCombo()->currentIndex(), 0);
        QCOMPARE(w.findChild<ElidedLabel*>(QStringLiteral("messageLabel"))->fullText(),
                 QStringLiteral("Volume 1 of 2: 3 frames, stack \"1\", time point 1; speckle filter: off (the scan as read)"));
    }

    void aFolderWithOneSeriesHasNothingToChoose()
    {
        TestWindow t;
        MainWindow& w = *t.window;
        QTemporaryDir dir;
        const std::filesystem::path folder = std::filesystem::path(dir.path().toStdString()) / "one";
        fp::test::writeDicomSeries(folder, fp::test::DicomTestImage{}, axialPositions(4, 1.0), ramp);
        QVERIFY(openAndWait(w, QString::fromStdString(folder.string())));
        ScanPanel& panel = *w.scanPanel();
        QVERIFY(panel.notesLabel()->isVisible());  // the folder is read: its notes are there
        QVERIFY(!panel.seriesCombo()->isVisible());
        QVERIFY(!panel.volumeCombo()->isVisible());
        QVERIFY(!panel.frameRows()->isVisible());
        QCOMPARE(w.voxelSource()->seriesChoices().options.size(), size_t{0});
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
