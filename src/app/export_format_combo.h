#pragma once
// The file format next to Export: STL (every slicer) or 3MF (smaller; PrusaSlicer, Cura and Bambu Studio open
// it with its size and name). Sets the ExportController's format when chosen.
#include <QComboBox>

#include "app/export_naming.h"

namespace fp::app {

class ExportController;

class ExportFormatCombo : public QComboBox {
    Q_OBJECT
public:
    explicit ExportFormatCombo(ExportController* exporter, QWidget* parent = nullptr);

    /// Shows format and sets it on the exporter (File → Export 3MF chooses 3MF this way).
    void choose(ExportFormat format);

signals:
    void formatChosen(fp::app::ExportFormat format);

private:
    ExportController* m_exporter;
};

}  // namespace fp::app
