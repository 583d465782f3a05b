#pragma once
// The export's progress, one row per pipeline stage: name, a thin bar, and the time it took once done.
#include <QString>
#include <QStringList>
#include <QWidget>

#include <vector>

#include "core/pipeline.h"

class QLabel;
class QProgressBar;

namespace fp::app {

class StageProgressWidget : public QWidget {
    Q_OBJECT
public:
    /// The stage names the core reports during an export, in order.
    static const QStringList& stages();
    /// The user-facing name of a stage ("surface" -> "Surface").
    static QString stageTitle(const QString& stage);

    explicit StageProgressWidget(QWidget* parent = nullptr);

    /// All bars empty, no times.
    void reset();
    /// The given stage is this far done (0..1); every earlier stage is shown complete.
    void setProgress(const QString& stage, double fraction);
    /// Shows the stage times and fills every bar.
    void setFinished(const std::vector<fp::StageTiming>& timings);
    /// The stage shown as running, or empty.
    QString currentStage() const { return m_current; }
    /// The fraction shown for a stage (tests).
    double fraction(const QString& stage) const;

private:
    struct Row {
        QLabel* name;
        QProgressBar* bar;
        QLabel* time;
    };
    std::vector<Row> m_rows;
    QString m_current;
};

}  // namespace fp::app
