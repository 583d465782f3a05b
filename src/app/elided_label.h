#pragma once
// A one-line plain-text label that never forces its window wider: when the text does not fit it is cut at the
// last whole word that fits and ends in "…" (a path without spaces is elided in the middle instead); the
// whole text is the tooltip.
#include <QLabel>
#include <QString>

class QFontMetrics;

namespace fp::app {

/// text as it fits in width pixels of fm: whole, cut after a word with "…", or (no space to cut at) elided in
/// the middle.
QString elideAtWord(const QFontMetrics& fm, const QString& text, int width);

class ElidedLabel : public QLabel {
    Q_OBJECT
public:
    explicit ElidedLabel(QWidget* parent = nullptr);

    /// Sets the whole text; what is shown is elided to the label's width.
    void setFullText(const QString& text);
    QString fullText() const { return m_full; }
    /// Elides in the middle instead of after a word (for paths, whose end matters).
    void setElideMiddle(bool middle);

    QSize minimumSizeHint() const override;
    QSize sizeHint() const override;

protected:
    void resizeEvent(QResizeEvent* event) override;

private:
    void refresh();

    QString m_full;
    bool m_middle = false;
};

}  // namespace fp::app
