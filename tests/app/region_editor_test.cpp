// RegionEditor: each edit one undo step, drags recorded once, merging by key, and a new scan starting afresh.
#include <QTest>

#include "app/region_editor.h"
#include "app/scan_document.h"
#include "app_test_support.h"

namespace fp::app::test {
namespace {

std::shared_ptr<const fp::Volume> cube(int64_t n)
{
    auto volume = std::make_shared<fp::Volume>();
    volume->dims = {n, n, n};
    volume->voxels.assign(static_cast<size_t>(n * n * n), 0);
    volume->voxels[0] = 200;
    return volume;
}

}  // namespace

class RegionEditorTest : public QObject {
    Q_OBJECT
private slots:
    void undoAndRedoRestoreCropAndCuts()
    {
        ScanDocument document;
        document.setVolume(QStringLiteral("a.mha"), cube(20));
        RegionEditor editor(&document);
        QUndoStack& stack = *editor.undoStack();
        editor.setCrop(fp::CropBox{{1, 2, 3}, {10, 11, 12}});
        QVERIFY(editor.addCut({2, {{0, 0}, {5, 0}, {0, 5}}, true}));
        editor.setCrop(fp::CropBox::whole(document.volume()->dims));  // the whole volume is stored as none
        QVERIFY(!document.crop());
        QCOMPARE(stack.count(), 3);
        stack.undo();
        QCOMPARE(*document.crop(), (fp::CropBox{{1, 2, 3}, {10, 11, 12}}));
        stack.undo();
        QVERIFY(document.scissors().empty());
        QVERIFY(document.crop().has_value());
        stack.undo();
        QVERIFY(!document.crop());
        stack.redo();
        stack.redo();
        QCOMPARE(document.scissors().size(), size_t{1});
        editor.setCrop(*document.crop());  // no change: no step
        QCOMPARE(stack.index(), 2);
    }

    void aDragIsOneStepAndTheDocumentFollowsIt()
    {
        ScanDocument document;
        document.setVolume(QStringLiteral("a.mha"), cube(20));
        RegionEditor editor(&document);
        const quint64 generation = document.regionGeneration();
        editor.beginCropDrag();
        for (int64_t last = 18; last >= 12; --last) {
            editor.dragCrop(fp::CropBox{{0, 0, 0}, {last, 19, 19}});
            QCOMPARE(document.crop()->last[0], last);
        }
        editor.endCropDrag();
        QVERIFY(document.regionGeneration() > generation);
        QCOMPARE(editor.undoStack()->count(), 1);
        editor.undoStack()->undo();
        QVERIFY(!document.crop());
        editor.beginCropDrag();  // a drag that ends where it began records nothing
        editor.endCropDrag();
        QCOMPARE(editor.undoStack()->count(), 1);
    }

    void clampsBoxesAndMergesStepsWithOneKey()
    {
        ScanDocument document;
        document.setVolume(QStringLiteral("a.mha"), cube(20));
        RegionEditor editor(&document);
        editor.setCrop(fp::CropBox{{-5, 3, 0}, {99, 2, 19}}, 4);
        QCOMPARE(*document.crop(), (fp::CropBox{{0, 3, 0}, {19, 3, 19}}));
        editor.setCrop(fp::CropBox{{0, 3, 0}, {19, 8, 19}}, 4);
        QCOMPARE(editor.undoStack()->count(), 1);
        editor.setCrop(fp::CropBox{{0, 3, 0}, {19, 8, 10}}, 5);
        QCOMPARE(editor.undoStack()->count(), 2);
        editor.undoStack()->undo();
        editor.undoStack()->undo();
        QVERIFY(!document.crop());
    }

    void aNewScanClearsTheRegionAndTheHistory()
    {
        ScanDocument document;
        document.setVolume(QStringLiteral("a.mha"), cube(20));
        RegionEditor editor(&document);
        editor.setTool(RegionEditor::Tool::Scissors);
        editor.setCrop(fp::CropBox{{1, 1, 1}, {5, 5, 5}});
        QVERIFY(editor.addCut({0, {{0, 0}, {5, 0}, {0, 5}}, false}));
        document.setVolume(QStringLiteral("b.mha"), cube(12));
        QVERIFY(!document.crop());
        QVERIFY(document.scissors().empty());
        QCOMPARE(editor.undoStack()->count(), 0);
        QCOMPARE(editor.tool(), RegionEditor::Tool::Navigate);
    }
};

}  // namespace fp::app::test

using fp::app::test::RegionEditorTest;
FP_APP_TEST(RegionEditorTest);

#include "region_editor_test.moc"
