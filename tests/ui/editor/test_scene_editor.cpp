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
#include <limits>
#include <vector>

#include "strutt/scene/scene_io.h"
#include "strutt/scene/scene_paths.h"
#include "strutt/ui/editor/scene_editor.h"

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

TEST_F(SceneEditorFixture, SurfaceDeviationsAreOneRowOfTrackedPairs) {
    // Table 1: c = 1.4, gamma = 0.28 -> ceil(1.68) = 2 tooth pairs.
    const QString g1 = QStringLiteral("mesh.surface_deviation.1");
    const QString g2 = QStringLiteral("mesh.surface_deviation.2");
    const QString g3 = QStringLiteral("mesh.surface_deviation.3");
    const QString g4 = QStringLiteral("mesh.surface_deviation.4");
    for (const QString& path : {g1, g2, g3, g4}) {
        ASSERT_TRUE(editor.fieldPaths().contains(path)) << path.toStdString();
        ASSERT_NE(editor.spinBox(path), nullptr);
        EXPECT_EQ(editor.groupOf(path), QStringLiteral("Mesh"));
        EXPECT_EQ(editor.unitOf(path), QStringLiteral("m"));  // like the backlash
        EXPECT_EQ(editor.spinBox(path)->value(), 0.0);
        const QString tip = editor.spinBox(path)->toolTip();
        EXPECT_TRUE(tip.contains(QStringLiteral("tooth surface deviation g_i")))
            << tip.toStdString();
        EXPECT_TRUE(tip.contains(QStringLiteral("Eq. (13)"))) << tip.toStdString();
        EXPECT_TRUE(tip.contains(QStringLiteral("g_i > 0 = material removed")));
        EXPECT_TRUE(tip.contains(QStringLiteral("used by the response and sweep (linear: a static transmission error), not by stability")));
    }
    EXPECT_TRUE(editor.spinBox(g2)->toolTip().startsWith(QStringLiteral("g\u2082 \u2014")));
    EXPECT_TRUE(editor.spinBox(g1)->isVisibleTo(&editor));
    EXPECT_TRUE(editor.spinBox(g2)->isVisibleTo(&editor));
    EXPECT_FALSE(editor.spinBox(g3)->isVisibleTo(&editor));
    EXPECT_FALSE(editor.spinBox(g4)->isVisibleTo(&editor));
    // All in one row: same height on screen, left to right.
    editor.resize(440, 900);
    editor.show();
    EXPECT_EQ(editor.spinBox(g1)->y(), editor.spinBox(g2)->y());
    EXPECT_LT(editor.spinBox(g1)->x(), editor.spinBox(g2)->x());

    // c = 2.5, gamma = 0.9 -> 4 pairs: all four boxes.
    ASSERT_TRUE(editor.editField("mesh.contact_ratio", 2.5));
    ASSERT_TRUE(editor.editField("mesh.gamma", 0.9));
    EXPECT_TRUE(editor.spinBox(g4)->isVisibleTo(&editor));
    stack.undo();
    stack.undo();
    EXPECT_FALSE(editor.spinBox(g3)->isVisibleTo(&editor));
    // Dimensionless scenes: no unit.
    editor.setScene(presetScene("liu-parker-sec5"));
    EXPECT_EQ(editor.unitOf(g2), QString());
}

TEST_F(SceneEditorFixture, EditingASurfaceDeviationIsOneUndoableCommand) {
    const QString g2 = QStringLiteral("mesh.surface_deviation.2");
    QSignalSpy changed(&editor, &SceneEditor::sceneChanged);
    editor.spinBox(g2)->setValue(5e-6);  // as typed
    EXPECT_EQ(editor.scene().mesh.surfaceDeviation, (std::vector<double>{0.0, 5e-6}));
    EXPECT_EQ(stack.count(), 1);
    EXPECT_EQ(changed.count(), 1);
    Scene expected = original;
    expected.mesh.surfaceDeviation = {0.0, 5e-6};
    EXPECT_EQ(editor.scene(), expected);  // nothing else changed
    EXPECT_EQ(stack.undoText(), QStringLiteral("Set Surface deviation g\u2082 to 5e-06"));

    ASSERT_TRUE(editor.editField("mesh.surface_deviation.1", -2e-6));
    EXPECT_EQ(editor.scene().mesh.surfaceDeviation, (std::vector<double>{-2e-6, 5e-6}));
    ASSERT_TRUE(editor.editField(g2, 0.0));  // trailing zeros are dropped
    EXPECT_EQ(editor.scene().mesh.surfaceDeviation, (std::vector<double>{-2e-6}));
    EXPECT_EQ(stack.count(), 3);

    stack.undo();
    EXPECT_EQ(editor.scene().mesh.surfaceDeviation, (std::vector<double>{-2e-6, 5e-6}));
    EXPECT_EQ(editor.spinBox(g2)->value(), 5e-6);
    stack.undo();
    stack.undo();
    EXPECT_EQ(editor.scene(), original);
    EXPECT_TRUE(editor.scene().mesh.surfaceDeviation.empty());
    EXPECT_EQ(editor.spinBox(g2)->value(), 0.0);
    stack.redo();
    EXPECT_EQ(editor.scene(), expected);
    EXPECT_EQ(editor.spinBox(g2)->value(), 5e-6);
    // Setting it back to 0 gives the scene without deviations again.
    ASSERT_TRUE(editor.editField(g2, 0.0));
    EXPECT_EQ(editor.scene(), original);
}

TEST_F(SceneEditorFixture, InvalidSurfaceDeviationsAreNamedAndNeverApplied) {
    const QString g2 = QStringLiteral("mesh.surface_deviation.2");
    QSignalSpy rejected(&editor, &SceneEditor::editRejected);
    EXPECT_FALSE(editor.editField(g2, std::numeric_limits<double>::quiet_NaN()));
    EXPECT_EQ(editor.scene(), original);
    EXPECT_EQ(stack.count(), 0);
    EXPECT_EQ(rejected.count(), 1);
    EXPECT_TRUE(editor.errorText().contains(QStringLiteral("mesh.surface_deviation.2")))
        << editor.errorText().toStdString();
    EXPECT_TRUE(editor.errorText().contains(QStringLiteral("not a finite number")));
    EXPECT_EQ(editor.fieldError(g2), editor.errorText());
    EXPECT_TRUE(editor.spinBox(g2)->property("invalid").toBool());
    editor.spinBox(g2)->setValue(1e-6);  // corrected
    EXPECT_EQ(editor.scene().mesh.surfaceDeviation, (std::vector<double>{0.0, 1e-6}));
    EXPECT_TRUE(editor.errorText().isEmpty());
    EXPECT_FALSE(editor.spinBox(g2)->property("invalid").toBool());

    // Three deviations at c = 2.5, gamma = 0.28 (3 pairs); then c = 1.4 would track only 2:
    // the c edit is rejected with the deviation's message, nothing changes.
    ASSERT_TRUE(editor.editField("mesh.contact_ratio", 2.5));
    ASSERT_TRUE(editor.spinBox(QStringLiteral("mesh.surface_deviation.3"))->isVisibleTo(&editor));
    ASSERT_TRUE(editor.editField("mesh.surface_deviation.3", 3e-6));
    const Scene before = editor.scene();
    const int commands = stack.count();
    QDoubleSpinBox* c = editor.spinBox("mesh.contact_ratio");
    c->setValue(1.4);
    EXPECT_EQ(editor.scene(), before);
    EXPECT_EQ(stack.count(), commands);
    EXPECT_EQ(c->value(), 1.4);  // not clamped
    const QString error = editor.errorText();
    EXPECT_TRUE(error.contains(QStringLiteral(
        "mesh.surface_deviation has 3 entries; the waveform tracks 2 tooth pairs for c = 1.4, "
        "gamma = 0.28")))
        << error.toStdString();
    EXPECT_EQ(editor.fieldError("mesh.contact_ratio"), error);
    // Clearing g_3 first makes the same c acceptable.
    c->setValue(2.5);
    ASSERT_TRUE(editor.editField("mesh.surface_deviation.3", 0.0));
    c->setValue(1.4);
    EXPECT_EQ(editor.scene().mesh.contactRatio, 1.4);
    EXPECT_TRUE(editor.errorText().isEmpty()) << editor.errorText().toStdString();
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
