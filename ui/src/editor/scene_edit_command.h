#pragma once
// Undo command for one SceneEditor edit: the whole scene before and after (scenes are small
// value types), so every kind of field undoes the same way.

#include <QUndoCommand>
#include <utility>

#include "strutt/scene/scene.h"
#include "strutt/ui/editor/scene_editor.h"

namespace strutt::ui {

class SceneEditCommand final : public QUndoCommand {
public:
    /// Commands with the same key and the same non-zero mergeId merge (one slider drag).
    SceneEditCommand(SceneEditor* editor, QString text, QString key, int mergeId,
                     strutt::Scene before, strutt::Scene after)
        : m_editor(editor),
          m_key(std::move(key)),
          m_mergeId(mergeId),
          m_before(std::move(before)),
          m_after(std::move(after)) {
        setText(text);
    }

    // Undo and redo show the scene in every field, a rejected value included (issue #13); the
    // first redo is the edit itself, which leaves other fields the user is correcting alone.
    void undo() override { m_editor->applyScene(m_before, true); }
    void redo() override {
        m_editor->applyScene(m_after, m_done);
        m_done = true;
    }
    [[nodiscard]] int id() const override { return m_mergeId == 0 ? -1 : 1; }
    bool mergeWith(const QUndoCommand* other) override {
        const auto* next = dynamic_cast<const SceneEditCommand*>(other);
        if (next == nullptr || next->m_mergeId != m_mergeId || next->m_key != m_key) return false;
        m_after = next->m_after;
        setText(next->text());
        return true;
    }

private:
    SceneEditor* m_editor;
    QString m_key;
    int m_mergeId;
    strutt::Scene m_before;
    strutt::Scene m_after;
    bool m_done = false;  ///< redo() ran once (the edit was applied)
};

}  // namespace strutt::ui
