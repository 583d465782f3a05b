#include "app/stage_progress_widget.h"

#include <QGridLayout>
#include <QLabel>
#include <QProgressBar>

#include <cmath>

namespace fp::app {

namespace {

// Stages an export runs only when the user asked for them: their rows appear once they report.
bool optionalStage(fp::Stage stage)
{
    return stage == fp::Stage::Cut || stage == fp::Stage::Frame || stage == fp::Stage::Decimate;
}

}  // namespace

const QStringList& StageProgressWidget::stages()
{
    static const QStringList names = [] {
        QStringList list;
        for (const fp::Stage stage : fp::kAllStages)
            if (stage > fp::Stage::Filter) list << QString::fromUtf8(fp::stageName(stage).data(), fp::stageName(stage).size());
        return list;
    }();
    return names;
}

QString StageProgressWidget::stageTitle(const QString& name)
{
    const std::optional<fp::Stage> stage = fp::stageFromName(name.toStdString());
    if (!stage) return name;
    switch (*stage) {
    case fp::Stage::Read: return tr("Reading");
    case fp::Stage::Filter: return tr("Speckle filter");
    case fp::Stage::Threshold: return tr("Threshold");
    case fp::Stage::Components: return tr("Keep largest piece");
    case fp::Stage::Cavities: return tr("Fill cavities");
    case fp::Stage::Surface: return tr("Surface");
    case fp::Stage::Smoothing: return tr("Smoothing");
    case fp::Stage::Cut: return tr("Flat base");
    case fp::Stage::Frame: return tr("Print size, thin parts");  // also the search at scan size
    case fp::Stage::Decimate: return tr("Reduce file size");
    case fp::Stage::Check: return tr("Mesh check");
    case fp::Stage::Write: return tr("Write file");
    case fp::Stage::Verify: return tr("Verify file");
    }
    return name;
}

StageProgressWidget::StageProgressWidget(QWidget* parent) : QWidget(parent)
{
    auto* grid = new QGridLayout(this);
    grid->setContentsMargins(0, 0, 0, 0);
    grid->setHorizontalSpacing(6);
    grid->setVerticalSpacing(2);
    int row = 0;
    for (const QString& stage : stages()) {
        Row r{new QLabel(stageTitle(stage), this), new QProgressBar(this), new QLabel(this)};
        r.bar->setRange(0, 1000);
        r.bar->setTextVisible(false);
        r.bar->setFixedHeight(8);
        r.time->setMinimumWidth(44);
        r.time->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
        grid->addWidget(r.name, row, 0);
        grid->addWidget(r.bar, row, 1);
        grid->addWidget(r.time, row, 2);
        r.optional = optionalStage(*fp::stageFromName(stage.toStdString()));
        m_rows.push_back(r);
        ++row;
    }
    grid->setColumnStretch(1, 1);
    reset();
}

void StageProgressWidget::reset()
{
    for (Row& r : m_rows) {
        r.bar->setValue(0);
        r.time->clear();
        r.name->setEnabled(false);
        showRow(r, !r.optional);
    }
    m_current.clear();
}

void StageProgressWidget::setProgress(const QString& stage, double fraction)
{
    const qsizetype index = stages().indexOf(stage);
    if (index < 0) return;
    m_current = stage;
    showRow(m_rows[static_cast<size_t>(index)], true);
    for (qsizetype i = 0; i < static_cast<qsizetype>(m_rows.size()); ++i) {
        Row& r = m_rows[static_cast<size_t>(i)];
        if (i < index) r.bar->setValue(1000);
        if (i == index) r.bar->setValue(static_cast<int>(std::lround(1000.0 * fraction)));
        r.name->setEnabled(i <= index);
    }
}

void StageProgressWidget::setFinished(const fp::StageTimings& timings)
{
    for (Row& r : m_rows) {
        r.bar->setValue(1000);
        r.name->setEnabled(true);
        r.time->setText(tr("—"));  // did not run: e.g. segmentation reused from the preview
        r.time->setToolTip(tr("Not needed in this export"));
    }
    for (const fp::Stage stage : fp::kAllStages) {
        if (stage <= fp::Stage::Filter) continue;
        Row& r = m_rows[static_cast<size_t>(static_cast<int>(stage) - static_cast<int>(fp::Stage::Threshold))];
        if (!fp::ranStage(timings, stage)) {
            if (r.optional) showRow(r, false);
            continue;
        }
        showRow(r, true);
        const double seconds = fp::stageSeconds(timings, stage);
        r.time->setText(seconds < 10 ? tr("%1 s").arg(seconds, 0, 'f', 2) : tr("%1 s").arg(seconds, 0, 'f', 0));
        r.time->setToolTip({});
    }
    m_current.clear();
}

void StageProgressWidget::showRow(Row& row, bool visible)
{
    row.name->setVisible(visible);
    row.bar->setVisible(visible);
    row.time->setVisible(visible);
}

double StageProgressWidget::fraction(const QString& stage) const
{
    const qsizetype index = stages().indexOf(stage);
    return index < 0 ? 0.0 : m_rows[static_cast<size_t>(index)].bar->value() / 1000.0;
}

}  // namespace fp::app
