#pragma once
// Scrolling the side panel with the mouse wheel must not change the settings the pointer passes over: a combo,
// spin box or slider in a scroll area takes the wheel only once clicked or tabbed to (it has focus); otherwise the
// wheel scrolls the area. Without this, scrolling at 1024×700 turned Smoothing to "None" on the way down, and the
// scan remembered it.
#include <QObject>

class QScrollArea;

namespace fp::app {

class WheelGuard : public QObject {
    Q_OBJECT
public:
    /// Guards the controls inside area (those there now and those added later); installs itself on the
    /// application, as a child of area.
    explicit WheelGuard(QScrollArea* area);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    QScrollArea* m_area;
};

}  // namespace fp::app
