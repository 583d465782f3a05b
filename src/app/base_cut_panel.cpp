#include "app/base_cut_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>

#include <cmath>

#include "app/region_editor.h"
#include "app/scan_document.h"

namespace fp::app {

BaseCutPanel::BaseCutPanel(RegionEditor* editor, QWidget* parent)
    : QWidget(parent), m_editor(editor), m_document(editor->document())
{
    setObjectName(QStringLiteral("baseCutPanel"));
    auto* grid = new QGridLayout(this);
    grid->setContentsMargins(0, 4, 0, 0);
    grid->setHorizontalSpacing(4);
    grid->setVerticalSpacing(2);

    m_enable = new QCheckBox(tr("Flat base"), this);
    m_enable->setObjectName(QStringLiteral("baseCutCheck"));
    m_enable->setToolTip(tr("Cut the model flat so it stands on its base and the face needs no supports"));
    QFont bold = m_enable->font();
    bold.setBold(true);
    m_enable->setFont(bold);
    m_axis = new QComboBox(this);
    m_axis->setObjectName(QStringLiteral("baseCutAxis"));
    m_axis->addItem(tr("parallel to axial (z)"), 2);
    m_axis->addItem(tr("parallel to coronal (y)"), 1);
    m_axis->addItem(tr("parallel to sagittal (x)"), 0);
    m_axis->setAccessibleName(tr("Flat base: the slices the cut is parallel to"));
    m_axis->setToolTip(tr("The cut is a straight line in the other two views"));
    grid->addWidget(m_enable, 0, 0);
    grid->addWidget(m_axis, 0, 1, 1, 2);

    m_slider = new QSlider(Qt::Horizontal, this);
    m_slider->setObjectName(QStringLiteral("baseCutSlider"));
    m_slider->setAccessibleName(tr("Flat base: depth, by slice"));
    m_depth = new QDoubleSpinBox(this);
    m_depth->setObjectName(QStringLiteral("baseCutDepth"));
    m_depth->setDecimals(1);
    m_depth->setSuffix(tr(" mm"));
    m_depth->setKeyboardTracking(false);
    m_depth->setAccessibleName(tr("Flat base: depth in mm from the first slice"));
    m_depth->setToolTip(tr("Where the cut lies, in mm from the scan's first slice"));
    grid->addWidget(m_slider, 1, 0, 1, 2);
    grid->addWidget(m_depth, 1, 2);

    m_at_cursor = new QPushButton(tr("At crosshair"), this);
    m_at_cursor->setObjectName(QStringLiteral("baseCutAtCrosshair"));
    m_at_cursor->setToolTip(tr("Put the cut through the crosshair"));
    m_flip = new QPushButton(tr("Keep other side"), this);
    m_flip->setObjectName(QStringLiteral("baseCutFlip"));
    m_flip->setToolTip(tr("Remove the other side of the cut instead"));
    grid->addWidget(m_at_cursor, 2, 0);
    grid->addWidget(m_flip, 2, 1, 1, 2);

    m_hint = new QLabel(tr("The hatched side is removed; the cut is closed with a flat face the model stands on."), this);
    m_hint->setObjectName(QStringLiteral("baseCutHint"));
    m_hint->setWordWrap(true);
    grid->addWidget(m_hint, 3, 0, 1, 3);
    grid->setColumnStretch(1, 1);

    connect(m_enable, &QCheckBox::toggled, this, &BaseCutPanel::onEnabled);
    connect(m_axis, &QComboBox::activated, this, &BaseCutPanel::onAxisChosen);
    connect(m_slider, &QSlider::valueChanged, this, [this](int slice) {
        if (const auto& cut = m_document->baseCut())
            onDepth(slice * m_document->volume()->spacing[static_cast<size_t>(cut->axis)]);
    });
    connect(m_depth, &QDoubleSpinBox::valueChanged, this, &BaseCutPanel::onDepth);
    connect(m_flip, &QPushButton::clicked, this, &BaseCutPanel::onFlip);
    connect(m_at_cursor, &QPushButton::clicked, this, &BaseCutPanel::onAtCrosshair);
    connect(m_document, &ScanDocument::volumeChanged, this, [this] {
        m_last.reset();
        syncFromDocument();
    });
    connect(m_document, &ScanDocument::baseCutChanged, this, &BaseCutPanel::syncFromDocument);
    syncFromDocument();
}

int BaseCutPanel::currentAxis() const { return m_axis->currentData().toInt(); }

void BaseCutPanel::onEnabled(bool on)
{
    if (!m_document->hasVolume()) return;
    if (!on) {
        m_last = m_document->baseCut();
        m_editor->setBaseCut(std::nullopt);
        return;
    }
    const auto mask = m_document->printMask();
    m_editor->setBaseCut(m_last ? *m_last : defaultBaseCut(currentAxis(), *m_document->volume(), mask.get()));
}

void BaseCutPanel::onAxisChosen()
{
    const auto& cut = m_document->baseCut();
    if (!cut || cut->axis == currentAxis()) return;
    const auto mask = m_document->printMask();
    BaseCut next = defaultBaseCut(currentAxis(), *m_document->volume(), mask.get());
    next.keep_upper = cut->keep_upper;
    m_editor->setBaseCut(next);
}

void BaseCutPanel::onDepth(double depth_mm)
{
    std::optional<BaseCut> cut = m_document->baseCut();
    if (!cut || std::abs(cut->depth_mm - depth_mm) < 1e-9) return;
    cut->depth_mm = depth_mm;
    m_editor->setBaseCut(cut, kDepthMergeKey);
}

void BaseCutPanel::onFlip()
{
    std::optional<BaseCut> cut = m_document->baseCut();
    if (!cut) return;
    cut->keep_upper = !cut->keep_upper;
    m_editor->setBaseCut(cut);
}

void BaseCutPanel::onAtCrosshair()
{
    std::optional<BaseCut> cut = m_document->baseCut();
    if (!cut) return;
    cut->depth_mm = m_document->cursor()[cut->axis] * m_document->volume()->spacing[static_cast<size_t>(cut->axis)];
    m_editor->setBaseCut(cut);
}

void BaseCutPanel::syncFromDocument()
{
    const bool has_volume = m_document->hasVolume();
    const std::optional<BaseCut>& cut = m_document->baseCut();
    const QSignalBlocker block_enable(m_enable), block_axis(m_axis), block_slider(m_slider), block_depth(m_depth);
    m_enable->setEnabled(has_volume);
    m_enable->setChecked(cut.has_value());
    for (QWidget* w : std::initializer_list<QWidget*>{m_axis, m_slider, m_depth, m_flip, m_at_cursor, m_hint})
        w->setEnabled(has_volume && cut.has_value());
    if (!has_volume) return;
    const fp::Volume& volume = *m_document->volume();
    const int axis = cut ? cut->axis : currentAxis();
    m_axis->setCurrentIndex(m_axis->findData(axis));
    const double spacing = volume.spacing[static_cast<size_t>(axis)];
    m_slider->setRange(0, static_cast<int>(volume.dims[axis] - 1));
    m_depth->setRange(0.0, baseCutMaxDepthMm(axis, volume));
    m_depth->setSingleStep(spacing);
    if (!cut) return;
    m_slider->setValue(static_cast<int>(std::lround(cut->depth_mm / spacing)));
    m_depth->setValue(cut->depth_mm);
    m_flip->setToolTip(cut->keep_upper ? tr("Now keeps the slices after the cut; click to keep those before it")
                                       : tr("Now keeps the slices before the cut; click to keep those after it"));
}

}  // namespace fp::app
