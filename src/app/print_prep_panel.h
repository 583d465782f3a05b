#pragma once
// The "Print preparation" panel: the crop box typed as voxel ranges (kept in step with faces dragged in the
// slice views), Reset, and the scissors tool: on/off, whether a cut removes the inside or keeps only the
// inside, how many cuts there are, Clear. Every change goes through the RegionEditor, so it can be undone.
// Below them the print size (scan size, longest side in mm, or percent) with the printed dimensions of what
// will print, updated whenever the print mask is; then the flat base (BaseCutPanel).
#include <QGroupBox>

#include <array>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QRadioButton;
class QSpinBox;

namespace fp::app {

class BaseCutPanel;
class RegionEditor;
class ScanDocument;

class PrintPrepPanel : public QGroupBox {
    Q_OBJECT
public:
    PrintPrepPanel(RegionEditor* editor, QWidget* parent = nullptr);

    /// The spin boxes of one axis (0 x, 1 y, 2 z): its first and last kept voxel index.
    QSpinBox* firstSpin(int axis) const { return m_first[static_cast<size_t>(axis)]; }
    QSpinBox* lastSpin(int axis) const { return m_last[static_cast<size_t>(axis)]; }
    QPushButton* scissorsButton() const { return m_scissors; }
    BaseCutPanel* baseCutPanel() const { return m_base_cut; }

private:
    void buildCropRows();
    void buildScissorsRows();
    void buildSizeRows();
    void onSizeChosen();
    void showPrintedSize();
    void syncFromDocument();
    void onSpinChanged(int merge_key);

    RegionEditor* m_editor;
    ScanDocument* m_document;
    std::array<QSpinBox*, 3> m_first{};
    std::array<QSpinBox*, 3> m_last{};
    QLabel* m_crop_summary = nullptr;
    QPushButton* m_reset_crop = nullptr;
    QPushButton* m_scissors = nullptr;
    QRadioButton* m_remove_inside = nullptr;
    QRadioButton* m_keep_inside = nullptr;
    QLabel* m_cut_count = nullptr;
    QLabel* m_scissors_hint = nullptr;
    QPushButton* m_clear_cuts = nullptr;
    QComboBox* m_size_mode = nullptr;
    QDoubleSpinBox* m_size_value = nullptr;
    QLabel* m_printed_size = nullptr;
    BaseCutPanel* m_base_cut = nullptr;
};

}  // namespace fp::app
