// SceneEditor: every group's fields, units, tooltips, validation messages, undo/redo, slider
// drags merged into one command.
#include <gtest/gtest.h>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QSignalSpy>
#include <QSlider>
#include <QTest>
#include <QUndoStack>

#include "strutt/scene_io.h"
#include "strutt/scene_paths.h"
#include "strutt/ui/scene_editor.h"

namespace strutt::ui::test {
namespace {

struct SceneEditorFixture : ::testing::Test {
    void SetUp() override {
        original = presetScene("liu-parker-table1");  // SI, every effect meaningful
        editor.setScene(original);
    }
    QUndoStack stack;
    SceneEditor editor{&stack};
    Scene original;
};

double fieldValue(const Scene& s, const QString& path) {
    if (path == QStringLiteral("pinion.teeth")) return s.pinion.teeth;
    if (path == QStringLiteral("gear.teeth")) return s.gear.teeth;
    return numericField(s, path.toStdString()).value();
}

TEST_F(SceneEditorFixture, EveryGroupAndFieldIsThereWithTooltipAndUnit) {
    const QStringList expected = {
        "pinion.teeth", "pinion.base_radius", "pinion.inertia", "pinion.mass", "pinion.kx",
        "pinion.ky", "gear.teeth", "gear.base_radius", "gear.inertia", "gear.mass", "gear.kx",
        "gear.ky", "mesh.k_mean", "mesh.epsilon", "mesh.contact_ratio", "mesh.alpha",
        "mesh.gamma", "friction.mu", "friction.beta", "damping.zeta", "load.torque",
        "load.backlash"};
    const QStringList paths = editor.fieldPaths();
    for (const QString& path : expected) {
        ASSERT_TRUE(paths.contains(path)) << path.toStdString();
        QDoubleSpinBox* box = editor.spinBox(path);
        ASSERT_NE(box, nullptr) << path.toStdString();
        EXPECT_FALSE(box->toolTip().isEmpty()) << path.toStdString();
        EXPECT_TRUE(box->toolTip().contains(QStringLiteral("Eq.")) ||
                    box->toolTip().contains(QStringLiteral("Sec.")))
            << path.toStdString() << ": " << box->toolTip().toStdString();
        EXPECT_EQ(box->value(), fieldValue(original, path)) << path.toStdString();  // exact
    }
    EXPECT_TRUE(editor.spinBox("mesh.epsilon")->toolTip().startsWith(QStringLiteral("\u03b5 \u2014")));
    EXPECT_TRUE(editor.spinBox("mesh.epsilon")->toolTip().contains(QStringLiteral("Eq. (5)")));
    EXPECT_EQ(editor.groupOf("pinion.kx"), QStringLiteral("Gears"));
    EXPECT_EQ(editor.groupOf("mesh.gamma"), QStringLiteral("Mesh"));
    EXPECT_EQ(editor.groupOf("friction.beta"), QStringLiteral("Friction"));
    EXPECT_EQ(editor.groupOf("damping.zeta"), QStringLiteral("Damping"));
    EXPECT_EQ(editor.groupOf("load.backlash"), QStringLiteral("Load"));
    EXPECT_EQ(editor.groupOf("effects.translations"), QStringLiteral("Effects"));
    EXPECT_EQ(editor.effectPaths().size(), 6);
    for (const char* path : {"mesh.epsilon", "friction.mu", "friction.beta", "mesh.contact_ratio",
                             "damping.zeta"})
        EXPECT_NE(editor.slider(path), nullptr) << path;

    // SI units in an SI scene, dimensionless in a dimensionless one.
    EXPECT_EQ(editor.unitOf("pinion.kx"), QStringLiteral("N/m"));
    EXPECT_EQ(editor.unitOf("pinion.mass"), QStringLiteral("kg"));
    EXPECT_EQ(editor.unitOf("gear.inertia"), QStringLiteral("kg m\u00b2"));
    EXPECT_EQ(editor.unitOf("load.torque"), QStringLiteral("N m"));
    EXPECT_EQ(editor.unitOf("load.backlash"), QStringLiteral("m"));
    EXPECT_EQ(editor.unitOf("mesh.epsilon"), QString());
    editor.setScene(presetScene("liu-parker-sec5"));
    EXPECT_EQ(editor.unitOf("pinion.kx"), QString());
    EXPECT_EQ(editor.unitOf("load.torque"), QString());
}

struct Edit {
    const char* path;
    double value;
};

TEST_F(SceneEditorFixture, EachGroupsEditIsOneUndoableCommand) {
    const Edit edits[] = {{"pinion.teeth", 40},         {"gear.base_radius", 0.07},
                          {"pinion.inertia", 0.003},    {"gear.mass", 2.5},
                          {"pinion.kx", 4e8},           {"gear.ky", 1e9},
                          {"mesh.k_mean", 3.1e8},       {"mesh.epsilon", 0.2},
                          {"mesh.contact_ratio", 1.6},  {"mesh.alpha", 0.5},
                          {"mesh.gamma", 0.3},          {"friction.mu", 0.07},
                          {"friction.beta", 0.02},      {"damping.zeta", 0.05},
                          {"load.torque", 250},         {"load.backlash", 2e-4}};
    for (const auto& [path, value] : edits) {
        SCOPED_TRACE(path);
        stack.clear();
        editor.setScene(original);
        QSignalSpy changed(&editor, &SceneEditor::sceneChanged);
        ASSERT_TRUE(editor.editField(path, value));
        EXPECT_EQ(fieldValue(editor.scene(), path), value);
        EXPECT_EQ(stack.count(), 1);
        EXPECT_EQ(changed.count(), 1);
        Scene expected = original;
        if (QString(path) == "pinion.teeth")
            expected.pinion.teeth = static_cast<int>(value);
        else
            setNumericField(expected, path, value);
        EXPECT_EQ(editor.scene(), expected);  // nothing else changed
        stack.undo();
        EXPECT_EQ(editor.scene(), original);
        EXPECT_EQ(editor.spinBox(path)->value(), fieldValue(original, path));
        stack.redo();
        EXPECT_EQ(editor.scene(), expected);
        EXPECT_EQ(editor.spinBox(path)->value(), value);
    }

    // Effects and the bending form.
    stack.clear();
    editor.setScene(original);
    editor.effectBox("effects.translations")->click();
    EXPECT_TRUE(editor.scene().effects.translations);
    editor.effectBox("effects.damping")->click();
    EXPECT_FALSE(editor.scene().effects.damping);
    editor.editBendingForm(BendingForm::PerPair);
    EXPECT_EQ(editor.scene().mesh.bendingForm, BendingForm::PerPair);
    EXPECT_EQ(editor.bendingFormBox()->currentData().toInt(), static_cast<int>(BendingForm::PerPair));
    EXPECT_EQ(stack.count(), 3);
    stack.undo();
    EXPECT_EQ(editor.scene().mesh.bendingForm, BendingForm::Paper);
    stack.undo();
    EXPECT_TRUE(editor.scene().effects.damping);
    EXPECT_TRUE(editor.effectBox("effects.damping")->isChecked());
    stack.undo();
    EXPECT_EQ(editor.scene(), original);
    EXPECT_FALSE(editor.effectBox("effects.translations")->isChecked());

    // The friction-moment sign (docs/model.md): one undoable command, the box follows.
    ASSERT_NE(editor.momentSignBox(), nullptr);
    editor.editMomentSign(MomentSign::Physical);
    EXPECT_EQ(editor.scene().friction.momentSign, MomentSign::Physical);
    EXPECT_EQ(editor.momentSignBox()->currentData().toInt(), static_cast<int>(MomentSign::Physical));
    EXPECT_EQ(stack.count(), 1);  // the three undone commands were discarded by the new one
    stack.undo();
    EXPECT_EQ(editor.scene(), original);
    EXPECT_EQ(editor.momentSignBox()->currentData().toInt(), static_cast<int>(MomentSign::Paper));
}

struct Bad {
    const char* path;
    double value;
    const char* mentions;  ///< part of the allowed range in the message
};

TEST_F(SceneEditorFixture, InvalidValuesAreShownNamedAndNeverApplied) {
    const Bad bad[] = {{"pinion.teeth", 3, "6 <= teeth <= 1000"},
                       {"gear.teeth", 40.5, "whole number"},
                       {"pinion.base_radius", 0, "base_radius > 0"},
                       {"gear.kx", -1e8, "kx > 0"},
                       {"mesh.k_mean", -5, "k_mean > 0"},
                       {"mesh.epsilon", 1.5, "epsilon <= 1"},
                       {"mesh.contact_ratio", 3, "contact_ratio < 3"},
                       {"mesh.alpha", -0.1, "0 <= alpha"},
                       {"mesh.gamma", 1, "gamma < 1"},
                       {"friction.mu", 1.2, "mu <= 1"},
                       {"friction.beta", 1, "beta < 1"},
                       {"damping.zeta", 1, "zeta < 1"},
                       {"load.torque", -1, "torque >= 0"},
                       {"load.backlash", -1e-4, "backlash >= 0"}};
    for (const auto& [path, value, mentions] : bad) {
        SCOPED_TRACE(path);
        stack.clear();
        editor.setScene(original);
        QSignalSpy rejected(&editor, &SceneEditor::editRejected);
        QDoubleSpinBox* box = editor.spinBox(path);
        box->setValue(value);  // as typed
        EXPECT_EQ(editor.scene(), original);  // not applied
        EXPECT_EQ(stack.count(), 0);          // no command
        EXPECT_EQ(box->value(), value);       // not clamped
        EXPECT_EQ(rejected.count(), 1);
        const QString error = editor.errorText();
        EXPECT_TRUE(error.contains(QString(path))) << error.toStdString();
        EXPECT_TRUE(error.contains(QString(mentions))) << error.toStdString();
        EXPECT_EQ(editor.fieldError(path), error);
        EXPECT_TRUE(box->property("invalid").toBool());  // red
        EXPECT_EQ(box->palette().color(QPalette::Base), QColor(0xfd, 0xe0, 0xe0));
        EXPECT_TRUE(box->toolTip().startsWith(error));
        // The group shows the message under its fields.
        auto* group = editor.findChild<QGroupBox*>(QStringLiteral("group.") + editor.groupOf(path));
        ASSERT_NE(group, nullptr);
        bool shown = false;
        for (auto* label : group->findChildren<QLabel*>())
            shown = shown || (label->isVisibleTo(&editor) && label->text().contains(error));
        EXPECT_TRUE(shown);

        // Corrected: accepted, marks gone.
        const double good = fieldValue(original, path) == 0 ? 1e-5 : fieldValue(original, path) * 1.01;
        const double fixed = QString(path).endsWith("teeth") ? fieldValue(original, path) + 1 : good;
        box->setValue(fixed);
        EXPECT_EQ(fieldValue(editor.scene(), path), fixed);
        EXPECT_TRUE(editor.errorText().isEmpty()) << editor.errorText().toStdString();
        EXPECT_TRUE(editor.fieldError(path).isEmpty());
        EXPECT_FALSE(box->property("invalid").toBool());
        EXPECT_NE(box->palette().color(QPalette::Base), QColor(0xfd, 0xe0, 0xe0));
    }
}

TEST_F(SceneEditorFixture, TypedTextIsParsedExactlyWithPointOrComma) {
    QDoubleSpinBox* mu = editor.spinBox("friction.mu");
    mu->selectAll();
    QTest::keyClicks(mu, QStringLiteral("0.125"));
    QTest::keyClick(mu, Qt::Key_Return);
    EXPECT_EQ(editor.scene().friction.mu, 0.125);
    mu->selectAll();
    QTest::keyClicks(mu, QStringLiteral("0,25"));
    QTest::keyClick(mu, Qt::Key_Return);
    EXPECT_EQ(editor.scene().friction.mu, 0.25);
    // Large SI values show exactly (no rounding to 4 decimals, no clamping to 1000).
    EXPECT_EQ(editor.spinBox("pinion.kx")->value(), original.pinion.kx);
    EXPECT_EQ(editor.spinBox("pinion.kx")->text().toDouble(), original.pinion.kx);
}

TEST_F(SceneEditorFixture, OneSliderDragIsOneCommand) {
    QSlider* slider = editor.slider("mesh.epsilon");
    ASSERT_NE(slider, nullptr);
    slider->setSliderDown(true);  // press
    for (int position : {100, 200, 300, 400}) slider->setValue(position);
    slider->setSliderDown(false);  // release
    EXPECT_EQ(stack.count(), 1);
    EXPECT_DOUBLE_EQ(editor.scene().mesh.epsilon, 0.2);  // 400 / 1000 of [0, 0.5]
    EXPECT_DOUBLE_EQ(editor.spinBox("mesh.epsilon")->value(), 0.2);

    slider->setSliderDown(true);  // a second drag: its own command
    slider->setValue(100);
    slider->setValue(120);
    slider->setSliderDown(false);
    EXPECT_EQ(stack.count(), 2);
    EXPECT_DOUBLE_EQ(editor.scene().mesh.epsilon, 0.06);
    stack.undo();
    EXPECT_DOUBLE_EQ(editor.scene().mesh.epsilon, 0.2);
    stack.undo();
    EXPECT_EQ(editor.scene(), original);
    EXPECT_EQ(slider->value(), static_cast<int>(std::lround(original.mesh.epsilon / 0.5 * 1000)));
}

TEST_F(SceneEditorFixture, HillScenesShowTheHillGroupOnly) {
    editor.setScene(presetScene("mathieu"));
    auto* hill = editor.findChild<QGroupBox*>(QStringLiteral("group.Hill equation"));
    auto* gears = editor.findChild<QGroupBox*>(QStringLiteral("group.Gears"));
    ASSERT_NE(hill, nullptr);
    ASSERT_NE(gears, nullptr);
    EXPECT_TRUE(hill->isVisibleTo(&editor));
    EXPECT_FALSE(gears->isVisibleTo(&editor));
    ASSERT_TRUE(editor.editField("hill.q", 2.5));
    EXPECT_EQ(editor.scene().hill.q, 2.5);
    ASSERT_TRUE(editor.editField("damping.zeta", 0.01));
    EXPECT_EQ(editor.scene().damping.zeta, 0.01);
    EXPECT_FALSE(editor.editField("hill.omega0", 0));
    EXPECT_TRUE(editor.errorText().contains("hill.omega0"));
}

TEST_F(SceneEditorFixture, InvalidFieldPicture) {
    // For looking at: the red field, its message under the group and the summary.
    editor.resize(440, 900);
    editor.spinBox("mesh.epsilon")->setValue(1.5);
    editor.spinBox("gear.kx")->setValue(-3);
    EXPECT_TRUE(editor.errorText().contains("gear.kx"));  // the last rejection
    EXPECT_FALSE(editor.fieldError("mesh.epsilon").isEmpty());
    editor.grab().save(QStringLiteral(STRUTT_TEST_OUTPUT_DIR "/scene-editor-invalid.png"));
}

}  // namespace
}  // namespace strutt::ui::test
