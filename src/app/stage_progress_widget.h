#pragma once
// The export's progress, one row per pipeline stage: name, a thin bar, and the time it took once done.
#include <QString>
#include <QStringList>
#include <QWidget>

#include <vector>

#include "core/stage.h"

class QLabel;
class QProgressBar;

namespace fp::app {

class StageProgressWidget : public QWidget {
    Q_OBJECT
public:
    /// The names (fp::stageName) of the stages an export can run, in order: threshold … verify.
    static const QStringList& stages();
    /// The user-facing name of a stage ("surface" -> "Surface"); a name that is no stage as it is.
    static QString stageTitle(const QString& stage);

    explicit StageProgressWidget(QWidget* parent = nullptr);

    /// All bars empty, no times.
    void reset();
    /// The given stage is this far done (0..1); every earlier stage is shown complete.
    void setProgress(const QString& stage, double fraction);
    /// Shows the stage times and fills every bar; stages that did not run show a dash (optional ones hide).
    void setFinished(const fp::StageTimings& timings);
    /// The stage shown as running, or empty.
    QString currentStage() const { return m_current; }
    /// The fraction shown for a stage (tests).
    double fraction(const QString& stage) const;

private:
    struct Row {
        QLabel* name;
        QProgressBar* bar;
        QLabel* time;
        bool optional = false;  // shown only when the export runs it
    };
    static void showRow(Row& row, bool visible);
    std::vector<Row> m_rows;
    QString m_current;
};

}  // namespace fp::app
