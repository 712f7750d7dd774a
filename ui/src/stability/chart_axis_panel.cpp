#include "strutt/ui/stability/chart_axis_panel.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPalette>
#include <QSignalBlocker>
#include <QVBoxLayout>
#include <cmath>

#include "editor/field_guard.h"
#include "editor/number_spin_box.h"
#include "strutt/scene/scene_paths.h"

namespace strutt::ui {
namespace {

constexpr int kAxisDigits = 6;

/// ChartSpec::validate speaks the CLI's flags; the panel names its own fields.
QString guiText(const std::string& text) {
    QString out = QString::fromStdString(text);
    out.replace(QStringLiteral("--x and --y"), QStringLiteral("x and y"));
    out.replace(QStringLiteral("--x"), QStringLiteral("x axis"));
    out.replace(QStringLiteral("--y"), QStringLiteral("y axis"));
    out.replace(QStringLiteral("--fm"), QStringLiteral("f_m"));
    return out;
}

}  // namespace

double frequencyFactor(FrequencyUnit unit, const strutt::Scene& scene) {
    if (unit == FrequencyUnit::Rpm && scene.pinion.teeth > 0) return 60.0 / scene.pinion.teeth;
    return 1.0;
}

strutt::ChartAxis defaultAxisFor(const std::string& path, const strutt::Scene& scene) {
    static const struct {
        const char* path;
        double min, max;
    } ranges[] = {{"mesh.epsilon", 0.0, 0.3},  {"friction.mu", 0.0, 0.3},
                  {"friction.beta", 0.0, 0.3}, {"mesh.contact_ratio", 1.0, 2.5},
                  {"damping.zeta", 0.0, 0.1},  {"mesh.alpha", 0.0, 1.0},
                  {"mesh.gamma", 0.0, 0.95},   {"hill.a", -1.0, 10.0},
                  {"hill.q", 0.0, 5.0},        {"hill.b", 0.0, 5.0},
                  {"pressure_angle_deg", 14.0, 30.0}};
    ChartAxis axis;
    axis.name = path;
    for (const auto& r : ranges)
        if (path == r.path) {
            axis.min = r.min;
            axis.max = r.max;
            return axis;
        }
    if (path == "fm") return defaultChartSpec(scene).x;
    const double v = numericField(scene, path).value_or(1.0);
    axis.min = v > 0 ? 0.5 * v : 0.0;
    axis.max = v > 0 ? 2.0 * v : 1.0;
    return axis;
}

ChartAxisPanel::ChartAxisPanel(QWidget* parent) : QWidget(parent) {
    setObjectName(QStringLiteral("chartAxisPanel"));
    const auto spin = [this](const QString& name, const QString& tip) {
        auto* box = new NumberSpinBox(this);
        // Six digits on screen (1894.74 rpm, not 1894.7368421052631); the range stays exact.
        box->setDisplayDigits(kAxisDigits);
        box->setObjectName(name);
        box->setToolTip(tip);
        connect(box, &QDoubleSpinBox::valueChanged, this, [this] { onEdited(); });
        return box;
    };
    m_xPath = new QComboBox(this);
    m_xPath->setObjectName(QStringLiteral("chartXPath"));
    m_xPath->setToolTip(tr("x axis: the mesh frequency f_m or any numeric scene field"));
    m_yPath = new QComboBox(this);
    m_yPath->setObjectName(QStringLiteral("chartYPath"));
    m_yPath->setToolTip(tr("y axis: \u03b5, \u03bc, \u03b2, c, \u03b6 or any numeric scene field"));
    m_xMin = spin(QStringLiteral("chartXMin"), tr("lower end of the x axis"));
    m_xMax = spin(QStringLiteral("chartXMax"), tr("upper end of the x axis"));
    m_yMin = spin(QStringLiteral("chartYMin"), tr("lower end of the y axis"));
    m_yMax = spin(QStringLiteral("chartYMax"), tr("upper end of the y axis"));
    m_fm = spin(QStringLiteral("chartFm"), tr("mesh frequency f_m of the chart when neither axis is f_m"));
    m_unitBox = new QComboBox(this);
    m_unitBox->setObjectName(QStringLiteral("chartFrequencyUnit"));
    m_unitBox->setSizeAdjustPolicy(QComboBox::AdjustToContents);
    m_unitBox->setToolTip(tr("Unit of the mesh frequency axis: Hz, or pinion speed in rpm = 60 f_m / N1"));
    m_error = new QLabel(this);
    m_error->setObjectName(QStringLiteral("chartAxisError"));
    m_error->setStyleSheet(QStringLiteral("color: #b00020;"));
    m_error->setWordWrap(true);
    m_error->hide();

    // Two rows (x, then y and f_m), so that the bar fits a 900 px window (issue #13); the long
    // path names are elided in the combo boxes, whose tooltips name them.
    auto* row = new QHBoxLayout;
    row->setContentsMargins(0, 0, 0, 0);
    row->addWidget(new QLabel(tr("x"), this));
    row->addWidget(m_xPath);
    row->addWidget(m_xMin);
    row->addWidget(new QLabel(QStringLiteral("\u2013"), this));
    row->addWidget(m_xMax);
    row->addWidget(m_unitBox);
    row->addStretch(1);
    auto* row2 = new QHBoxLayout;
    row2->setContentsMargins(0, 0, 0, 0);
    row2->addWidget(new QLabel(tr("y"), this));
    row2->addWidget(m_yPath);
    row2->addWidget(m_yMin);
    row2->addWidget(new QLabel(QStringLiteral("\u2013"), this));
    row2->addWidget(m_yMax);
    row2->addSpacing(12);
    m_fmLabel = new QLabel(tr("f_m"), this);
    row2->addWidget(m_fmLabel);
    row2->addWidget(m_fm);
    row2->addStretch(1);
    for (QComboBox* box : {m_xPath, m_yPath}) {
        box->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
        box->setMinimumContentsLength(16);
    }
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(6, 4, 6, 2);
    layout->setSpacing(3);
    layout->addLayout(row);
    layout->addLayout(row2);
    layout->addWidget(m_error);

    connect(m_xPath, &QComboBox::activated, this, [this] { onPathChanged(true); });
    connect(m_yPath, &QComboBox::activated, this, [this] { onPathChanged(false); });
    connect(m_unitBox, &QComboBox::activated, this, [this](int index) {
        setFrequencyUnit(static_cast<FrequencyUnit>(m_unitBox->itemData(index).toInt()));
    });
    m_spec = defaultChartSpec(m_scene);
    resetForScene(m_scene);
    guardFields(this);
}

void ChartAxisPanel::resetForScene(const strutt::Scene& scene) {
    m_scene = scene;
    m_spec = defaultChartSpec(scene);
    m_spec.fm = m_spec.x.isFm() ? 0.5 * (m_spec.x.min + m_spec.x.max) : 1.0;
    {
        const QSignalBlocker blocker(m_unitBox);
        m_unitBox->clear();
        if (scene.units == Units::SI) {
            m_unitBox->addItem(tr("Hz"), static_cast<int>(FrequencyUnit::Hz));
            m_unitBox->addItem(tr("rpm (pinion)"), static_cast<int>(FrequencyUnit::Rpm));
            m_unit = FrequencyUnit::Hz;
        } else {
            m_unitBox->addItem(tr("dimensionless"), static_cast<int>(FrequencyUnit::Dimensionless));
            m_unit = FrequencyUnit::Dimensionless;
        }
        m_unitBox->setEnabled(scene.units == Units::SI);
    }
    fillPaths();
    showSpec();
    m_error->hide();
}

void ChartAxisPanel::setScene(const strutt::Scene& scene) {
    const bool rescale = m_unit == FrequencyUnit::Rpm && scene.pinion.teeth != m_scene.pinion.teeth;
    m_scene = scene;
    if (rescale) {
        showSpec();
        m_showingView = false;
    }
    if (m_showingView) {
        check(m_spec);  // the boxes show the zoomed view: only the chart's axes are checked
        return;
    }
    onEdited();
}

void ChartAxisPanel::fillPaths() {
    const QSignalBlocker bx(m_xPath);
    const QSignalBlocker by(m_yPath);
    m_xPath->clear();
    m_yPath->clear();
    if (m_scene.model == ModelKind::GearPair)
        m_xPath->addItem(tr("f_m (mesh frequency)"), QStringLiteral("fm"));
    for (const auto& path : numericScenePaths(m_scene.model)) {
        const QString p = QString::fromStdString(path);
        m_xPath->addItem(p, p);
        m_yPath->addItem(p, p);
    }
}

double ChartAxisPanel::factorFor(const std::string& path) const {
    return path == "fm" ? frequencyFactor(m_unit, m_scene) : 1.0;
}

void ChartAxisPanel::showSpec() {
    m_updating = true;
    m_xPath->setCurrentIndex(m_xPath->findData(QString::fromStdString(m_spec.x.name)));
    m_yPath->setCurrentIndex(m_yPath->findData(QString::fromStdString(m_spec.y.name)));
    const double fx = factorFor(m_spec.x.name);
    m_xMin->setValue(m_spec.x.min * fx);
    m_xMax->setValue(m_spec.x.max * fx);
    m_yMin->setValue(m_spec.y.min);
    m_yMax->setValue(m_spec.y.max);
    const double ff = frequencyFactor(m_unit, m_scene);
    m_fm->setValue(m_spec.fm * ff);
    const bool needFm = m_scene.model == ModelKind::GearPair && !m_spec.x.isFm() && !m_spec.y.isFm();
    m_fm->setVisible(needFm);
    m_fmLabel->setVisible(needFm);
    // Only SI scenes have a choice (Hz or rpm); dimensionless ones say so in the axis label.
    m_unitBox->setVisible(m_scene.model == ModelKind::GearPair && m_scene.units == Units::SI);
    m_updating = false;
    m_showingView = false;
}

void ChartAxisPanel::onPathChanged(bool xAxis) {
    QComboBox* box = xAxis ? m_xPath : m_yPath;
    const std::string path = box->currentData().toString().toStdString();
    const ChartAxis& current = xAxis ? m_spec.x : m_spec.y;
    if (path == current.name) return;
    // The boxes show the new axis' default range; onEdited() compares them with the last
    // valid spec (still the old axis), so the change applies at once.
    const ChartSpec previous = m_spec;
    (xAxis ? m_spec.x : m_spec.y) = defaultAxisFor(path, m_scene);
    if (m_spec.fm <= 0.0) m_spec.fm = 1.0;
    showSpec();
    m_spec = previous;
    onEdited();
}

bool ChartAxisPanel::setAxes(const strutt::ChartAxis& x, const strutt::ChartAxis& y, double fm) {
    ChartSpec candidate = m_spec;
    candidate.x = {x.name, x.min, x.max, 2};
    candidate.y = {y.name, y.min, y.max, 2};
    if (fm > 0.0) candidate.fm = fm;
    const auto errors = candidate.validate(m_scene);
    if (!errors.empty()) {
        m_error->setText(guiText(formatErrors(errors)));
        m_error->show();
        return false;
    }
    m_spec = candidate;
    showSpec();
    m_error->hide();
    emit specChanged();
    return true;
}

void ChartAxisPanel::onEdited() {
    if (m_updating) return;
    ChartSpec candidate = m_spec;
    candidate.x.name = m_xPath->currentData().toString().toStdString();
    candidate.y.name = m_yPath->currentData().toString().toStdString();
    const double fx = factorFor(candidate.x.name);
    candidate.x.min = m_xMin->value() / fx;
    candidate.x.max = m_xMax->value() / fx;
    candidate.y.min = m_yMin->value();
    candidate.y.max = m_yMax->value();
    candidate.fm = m_fm->value() / frequencyFactor(m_unit, m_scene);
    candidate.x.count = candidate.y.count = 2;
    if (!check(candidate)) return;
    const bool changed = candidate.x.name != m_spec.x.name || candidate.y.name != m_spec.y.name ||
                         candidate.x.min != m_spec.x.min || candidate.x.max != m_spec.x.max ||
                         candidate.y.min != m_spec.y.min || candidate.y.max != m_spec.y.max ||
                         candidate.fm != m_spec.fm;
    m_spec = candidate;
    m_showingView = false;
    if (changed) emit specChanged();
}

bool ChartAxisPanel::check(const strutt::ChartSpec& candidate) {
    auto errors = candidate.validate(m_scene);
    // Spec errors are named "--x", "--y", "--fm"; the scene's at the chart corners by its path.
    const auto bad = [&](const char* which) {
        const std::string flag = std::string("--") + which;
        const std::string& name = flag == "--x" ? candidate.x.name : flag == "--y" ? candidate.y.name : flag;
        for (const auto& e : errors)
            if (e.path == flag || e.path == name) return true;
        return false;
    };
    const auto mark = [](QDoubleSpinBox* box, bool invalid) {
        QPalette palette;  // a palette keeps the native arrow buttons (a style sheet does not)
        if (invalid) palette.setColor(QPalette::Base, QColor(0xfd, 0xe0, 0xe0));
        box->setPalette(palette);
        box->setProperty("invalid", invalid);
    };
    mark(m_xMin, bad("x"));
    mark(m_xMax, bad("x"));
    mark(m_yMin, bad("y"));
    mark(m_yMax, bad("y"));
    mark(m_fm, bad("fm"));
    if (!errors.empty()) {
        m_error->setText(guiText(formatErrors(errors)));
        m_error->show();
        return false;
    }
    m_error->hide();
    return true;
}

void ChartAxisPanel::showViewRange(double xMin, double xMax, double yMin, double yMax, bool whole) {
    if (whole) {
        showSpec();
        m_showingView = false;
        return;
    }
    m_updating = true;
    const double fx = factorFor(m_spec.x.name);
    m_xMin->setValue(xMin * fx);
    m_xMax->setValue(xMax * fx);
    m_yMin->setValue(yMin);
    m_yMax->setValue(yMax);
    m_updating = false;
    m_showingView = true;
}

strutt::ChartSpec ChartAxisPanel::spec(ChartResolution resolution) const {
    ChartSpec spec = defaultChartSpec(m_scene, resolution);
    spec.x = {m_spec.x.name, m_spec.x.min, m_spec.x.max, resolution.xCount};
    spec.y = {m_spec.y.name, m_spec.y.min, m_spec.y.max, resolution.yCount};
    spec.fm = spec.x.isFm() || spec.y.isFm() ? 0.0 : m_spec.fm;
    return spec;
}

void ChartAxisPanel::setFrequencyUnit(FrequencyUnit unit) {
    if (unit == m_unit) return;
    if (m_scene.units != Units::SI && unit != FrequencyUnit::Dimensionless) return;
    if (m_scene.units == Units::SI && unit == FrequencyUnit::Dimensionless) return;
    m_unit = unit;
    {
        const QSignalBlocker blocker(m_unitBox);
        m_unitBox->setCurrentIndex(m_unitBox->findData(static_cast<int>(unit)));
    }
    showSpec();
    emit frequencyUnitChanged(unit);
}

QString ChartAxisPanel::errorText() const { return m_error->isHidden() ? QString() : m_error->text(); }

}  // namespace strutt::ui
