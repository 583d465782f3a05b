#include "app/export_format_combo.h"

#include "app/export_controller.h"

namespace fp::app {

ExportFormatCombo::ExportFormatCombo(ExportController* exporter, QWidget* parent) : QComboBox(parent), m_exporter(exporter)
{
    setObjectName(QStringLiteral("exportFormatCombo"));
    addItem(QStringLiteral("STL"), static_cast<int>(ExportFormat::Stl));
    addItem(QStringLiteral("3MF"), static_cast<int>(ExportFormat::Threemf));
    setCurrentIndex(findData(static_cast<int>(exporter->format())));
    setToolTip(tr("STL: every slicer. 3MF: smaller, opens in PrusaSlicer, Cura and Bambu Studio with its size"));
    setAccessibleName(tr("File format"));
    connect(this, &QComboBox::activated, this, [this] { choose(static_cast<ExportFormat>(currentData().toInt())); });
}

void ExportFormatCombo::choose(ExportFormat format)
{
    setCurrentIndex(findData(static_cast<int>(format)));
    m_exporter->setFormat(format);
    emit formatChosen(format);
}

}  // namespace fp::app
