#include "app/region_editor.h"

#include <QUndoCommand>

#include <algorithm>

#include "app/scan_document.h"
#include "core/error.h"

namespace fp::app {

// Restores one whole region (crop and cuts) on undo and the other on redo.
class RegionEditor::Command : public QUndoCommand {
public:
    Command(ScanDocument* document, const QString& text, Region before, Region after, int merge_key)
        : QUndoCommand(text), m_document(document), m_before(std::move(before)), m_after(std::move(after)),
          m_merge_key(merge_key)
    {
    }
    void undo() override { apply(m_before); }
    void redo() override { apply(m_after); }
    int id() const override { return m_merge_key >= 0 ? 1 : -1; }
    bool mergeWith(const QUndoCommand* other) override
    {
        const auto* next = static_cast<const Command*>(other);
        if (next->m_merge_key != m_merge_key) return false;
        m_after = next->m_after;
        return true;
    }

private:
    void apply(const Region& region)
    {
        m_document->setCrop(region.crop);
        m_document->setScissors(region.scissors);
        m_document->setBaseCut(region.base_cut);
    }

    ScanDocument* m_document;
    Region m_before;
    Region m_after;
    int m_merge_key;
};

RegionEditor::RegionEditor(ScanDocument* document, QObject* parent)
    : QObject(parent), m_document(document), m_stack(this)
{
    connect(document, &ScanDocument::volumeChanged, this, [this] {
        m_drag_start.reset();
        m_stack.clear();
        setTool(Tool::Navigate);
    });
}

void RegionEditor::setTool(Tool tool)
{
    if (tool == m_tool) return;
    m_tool = tool;
    emit toolChanged(m_tool);
}

void RegionEditor::setRemoveInside(bool remove_inside)
{
    if (remove_inside == m_remove_inside) return;
    m_remove_inside = remove_inside;
    emit removeInsideChanged(m_remove_inside);
}

RegionEditor::Region RegionEditor::region() const
{
    return {m_document->crop(), m_document->scissors(), m_document->baseCut()};
}

fp::CropBox RegionEditor::currentCrop() const
{
    if (m_document->crop()) return *m_document->crop();
    return m_document->hasVolume() ? fp::CropBox::whole(m_document->volume()->dims) : fp::CropBox{};
}

void RegionEditor::push(const QString& text, Region after, int merge_key)
{
    Region before = region();
    if (m_drag_start) before = *std::exchange(m_drag_start, std::nullopt);
    if (before.crop == after.crop && before.scissors == after.scissors && before.base_cut == after.base_cut) return;
    m_stack.push(new Command(m_document, text, std::move(before), std::move(after), merge_key));
}

void RegionEditor::setCrop(const fp::CropBox& crop, int merge_key)
{
    if (!m_document->hasVolume()) return;
    Region after = region();
    after.crop = ScanDocument::clampedCrop(crop, m_document->volume()->dims);
    push(tr("Crop box"), std::move(after), merge_key);
}

void RegionEditor::resetCrop()
{
    Region after = region();
    after.crop.reset();
    push(tr("Reset crop box"), std::move(after));
}

void RegionEditor::beginCropDrag()
{
    if (m_document->hasVolume()) m_drag_start = region();
}

void RegionEditor::dragCrop(const fp::CropBox& crop)
{
    if (m_drag_start) m_document->setCrop(crop);
}

void RegionEditor::endCropDrag()
{
    if (m_drag_start) push(tr("Drag crop box"), region());
}

bool RegionEditor::addCut(const fp::ScissorsCut& cut)
{
    if (!m_document->hasVolume()) return false;
    try {
        fp::validateScissorsCut(cut);
    } catch (const fp::Error&) {
        return false;
    }
    Region after = region();
    after.scissors.push_back(cut);
    push(cut.remove_inside ? tr("Scissors cut") : tr("Scissors keep"), std::move(after));
    return true;
}

void RegionEditor::clearCuts()
{
    Region after = region();
    after.scissors.clear();
    push(tr("Clear scissors cuts"), std::move(after));
}

void RegionEditor::setBaseCut(const std::optional<BaseCut>& cut, int merge_key)
{
    if (!m_document->hasVolume()) return;
    Region after = region();
    after.base_cut = cut;
    if (after.base_cut) {  // as the document will store it
        after.base_cut->depth_mm =
            std::clamp(after.base_cut->depth_mm, 0.0, baseCutMaxDepthMm(after.base_cut->axis, *m_document->volume()));
    }
    push(!cut ? tr("No flat base") : merge_key >= 0 ? tr("Move flat base") : tr("Flat base"), std::move(after), merge_key);
}

}  // namespace fp::app
