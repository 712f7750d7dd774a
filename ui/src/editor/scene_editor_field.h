#pragma once
// Private to the scene_editor*.cpp files: one numeric field of the SceneEditor (its path,
// label, tooltip, unit, how it reads and writes the scene, and its widgets) and the group
// titles. scene_editor_fields.cpp holds the field catalogue, scene_editor.cpp the layout and
// the editing.

#include <QString>

#include "strutt/scene/scene.h"
#include "strutt/ui/editor/scene_editor.h"

class QDoubleSpinBox;
class QLabel;
class QSlider;

namespace strutt::ui {

inline const QString kGeometry = QStringLiteral("Geometry");
inline const QString kGears = QStringLiteral("Gears");
inline const QString kMesh = QStringLiteral("Mesh");
inline const QString kFriction = QStringLiteral("Friction");
inline const QString kDamping = QStringLiteral("Damping");
inline const QString kLoad = QStringLiteral("Load");
inline const QString kHill = QStringLiteral("Hill equation");

/// Spin boxes of the surface deviations g_1 .. g_4 (no mesh tracks more tooth pairs).
constexpr int kDeviationPairs = 4;

struct SceneEditor::Field {
    QString path;
    QString group;
    QString label;    ///< "Stiffness variation ε"
    QString tooltip;  ///< symbol, meaning, equation
    QString siUnit;   ///< "" for dimensionless quantities
    bool integer = false;
    bool physical = false;  ///< has an SI unit in SI scenes (dimensionless otherwise)
    bool hill = false;      ///< Hill scenes only; otherwise gear pairs (zeta: both)
    bool hasSlider = false;
    double sliderMin = 0.0;
    double sliderMax = 1.0;
    /// 1-based tooth pair of a surface deviation g_i (path "mesh.surface_deviation.i", the
    /// --set form); 0 for every other field.
    int pair = 0;
    /// Geometry fields (path "geometry.*"): shown as SI value x displayFactor (mm: 1e3,
    /// GPa: 1e-9); setting one re-derives the lumped values (strutt::applyGeometry).
    bool geometry = false;
    double displayFactor = 1.0;
    QDoubleSpinBox* spinBox = nullptr;
    QSlider* slider = nullptr;
    QLabel* rowLabel = nullptr;
    QLabel* pairLabel = nullptr;  ///< "g₂" in front of a deviation's spin box
    QLabel* unitLabel = nullptr;
    QLabel* groupError = nullptr;
    QString error;

    /// NaN when the scene has no such field.
    [[nodiscard]] double get(const Scene& scene) const;
    /// A deviation beyond the array grows it with zeros; trailing zeros are dropped, so that
    /// setting every g_i back to 0 gives the empty array of a scene without deviations.
    void set(Scene& scene, double value) const;
    /// The path validate() reports this field under ("mesh.surface_deviation[1]" for g_2).
    [[nodiscard]] std::string validatePath() const;
};

}  // namespace strutt::ui
