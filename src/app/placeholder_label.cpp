#include "app/placeholder_label.h"

#include <QLabel>

namespace fp::app {

QLabel* makePlaceholderLabel(QWidget* parent)
{
    auto* label = new QLabel(parent);
    label->setAlignment(Qt::AlignCenter);
    label->setWordWrap(true);
    label->setAttribute(Qt::WA_TransparentForMouseEvents);
    label->setStyleSheet(QStringLiteral("QLabel { color: #b4bcc6; background: transparent; font-size: 11pt; }"));
    label->hide();
    return label;
}

}  // namespace fp::app
