#include "strutt/ui/editor/scene_editor.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPalette>
#include <QPushButton>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QSlider>
#include <QUndoStack>
#include <QRegularExpression>
#include <QVBoxLayout>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <exception>
#include <limits>
#include <string>
#include <vector>

#include "editor/field_guard.h"
#include "editor/number_spin_box.h"
#include "editor/scene_edit_command.h"
#include "editor/scene_editor_field.h"
#include "strutt/model/mesh.h"
#include "strutt/scene/scene_geometry.h"

namespace strutt::ui {
namespace {

constexpr int kSliderSteps = 1000;

/// Step of the spin box arrows: about a tenth of the value's magnitude.
double stepFor(double value, bool integer) {
    if (integer) return 1.0;
    if (value == 0.0 || !std::isfinite(value)) return 0.01;
    return std::pow(10.0, std::floor(std::log10(std::fabs(value))) - 1.0);
}

}  // namespace

SceneEditor::SceneEditor(QUndoStack* undoStack, QWidget* parent)
    : QWidget(parent), m_undoStack(undoStack) {
    buildFields();
    buildLayout();
    setScene(m_scene);
}

SceneEditor::~SceneEditor() = default;

void SceneEditor::buildLayout() {
    auto* content = new QWidget;
    auto* contentLayout = new QVBoxLayout(content);
    contentLayout->setContentsMargins(4, 4, 4, 4);

    m_nameLabel = new QLabel(content);
    m_nameLabel->setObjectName(QStringLiteral("sceneName"));
    m_nameLabel->setWordWrap(true);
    m_nameLabel->setTextFormat(Qt::PlainText);
    QFont bold = m_nameLabel->font();
    bold.setBold(true);
    m_nameLabel->setFont(bold);
    m_descriptionLabel = new QLabel(content);
    m_descriptionLabel->setWordWrap(true);
    m_descriptionLabel->setTextFormat(Qt::PlainText);
    m_descriptionLabel->setStyleSheet(QStringLiteral("color: #555555;"));
    contentLayout->addWidget(m_nameLabel);
    contentLayout->addWidget(m_descriptionLabel);

    const auto makeSpin = [this](Field& f, QWidget* parent) {
        auto* box = new NumberSpinBox(parent);
        box->setObjectName(f.path);
        box->setToolTip(f.tooltip);
        box->setAccessibleName(f.label);
        f.spinBox = box;
        const QString path = f.path;
        connect(box, &QDoubleSpinBox::valueChanged, this,
                [this, path](double value) { editField(path, value); });
        return box;
    };
    const auto makeUnit = [](Field& f, QWidget* parent) {
        auto* unit = new QLabel(parent);
        unit->setObjectName(f.path + QStringLiteral(".unit"));
        unit->setMinimumWidth(34);
        f.unitLabel = unit;
        return unit;
    };
    const auto makeGroupError = [](QWidget* parent) {
        // One line whose place is kept while hidden, so a message never moves the fields below
        // it under the cursor (issue #13); the whole text is in the tooltip and in the summary.
        auto* label = new QLabel(parent);
        label->setWordWrap(false);
        label->setStyleSheet(QStringLiteral("color: #b00020;"));
        label->setFixedHeight(label->fontMetrics().lineSpacing() + 2);
        QSizePolicy policy(QSizePolicy::Ignored, QSizePolicy::Fixed);
        policy.setRetainSizeWhenHidden(true);
        label->setSizePolicy(policy);
        label->hide();
        return label;
    };

    // Gears: one row per property, pinion and gear side by side.
    {
        auto* group = new QGroupBox(kGears, content);
        group->setObjectName(QStringLiteral("group.Gears"));
        auto* grid = new QGridLayout(group);
        grid->addWidget(new QLabel(tr("<b>Pinion</b>"), group), 0, 1, Qt::AlignHCenter);
        grid->addWidget(new QLabel(tr("<b>Gear</b>"), group), 0, 2, Qt::AlignHCenter);
        auto* error = makeGroupError(group);
        static const char* properties[] = {"teeth", "base_radius", "inertia", "mass", "kx", "ky"};
        int row = 1;
        for (const char* property : properties) {
            Field* pinion = field(QStringLiteral("pinion.") + QLatin1String(property));
            Field* gear = field(QStringLiteral("gear.") + QLatin1String(property));
            QString label = pinion->label;
            label.chop(1);  // "Teeth N1" -> "Teeth N"
            auto* rowLabel = new QLabel(label, group);
            rowLabel->setToolTip(pinion->tooltip);
            pinion->rowLabel = rowLabel;
            gear->rowLabel = rowLabel;
            grid->addWidget(rowLabel, row, 0);
            // Two columns of exact values: no arrow buttons, so that long values (inertias from
            // eta, bearing stiffnesses from frequencies) fit; the keyboard arrows still step.
            for (auto [f, column] : {std::pair{pinion, 1}, std::pair{gear, 2}}) {
                auto* box = makeSpin(*f, group);
                box->setButtonSymbols(QAbstractSpinBox::NoButtons);
                box->setMinimumWidth(80);  // two columns in a 900 px window (issue #13)
                grid->addWidget(box, row, column);
            }
            auto* unit = makeUnit(*pinion, group);
            gear->unitLabel = unit;
            grid->addWidget(unit, row, 3);
            pinion->groupError = error;
            gear->groupError = error;
            ++row;
        }
        grid->addWidget(error, row, 0, 1, 4);
        grid->setColumnStretch(1, 1);
        grid->setColumnStretch(2, 1);
        contentLayout->addWidget(group);
        m_gearGroups.push_back(group);
    }

    // The surface deviations g_1 .. g_4 in one row, "g₁ [ ] g₂ [ ] ...", with one unit.
    const auto addDeviationRow = [&](QGridLayout* grid, int row, QWidget* group, QLabel* error) {
        Field* first = field(QStringLiteral("mesh.surface_deviation.1"));
        auto* rowLabel = new QLabel(tr("Surface deviations"), group);
        rowLabel->setToolTip(first->tooltip);
        auto* unit = makeUnit(*first, group);
        auto* box = new QHBoxLayout;
        box->setSpacing(4);
        for (auto& f : m_fields) {
            if (f.pair == 0) continue;
            auto* spin = makeSpin(f, group);
            spin->setMinimumWidth(56);
            auto* pairLabel = new QLabel(f.label.section(QLatin1Char(' '), -1), group);  // "g₂"
            pairLabel->setToolTip(f.tooltip);
            pairLabel->setBuddy(spin);
            f.pairLabel = pairLabel;
            f.rowLabel = rowLabel;
            f.unitLabel = unit;
            f.groupError = error;
            box->addWidget(pairLabel);
            box->addWidget(spin, 1);
        }
        rowLabel->setBuddy(first->spinBox);
        grid->addWidget(rowLabel, row, 0);
        grid->addLayout(box, row, 1);
        grid->addWidget(unit, row, 2);
    };

    const auto addGroup = [&](const QString& title) {
        auto* group = new QGroupBox(title, content);
        group->setObjectName(QStringLiteral("group.") + title);
        auto* grid = new QGridLayout(group);
        auto* error = makeGroupError(group);
        int row = 0;
        for (auto& f : m_fields) {
            if (f.group != title) continue;
            if (f.pair != 0) {
                if (f.pair == 1) addDeviationRow(grid, row++, group, error);
                continue;
            }
            auto* rowLabel = new QLabel(f.label, group);
            rowLabel->setToolTip(f.tooltip);
            rowLabel->setBuddy(makeSpin(f, group));
            f.rowLabel = rowLabel;
            f.groupError = error;
            grid->addWidget(rowLabel, row, 0);
            if (f.hasSlider) {
                auto* box = new QHBoxLayout;
                auto* slider = new QSlider(Qt::Horizontal, group);
                slider->setObjectName(f.path + QStringLiteral(".slider"));
                slider->setRange(0, kSliderSteps);
                slider->setToolTip(f.tooltip);
                slider->setMinimumWidth(60);
                f.slider = slider;
                const QString path = f.path;
                connect(slider, &QSlider::sliderPressed, this, [this] {
                    ++m_dragCounter;
                    emit sliderDragStarted();
                });
                connect(slider, &QSlider::sliderReleased, this, [this] { emit sliderDragFinished(); });
                connect(slider, &QSlider::valueChanged, this, [this, path](int position) {
                    if (Field* target = field(path)) onSliderMoved(*target, position);
                });
                box->addWidget(slider, 1);
                box->addWidget(f.spinBox, 0);
                grid->addLayout(box, row, 1);
            } else {
                grid->addWidget(f.spinBox, row, 1);
            }
            grid->addWidget(makeUnit(f, group), row, 2);
            ++row;
        }
        // A labelled choice (enum field) spanning the value and unit columns.
        const auto addChoice = [&](const QString& path, const QString& text, const QString& tip,
                                   const QList<QPair<QString, int>>& items) {
            auto* box = new QComboBox(group);
            box->setObjectName(path);
            for (const auto& [name, value] : items) box->addItem(name, value);
            box->setToolTip(tip);
            auto* label = new QLabel(text, group);
            label->setToolTip(tip);
            label->setBuddy(box);
            grid->addWidget(label, row, 0);
            grid->addWidget(box, row, 1, 1, 2);
            ++row;
            return box;
        };
        if (title == kMesh) {
            m_bendingForm = addChoice(
                QStringLiteral("mesh.bending_form"), tr("Bending form"),
                tr("How \u03b2 enters the double-contact ramp: \u2018paper\u2019 keeps k_m constant "
                   "in the ramp as Eqs. (5) and (16) print it; \u2018per pair\u2019 applies "
                   "k_i = k\u0303_i (1 + sgn(v_i) \u03b2) at every instant (first order of Eq. 4)"),
                {{tr("paper (Eqs. 5, 16)"), static_cast<int>(BendingForm::Paper)},
                 {tr("per pair (Eq. 4)"), static_cast<int>(BendingForm::PerPair)}});
            connect(m_bendingForm, &QComboBox::activated, this, [this](int index) {
                editBendingForm(static_cast<BendingForm>(m_bendingForm->itemData(index).toInt()));
            });
        }
        if (title == kGeometry) {
            m_stiffnessModel = addChoice(
                QStringLiteral("geometry.stiffness_model"), tr("Stiffness model"),
                tr("Mesh stiffness from the drawing: \u2018ISO 6336\u2019 c' and c_\u03b3\u03b1 of "
                   "ISO 6336-1 method B (Eqs. 9.1, 9.2) in the paper's rectangular waveform; "
                   "\u2018potential energy\u2019 the per-pair stiffness along the path (Hertz, "
                   "bending, shear, compression, fillet foundation of Sainsot et al. 2004)"),
                {{tr("ISO 6336 (method B)"), static_cast<int>(StiffnessModel::Iso6336)},
                 {tr("potential energy"), static_cast<int>(StiffnessModel::PotentialEnergy)}});
            connect(m_stiffnessModel, &QComboBox::activated, this, [this](int index) {
                editStiffnessModel(
                    static_cast<StiffnessModel>(m_stiffnessModel->itemData(index).toInt()));
            });
        }
        if (title == kFriction) {
            m_momentSign = addChoice(
                QStringLiteral("friction.moment_sign"), tr("Moment sign"),
                tr("Sign of the friction moments L_m: \u2018paper\u2019 follows Eqs. (6), (7) and (13) as "
                   "printed (the paper's figures); \u2018physical\u2019 the free-body sign of Eq. (2) "
                   "(docs/model.md)"),
                {{tr("paper (Eq. 13 as printed)"), static_cast<int>(MomentSign::Paper)},
                 {tr("physical (Eq. 2, free body)"), static_cast<int>(MomentSign::Physical)}});
            connect(m_momentSign, &QComboBox::activated, this, [this](int index) {
                editMomentSign(static_cast<MomentSign>(m_momentSign->itemData(index).toInt()));
            });
        }
        grid->addWidget(error, row, 0, 1, 3);
        grid->setColumnStretch(1, 1);
        contentLayout->addWidget(group);
        return group;
    };
    m_hillGroup = addGroup(kHill);  // Hill scenes: first, above Damping
    // Geometry scenes: the drawing first (above Gears), the derived values beside it.
    m_geometryGroup = addGroup(kGeometry);
    contentLayout->removeWidget(m_geometryGroup);
    contentLayout->insertWidget(2, m_geometryGroup);
    {
        m_derivedGroup = new QGroupBox(tr("Derived from the geometry"), content);
        m_derivedGroup->setObjectName(QStringLiteral("group.Derived"));
        auto* grid = new QGridLayout(m_derivedGroup);
        const QString tip = tr("derived from the geometry (read-only)");
        const QList<std::pair<QString, QString>> rows = {
            {QStringLiteral("contact_ratio"), tr("Contact ratio \u03b5_\u03b1")},
            {QStringLiteral("k_iso6336"), tr("k\u0304 ISO 6336 (c_\u03b3\u03b1 b)")},
            {QStringLiteral("k_potential_energy"), tr("k\u0304 potential energy")},
            {QStringLiteral("f1"), tr("Natural frequency f\u2081")},
            {QStringLiteral("f2"), tr("Natural frequency f\u2082")},
            {QStringLiteral("f3"), tr("Natural frequency f\u2083")},
            {QStringLiteral("f4"), tr("Natural frequency f\u2084")},
            {QStringLiteral("f5"), tr("Natural frequency f\u2085")}};
        int row = 0;
        for (const auto& [key, text] : rows) {
            auto* label = new QLabel(text, m_derivedGroup);
            label->setToolTip(tip);
            auto* value = new QLabel(m_derivedGroup);
            value->setObjectName(QStringLiteral("derived.") + key);
            value->setTextInteractionFlags(Qt::TextSelectableByMouse);
            value->setToolTip(tip);
            grid->addWidget(label, row, 0);
            grid->addWidget(value, row, 1);
            m_derived.emplace_back(key, value);
            ++row;
        }
        m_toLumped = new QPushButton(tr("Convert to lumped (paper)"), m_derivedGroup);
        m_toLumped->setObjectName(QStringLiteral("geometry.to_lumped"));
        m_toLumped->setToolTip(tr("Replace the drawing by the lumped values it derives (as strutt-cli "
                                  "show --lumped): the scene computes bit-identically, and every "
                                  "paper parameter becomes editable; undo brings the drawing back"));
        connect(m_toLumped, &QPushButton::clicked, this, &SceneEditor::convertToLumped);
        grid->addWidget(m_toLumped, row, 0, 1, 2);
        grid->setColumnStretch(1, 1);
        contentLayout->insertWidget(3, m_derivedGroup);
    }
    m_gearGroups.push_back(addGroup(kMesh));
    m_gearGroups.push_back(addGroup(kFriction));
    addGroup(kDamping);
    m_gearGroups.push_back(addGroup(kLoad));

    {
        auto* group = new QGroupBox(tr("Effects"), content);
        group->setObjectName(QStringLiteral("group.Effects"));
        auto* grid = new QGridLayout(group);
        int index = 0;
        for (auto& e : m_effects) {
            auto* box = new QCheckBox(e.label, group);
            box->setObjectName(e.path);
            box->setToolTip(e.tooltip);
            e.box = box;
            grid->addWidget(box, index / 2, index % 2);
            ++index;
            const QString path = e.path;
            connect(box, &QCheckBox::toggled, this,
                    [this, path](bool on) { editEffect(path, on); });
        }
        contentLayout->addWidget(group);
        m_gearGroups.push_back(group);
    }
    contentLayout->addStretch(1);

    auto* scroll = new QScrollArea(this);
    scroll->setObjectName(QStringLiteral("sceneEditorScroll"));
    scroll->setWidget(content);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAsNeeded);  // 200 % scaling: scroll, never clip

    m_errorLabel = new QLabel(this);
    m_errorLabel->setObjectName(QStringLiteral("sceneEditorError"));
    m_errorLabel->setWordWrap(true);
    m_errorLabel->setStyleSheet(QStringLiteral("color: #b00020;"));
    m_errorLabel->hide();

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(scroll, 1);
    layout->addWidget(m_errorLabel);
    setMinimumWidth(330);
    guardFields(this);
}

void SceneEditor::setScene(const strutt::Scene& scene) {
    for (auto& f : m_fields) clearInvalid(f);
    m_lastError.clear();
    updateErrorSummary();
    applyScene(scene);
}

void SceneEditor::applyScene(const strutt::Scene& scene, bool resetFields) {
    if (resetFields)
        for (auto& f : m_fields) clearInvalid(f);
    m_scene = scene;
    showScene();
    emit sceneChanged(m_scene);
}

void SceneEditor::showScene() {
    m_nameLabel->setText(QString::fromStdString(m_scene.name.empty() ? "untitled scene" : m_scene.name));
    // Long descriptions are cut to a few lines; the whole text is the tooltip.
    constexpr int kDescriptionChars = 240;
    const QString description = QString::fromStdString(m_scene.description);
    m_descriptionLabel->setText(description.size() > kDescriptionChars
                                    ? description.left(kDescriptionChars) + QStringLiteral("\u2026")
                                    : description);
    m_descriptionLabel->setToolTip(description);
    m_descriptionLabel->setHidden(m_scene.description.empty());

    const bool gearPair = m_scene.model == ModelKind::GearPair;
    for (auto* group : m_gearGroups) group->setVisible(gearPair);
    m_hillGroup->setVisible(!gearPair);
    const bool si = m_scene.units == Units::SI;
    for (auto& f : m_fields) {
        // A field the user is correcting keeps the rejected text; the others show the scene.
        if (f.error.isEmpty()) showValue(f, f.get(m_scene));
        const QString unit = f.siUnit.isEmpty() || (f.physical && !si) ? QStringLiteral("\u2013")
                                                                        : f.siUnit;
        f.unitLabel->setText(unit);
        f.unitLabel->setToolTip(unit == QStringLiteral("\u2013") ? tr("dimensionless") : QString());
        bool used = f.hill ? !gearPair : (gearPair || f.path == QStringLiteral("damping.zeta"));
        // Mathieu and Meissner have their own period (pi, 2 pi); only the sawtooth's is set.
        if (f.path == QStringLiteral("hill.period")) used = used && m_scene.hill.kind == HillKind::Sawtooth;
        // Optional drawing values are editable only when the scene gives them.
        if (f.geometry) used = gearPair && std::isfinite(f.get(m_scene));
        const bool derived = isDerived(f.path);
        f.spinBox->setEnabled(used && !derived);
        if (f.error.isEmpty())
            f.spinBox->setToolTip(derived ? tr("derived from the geometry") + QStringLiteral("\n\n") + f.tooltip
                                          : f.tooltip);
    }
    const bool hasGeometry = gearPair && m_scene.geometry.has_value();
    m_geometryGroup->setVisible(hasGeometry);
    m_derivedGroup->setVisible(hasGeometry);
    if (hasGeometry) {
        const QSignalBlocker blocker(m_stiffnessModel);
        m_stiffnessModel->setCurrentIndex(
            m_stiffnessModel->findData(static_cast<int>(m_scene.geometry->stiffnessModel)));
    }
    showDerived();
    // As many deviations as the mesh tracks tooth pairs (and at least those the scene has).
    const int pairs = std::clamp(std::max(trackedPairCount(m_scene.mesh),
                                          static_cast<int>(m_scene.mesh.surfaceDeviation.size())),
                                 1, kDeviationPairs);
    for (auto& f : m_fields) {
        if (f.pair == 0) continue;
        f.spinBox->setVisible(f.pair <= pairs);
        f.pairLabel->setVisible(f.pair <= pairs);
    }
    {
        const QSignalBlocker blocker(m_bendingForm);
        m_bendingForm->setCurrentIndex(m_bendingForm->findData(static_cast<int>(m_scene.mesh.bendingForm)));
    }
    {
        const QSignalBlocker blocker(m_momentSign);
        m_momentSign->setCurrentIndex(m_momentSign->findData(static_cast<int>(m_scene.friction.momentSign)));
        m_momentSign->setEnabled(gearPair);
    }
    for (auto& e : m_effects) {
        const QSignalBlocker blocker(e.box);
        e.box->setChecked(m_scene.effects.*e.member);
    }
}

QStringList SceneEditor::fieldPaths() const {
    QStringList paths;
    for (const auto& f : m_fields) paths.push_back(f.path);
    return paths;
}

QStringList SceneEditor::effectPaths() const {
    QStringList paths;
    for (const auto& e : m_effects) paths.push_back(e.path);
    return paths;
}

QString SceneEditor::groupOf(const QString& path) const {
    if (const Field* f = field(path)) return f->group;
    if (path == QStringLiteral("mesh.bending_form")) return kMesh;
    if (path == QStringLiteral("friction.moment_sign")) return kFriction;
    for (const auto& e : m_effects)
        if (e.path == path) return tr("Effects");
    return {};
}

QDoubleSpinBox* SceneEditor::spinBox(const QString& path) const {
    const Field* f = field(path);
    return f != nullptr ? f->spinBox : nullptr;
}

bool SceneEditor::isDragging() const {
    for (const Field& f : m_fields)
        if (f.slider != nullptr && f.slider->isSliderDown()) return true;
    return false;
}

QSlider* SceneEditor::slider(const QString& path) const {
    const Field* f = field(path);
    return f != nullptr ? f->slider : nullptr;
}

QCheckBox* SceneEditor::effectBox(const QString& path) const {
    for (const auto& e : m_effects)
        if (e.path == path) return e.box;
    return nullptr;
}

QString SceneEditor::unitOf(const QString& path) const {
    const Field* f = field(path);
    if (f == nullptr) return {};
    const QString text = f->unitLabel->text();
    return text == QStringLiteral("\u2013") ? QString() : text;
}

QString SceneEditor::errorText() const {
    return m_errorLabel->isHidden() ? QString() : m_lastError;
}

QString SceneEditor::fieldError(const QString& path) const {
    const Field* f = field(path);
    return f != nullptr ? f->error : QString();
}

bool SceneEditor::editField(const QString& path, double value, int mergeId) {
    Field* f = field(path);
    if (f == nullptr) return false;
    const double before = f->get(m_scene);
    QString message;
    if (!std::isfinite(value)) {
        message = tr("%1 = %2 is not a finite number").arg(path, numberText(value));
    } else if (f->integer && value != std::floor(value)) {
        message = tr("%1 = %2 is not a whole number").arg(path, numberText(value));
    } else {
        // Rejected: an error on this field, or a new one on another field that depends on it
        // (lowering c below the pairs that mesh.surface_deviation has entries for).
        Scene candidate = m_scene;
        f->set(candidate, value);
        const std::string own = f->validatePath();
        std::vector<std::string> known;
        for (const auto& error : strutt::validate(m_scene)) known.push_back(error.path);
        const auto errors = strutt::validate(candidate);
        for (const auto& error : errors)
            if (error.path == own) {
                message = QString::fromStdString(error.message);
                break;
            }
        for (const auto& error : errors)
            if (message.isEmpty() &&
                std::find(known.begin(), known.end(), error.path) == known.end())
                message = QString::fromStdString(error.message);
    }
    if (!message.isEmpty()) {
        message = QStringLiteral("%1: %2").arg(f->label, message);
        showValue(*f, value);
        markInvalid(*f, message);
        emit editRejected(message);
        return false;
    }
    const bool wasInvalid = !f->error.isEmpty();
    clearInvalid(*f);
    if (value == before) {
        if (wasInvalid) showValue(*f, value);
        return true;
    }
    Scene after = m_scene;
    f->set(after, value);
    pushScene(after, tr("Set %1 to %2").arg(f->label, numberText(value)), path, mergeId);
    return true;
}

bool SceneEditor::editScene(const strutt::Scene& scene, const QString& text) {
    if (!validate(scene).empty()) return false;
    pushScene(scene, text, QStringLiteral("scene"), 0);
    return true;
}

bool SceneEditor::editEffect(const QString& path, bool on) {
    for (const auto& e : m_effects) {
        if (e.path != path) continue;
        if (m_scene.effects.*e.member == on) return true;
        Scene after = m_scene;
        after.effects.*e.member = on;
        pushScene(after, (on ? tr("Switch on %1") : tr("Switch off %1")).arg(e.label.toLower()),
                  path, 0);
        return true;
    }
    return false;
}

void SceneEditor::editBendingForm(strutt::BendingForm form) {
    if (m_scene.mesh.bendingForm == form) return;
    Scene after = m_scene;
    after.mesh.bendingForm = form;
    pushScene(after,
              tr("Set bending form to %1")
                  .arg(form == BendingForm::Paper ? QStringLiteral("paper") : QStringLiteral("per pair")),
              QStringLiteral("mesh.bending_form"), 0);
}

void SceneEditor::editMomentSign(strutt::MomentSign sign) {
    if (m_scene.friction.momentSign == sign) return;
    Scene after = m_scene;
    after.friction.momentSign = sign;
    pushScene(after,
              tr("Set friction moment sign to %1")
                  .arg(sign == MomentSign::Paper ? QStringLiteral("paper") : QStringLiteral("physical")),
              QStringLiteral("friction.moment_sign"), 0);
}

void SceneEditor::pushScene(const strutt::Scene& after, const QString& what,
                            const QString& mergeKey, int mergeId) {
    m_undoStack->push(new SceneEditCommand(this, what, mergeKey, mergeId, m_scene, after));
}

SceneEditor::Field* SceneEditor::field(const QString& path) {
    for (auto& f : m_fields)
        if (f.path == path) return &f;
    return nullptr;
}

const SceneEditor::Field* SceneEditor::field(const QString& path) const {
    for (const auto& f : m_fields)
        if (f.path == path) return &f;
    return nullptr;
}

void SceneEditor::onSliderMoved(Field& f, int position) {
    // Rounded to the slider's resolution so that a drag gives 0.123, not 0.12300000000000001.
    const double span = f.sliderMax - f.sliderMin;
    const double raw = f.sliderMin + span * position / kSliderSteps;
    const double quantum = span / kSliderSteps;
    const double value = std::round(std::round(raw / quantum) * quantum * 1e9) / 1e9;
    editField(f.path, value, f.slider->isSliderDown() ? m_dragCounter : 0);
}

void SceneEditor::showValue(Field& f, double value) {
    if (!std::isfinite(value)) return;
    {
        const QSignalBlocker blocker(f.spinBox);
        f.spinBox->setSingleStep(stepFor(value, f.integer));
        f.spinBox->setValue(value);
    }
    if (f.slider != nullptr && !f.slider->isSliderDown()) {
        const QSignalBlocker blocker(f.slider);
        const double t = (value - f.sliderMin) / (f.sliderMax - f.sliderMin);
        f.slider->setValue(static_cast<int>(std::lround(std::clamp(t, 0.0, 1.0) * kSliderSteps)));
    }
}

void SceneEditor::markInvalid(Field& f, const QString& message) {
    f.error = message;
    // A palette, not a style sheet: style sheets replace the native arrow buttons.
    QPalette red = f.spinBox->palette();
    red.setColor(QPalette::Base, QColor(0xfd, 0xe0, 0xe0));
    red.setColor(QPalette::Text, QColor(0xb0, 0x00, 0x20));
    f.spinBox->setPalette(red);
    f.spinBox->setProperty("invalid", true);
    f.spinBox->setToolTip(message + QStringLiteral("\n\n") + f.tooltip);
    m_lastError = message;
    updateErrorSummary();
}

void SceneEditor::clearInvalid(Field& f) {
    if (f.error.isEmpty()) return;
    if (m_lastError == f.error) m_lastError.clear();
    f.error.clear();
    f.spinBox->setPalette(QPalette());
    f.spinBox->setProperty("invalid", false);
    f.spinBox->setToolTip(f.tooltip);
    updateErrorSummary();
}

void SceneEditor::updateErrorSummary() {
    // Each group lists the messages of its invalid fields under its grid; the summary at the
    // bottom repeats the last rejection while any field is invalid.
    QString last;
    QList<QLabel*> labels;
    for (const auto& f : m_fields)
        if (f.groupError != nullptr && !labels.contains(f.groupError)) labels.push_back(f.groupError);
    for (QLabel* label : labels) {
        QStringList messages;
        for (const auto& f : m_fields)
            if (f.groupError == label && !f.error.isEmpty()) messages.push_back(f.error);
        label->setText(messages.join(QStringLiteral("; ")));
        label->setToolTip(messages.join(QLatin1Char('\n')));
        label->setVisible(!messages.isEmpty());
        if (!messages.isEmpty()) last = messages.back();
    }
    bool anyInvalid = false;
    for (const auto& f : m_fields) anyInvalid = anyInvalid || !f.error.isEmpty();
    if (!anyInvalid) {
        m_lastError.clear();
        const bool wasShown = !m_errorLabel->isHidden();
        m_errorLabel->hide();
        if (wasShown) emit errorsCleared();
        return;
    }
    if (m_lastError.isEmpty()) m_lastError = last;
    m_errorLabel->setText(m_lastError);
    m_errorLabel->show();
}

}  // namespace strutt::ui
