#include "app/scan_panel.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QVBoxLayout>

#include "app/background_task.h"
#include "app/voxel_source.h"

namespace fp::app {
namespace {

// The reader's notes shown in the panel; the rest are in its tooltip. The DICOM reader puts the series it
// read and the others in the folder first.
constexpr int kNotesShown = 2;

// Wide enough for "Series 12 (US), 240 slices" without widening the side panel; the list shows the whole lines.
constexpr int kChoiceCharacters = 18;

// The rows of the panel's grid, top down.
constexpr int kSeriesRow = 0;
constexpr int kVolumeRow = 1;
constexpr int kFrameRow = 2;
constexpr int kFilterRow = 3;
constexpr int kSigmaRow = 4;

// A reader's line for a choice as the combo shows it: capitalised, without the trailing ", UID …" (in the tooltip).
QString choiceText(const QString& line)
{
    QString text = line;
    if (const qsizetype uid = text.lastIndexOf(QLatin1String(", UID ")); uid > 0) text.truncate(uid);
    if (!text.isEmpty()) text[0] = text[0].toUpper();
    return text;
}

// Lists choices in combo (whole lines in the tooltips) with the one asked for, `wanted`, selected; the combo's
// tooltip is its line and the hint.
void fillChoices(QComboBox* combo, const fp::ChoiceList& choices, int64_t wanted, const QString& hint)
{
    const QSignalBlocker block(combo);
    QStringList lines;
    for (const std::string& line : choices.options) lines << QString::fromStdString(line);
    QStringList listed;
    for (int i = 0; i < combo->count(); ++i) listed << combo->itemData(i, Qt::ToolTipRole).toString();
    if (listed != lines) {
        combo->clear();
        for (const QString& line : lines) {
            combo->addItem(choiceText(line));
            combo->setItemData(combo->count() - 1, line, Qt::ToolTipRole);
        }
    }
    combo->setCurrentIndex(static_cast<int>(wanted));  // -1 (the reader's default, being read): none selected
    combo->setToolTip(combo->currentIndex() >= 0 ? lines[combo->currentIndex()] + QLatin1Char('\n') + hint : hint);
}

QLabel* makeBuddyLabel(const QString& text, QWidget* buddy, QWidget* parent)
{
    auto* label = new QLabel(text, parent);
    label->setBuddy(buddy);
    return label;
}

}  // namespace

ScanPanel::ScanPanel(VoxelSource* source, QWidget* parent) : QGroupBox(tr("Scan"), parent), m_source(source)
{
    setObjectName(QStringLiteral("scanPanel"));
    auto* layout = new QVBoxLayout(this);
    layout->setSpacing(4);
    m_grid = new QGridLayout;  // the combos line up under one another
    m_grid->setHorizontalSpacing(6);
    m_grid->setVerticalSpacing(2);
    m_grid->setColumnStretch(1, 1);
    layout->addLayout(m_grid);
    buildChoiceRows();
    buildFrameRows();
    buildFilterRow();
    buildBusyRow();
    m_notes = new QLabel(this);
    m_notes->setObjectName(QStringLiteral("readerNotesLabel"));
    m_notes->setWordWrap(true);
    m_notes->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(m_notes);
    connect(m_source, &VoxelSource::changed, this, &ScanPanel::syncFromSource);
    connect(m_source, &VoxelSource::busyChanged, this, &ScanPanel::syncFromSource);
    connect(m_source->task(), &BackgroundTask::progressed, this, [this](const QString& stage, double fraction) {
        m_progress->setFormat(stage == QLatin1String("filter") ? tr("Filtering %p%") : tr("Reading %p%"));
        m_progress->setValue(static_cast<int>(fraction * 1000));
    });
    syncFromSource();
}

void ScanPanel::buildChoiceRows()
{
    m_series = new QComboBox(this);
    m_series->setObjectName(QStringLiteral("seriesCombo"));
    m_series->setAccessibleName(tr("Series shown of the DICOM folder"));
    m_series_label = addChoiceRow(kSeriesRow, tr("Se&ries"), m_series);
    m_volume = new QComboBox(this);
    m_volume->setObjectName(QStringLiteral("dicomVolumeCombo"));
    m_volume->setAccessibleName(tr("Volume shown of the DICOM file"));
    m_volume_label = addChoiceRow(kVolumeRow, tr("Vo&lume"), m_volume);
    connect(m_series, &QComboBox::currentIndexChanged, this, [this](int index) { m_source->setSeries(index); });
    connect(m_volume, &QComboBox::currentIndexChanged, this, [this](int index) { m_source->setVolume(index); });
}

QLabel* ScanPanel::addChoiceRow(int row, const QString& label, QComboBox* combo)
{
    combo->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    combo->setMinimumContentsLength(kChoiceCharacters);
    QLabel* buddy = makeBuddyLabel(label, combo, this);
    m_grid->addWidget(buddy, row, 0);
    m_grid->addWidget(combo, row, 1);
    return buddy;
}

void ScanPanel::buildFrameRows()
{
    m_frame_rows = new QWidget(this);
    m_frame_rows->setObjectName(QStringLiteral("frameRows"));
    auto* grid = new QGridLayout(m_frame_rows);
    grid->setContentsMargins(0, 0, 0, 0);
    grid->setHorizontalSpacing(6);
    grid->setVerticalSpacing(2);
    m_frame = new QSpinBox(m_frame_rows);
    m_frame->setObjectName(QStringLiteral("frameSpin"));
    m_frame->setKeyboardTracking(false);  // one read when the typed number is committed, not one per digit
    m_frame->setToolTip(tr("This file holds a 4D scan: several volumes, one after another in time. Choose the one "
                           "where the face is clearest."));
    m_frame->setAccessibleName(tr("Volume shown of the 4D scan"));
    m_frame_count = new QLabel(m_frame_rows);
    m_frame_count->setObjectName(QStringLiteral("frameCountLabel"));
    m_average = new QSpinBox(m_frame_rows);
    m_average->setObjectName(QStringLiteral("averageSpin"));
    m_average->setKeyboardTracking(false);
    m_average->setMinimum(1);
    m_average->setSpecialValueText(tr("off"));
    m_average->setSuffix(tr(" volumes"));
    m_average->setToolTip(tr("Averages this many consecutive volumes: less speckle, but blurred where the baby "
                             "moved between them"));
    m_average->setAccessibleName(tr("Volumes averaged"));
    grid->addWidget(makeBuddyLabel(tr("Vol&ume"), m_frame, m_frame_rows), 0, 0);
    grid->addWidget(m_frame, 0, 1);
    grid->addWidget(m_frame_count, 0, 2);
    grid->addWidget(makeBuddyLabel(tr("Avera&ge"), m_average, m_frame_rows), 1, 0);
    grid->addWidget(m_average, 1, 1, 1, 2);
    grid->setColumnStretch(2, 1);
    m_grid->addWidget(m_frame_rows, kFrameRow, 0, 1, 2);
    auto choose = [this] { m_source->setFrame(m_frame->value() - 1, m_average->value()); };
    connect(m_frame, &QSpinBox::valueChanged, this, choose);
    connect(m_average, &QSpinBox::valueChanged, this, choose);
}

void ScanPanel::buildFilterRow()
{
    m_filter = new QComboBox(this);
    m_filter->setObjectName(QStringLiteral("speckleFilterCombo"));
    m_filter->addItem(tr("Off"), static_cast<int>(fp::SpeckleFilterKind::None));
    m_filter->addItem(tr("Median 3×3×3"), static_cast<int>(fp::SpeckleFilterKind::Median3));
    m_filter->addItem(tr("Median 5×5×5"), static_cast<int>(fp::SpeckleFilterKind::Median5));
    m_filter->addItem(tr("Gaussian"), static_cast<int>(fp::SpeckleFilterKind::Gaussian));
    m_filter->setToolTip(tr("Smooths the speckle of the ultrasound before the threshold. Median keeps edges sharp "
                            "(5×5×5 is stronger); Gaussian blurs by σ millimetres."));
    m_filter->setAccessibleName(tr("Speckle filter"));
    m_sigma = new QDoubleSpinBox(this);
    m_sigma->setObjectName(QStringLiteral("sigmaSpin"));
    m_sigma->setKeyboardTracking(false);
    m_sigma->setRange(0.1, fp::kMaxGaussianSigmaMm);
    m_sigma->setSingleStep(0.1);
    m_sigma->setDecimals(1);
    m_sigma->setValue(1.0);
    m_sigma->setPrefix(QStringLiteral("σ "));
    m_sigma->setSuffix(tr(" mm"));
    m_sigma->setToolTip(tr("How far the Gaussian blurs, in millimetres"));
    m_sigma->setAccessibleName(tr("Gaussian filter width σ in millimetres"));
    m_grid->addWidget(makeBuddyLabel(tr("Speckle fil&ter"), m_filter, this), kFilterRow, 0);
    m_grid->addWidget(m_filter, kFilterRow, 1);
    m_grid->addWidget(m_sigma, kSigmaRow, 1);  // under the kind, so the panel is no wider with it
    connect(m_filter, &QComboBox::currentIndexChanged, this, &ScanPanel::onFilterChosen);
    connect(m_sigma, &QDoubleSpinBox::valueChanged, this, &ScanPanel::onFilterChosen);
}

void ScanPanel::buildBusyRow()
{
    m_busy_row = new QWidget(this);
    auto* row = new QHBoxLayout(m_busy_row);
    row->setContentsMargins(0, 0, 0, 0);
    m_progress = new QProgressBar(m_busy_row);
    m_progress->setObjectName(QStringLiteral("voxelProgress"));
    m_progress->setRange(0, 1000);
    m_progress->setAccessibleName(tr("Progress of reading or filtering the scan"));
    m_cancel = new QPushButton(tr("Cancel"), m_busy_row);
    m_cancel->setObjectName(QStringLiteral("voxelCancelButton"));
    m_cancel->setToolTip(tr("Stop; the scan stays as it is shown"));
    row->addWidget(m_progress, 1);
    row->addWidget(m_cancel);
    static_cast<QVBoxLayout*>(layout())->addWidget(m_busy_row);
    connect(m_cancel, &QPushButton::clicked, m_source, &VoxelSource::cancel);
}

void ScanPanel::onFilterChosen()
{
    fp::SpeckleFilter filter;
    filter.kind = static_cast<fp::SpeckleFilterKind>(m_filter->currentData().toInt());
    filter.sigma_mm = m_sigma->value();
    m_sigma->setVisible(filter.kind == fp::SpeckleFilterKind::Gaussian);
    m_source->setFilter(filter);
}

void ScanPanel::syncFromSource()
{
    setEnabled(m_source->original() != nullptr);  // nothing to filter before a scan is open
    syncChoices();
    const int64_t count = m_source->frameCount();
    m_frame_rows->setVisible(count > 1);
    {
        const QSignalBlocker block_frame(m_frame), block_average(m_average);
        const int average = static_cast<int>(m_source->averagedFrames());
        m_average->setMaximum(static_cast<int>(count));
        m_average->setValue(average);
        m_frame->setRange(1, static_cast<int>(count) - average + 1);
        m_frame->setValue(static_cast<int>(m_source->frame()) + 1);
        m_frame_count->setText(average > 1 ? tr("to %1 of %2").arg(m_source->frame() + average).arg(count)
                                           : tr("of %1").arg(count));
    }
    {
        const QSignalBlocker block_filter(m_filter), block_sigma(m_sigma);
        const fp::SpeckleFilter& filter = m_source->filter();
        m_filter->setCurrentIndex(m_filter->findData(static_cast<int>(filter.kind)));
        if (filter.kind == fp::SpeckleFilterKind::Gaussian) m_sigma->setValue(filter.sigma_mm);
        m_sigma->setVisible(filter.kind == fp::SpeckleFilterKind::Gaussian);
    }
    const bool busy = m_source->busy();
    if (busy && m_busy_row->isHidden()) m_progress->setValue(0);
    m_busy_row->setVisible(busy);
    showNotes();
}

void ScanPanel::syncChoices()
{
    const fp::ChoiceList& series = m_source->seriesChoices();
    const bool several_series = series.options.size() > 1;
    m_series_label->setVisible(several_series);
    m_series->setVisible(several_series);
    fillChoices(m_series, series, m_source->series(), tr("This folder holds several series (scans); choose the one to print."));
    // The volumes listed belong to the series shown: hidden while another series is read.
    const fp::ChoiceList& volumes = m_source->volumeChoices();
    const bool other_series = m_source->series() != series.chosen;
    const bool several_volumes = volumes.options.size() > 1 && !other_series;
    m_volume_label->setVisible(several_volumes);
    m_volume->setVisible(several_volumes);
    fillChoices(m_volume, volumes, other_series ? -1 : m_source->volume(),
                tr("This file holds several volumes (stacks, time points or repeats); choose the one to print."));
}

QString ScanPanel::shownText() const
{
    const fp::SpeckleFilter filter = m_source->shownFilter();
    QString name;
    switch (filter.kind) {
    case fp::SpeckleFilterKind::None: name = tr("off (the scan as read)"); break;
    case fp::SpeckleFilterKind::Median3: name = tr("median 3×3×3"); break;
    case fp::SpeckleFilterKind::Median5: name = tr("median 5×5×5"); break;
    case fp::SpeckleFilterKind::Gaussian: name = tr("Gaussian, σ %1 mm").arg(QLocale().toString(filter.sigma_mm, 'f', 1)); break;
    }
    QStringList shown;  // which series and volume of the file, outermost first
    const fp::ChoiceList& series = m_source->seriesChoices();
    if (series.options.size() > 1)
        shown << tr("%1 (%2 of %3 series)")
                     .arg(choiceText(QString::fromStdString(series.options[static_cast<size_t>(series.chosen)])))
                     .arg(series.chosen + 1)
                     .arg(series.options.size());
    const fp::ChoiceList& volumes = m_source->volumeChoices();
    if (volumes.options.size() > 1)
        shown << tr("volume %1 of %2: %3")
                     .arg(volumes.chosen + 1)
                     .arg(volumes.options.size())
                     .arg(choiceText(QString::fromStdString(volumes.options[static_cast<size_t>(volumes.chosen)])));
    if (!shown.isEmpty()) shown[0][0] = shown[0][0].toUpper();
    const QString where = shown.join(QStringLiteral("; "));
    const fp::FrameSelection& frames = m_source->shownFrames();
    QString text;
    if (frames.count <= 1)
        text = where.isEmpty() ? tr("Speckle filter: %1").arg(name) : tr("%1; speckle filter: %2").arg(where, name);
    else if (frames.averaged > 1)
        text = tr("Volumes %1 to %2 of %3 averaged; speckle filter: %4")
                   .arg(frames.first + 1).arg(frames.first + frames.averaged).arg(frames.count).arg(name);
    else
        text = tr("Volume %1 of %2; speckle filter: %3").arg(frames.first + 1).arg(frames.count).arg(name);
    return where.isEmpty() || frames.count <= 1 ? text : where + QStringLiteral("; ") + text;
}

void ScanPanel::showNotes()
{
    const std::vector<std::string>& notes = m_source->readerNotes();
    QStringList shown, all;
    for (const std::string& note : notes) {
        all << QString::fromStdString(note);
        if (shown.size() < kNotesShown) shown << all.back();
    }
    m_notes->setVisible(!notes.empty());
    if (notes.empty()) return;
    QString text = shown.join(QLatin1Char('\n'));
    if (all.size() > shown.size()) text += QLatin1Char('\n') + tr("(%1 more when you point here)").arg(all.size() - shown.size());
    m_notes->setText(text);
    m_notes->setToolTip(tr("What the reader chose and found:") + QLatin1Char('\n') + all.join(QLatin1Char('\n')));
    m_notes->setAccessibleName(tr("Reader notes"));
}

}  // namespace fp::app
