#pragma once
// Editor of every scene parameter, grouped as in the paper: gears, mesh, friction, damping,
// load, effects (and the Hill equation for Hill scenes).

#include <QMetaType>
#include <QString>
#include <QStringList>
#include <QWidget>
#include <functional>
#include <vector>

#include "strutt/scene/scene.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QGroupBox;
class QLabel;
class QPushButton;
class QSlider;
class QUndoStack;

namespace strutt::ui {

/// One spin box per numeric field (plus a slider for epsilon, mu, beta, c and zeta), a combo
/// box for the bending form and a check box per effect, in group boxes inside a scroll area.
/// The tooth surface deviations g_1 .. g_4 (mesh.surface_deviation) share one row of the Mesh
/// group, showing as many as the mesh tracks tooth pairs (strutt::trackedPairCount).
/// Units follow scene.units; tooltips name the paper's symbol and equation; the allowed ranges
/// are those of strutt::validate().
///
/// Every accepted edit is one command on the QUndoStack (consecutive steps of one slider drag
/// merge into one). A value validate() rejects is not applied and not clamped: the field keeps
/// it, turns red with a message under it naming the field and its allowed range, and
/// errorText() returns that message until the field is corrected or the scene is replaced. An
/// edit that makes another field invalid is rejected the same way (lowering c below the tooth
/// pairs that have a surface deviation).
/// GUI thread only.
class SceneEditor : public QWidget {
    Q_OBJECT

public:
    /// The undo stack is not owned and must outlive the editor.
    explicit SceneEditor(QUndoStack* undoStack, QWidget* parent = nullptr);
    ~SceneEditor() override;

    /// Shows a scene without an undo command (loading a file or a preset).
    void setScene(const strutt::Scene& scene);
    [[nodiscard]] const strutt::Scene& scene() const { return m_scene; }

    /// Paths of the numeric fields ("pinion.teeth", "mesh.epsilon", ...), in display order. The
    /// deviation g_i is "mesh.surface_deviation.i" (i = 1 .. 4, the 1-based tooth pair, as for
    /// --set); validate() names it "mesh.surface_deviation[i - 1]".
    [[nodiscard]] QStringList fieldPaths() const;
    /// Paths of the effect switches ("effects.stiffness_variation", ...).
    [[nodiscard]] QStringList effectPaths() const;
    /// Group title of a field path ("Gears", "Mesh", ...); empty for an unknown path.
    [[nodiscard]] QString groupOf(const QString& path) const;
    /// The spin box of a numeric field path, or null.
    [[nodiscard]] QDoubleSpinBox* spinBox(const QString& path) const;
    /// The slider of a field that has one (epsilon, mu, beta, c, zeta), or null.
    [[nodiscard]] QSlider* slider(const QString& path) const;
    /// True while one of the sliders is held down (a drag: the Stability tab shows live
    /// previews, issue #15 item 6).
    [[nodiscard]] bool isDragging() const;
    /// The check box of an effect path, or null.
    [[nodiscard]] QCheckBox* effectBox(const QString& path) const;
    [[nodiscard]] QComboBox* bendingFormBox() const { return m_bendingForm; }
    [[nodiscard]] QComboBox* momentSignBox() const { return m_momentSign; }
    /// Geometry scenes: the stiffness model (iso6336 | potential-energy) of the drawing.
    [[nodiscard]] QComboBox* stiffnessModelBox() const { return m_stiffnessModel; }
    /// Geometry scenes: the read-only derived values beside the Geometry group, by key
    /// ("contact_ratio", "k_iso6336", "k_potential_energy", "f1" .. "f5"); empty otherwise.
    [[nodiscard]] QString derivedText(const QString& key) const;
    /// Whether a field is shown read-only because a geometry scene derives it.
    [[nodiscard]] bool isDerived(const QString& path) const;
    /// The unit shown next to a field ("N/m", "kg", "" for dimensionless quantities).
    [[nodiscard]] QString unitOf(const QString& path) const;
    /// The message about the last rejected value; empty when every field is valid.
    [[nodiscard]] QString errorText() const;
    /// The message shown under one field; empty when it is valid.
    [[nodiscard]] QString fieldError(const QString& path) const;

    /// Edits a numeric field as the user would (undo command, or rejection). Returns whether
    /// accepted. mergeId != 0: merges with the previous command of the same field and id (one
    /// slider drag).
    bool editField(const QString& path, double value, int mergeId = 0);
    /// Replaces the whole scene as one undo command named text (a design chosen in a study);
    /// false, with nothing changed, when the scene is invalid.
    bool editScene(const strutt::Scene& scene, const QString& text);
    /// Switches an effect (undo command).
    bool editEffect(const QString& path, bool on);
    /// Sets the bending form (undo command).
    void editBendingForm(strutt::BendingForm form);
    void editMomentSign(strutt::MomentSign sign);
    /// Sets the stiffness model of a geometry scene (undo command; re-derives the mesh).
    void editStiffnessModel(strutt::StiffnessModel model);
    /// Geometry scenes: replaces the drawing by the equivalent lumped scene (core lumpedScene,
    /// "lumped (paper)"), one undo command; false (nothing changed) without valid geometry.
    bool convertToLumped();

    /// Replaces the scene without a command and shows it; for the undo commands. resetFields:
    /// fields showing a rejected value show the scene's value again (undo, redo).
    void applyScene(const strutt::Scene& scene, bool resetFields = false);

signals:
    /// The scene changed (edit, undo, redo or setScene).
    void sceneChanged(const strutt::Scene& scene);
    /// A value was rejected; message names the field and the allowed range.
    void editRejected(const QString& message);
    /// Every field holds a valid value again (after a rejection).
    void errorsCleared();
    /// A slider was pressed / released (its value edits arrive between the two).
    void sliderDragStarted();
    void sliderDragFinished();

private:
    struct Field;

    [[nodiscard]] Field* field(const QString& path);
    [[nodiscard]] const Field* field(const QString& path) const;
    void buildFields();
    void buildLayout();
    void pushScene(const strutt::Scene& after, const QString& what, const QString& mergeKey,
                   int mergeId);
    void showScene();
    void showValue(Field& field, double value);
    void markInvalid(Field& field, const QString& message);
    void clearInvalid(Field& field);
    void updateErrorSummary();
    void onSliderMoved(Field& field, int position);
    void showDerived();

    QUndoStack* m_undoStack;
    strutt::Scene m_scene;
    std::vector<Field> m_fields;
    struct Effect {
        QString path;
        QString label;
        QString tooltip;
        bool strutt::Effects::*member;
        QCheckBox* box = nullptr;
    };
    std::vector<Effect> m_effects;
    std::vector<QGroupBox*> m_gearGroups;  ///< hidden for Hill scenes
    QGroupBox* m_hillGroup = nullptr;      ///< shown for Hill scenes only
    QComboBox* m_bendingForm = nullptr;
    QComboBox* m_momentSign = nullptr;
    QComboBox* m_stiffnessModel = nullptr;
    QGroupBox* m_geometryGroup = nullptr;  ///< shown for geometry scenes only
    QGroupBox* m_derivedGroup = nullptr;
    QPushButton* m_toLumped = nullptr;
    std::vector<std::pair<QString, QLabel*>> m_derived;
    QLabel* m_nameLabel = nullptr;
    QLabel* m_descriptionLabel = nullptr;
    QLabel* m_errorLabel = nullptr;
    QString m_lastError;
    int m_dragCounter = 0;
};

}  // namespace strutt::ui

// Declared here, at the lowest UI header that passes a Scene through signals and QVariant (the
// main window and the tests use it too): moc of any later header must see it first.
Q_DECLARE_METATYPE(strutt::Scene)
