#pragma once
// Input fields that never change by accident (issue #13): a wheel over a spin box, combo box or
// slider that does not have the keyboard focus scrolls the surrounding scroll area instead of
// editing (as KDE and Qt Creator do), and Undo / Redo shortcuts pressed in a spin box whose
// text is committed reach the window's undo stack instead of the line edit's own text undo.
// Private to strutt_ui.

class QWidget;

namespace strutt::ui {

/// Guards every QAbstractSpinBox, QComboBox and QAbstractSlider under root (root included):
/// Qt::StrongFocus (a wheel no longer gives them the focus) and the event filter above.
void guardFields(QWidget* root);

}  // namespace strutt::ui
