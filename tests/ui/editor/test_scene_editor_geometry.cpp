// SceneEditor on geometry scenes (issue #12 item 6): the Geometry group in mm / degrees / GPa,
// typed edits re-derive the lumped values as core's deriveGeometry() does, bad geometry is
// marked on the field and never reaches the scene, the derived lumped fields are read-only and
// the derived values beside the group follow the drawing.
#include <gtest/gtest.h>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGroupBox>
#include <QPushButton>
#include <QTest>
#include <QUndoStack>
#include <cmath>

#include "strutt/geometry/stiffness.h"
#include "strutt/model/model.h"
#include "strutt/scene/scene_geometry.h"
#include "strutt/scene/scene_io.h"
#include "strutt/ui/editor/scene_editor.h"

namespace strutt::ui::test {
namespace {

/// The FZG type C pair with the centre distance and tip diameters left to x1 + x2 and the
/// addendum rule, so that the tooth counts can change.
Scene freeFzg() {
    Scene s = presetScene("fzg-type-c");
    s.geometry->design.centreDistance.reset();
    s.geometry->design.tipDiameter.reset();
    EXPECT_TRUE(applyGeometry(s).empty());
    return s;
}

void typeInto(QDoubleSpinBox* box, const QString& text) {
    box->setFocus();
    box->selectAll();
    QTest::keyClicks(box, text);
    QTest::keyClick(box, Qt::Key_Return);
}

struct GeometryEditorFixture : ::testing::Test {
    QUndoStack stack;
    SceneEditor editor{&stack};
};

TEST_F(GeometryEditorFixture, GroupShowsTheDrawingInMillimetresDegreesAndGigapascal) {
    const Scene fzg = presetScene("fzg-type-c");
    editor.setScene(fzg);
    auto* group = editor.findChild<QGroupBox*>(QStringLiteral("group.Geometry"));
    ASSERT_NE(group, nullptr);
    EXPECT_FALSE(group->isHidden());
    EXPECT_DOUBLE_EQ(editor.spinBox("geometry.module")->value(), 4.5);  // 0.0045 m
    EXPECT_EQ(editor.unitOf("geometry.module"), QStringLiteral("mm"));
    EXPECT_EQ(editor.spinBox("geometry.teeth.1")->value(), 16);
    EXPECT_EQ(editor.spinBox("geometry.teeth.2")->value(), 24);
    EXPECT_DOUBLE_EQ(editor.spinBox("geometry.profile_shift.1")->value(), 0.1817);
    EXPECT_DOUBLE_EQ(editor.spinBox("geometry.face_width")->value(), 14.0);
    EXPECT_DOUBLE_EQ(editor.spinBox("geometry.centre_distance")->value(), 91.5);
    // Shown through the shortest decimal: 0.08246 m is 82.46 mm exactly, and back.
    EXPECT_EQ(editor.spinBox("geometry.tip_diameter.1")->value(), 82.46);
    EXPECT_EQ(editor.spinBox("geometry.tip_diameter.2")->text(), QStringLiteral("118.36"));
    EXPECT_DOUBLE_EQ(editor.spinBox("geometry.material.youngs_modulus")->value(), 206.0);
    EXPECT_EQ(editor.unitOf("geometry.material.youngs_modulus"), QStringLiteral("GPa"));
    EXPECT_EQ(editor.unitOf("geometry.pressure_angle_deg"), QStringLiteral("\u00b0"));
    EXPECT_TRUE(editor.spinBox("geometry.module")->toolTip().contains(QStringLiteral("m_n")));
    EXPECT_TRUE(
        editor.spinBox("geometry.pressure_angle_deg")->toolTip().contains(QStringLiteral("inv")));
    EXPECT_EQ(editor.stiffnessModelBox()->currentData().toInt(),
              static_cast<int>(StiffnessModel::Iso6336));

    // A lumped scene hides the group; a Hill scene too.
    editor.setScene(presetScene("liu-parker-sec5"));
    EXPECT_TRUE(group->isHidden());
    EXPECT_TRUE(editor.derivedText(QStringLiteral("contact_ratio")).isEmpty());
}

TEST_F(GeometryEditorFixture, DerivedLumpedFieldsAreReadOnly) {
    editor.setScene(presetScene("fzg-type-c"));
    for (const char* path :
         {"pinion.teeth", "gear.base_radius", "pressure_angle_deg", "mesh.k_mean", "mesh.epsilon",
          "mesh.contact_ratio", "mesh.alpha", "mesh.gamma", "pinion.mass", "gear.inertia"}) {
        SCOPED_TRACE(path);
        EXPECT_TRUE(editor.isDerived(path));
        EXPECT_FALSE(editor.spinBox(path)->isEnabled());
        EXPECT_TRUE(editor.spinBox(path)->toolTip().startsWith(
            QStringLiteral("derived from the geometry")));
    }
    for (const char* path : {"pinion.kx", "friction.mu", "load.torque", "geometry.module"}) {
        SCOPED_TRACE(path);
        EXPECT_FALSE(editor.isDerived(path));
        EXPECT_TRUE(editor.spinBox(path)->isEnabled());
    }
    // The lumped scene of the same pair: every field is editable again.
    editor.setScene(lumpedScene(presetScene("fzg-type-c")));
    EXPECT_FALSE(editor.isDerived("mesh.contact_ratio"));
    EXPECT_TRUE(editor.spinBox("mesh.contact_ratio")->isEnabled());
}

TEST_F(GeometryEditorFixture, TypingZ1ReDerivesTheContactRatioAsCoreDoes) {
    const Scene start = freeFzg();
    editor.setScene(start);
    typeInto(editor.spinBox("geometry.teeth.1"), QStringLiteral("18"));
    const Scene& s = editor.scene();
    ASSERT_TRUE(s.geometry.has_value());
    EXPECT_EQ(s.geometry->design.teeth[0], 18);
    EXPECT_TRUE(editor.fieldError("geometry.teeth.1").isEmpty());

    Scene expected = start;
    expected.geometry->design.teeth[0] = 18;
    const auto d = deriveGeometry(expected);
    ASSERT_TRUE(d.errors.empty());
    EXPECT_EQ(s.mesh.contactRatio, d.geometry.contactRatio);  // bit-identical to core
    EXPECT_EQ(s.mesh.contactRatio, d.mesh.contactRatio);
    EXPECT_NE(s.mesh.contactRatio, start.mesh.contactRatio);
    EXPECT_EQ(s.pinion.teeth, 18);
    EXPECT_EQ(s.pinion.baseRadius, d.pinion.baseRadius);
    EXPECT_EQ(s.mesh.kMean, d.mesh.kMean);
    // The read-only value beside the group shows it, and the lumped field follows.
    EXPECT_EQ(editor.derivedText(QStringLiteral("contact_ratio")).toDouble(),
              d.geometry.contactRatio);
    EXPECT_EQ(editor.spinBox("mesh.contact_ratio")->value(), d.geometry.contactRatio);
    EXPECT_EQ(editor.spinBox("pinion.teeth")->value(), 18);

    // One undo command for the accepted value ("1" on the way was rejected: z below 6),
    // and undo restores the drawing and everything derived from it.
    EXPECT_EQ(stack.count(), 1);
    stack.undo();
    EXPECT_EQ(editor.scene(), start);
    EXPECT_EQ(editor.spinBox("geometry.teeth.1")->value(), 16);
    stack.redo();
    EXPECT_EQ(editor.scene().mesh.contactRatio, d.geometry.contactRatio);
}

TEST_F(GeometryEditorFixture, ProfileShiftAndModuleEditsFollowCore) {
    const Scene start = freeFzg();
    editor.setScene(start);
    ASSERT_TRUE(editor.editField("geometry.profile_shift.1", 0.4));
    ASSERT_TRUE(editor.editField("geometry.module", 5.0));       // mm
    ASSERT_TRUE(editor.editField("geometry.face_width", 12.7));  // mm
    Scene expected = start;
    expected.geometry->design.profileShift[0] = 0.4;
    expected.geometry->design.module = 0.005;
    expected.geometry->design.faceWidth = 0.0127;  // exactly, not 12.7 / 1e3
    ASSERT_TRUE(applyGeometry(expected).empty());
    EXPECT_EQ(editor.scene(), expected);
    EXPECT_EQ(stack.count(), 3);
}

TEST_F(GeometryEditorFixture, BadGeometryIsMarkedAndNeverReachesTheScene) {
    // The FZG drawing fixes a = 91.5 mm: z1 = 18 needs another x1 + x2.
    const Scene fzg = presetScene("fzg-type-c");
    editor.setScene(fzg);
    typeInto(editor.spinBox("geometry.teeth.1"), QStringLiteral("18"));
    EXPECT_EQ(editor.scene(), fzg);
    EXPECT_EQ(stack.count(), 0);
    const QString error = editor.fieldError("geometry.teeth.1");
    EXPECT_TRUE(error.contains(QStringLiteral("geometry.centre_distance"))) << error.toStdString();
    EXPECT_TRUE(error.contains(QStringLiteral("x1 + x2"))) << error.toStdString();
    EXPECT_TRUE(editor.spinBox("geometry.teeth.1")->property("invalid").toBool());
    EXPECT_EQ(editor.spinBox("geometry.teeth.1")->value(), 18);  // kept, not clamped

    // Too few teeth for the profile shift (undercut), a pointed tip: the limit is named.
    editor.setScene(freeFzg());
    const Scene free = editor.scene();
    EXPECT_FALSE(editor.editField("geometry.teeth.1", 9));
    EXPECT_EQ(editor.scene(), free);
    EXPECT_FALSE(editor.fieldError("geometry.teeth.1").isEmpty());
    EXPECT_FALSE(editor.editField("geometry.module", -1.0));
    EXPECT_TRUE(editor.fieldError("geometry.module").contains(QStringLiteral("geometry.module")));
    EXPECT_EQ(editor.scene(), free);
    EXPECT_FALSE(editor.editField("geometry.material.poisson_ratio", 0.6));
    EXPECT_TRUE(
        editor.fieldError("geometry.material.poisson_ratio").contains(QStringLiteral("0.49")));
    EXPECT_EQ(editor.scene(), free);
    // Correcting the field clears the mark.
    EXPECT_TRUE(editor.editField("geometry.material.poisson_ratio", 0.3));
    EXPECT_TRUE(editor.fieldError("geometry.material.poisson_ratio").isEmpty());
}

TEST_F(GeometryEditorFixture, DerivedValuesShowBothStiffnessMeansAndTheNaturalFrequencies) {
    const Scene fzg = presetScene("fzg-type-c");
    editor.setScene(fzg);
    const auto d = deriveGeometry(fzg);
    ASSERT_TRUE(d.errors.empty());
    EXPECT_EQ(editor.derivedText(QStringLiteral("contact_ratio")).toDouble(),
              d.geometry.contactRatio);
    const auto number = [](const QString& text) {
        return text.section(QLatin1Char(' '), 0, 0).toDouble();
    };
    EXPECT_EQ(number(editor.derivedText(QStringLiteral("k_iso6336"))), d.iso.kMean);
    const auto pe = geometry::potentialEnergyTable(fzg.geometry->design, d.geometry,
                                                   kPotentialEnergySamples, kPotentialEnergyPanels);
    EXPECT_EQ(number(editor.derivedText(QStringLiteral("k_potential_energy"))), pe.kMean);
    const auto modes = modalAnalysis(fzg);
    ASSERT_EQ(modes.frequency.size(), 5U);
    for (int n = 0; n < 5; ++n)
        EXPECT_EQ(number(editor.derivedText(QStringLiteral("f%1").arg(n + 1))),
                  modes.frequency[static_cast<std::size_t>(n)]);

    // Switching the stiffness model is one undoable command that re-derives k-bar.
    const int index =
        editor.stiffnessModelBox()->findData(static_cast<int>(StiffnessModel::PotentialEnergy));
    editor.stiffnessModelBox()->setCurrentIndex(index);
    emit editor.stiffnessModelBox()->activated(index);
    ASSERT_EQ(stack.count(), 1);
    EXPECT_EQ(editor.scene().geometry->stiffnessModel, StiffnessModel::PotentialEnergy);
    EXPECT_EQ(editor.scene().mesh.kMean, pe.kMean);
    stack.undo();
    EXPECT_EQ(editor.scene(), fzg);
}

TEST_F(GeometryEditorFixture, ConvertToLumpedIsCoresLumpedSceneAndUndoable) {
    const Scene fzg = presetScene("fzg-type-c");
    editor.setScene(fzg);
    auto* button = editor.findChild<QPushButton*>(QStringLiteral("geometry.to_lumped"));
    ASSERT_NE(button, nullptr);
    QTest::mouseClick(button, Qt::LeftButton);
    ASSERT_EQ(stack.count(), 1);
    EXPECT_EQ(editor.scene(), lumpedScene(fzg));
    EXPECT_FALSE(editor.scene().geometry.has_value());
    EXPECT_TRUE(editor.findChild<QGroupBox*>(QStringLiteral("group.Geometry"))->isHidden());
    EXPECT_TRUE(editor.spinBox("mesh.contact_ratio")->isEnabled());
    EXPECT_EQ(editor.spinBox("mesh.contact_ratio")->value(), fzg.mesh.contactRatio);
    stack.undo();
    EXPECT_EQ(editor.scene(), fzg);
    // A lumped scene has nothing to convert.
    editor.setScene(lumpedScene(fzg));
    EXPECT_FALSE(editor.convertToLumped());
    EXPECT_EQ(stack.count(), 1);
}

}  // namespace
}  // namespace strutt::ui::test
