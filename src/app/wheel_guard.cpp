#include "app/wheel_guard.h"

#include <QAbstractSlider>
#include <QAbstractSpinBox>
#include <QApplication>
#include <QComboBox>
#include <QEvent>
#include <QScrollArea>
#include <QScrollBar>

namespace fp::app {
namespace {

bool isValueControl(const QObject* object)
{
    return qobject_cast<const QComboBox*>(object) != nullptr || qobject_cast<const QAbstractSpinBox*>(object) != nullptr ||
           qobject_cast<const QAbstractSlider*>(object) != nullptr;
}

// A wheel gives focus to a control with Qt::WheelFocus before anyone sees the event; StrongFocus keeps it to
// clicks and Tab.
void guard(QWidget* control)
{
    if (control->focusPolicy() & Qt::WheelFocus) control->setFocusPolicy(Qt::StrongFocus);
}

}  // namespace

WheelGuard::WheelGuard(QScrollArea* area) : QObject(area), m_area(area)
{
    for (QWidget* child : area->findChildren<QWidget*>())
        if (isValueControl(child) && child != area->verticalScrollBar() && child != area->horizontalScrollBar()) guard(child);
    qApp->installEventFilter(this);
}

bool WheelGuard::eventFilter(QObject* watched, QEvent* event)
{
    if (event->type() != QEvent::Wheel && event->type() != QEvent::Polish) return false;
    if (!isValueControl(watched)) return false;
    auto* control = static_cast<QWidget*>(watched);
    if (control == m_area->verticalScrollBar() || control == m_area->horizontalScrollBar()) return false;
    if (!m_area->widget() || !m_area->widget()->isAncestorOf(control)) return false;
    if (event->type() == QEvent::Polish) {
        guard(control);
        return false;
    }
    if (control->hasFocus()) return false;
    QCoreApplication::sendEvent(m_area->viewport(), event);
    return true;
}

}  // namespace fp::app
