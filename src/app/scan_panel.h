#pragma once
// The "Scan" panel above the threshold: for a DICOM folder or archive holding several series, which one is shown;
// for an enhanced multi-frame DICOM file holding several volumes, which one; for a 4D file, which of its volumes is shown ("Volume 3 of 12") and how
// many consecutive ones are averaged; the speckle filter (Off, median 3×3×3 or 5×5×5, Gaussian with σ in mm);
// the progress of re-reading or filtering with Cancel; and what the reader chose (e.g. which DICOM series of a
// folder was opened, and the others). Every choice goes through the VoxelSource.
#include <QGroupBox>

class QComboBox;
class QDoubleSpinBox;
class QGridLayout;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QWidget;

namespace fp::app {

class VoxelSource;

class ScanPanel : public QGroupBox {
    Q_OBJECT
public:
    explicit ScanPanel(VoxelSource* source, QWidget* parent = nullptr);

    /// The series of a DICOM folder or archive (the reader's description of each); hidden for one.
    QComboBox* seriesCombo() const { return m_series; }
    /// The volumes of an enhanced multi-frame DICOM file; hidden for one.
    QComboBox* volumeCombo() const { return m_volume; }
    QSpinBox* frameSpin() const { return m_frame; }
    QSpinBox* averageSpin() const { return m_average; }
    QComboBox* filterCombo() const { return m_filter; }
    QDoubleSpinBox* sigmaSpin() const { return m_sigma; }
    QPushButton* cancelButton() const { return m_cancel; }
    QLabel* notesLabel() const { return m_notes; }
    /// What the document shows, for the status bar: "Volume 3 of 12; speckle filter: median 3×3×3", "Series 2 (MR),
    /// 40 slices (2 of 3 series); speckle filter: off (the scan as read)".
    QString shownText() const;
    /// The frame rows (hidden for files with one volume).
    QWidget* frameRows() const { return m_frame_rows; }

private:
    void buildChoiceRows();
    QLabel* addChoiceRow(int row, const QString& label, QComboBox* combo);
    void buildFrameRows();
    void buildFilterRow();
    void buildBusyRow();
    void onFilterChosen();
    void syncFromSource();
    void syncChoices();
    void showNotes();

    VoxelSource* m_source;
    QGridLayout* m_grid = nullptr;
    QLabel* m_series_label = nullptr;
    QComboBox* m_series = nullptr;
    QLabel* m_volume_label = nullptr;
    QComboBox* m_volume = nullptr;
    QWidget* m_frame_rows = nullptr;
    QSpinBox* m_frame = nullptr;
    QLabel* m_frame_count = nullptr;
    QSpinBox* m_average = nullptr;
    QComboBox* m_filter = nullptr;
    QDoubleSpinBox* m_sigma = nullptr;
    QWidget* m_busy_row = nullptr;
    QProgressBar* m_progress = nullptr;
    QPushButton* m_cancel = nullptr;
    QLabel* m_notes = nullptr;
};

}  // namespace fp::app
