#include "app/stage_progress_widget.h"

#include <QGridLayout>
#include <QLabel>
#include <QProgressBar>

#include <cmath>

namespace fp::app {

const QStringList& StageProgressWidget::stages()
{
    static const QStringList names = {QStringLiteral("threshold"), QStringLiteral("components"),
                                      QStringLiteral("cavities"),  QStringLiteral("surface"),
                                      QStringLiteral("smoothing"), QStringLiteral("check"),
                                      QStringLiteral("write"),     QStringLiteral("verify")};
    return names;
}

QString StageProgressWidget::stageTitle(const QString& stage)
{
    if (stage == QLatin1String("threshold")) return tr("Threshold");
    if (stage == QLatin1String("components")) return tr("Keep largest piece");
    if (stage == QLatin1String("cavities")) return tr("Fill cavities");
    if (stage == QLatin1String("surface")) return tr("Surface");
    if (stage == QLatin1String("smoothing")) return tr("Smoothing");
    if (stage == QLatin1String("check")) return tr("Mesh check");
    if (stage == QLatin1String("write")) return tr("Write STL");
    if (stage == QLatin1String("verify")) return tr("Verify STL");
    if (stage == QLatin1String("read")) return tr("Reading");
    return stage;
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
    }
    m_current.clear();
}

void StageProgressWidget::setProgress(const QString& stage, double fraction)
{
    const qsizetype index = stages().indexOf(stage);
    if (index < 0) return;
    m_current = stage;
    for (qsizetype i = 0; i < static_cast<qsizetype>(m_rows.size()); ++i) {
        Row& r = m_rows[static_cast<size_t>(i)];
        if (i < index) r.bar->setValue(1000);
        if (i == index) r.bar->setValue(static_cast<int>(std::lround(1000.0 * fraction)));
        r.name->setEnabled(i <= index);
    }
}

void StageProgressWidget::setFinished(const std::vector<fp::StageTiming>& timings)
{
    for (Row& r : m_rows) {
        r.bar->setValue(1000);
        r.name->setEnabled(true);
    }
    for (const fp::StageTiming& t : timings) {
        const qsizetype index = stages().indexOf(QString::fromStdString(t.stage));
        if (index >= 0)
            m_rows[static_cast<size_t>(index)].time->setText(
                t.seconds < 10 ? tr("%1 s").arg(t.seconds, 0, 'f', 2) : tr("%1 s").arg(t.seconds, 0, 'f', 0));
    }
    m_current.clear();
}

double StageProgressWidget::fraction(const QString& stage) const
{
    const qsizetype index = stages().indexOf(stage);
    return index < 0 ? 0.0 : m_rows[static_cast<size_t>(index)].bar->value() / 1000.0;
}

}  // namespace fp::app
