#pragma once
// The centred grey text a GL view shows over itself while it has nothing to draw ("No scan loaded").
class QLabel;
class QWidget;

namespace fp::app {

/// A word-wrapped, mouse-transparent label on parent, hidden at first; the parent keeps its geometry.
QLabel* makePlaceholderLabel(QWidget* parent);

}  // namespace fp::app
