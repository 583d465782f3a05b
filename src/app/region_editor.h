#pragma once
// The undoable edits of the print region: the crop box (dragged in a slice view or typed in the print
// preparation panel), the scissors cuts (drawn in a slice view) and the flat base (chosen in the panel). Each edit is one step on a QUndoStack
// (Edit → Undo / Redo); a face drag is one step however far it moves, and repeated steps of one spin box merge.
// Also holds which tool the slice views' left button uses. The stack is cleared when a new scan is loaded.
#include <QObject>
#include <QUndoStack>

#include <optional>
#include <vector>

#include "app/base_cut.h"
#include "core/segmentation/crop_mask.h"

namespace fp::app {

class ScanDocument;

class RegionEditor : public QObject {
    Q_OBJECT
public:
    /// What a left click in a slice view does: move the crosshair (and drag crop faces), or add a scissors point.
    enum class Tool { Navigate, Scissors };

    explicit RegionEditor(ScanDocument* document, QObject* parent = nullptr);

    ScanDocument* document() const { return m_document; }
    QUndoStack* undoStack() { return &m_stack; }

    Tool tool() const { return m_tool; }
    void setTool(Tool tool);
    /// Whether a new cut removes the voxels inside its polygon (true) or keeps only those inside (false).
    bool removeInside() const { return m_remove_inside; }
    void setRemoveInside(bool remove_inside);

    /// The box a crop edit starts from: the document's box, or the whole volume when it has none.
    fp::CropBox currentCrop() const;
    /// Sets the crop box as one undo step; steps with the same merge_key >= 0 in a row merge into one.
    void setCrop(const fp::CropBox& crop, int merge_key = -1);
    /// Back to the whole volume (one undo step).
    void resetCrop();
    /// A face drag: the document follows every dragCrop(); endCropDrag() records one undo step.
    void beginCropDrag();
    void dragCrop(const fp::CropBox& crop);
    void endCropDrag();
    bool draggingCrop() const { return m_drag_start.has_value(); }

    /// Adds a cut (one undo step). Ignores a polygon that fp::validateScissorsCut() refuses and returns false.
    bool addCut(const fp::ScissorsCut& cut);
    /// Removes every cut (one undo step).
    void clearCuts();
    /// Sets or removes the flat base (one undo step; steps with the same merge_key >= 0 in a row merge).
    void setBaseCut(const std::optional<BaseCut>& cut, int merge_key = -1);

signals:
    void toolChanged(fp::app::RegionEditor::Tool tool);
    void removeInsideChanged(bool remove_inside);

private:
    struct Region {
        std::optional<fp::CropBox> crop;
        std::vector<fp::ScissorsCut> scissors;
        std::optional<BaseCut> base_cut;
    };
    class Command;
    Region region() const;
    void push(const QString& text, Region after, int merge_key = -1);

    ScanDocument* m_document;
    QUndoStack m_stack;
    Tool m_tool = Tool::Navigate;
    bool m_remove_inside = true;
    std::optional<Region> m_drag_start;
};

}  // namespace fp::app
