#pragma once
// The "Flat base" rows of the print preparation panel: on/off, which slices the cutting plane is parallel to
// (axial, coronal, sagittal), its depth (slider by slice and spin box in mm), "At crosshair", and which side is
// kept. The slice views hatch the side removed. Every change goes through the RegionEditor, so it can be undone.
#include <QWidget>

#include <optional>

#include "app/base_cut.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSlider;

namespace fp::app {

class RegionEditor;
class ScanDocument;

class BaseCutPanel : public QWidget {
    Q_OBJECT
public:
    explicit BaseCutPanel(RegionEditor* editor, QWidget* parent = nullptr);

    QCheckBox* enableBox() const { return m_enable; }
    QComboBox* axisCombo() const { return m_axis; }
    QSlider* depthSlider() const { return m_slider; }
    QDoubleSpinBox* depthSpin() const { return m_depth; }
    QPushButton* flipButton() const { return m_flip; }
    QPushButton* atCrosshairButton() const { return m_at_cursor; }

private:
    /// Merge key of depth steps: a slider drag or spin steps in a row are one undo step.
    static constexpr int kDepthMergeKey = 10;

    void onEnabled(bool on);
    void onAxisChosen();
    void onDepth(double depth_mm);
    void onFlip();
    void onAtCrosshair();
    void syncFromDocument();
    int currentAxis() const;

    RegionEditor* m_editor;
    ScanDocument* m_document;
    QCheckBox* m_enable = nullptr;
    QComboBox* m_axis = nullptr;
    QSlider* m_slider = nullptr;
    QDoubleSpinBox* m_depth = nullptr;
    QPushButton* m_flip = nullptr;
    QPushButton* m_at_cursor = nullptr;
    QLabel* m_hint = nullptr;
    std::optional<BaseCut> m_last;  // the cut switched off, so switching on again brings it back
};

}  // namespace fp::app
