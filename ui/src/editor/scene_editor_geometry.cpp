// The SceneEditor's geometry-scene parts (issue #12): the stiffness model choice, which lumped
// fields the drawing derives, the derived values beside the Geometry group and the conversion to
// the lumped scene.
#include <QComboBox>
#include <QGroupBox>
#include <QLabel>
#include <algorithm>
#include <exception>
#include <string>

#include "editor/number_spin_box.h"
#include "editor/scene_editor_field.h"
#include "strutt/geometry/stiffness.h"
#include "strutt/model/model.h"
#include "strutt/scene/scene_geometry.h"
#include "strutt/ui/editor/scene_editor.h"

namespace strutt::ui {

void SceneEditor::editStiffnessModel(strutt::StiffnessModel model) {
    if (!m_scene.geometry || m_scene.geometry->stiffnessModel == model) return;
    Scene after = m_scene;
    after.geometry->stiffnessModel = model;
    if (!applyGeometry(after).empty()) {
        showScene();  // the combo shows the scene's model again
        return;
    }
    pushScene(after,
              tr("Set stiffness model to %1")
                  .arg(model == StiffnessModel::Iso6336 ? QStringLiteral("ISO 6336")
                                                        : QStringLiteral("potential energy")),
              QStringLiteral("geometry.stiffness_model"), 0);
}

bool SceneEditor::convertToLumped() {
    if (!m_scene.geometry) return false;
    Scene check = m_scene;
    if (!applyGeometry(check).empty()) return false;
    pushScene(lumpedScene(m_scene), tr("Convert to lumped (paper)"),
              QStringLiteral("geometry.to_lumped"), 0);
    return true;
}

bool SceneEditor::isDerived(const QString& path) const {
    if (!m_scene.geometry || m_scene.model != ModelKind::GearPair) return false;
    const std::string p = path.toStdString();
    const auto& derived = geometryDerivedPaths();
    if (std::find(derived.begin(), derived.end(), p) != derived.end()) return true;
    // Masses and inertias are disc estimates unless the scene gives them (real bodies).
    for (int i = 0; i < 2; ++i) {
        const std::string body = i == 0 ? "pinion." : "gear.";
        if (p == body + "mass") return !m_scene.geometry->mass[static_cast<std::size_t>(i)];
        if (p == body + "inertia") return !m_scene.geometry->inertia[static_cast<std::size_t>(i)];
    }
    return false;
}

QString SceneEditor::derivedText(const QString& key) const {
    for (const auto& [k, label] : m_derived)
        if (k == key) return m_derivedGroup->isHidden() ? QString() : label->text();
    return {};
}

void SceneEditor::showDerived() {
    if (!m_scene.geometry || m_scene.model != ModelKind::GearPair) return;
    const auto set = [this](const QString& key, const QString& text) {
        for (auto& [k, label] : m_derived)
            if (k == key) label->setText(text);
    };
    const QString dash = QStringLiteral("\u2013");
    for (auto& [k, label] : m_derived) label->setText(dash);
    const auto derivation = deriveGeometry(m_scene);
    if (!derivation.errors.empty()) return;  // the field with the error says why
    const auto& g = derivation.geometry;
    set(QStringLiteral("contact_ratio"), numberText(g.contactRatio));
    // Both models' means side by side (docs/model.md compares them).
    set(QStringLiteral("k_iso6336"), numberText(derivation.iso.kMean) + QStringLiteral(" N/m"));
    const double kPe = derivation.table ? derivation.table->kMean
                                        : geometry::potentialEnergyTable(m_scene.geometry->design,
                                                                         g, kPotentialEnergySamples,
                                                                         kPotentialEnergyPanels)
                                              .kMean;
    set(QStringLiteral("k_potential_energy"), numberText(kPe) + QStringLiteral(" N/m"));
    try {
        const auto modes = modalAnalysis(m_scene);
        for (std::size_t n = 0; n < modes.frequency.size() && n < 5; ++n)
            set(QStringLiteral("f%1").arg(n + 1),
                numberText(modes.frequency[n]) + QStringLiteral(" Hz"));
    } catch (const std::exception&) {
        // an invalid lumped part (bearing stiffness): the fields name it
    }
}

}  // namespace strutt::ui
