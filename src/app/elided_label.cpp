#include "app/elided_label.h"

#include <QFontMetrics>
#include <QResizeEvent>

namespace fp::app {

QString elideAtWord(const QFontMetrics& fm, const QString& text, int width)
{
    if (fm.horizontalAdvance(text) <= width) return text;
    const QString ellipsis = QStringLiteral("…");
    for (qsizetype space = text.lastIndexOf(u' '); space > 0; space = text.lastIndexOf(u' ', space - 1)) {
        QString head = text.left(space);
        while (!head.isEmpty() && (head.back().isSpace() || head.back().isPunct())) head.chop(1);
        if (head.isEmpty()) break;
        if (fm.horizontalAdvance(head + ellipsis) <= width) return head + ellipsis;
    }
    return fm.elidedText(text, Qt::ElideMiddle, width);
}

ElidedLabel::ElidedLabel(QWidget* parent) : QLabel(parent)
{
    setTextFormat(Qt::PlainText);
    setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
}

void ElidedLabel::setFullText(const QString& text)
{
    if (text == m_full && !text.isEmpty()) return;
    m_full = text;
    setToolTip(text);
    refresh();
    updateGeometry();
}

QSize ElidedLabel::minimumSizeHint() const
{
    const QFontMetrics fm = fontMetrics();
    return {fm.horizontalAdvance(QStringLiteral("M…")) + contentsMargins().left() + contentsMargins().right(),
            QLabel::minimumSizeHint().height()};
}

QSize ElidedLabel::sizeHint() const
{
    const QMargins m = contentsMargins();
    return {fontMetrics().horizontalAdvance(m_full) + m.left() + m.right() + 2 * margin(), QLabel::sizeHint().height()};
}

void ElidedLabel::resizeEvent(QResizeEvent* event)
{
    QLabel::resizeEvent(event);
    refresh();
}

void ElidedLabel::setElideMiddle(bool middle)
{
    m_middle = middle;
    refresh();
}

void ElidedLabel::refresh()
{
    const int width = contentsRect().width() - 2 * margin();
    QLabel::setText(m_middle ? fontMetrics().elidedText(m_full, Qt::ElideMiddle, width)
                             : elideAtWord(fontMetrics(), m_full, width));
}

}  // namespace fp::app
