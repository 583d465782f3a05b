// VoxelSource: the speckle filter chosen in the Scan panel gives the document the voxels the core filter gives,
// "Off" gives back the voxels as read, the print preview and the export follow the filtered voxels, Cancel keeps
// what is shown, and the choice is remembered with the scan.
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include "app/export_controller.h"
#include "app/main_window.h"
#include "app/scan_panel.h"
#include "app/slice_view.h"
#include "app/volume_textures.h"
#include "app/voxel_source.h"
#include "app_test_support.h"
#include "core/pipeline.h"
#include "core/segmentation/speckle_filter.h"

namespace fp::app::test {
namespace {

bool waitUntilIdle(VoxelSource& source, int timeout_ms = 60000)
{
    return QTest::qWaitFor([&] { return !source.busy(); }, timeout_ms);
}

void choose(ScanPanel& panel, fp::SpeckleFilterKind kind)
{
    panel.filterCombo()->setCurrentIndex(panel.filterCombo()->findData(static_cast<int>(kind)));
}

}  // namespace

class VoxelSourceTest : public QObject {
    Q_OBJECT
private slots:
    void init()
    {
        m_window = std::make_unique<TestWindow>();
        QVERIFY(openAndWait(*m_window->window, writeSmallPhantom(m_dir.path(), QStringLiteral("phantom.mha"), 48)));
        m_original = *m_window->window->document()->volume();
    }
    void cleanup() { m_window.reset(); }

    void eachFilterGivesTheCoreFiltersVoxelsAndOffGivesTheOriginalBack()
    {
        MainWindow& w = *m_window->window;
        ScanPanel& panel = *w.scanPanel();
        QVERIFY(panel.isVisible());
        QVERIFY(!panel.frameRows()->isVisible());  // a 3D file: no frame control
        QCOMPARE(panel.filterCombo()->currentData().toInt(), static_cast<int>(fp::SpeckleFilterKind::None));
        const int threshold = w.document()->threshold();
        for (auto kind : {fp::SpeckleFilterKind::Median3, fp::SpeckleFilterKind::Median5, fp::SpeckleFilterKind::Gaussian}) {
            const quint64 generation = w.document()->volumeGeneration();
            choose(panel, kind);
            QVERIFY(w.voxelSource()->busy());
            QVERIFY(!w.exportBlockedReason().isEmpty());  // no export of the voxels about to be replaced
            QVERIFY(waitUntilIdle(*w.voxelSource()));
            fp::SpeckleFilter filter;
            filter.kind = kind;
            filter.sigma_mm = panel.sigmaSpin()->value();
            QVERIFY(w.document()->volumeGeneration() > generation);
            QCOMPARE(w.document()->speckleFilter().kind, kind);
            QVERIFY(w.document()->volume()->voxels == fp::applySpeckleFilter(m_original, filter).voxels);
            QVERIFY(w.document()->volume()->voxels != m_original.voxels);
            QCOMPARE(panel.sigmaSpin()->isVisible(), kind == fp::SpeckleFilterKind::Gaussian);
            QCOMPARE(w.document()->threshold(), threshold);  // the threshold chosen stays
        }
        panel.sigmaSpin()->setValue(2.5);
        QVERIFY(waitUntilIdle(*w.voxelSource()));
        fp::SpeckleFilter wide{fp::SpeckleFilterKind::Gaussian, 2.5};
        QCOMPARE(w.document()->speckleFilter().sigma_mm, 2.5);
        QVERIFY(w.document()->volume()->voxels == fp::applySpeckleFilter(m_original, wide).voxels);

        choose(panel, fp::SpeckleFilterKind::None);
        QVERIFY(waitUntilIdle(*w.voxelSource()));
        QCOMPARE(w.document()->speckleFilter().kind, fp::SpeckleFilterKind::None);
        QVERIFY(w.document()->volume()->voxels == m_original.voxels);
        QVERIFY(w.exportBlockedReason().isEmpty());
    }

    void thePreviewAndTheExportUseTheFilteredVoxels()
    {
        MainWindow& w = *m_window->window;
        QVERIFY(waitForPrintMask(w));
        const fp::BinaryMask unfiltered_mask = *w.document()->printMask();
        SliceView& view = *w.sliceView(SliceAxis::Axial);
        view.grabFramebuffer();  // the voxels as read are on the GPU
        const int uploads = w.textures().volumeUploads();
        choose(*w.scanPanel(), fp::SpeckleFilterKind::Median5);
        QVERIFY(waitUntilIdle(*w.voxelSource()));
        QVERIFY(waitForPrintMask(w));
        const fp::Volume filtered = fp::applySpeckleFilter(m_original, {fp::SpeckleFilterKind::Median5, 1.0});
        const fp::PipelineOptions options = w.document()->pipelineOptions();
        const fp::SegmentationResult expected = fp::segmentPrintMask(filtered, options);
        QVERIFY(w.document()->printMask()->data == expected.mask.data);
        QVERIFY(w.document()->printMask()->data != unfiltered_mask.data);
        // The slices draw the filtered voxels' "will print" tint: on an axial slice where the masks differ, a voxel
        // only the filtered mask prints is amber, one only the unfiltered mask printed is not.
        const fp::BinaryMask& mask = *w.document()->printMask();
        std::optional<Voxel> gained, lost;
        for (int z = 0; z < w.document()->sliceCount(SliceAxis::Axial) && !(gained && lost); ++z) {
            w.document()->setCursor({1, 1, z});  // the crosshair in a corner, out of the way
            if (!gained)
                gained = findVoxelOnSlice(w, SliceAxis::Axial, 0, [&](const Voxel& v) {
                    return mask.at(v[0], v[1], v[2]) && !unfiltered_mask.at(v[0], v[1], v[2]);
                });
            if (!lost)
                lost = findVoxelOnSlice(w, SliceAxis::Axial, 0, [&](const Voxel& v) {
                    return !mask.at(v[0], v[1], v[2]) && unfiltered_mask.at(v[0], v[1], v[2]);
                });
        }
        QVERIFY(gained || lost);
        for (const auto& [voxel, amber] : {std::pair{gained, true}, std::pair{lost, false}}) {
            if (!voxel) continue;
            w.document()->setCursor({1, 1, (*voxel)[2]});
            QCOMPARE(looksAmber(pixelAt(view.grabFramebuffer(), view, *voxel)), amber);
        }
        QCOMPARE(w.textures().volumeUploads(), uploads + 1);

        QSignalSpy finished(w.exporter(), &ExportController::finished);
        QTemporaryDir out;
        w.exporter()->setFolder(out.path());
        w.startExport();
        QVERIFY(finished.wait(60000));
        const auto outcome = finished.front().front().value<ExportOutcome>();
        QVERIFY(outcome.reused_preview_mask);  // the preview's mask of the filtered voxels
        const fp::PrintMesh direct = fp::buildPrintMesh(filtered, options);
        QCOMPARE(outcome.mesh->triangles.size(), direct.mesh.triangles.size());
        QVERIFY(outcome.mesh->vertices == direct.mesh.vertices);
        QVERIFY(!w.previewOutOfDate());

        choose(*w.scanPanel(), fp::SpeckleFilterKind::None);
        QVERIFY(waitUntilIdle(*w.voxelSource()));
        QVERIFY(w.previewOutOfDate());  // the print was made from the filtered voxels
    }

    void cancelKeepsTheVoxelsShown()
    {
        MainWindow& w = *m_window->window;
        const quint64 generation = w.document()->volumeGeneration();
        choose(*w.scanPanel(), fp::SpeckleFilterKind::Median5);
        QVERIFY(w.scanPanel()->cancelButton()->isVisible());
        w.scanPanel()->cancelButton()->click();
        QVERIFY(waitUntilIdle(*w.voxelSource()));
        QCOMPARE(w.document()->volumeGeneration(), generation);
        QCOMPARE(w.document()->speckleFilter().kind, fp::SpeckleFilterKind::None);
        QCOMPARE(w.scanPanel()->filterCombo()->currentData().toInt(), static_cast<int>(fp::SpeckleFilterKind::None));
        QVERIFY(!w.scanPanel()->cancelButton()->isVisible());
    }

    void theNewestChoiceWins()
    {
        MainWindow& w = *m_window->window;
        choose(*w.scanPanel(), fp::SpeckleFilterKind::Median5);
        choose(*w.scanPanel(), fp::SpeckleFilterKind::Median3);
        QVERIFY(waitUntilIdle(*w.voxelSource()));
        QCOMPARE(w.document()->speckleFilter().kind, fp::SpeckleFilterKind::Median3);
        QVERIFY(w.document()->volume()->voxels == fp::medianFilter(m_original, 1).voxels);
    }

    void theFilterIsRememberedWithTheScan()
    {
        MainWindow& w = *m_window->window;
        // A scan of its own, so what is remembered here does not reach the other tests' scan.
        const QString path = writeSmallPhantom(m_dir.path(), QStringLiteral("remembered.mha"), 44);
        QVERIFY(openAndWait(w, path));
        const fp::Volume original = *w.document()->volume();
        w.scanPanel()->sigmaSpin()->setValue(1.5);
        choose(*w.scanPanel(), fp::SpeckleFilterKind::Gaussian);
        QVERIFY(waitUntilIdle(*w.voxelSource()));
        QVERIFY(openAndWait(w, samplePath()));  // another scan: its own choices (none), so no filter
        QCOMPARE(w.document()->speckleFilter().kind, fp::SpeckleFilterKind::None);
        QCOMPARE(w.scanPanel()->filterCombo()->currentData().toInt(), static_cast<int>(fp::SpeckleFilterKind::None));
        QVERIFY(openAndWait(w, path));
        QVERIFY(waitUntilIdle(*w.voxelSource()));
        QCOMPARE(w.document()->speckleFilter().kind, fp::SpeckleFilterKind::Gaussian);
        QCOMPARE(w.document()->speckleFilter().sigma_mm, 1.5);
        QCOMPARE(w.scanPanel()->filterCombo()->currentData().toInt(), static_cast<int>(fp::SpeckleFilterKind::Gaussian));
        QVERIFY(w.document()->volume()->voxels == fp::gaussianFilter(original, 1.5).voxels);
    }

private:
    QTemporaryDir m_dir;
    std::unique_ptr<TestWindow> m_window;
    fp::Volume m_original;
};

FP_APP_TEST(VoxelSourceTest);

}  // namespace fp::app::test

#include "voxel_source_test.moc"
