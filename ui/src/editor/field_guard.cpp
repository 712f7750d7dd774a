#include "editor/field_guard.h"

#include <QAbstractScrollArea>
#include <QAbstractSlider>
#include <QAbstractSpinBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QKeyEvent>
#include <QScrollBar>
#include <QSpinBox>
#include <QWheelEvent>
#include <QWidget>

namespace strutt::ui {
namespace {

/// The text of a spin box is the committed value (nothing typed since Enter or focus-in).
bool isCommitted(const QAbstractSpinBox* box) {
    if (const auto* d = qobject_cast<const QDoubleSpinBox*>(box))
        return d->cleanText() == d->textFromValue(d->value());
    if (const auto* i = qobject_cast<const QSpinBox*>(box)) return i->cleanText() == i->locale().toString(i->value());
    return true;
}

class FieldGuard final : public QObject {
public:
    using QObject::QObject;

protected:
    bool eventFilter(QObject* watched, QEvent* event) override {
        auto* widget = qobject_cast<QWidget*>(watched);
        if (widget == nullptr) return false;
        if (event->type() == QEvent::Wheel && !widget->hasFocus()) {
            // Not an edit: the enclosing scroll area scrolls (a synthesized wheel event does not
            // propagate to the parents by itself), or the event goes on to the parents.
            for (QWidget* p = widget->parentWidget(); p != nullptr; p = p->parentWidget())
                if (auto* area = qobject_cast<QAbstractScrollArea*>(p)) {
                    QCoreApplication::sendEvent(area->viewport(), event);
                    return true;
                }
            event->ignore();
            return true;
        }
        if (event->type() == QEvent::ShortcutOverride) {
            auto* key = static_cast<QKeyEvent*>(event);
            const bool undoRedo = key->matches(QKeySequence::Undo) || key->matches(QKeySequence::Redo);
            auto* box = qobject_cast<QAbstractSpinBox*>(widget);
            if (undoRedo && box != nullptr && isCommitted(box)) {
                event->ignore();  // the window's Undo / Redo shortcut takes it
                return true;
            }
        }
        return false;
    }
};

void guard(QWidget* w, FieldGuard* filter) {
    w->setFocusPolicy(Qt::StrongFocus);
    w->installEventFilter(filter);
}

}  // namespace

void guardFields(QWidget* root) {
    auto* filter = new FieldGuard(root);
    const auto guardOne = [filter](QWidget* w) {
        if (qobject_cast<QAbstractSpinBox*>(w) != nullptr || qobject_cast<QComboBox*>(w) != nullptr ||
            qobject_cast<QAbstractSlider*>(w) != nullptr)
            guard(w, filter);
    };
    guardOne(root);
    for (QWidget* w : root->findChildren<QWidget*>()) {
        if (qobject_cast<QScrollBar*>(w) != nullptr) continue;  // scroll bars keep their wheel
        guardOne(w);
    }
}

}  // namespace strutt::ui
