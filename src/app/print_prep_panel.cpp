#include "app/print_prep_panel.h"

#include <QButtonGroup>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QRadioButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QVBoxLayout>

#include "app/base_cut_panel.h"
#include "app/print_size.h"
#include "app/region_editor.h"
#include "app/scan_document.h"

namespace fp::app {
namespace {

const char* const kAxisLetters[] = {"x", "y", "z"};

QSpinBox* makeIndexSpin(QWidget* parent, const QString& name)
{
    auto* spin = new QSpinBox(parent);
    spin->setObjectName(name);
    spin->setKeyboardTracking(false);  // one step when the typed number is committed, not one per digit
    spin->setAccelerated(true);
    return spin;
}

}  // namespace

PrintPrepPanel::PrintPrepPanel(RegionEditor* editor, QWidget* parent)
    : QGroupBox(tr("Print preparation"), parent), m_editor(editor), m_document(editor->document())
{
    setObjectName(QStringLiteral("printPrepPanel"));
    auto* layout = new QVBoxLayout(this);
    layout->setSpacing(4);
    buildCropRows();
    buildScissorsRows();
    buildSizeRows();
    m_base_cut = new BaseCutPanel(m_editor, this);
    layout->addWidget(m_base_cut);
    connect(m_document, &ScanDocument::volumeChanged, this, &PrintPrepPanel::syncFromDocument);
    connect(m_document, &ScanDocument::regionChanged, this, &PrintPrepPanel::syncFromDocument);
    connect(m_editor, &RegionEditor::toolChanged, this, &PrintPrepPanel::syncFromDocument);
    syncFromDocument();
}

void PrintPrepPanel::buildCropRows()
{
    auto* row = new QHBoxLayout;
    m_crop_summary = new QLabel(this);
    m_crop_summary->setObjectName(QStringLiteral("cropSummary"));
    m_crop_summary->setToolTip(tr("The voxels kept, by index, inclusive; or drag the box's edges in a slice view"));
    m_reset_crop = new QPushButton(tr("Whole scan"), this);
    m_reset_crop->setObjectName(QStringLiteral("resetCropButton"));
    m_reset_crop->setToolTip(tr("Back to the whole scan (no crop)"));
    row->addWidget(m_crop_summary, 1);
    row->addWidget(m_reset_crop);
    static_cast<QVBoxLayout*>(layout())->addLayout(row);

    auto* grid = new QGridLayout;
    grid->setHorizontalSpacing(4);
    grid->setVerticalSpacing(2);
    grid->addWidget(new QLabel(tr("from"), this), 1, 0);
    grid->addWidget(new QLabel(tr("to"), this), 2, 0);
    for (int a = 0; a < 3; ++a) {
        const QString letter = QLatin1String(kAxisLetters[a]);
        auto* header = new QLabel(letter, this);
        header->setAlignment(Qt::AlignCenter);
        grid->addWidget(header, 0, a + 1);
        QSpinBox*& first = m_first[static_cast<size_t>(a)];
        QSpinBox*& last = m_last[static_cast<size_t>(a)];
        first = makeIndexSpin(this, QStringLiteral("cropFirst") + letter.toUpper());
        last = makeIndexSpin(this, QStringLiteral("cropLast") + letter.toUpper());
        first->setToolTip(tr("First %1 index kept").arg(letter));
        last->setToolTip(tr("Last %1 index kept").arg(letter));
        first->setAccessibleName(tr("Crop box: first %1 slice kept").arg(letter));
        last->setAccessibleName(tr("Crop box: last %1 slice kept").arg(letter));
        grid->addWidget(first, 1, a + 1);
        grid->addWidget(last, 2, a + 1);
        grid->setColumnStretch(a + 1, 1);
        connect(first, &QSpinBox::valueChanged, this, [this, a] { onSpinChanged(2 * a); });
        connect(last, &QSpinBox::valueChanged, this, [this, a] { onSpinChanged(2 * a + 1); });
    }
    static_cast<QVBoxLayout*>(layout())->addLayout(grid);
    connect(m_reset_crop, &QPushButton::clicked, m_editor, &RegionEditor::resetCrop);
}

void PrintPrepPanel::buildScissorsRows()
{
    auto* row = new QHBoxLayout;
    m_scissors = new QPushButton(tr("✂ Scissors"), this);
    m_scissors->setObjectName(QStringLiteral("scissorsButton"));
    m_scissors->setCheckable(true);
    m_scissors->setToolTip(tr("Draw a closed outline in a slice view to cut through the whole scan along that view"));
    m_remove_inside = new QRadioButton(tr("cut inside"), this);
    m_remove_inside->setObjectName(QStringLiteral("removeInsideRadio"));
    m_keep_inside = new QRadioButton(tr("keep inside"), this);
    m_keep_inside->setObjectName(QStringLiteral("keepInsideRadio"));
    auto* group = new QButtonGroup(this);
    group->addButton(m_remove_inside);
    group->addButton(m_keep_inside);
    row->addWidget(m_scissors);
    row->addWidget(m_remove_inside);
    row->addWidget(m_keep_inside);
    static_cast<QVBoxLayout*>(layout())->addLayout(row);
    auto* hint = new QLabel(tr("Click points in a slice view; double-click or Enter closes the outline, Backspace "
                               "removes a point, Esc cancels. Undo: Ctrl+Z."),
                            this);
    hint->setWordWrap(true);
    hint->setObjectName(QStringLiteral("scissorsHint"));
    hint->hide();  // shown while the tool is on
    m_scissors_hint = hint;
    layout()->addWidget(hint);
    auto* count_row = new QHBoxLayout;
    m_cut_count = new QLabel(this);
    m_cut_count->setObjectName(QStringLiteral("cutCountLabel"));
    m_clear_cuts = new QPushButton(tr("Clear cuts"), this);
    m_clear_cuts->setObjectName(QStringLiteral("clearCutsButton"));
    count_row->addWidget(m_cut_count, 1);
    count_row->addWidget(m_clear_cuts);
    static_cast<QVBoxLayout*>(layout())->addLayout(count_row);

    connect(m_scissors, &QPushButton::toggled, m_editor, [this](bool on) {
        m_editor->setTool(on ? RegionEditor::Tool::Scissors : RegionEditor::Tool::Navigate);
    });
    connect(m_remove_inside, &QRadioButton::toggled, m_editor, &RegionEditor::setRemoveInside);
    connect(m_editor, &RegionEditor::removeInsideChanged, this, [this](bool remove) {
        (remove ? m_remove_inside : m_keep_inside)->setChecked(true);
    });
    connect(m_clear_cuts, &QPushButton::clicked, m_editor, &RegionEditor::clearCuts);
    (m_editor->removeInside() ? m_remove_inside : m_keep_inside)->setChecked(true);
}

void PrintPrepPanel::buildSizeRows()
{
    auto* row = new QHBoxLayout;
    m_size_mode = new QComboBox(this);
    m_size_mode->setObjectName(QStringLiteral("printSizeMode"));
    m_size_mode->addItem(tr("Scan size"), static_cast<int>(PrintSize::Mode::ScanSize));
    m_size_mode->addItem(tr("Longest side"), static_cast<int>(PrintSize::Mode::LongestSideMm));
    m_size_mode->addItem(tr("Scale"), static_cast<int>(PrintSize::Mode::Percent));
    m_size_value = new QDoubleSpinBox(this);
    m_size_value->setObjectName(QStringLiteral("printSizeValue"));
    m_size_value->setDecimals(0);
    m_size_mode->setAccessibleName(tr("Print size: how it is chosen"));
    m_size_value->setAccessibleName(tr("Print size: longest side in mm, or scale in percent"));
    m_size_value->setKeyboardTracking(false);
    auto* label = new QLabel(tr("<b>Print size</b>"), this);
    row->addWidget(label);
    row->addWidget(m_size_mode, 1);
    row->addWidget(m_size_value, 1);
    static_cast<QVBoxLayout*>(layout())->addLayout(row);
    m_printed_size = new QLabel(this);
    m_printed_size->setObjectName(QStringLiteral("printedSizeLabel"));
    m_printed_size->setWordWrap(true);
    layout()->addWidget(m_printed_size);
    connect(m_size_mode, &QComboBox::activated, this, &PrintPrepPanel::onSizeChosen);
    connect(m_size_value, &QDoubleSpinBox::valueChanged, this, &PrintPrepPanel::onSizeChosen);
    connect(m_document, &ScanDocument::printMaskChanged, this, &PrintPrepPanel::showPrintedSize);
    connect(m_document, &ScanDocument::printSizeChanged, this, &PrintPrepPanel::showPrintedSize);
    showPrintedSize();
}

void PrintPrepPanel::onSizeChosen()
{
    PrintSize size;
    size.mode = static_cast<PrintSize::Mode>(m_size_mode->currentData().toInt());
    if (size.mode != m_document->printSize().mode) {  // a new mode starts from its usual value
        size.value = size.mode == PrintSize::Mode::LongestSideMm ? 80.0 : 100.0;
    } else {
        size.value = m_size_value->value();
    }
    m_document->setPrintSize(size);
}

void PrintPrepPanel::showPrintedSize()
{
    const PrintSize& size = m_document->printSize();
    {
        const QSignalBlocker block_mode(m_size_mode);
        const QSignalBlocker block_value(m_size_value);
        m_size_mode->setCurrentIndex(m_size_mode->findData(static_cast<int>(size.mode)));
        const bool mm = size.mode == PrintSize::Mode::LongestSideMm;
        m_size_value->setEnabled(size.mode != PrintSize::Mode::ScanSize);
        m_size_value->setRange(mm ? kMinLongestSideMm : kMinPercent, mm ? kMaxLongestSideMm : kMaxPercent);
        m_size_value->setSuffix(mm ? tr(" mm") : tr(" %"));
        m_size_value->setValue(size.mode == PrintSize::Mode::ScanSize ? 100.0 : size.value);
    }
    const auto mask = m_document->printMask();
    const auto model = mask ? modelSizeMm(*mask, m_document->volume()->spacing) : std::nullopt;
    if (!model) {
        m_printed_size->setText(m_document->hasVolume() ? tr("Printed size: waiting for what will print…") : QString());
        return;
    }
    const double scale = printScale(size, *model);
    QString text = tr("Prints at about %1 × %2 × %3 mm (%4 %)")
                       .arg((*model)[0] * scale, 0, 'f', 1)
                       .arg((*model)[1] * scale, 0, 'f', 1)
                       .arg((*model)[2] * scale, 0, 'f', 1)
                       .arg(scale * 100.0, 0, 'f', 0);
    m_printed_size->setText(text);
}

void PrintPrepPanel::syncFromDocument()
{
    const bool has_volume = m_document->hasVolume();
    setEnabled(has_volume);
    const fp::CropBox box = m_editor->currentCrop();
    for (int a = 0; a < 3; ++a) {
        const int top = has_volume ? static_cast<int>(m_document->volume()->dims[a]) - 1 : 0;
        for (QSpinBox* spin : {m_first[static_cast<size_t>(a)], m_last[static_cast<size_t>(a)]}) {
            const QSignalBlocker block(spin);
            spin->setRange(0, top);
        }
        const QSignalBlocker block_first(m_first[static_cast<size_t>(a)]);
        const QSignalBlocker block_last(m_last[static_cast<size_t>(a)]);
        m_first[static_cast<size_t>(a)]->setValue(static_cast<int>(box.first[a]));
        m_last[static_cast<size_t>(a)]->setValue(static_cast<int>(box.last[a]));
    }
    const bool cropped = m_document->crop().has_value();
    m_reset_crop->setEnabled(cropped);
    if (!has_volume) {
        m_crop_summary->clear();
    } else {
        const auto& spacing = m_document->volume()->spacing;
        auto extent = [&](int a) { return static_cast<double>(box.last[a] - box.first[a] + 1) * spacing[a]; };
        m_crop_summary->setText(cropped ? tr("<b>Crop box</b> %1 × %2 × %3 mm")
                                              .arg(extent(0), 0, 'f', 1)
                                              .arg(extent(1), 0, 'f', 1)
                                              .arg(extent(2), 0, 'f', 1)
                                        : tr("<b>Crop box</b> whole scan"));
    }
    const int cuts = static_cast<int>(m_document->scissors().size());
    m_cut_count->setText(cuts == 0   ? tr("No scissors cuts")
                         : cuts == 1 ? tr("1 scissors cut")
                                     : tr("%1 scissors cuts").arg(cuts));
    m_clear_cuts->setEnabled(cuts > 0);
    const QSignalBlocker block(m_scissors);
    m_scissors->setChecked(m_editor->tool() == RegionEditor::Tool::Scissors);
    m_scissors_hint->setVisible(m_editor->tool() == RegionEditor::Tool::Scissors);
}

void PrintPrepPanel::onSpinChanged(int merge_key)
{
    fp::CropBox box;
    for (int a = 0; a < 3; ++a) {
        box.first[a] = m_first[static_cast<size_t>(a)]->value();
        box.last[a] = std::max(m_last[static_cast<size_t>(a)]->value(), m_first[static_cast<size_t>(a)]->value());
    }
    m_editor->setCrop(box, merge_key);
    syncFromDocument();  // a first index past the last pushes the last along
}

}  // namespace fp::app
