#include "strutt/ui/window/result_views.h"

#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSpinBox>
#include <QTabWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "strutt/stability/chart.h"
#include "strutt/model/model.h"
#include "strutt/scene/scene_io.h"
#include "strutt/scene/scene_paths.h"
#include "strutt/response/sweep.h"
#include "strutt/ui/views/accuracy_view.h"
#include "strutt/ui/plots/exportable_view.h"
#include "strutt/ui/editor/scene_editor.h"
#include "strutt/ui/window/main_window.h"
#include "strutt/ui/views/mesh_view.h"
#include "strutt/ui/views/modes_view.h"
#include "strutt/ui/views/response_view.h"
#include "strutt/ui/stability/stability_tab.h"
#include "strutt/ui/views/study_view.h"
#include "strutt/ui/views/sweep_view.h"
#include "editor/field_guard.h"
#include "editor/number_spin_box.h"

namespace strutt::ui {

/// A tab: a control row above a view; exports delegate to the view (the controls are not part
/// of the picture or the CSV).
class ViewPanel : public QWidget, public ExportableView {
public:
    ViewPanel(QWidget* view, ExportableView* exportable, QWidget* parent)
        : QWidget(parent), m_exportable(exportable) {
        auto* layout = new QVBoxLayout(this);
        layout->setContentsMargins(4, 4, 4, 4);
        // The control row scrolls sideways when the window is narrower than it (900 px and
        // 200 % scaling, issue #13) instead of widening the window.
        auto* row = new QWidget;
        m_controls = new QHBoxLayout(row);
        m_controls->setContentsMargins(0, 0, 0, 0);
        m_scroll = new QScrollArea(this);
        m_scroll->setObjectName(QStringLiteral("controlsScroll"));
        m_scroll->setWidget(row);
        m_scroll->setWidgetResizable(true);
        m_scroll->setFrameShape(QFrame::NoFrame);
        m_scroll->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
        m_scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAsNeeded);
        m_scroll->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
        layout->addWidget(m_scroll);
        layout->addWidget(view, 1);
    }
    [[nodiscard]] QHBoxLayout* controls() const { return m_controls; }
    /// Fits the scroll area's height to the controls (and the scroll bar when it is shown).
    void fitControls() {
        const int h = m_controls->parentWidget()->sizeHint().height();
        m_scroll->setFixedHeight(h + m_scroll->horizontalScrollBar()->sizeHint().height() + 2);
    }

    [[nodiscard]] QString exportName() const override { return m_exportable->exportName(); }
    [[nodiscard]] bool hasExportableResult() const override { return m_exportable->hasExportableResult(); }
    void paintExport(QPainter& painter, const QRectF& target) const override {
        m_exportable->paintExport(painter, target);
    }
    [[nodiscard]] QString csvText() const override { return m_exportable->csvText(); }

private:
    ExportableView* m_exportable;
    QHBoxLayout* m_controls = nullptr;
    QScrollArea* m_scroll = nullptr;
};

namespace {

QDoubleSpinBox* frequencyBox(QWidget* parent, const QString& tip) {
    auto* box = new NumberSpinBox(parent);  // shortest exact text: a clicked fm is used unrounded
    box->setRange(1e-6, 1e9);
    box->setValue(1.0);
    box->setToolTip(tip);
    box->setMinimumWidth(110);
    return box;
}

QSpinBox* countBox(QWidget* parent, int lo, int hi, int value, const QString& tip) {
    auto* box = new QSpinBox(parent);
    box->setRange(lo, hi);
    box->setValue(value);
    box->setToolTip(tip);
    return box;
}

void addLabelled(QHBoxLayout* row, const QString& label, QWidget* w) {
    row->addWidget(new QLabel(label, w->parentWidget()));
    row->addWidget(w);
    if (dynamic_cast<NumberSpinBox*>(w) != nullptr) {  // frequency: its unit beside it
        auto* unit = new QLabel(w->parentWidget());
        unit->setObjectName(QStringLiteral("frequencyUnit"));
        w->setProperty("unitLabel", QVariant::fromValue(static_cast<QObject*>(unit)));
        row->addWidget(unit);
    }
}

QString unitText(const Scene& scene) {
    return scene.units == Units::SI ? QStringLiteral("Hz") : QStringLiteral("(dimensionless)");
}

}  // namespace

ResultViews::ResultViews(MainWindow* window) : QObject(window), m_window(window) {
    QTabWidget* tabs = window->tabs();
    auto addTab = [&](QWidget* view, ExportableView* exportable, const QString& title) {
        auto* panel = new ViewPanel(view, exportable, tabs);
        window->addResultView(panel, title);
        m_tabs.push_back({view, panel, true, 0, {}});
        return panel;
    };

    m_response = new ResponseView;
    ViewPanel* response = addTab(m_response, m_response, tr("Response"));
    m_responseFm = frequencyBox(response, tr("mesh frequency f_m of the transient (a click on the chart sets it)"));
    m_responsePeriods = countBox(response, 1, 1000000, 200, tr("mesh periods to simulate"));
    auto* runResponse = new QPushButton(tr("Run"), response);
    runResponse->setObjectName(QStringLiteral("runResponse"));
    addLabelled(response->controls(), tr("f_m"), m_responseFm);
    addLabelled(response->controls(), tr("periods"), m_responsePeriods);
    response->controls()->addWidget(runResponse);
    response->controls()->addStretch(1);
    // Issue #13: a transient at a clicked chart point says so, beside the scene's values.
    auto* noteRow = new QHBoxLayout;
    m_pointNote = new QLabel(response);
    m_pointNote->setObjectName(QStringLiteral("responsePointNote"));
    m_pointNote->setWordWrap(true);
    m_pointNote->setStyleSheet(QStringLiteral("color: #8a4b00;"));
    m_sceneValues = new QPushButton(tr("Use the scene's values"), response);
    m_sceneValues->setObjectName(QStringLiteral("responseSceneValues"));
    m_sceneValues->setToolTip(tr("Forget the chart point: the transient runs at the values of the scene editor"));
    noteRow->addWidget(m_pointNote, 1);
    noteRow->addWidget(m_sceneValues);
    static_cast<QVBoxLayout*>(response->layout())->insertLayout(1, noteRow);
    m_pointNote->hide();
    m_sceneValues->hide();
    connect(m_sceneValues, &QPushButton::clicked, this, [this] {
        m_point.reset();
        updatePointNote();
        run(m_response);
    });

    m_sweep = new SweepView;
    ViewPanel* sweep = addTab(m_sweep, m_sweep, tr("Sweep"));
    m_sweepFrom = frequencyBox(sweep, tr("lowest mesh frequency of the sweep"));
    m_sweepTo = frequencyBox(sweep, tr("highest mesh frequency of the sweep"));
    m_sweepCount = countBox(sweep, 1, 5000, 101, tr("number of speeds (each swept up and down)"));
    m_sweepPeriods = countBox(sweep, 4, 100000, 300, tr("mesh periods per speed; u_rms (Eq. 55) over the last 50 (or half)"));
    auto* runSweep = new QPushButton(tr("Run"), sweep);
    runSweep->setObjectName(QStringLiteral("runSweep"));
    addLabelled(sweep->controls(), tr("f_m from"), m_sweepFrom);
    addLabelled(sweep->controls(), tr("to"), m_sweepTo);
    addLabelled(sweep->controls(), tr("speeds"), m_sweepCount);
    addLabelled(sweep->controls(), tr("periods / speed"), m_sweepPeriods);
    sweep->controls()->addWidget(runSweep);
    sweep->controls()->addStretch(1);

    m_mesh = new MeshView;
    addTab(m_mesh, m_mesh, tr("Mesh"));
    m_modes = new ModesView;
    addTab(m_modes, m_modes, tr("Modes"));

    m_accuracy = new AccuracyView;
    ViewPanel* accuracy = addTab(m_accuracy, m_accuracy, tr("Accuracy"));
    m_accuracyFm = frequencyBox(accuracy, tr("mesh frequency of the work-precision diagram"));
    auto* runAccuracy = new QPushButton(tr("Run"), accuracy);
    runAccuracy->setObjectName(QStringLiteral("runAccuracy"));
    addLabelled(accuracy->controls(), tr("f_m"), m_accuracyFm);
    accuracy->controls()->addWidget(runAccuracy);
    accuracy->controls()->addStretch(1);

    // The Study tab runs on its own Run button and keeps its result across edits (a chosen
    // design is loaded into the editor as one undoable edit), so it is not a stale-tracked tab.
    m_study = new StudyView;
    auto* studyPanel = new ViewPanel(m_study, m_study, tabs);
    if (auto* empty = studyPanel->findChild<QScrollArea*>(QStringLiteral("controlsScroll"))) empty->hide();  // own rows
    window->addResultView(studyPanel, tr("Study"));
    m_studyPanel = studyPanel;
    connect(m_study, &StudyView::designChosen, this, [this](const Scene& scene, long long design) {
        m_window->sceneEditor()->editScene(scene, tr("Load study design %1").arg(design));
    });

    connect(runResponse, &QPushButton::clicked, this, [this] { run(m_response); });
    connect(runSweep, &QPushButton::clicked, this, [this] { run(m_sweep); });
    connect(runAccuracy, &QPushButton::clicked, this, [this] { run(m_accuracy); });
    connect(window, &MainWindow::sceneChanged, this, &ResultViews::onSceneChanged);
    connect(window, &MainWindow::pointActivated, this, &ResultViews::showPoint);
    connect(m_sweep, &SweepView::speedPicked, this, [this](double fm) { m_responseFm->setValue(fm); run(m_response); m_window->tabs()->setCurrentWidget(tabOf(m_response)); });
    connect(tabs, &QTabWidget::currentChanged, this, &ResultViews::onCurrentChanged);

    for (QDoubleSpinBox* box : {m_responseFm, m_sweepFrom, m_sweepTo, m_accuracyFm})
        connect(box, &QDoubleSpinBox::valueChanged, this, [this] { updateSpeedLabels(); });
    for (auto& t : m_tabs) {
        guardFields(t.panel);
        t.panel->fitControls();
    }
    m_scene = window->scene();
    m_study->setScene(m_scene);
    resetDefaults(m_scene);
}

ResultViews::Tab* ResultViews::find(const QObject* view) {
    for (auto& t : m_tabs)
        if (t.view == view || t.panel == view) return &t;
    return nullptr;
}

const ResultViews::Tab* ResultViews::find(const QObject* view) const {
    for (const auto& t : m_tabs)
        if (t.view == view || t.panel == view) return &t;
    return nullptr;
}

QWidget* ResultViews::tabOf(const QObject* view) const {
    if (view == m_study && m_study != nullptr) return m_studyPanel;
    const Tab* t = find(view);
    return t ? t->panel : nullptr;
}

bool ResultViews::isStale(const QObject* view) const {
    const Tab* t = find(view);
    return t == nullptr || t->stale;
}

int ResultViews::runCount(const QObject* view) const {
    const Tab* t = find(view);
    return t ? t->runs : 0;
}

void ResultViews::resetDefaults(const Scene& scene) {
    const std::string key = scene.name + "|" + std::to_string(static_cast<int>(scene.units)) + "|" +
                            std::to_string(static_cast<int>(scene.model));
    if (key == m_defaultsFor) return;
    m_defaultsFor = key;
    // Around the first natural frequency: the primary resonance (fm = f1) and the sweep range
    // 0.6 f1 .. 1.4 f1 (Table 1: 1101 .. 2569 Hz, Fig. 12's range).
    double f1 = 1.0;
    if (scene.model == ModelKind::GearPair && validate(scene).empty()) {
        try {
            const ModalData modes = modalAnalysis(scene);
            if (!modes.frequency.empty() && std::isfinite(modes.frequency[0])) f1 = modes.frequency[0];
        } catch (const std::exception&) {
        }
    }
    const auto round4 = [](double v) {
        const double scale = std::pow(10.0, std::floor(std::log10(v)) - 3);
        return std::round(v / scale) * scale;
    };
    m_responseFm->setValue(round4(f1));
    m_accuracyFm->setValue(round4(f1));
    m_sweepFrom->setValue(round4(0.6 * f1));
    m_sweepTo->setValue(round4(1.4 * f1));
    m_point.reset();
    m_haveTransient = false;
    updatePointNote();
    updateSpeedLabels();
}

void ResultViews::updateSpeedLabels() {
    // Hz and the pinion speed n1 = 60 f_m / N1 beside every mesh frequency (issue #13).
    const bool rpm = m_scene.units == Units::SI && m_scene.model == ModelKind::GearPair && m_scene.pinion.teeth > 0;
    for (QDoubleSpinBox* box : {m_responseFm, m_sweepFrom, m_sweepTo, m_accuracyFm}) {
        auto* label = qobject_cast<QLabel*>(box->property("unitLabel").value<QObject*>());
        if (label == nullptr) continue;
        label->setText(rpm ? tr("Hz (%1 rpm)").arg(60.0 * box->value() / m_scene.pinion.teeth, 0, 'g', 5)
                           : unitText(m_scene));
        label->setToolTip(rpm ? tr("mesh frequency in Hz; in brackets the pinion speed n1 = 60 f_m / N1")
                              : QString());
    }
}

void ResultViews::onSceneChanged(const Scene& scene) {
    m_scene = scene;
    m_study->setScene(scene);
    resetDefaults(scene);
    updatePointNote();
    updateSpeedLabels();
    for (auto& t : m_tabs) t.stale = true;
    onCurrentChanged();
}

void ResultViews::onCurrentChanged() {
    QWidget* current = m_window->tabs()->currentWidget();
    for (auto& t : m_tabs)
        if (t.panel == current && t.stale) refresh(t, false);
}

std::string ResultViews::inputsOf(const Tab& tab, Scene* sceneOut) const {
    Scene scene = m_scene;
    std::string settings;
    if (tab.view == m_response) {
        if (m_point)
            for (const auto& [path, value] : m_point->fields) setNumericField(scene, path, value);
        settings = std::to_string(m_responseFm->value()) + "|" + std::to_string(m_responsePeriods->value());
    } else if (tab.view == m_sweep) {
        settings = std::to_string(m_sweepFrom->value()) + "|" + std::to_string(m_sweepTo->value()) + "|" +
                   std::to_string(m_sweepCount->value()) + "|" + std::to_string(m_sweepPeriods->value());
    } else if (tab.view == m_accuracy) {
        settings = std::to_string(m_accuracyFm->value());
    }
    if (sceneOut) *sceneOut = scene;
    std::string text;
    try {
        text = sceneToJsonText(scene);
    } catch (const std::exception&) {
        text = "<unprintable>";
    }
    return text + "\n" + settings;
}

void ResultViews::refresh(Tab& tab, bool force) {
    Scene scene;
    const std::string inputs = inputsOf(tab, &scene);
    if (tab.view == m_response && !m_haveTransient) return;  // nothing asked for yet
    tab.stale = false;
    if (!force && inputs == tab.lastInputs) return;  // nothing it depends on changed
    tab.lastInputs = inputs;
    ++tab.runs;
    if (tab.view == m_mesh) {
        m_mesh->setScene(scene);
    } else if (tab.view == m_modes) {
        m_modes->setScene(scene);
    } else if (tab.view == m_response) {
        m_response->showTransient(scene, m_responseFm->value(), m_responsePeriods->value());
    } else if (tab.view == m_accuracy) {
        m_accuracy->start(scene, m_accuracyFm->value());
    } else if (tab.view == m_sweep) {
        SweepSpec spec;
        spec.fmStart = std::min(m_sweepFrom->value(), m_sweepTo->value());
        spec.fmEnd = std::max(m_sweepFrom->value(), m_sweepTo->value());
        spec.count = m_sweepCount->value();
        spec.periodsPerSpeed = m_sweepPeriods->value();
        spec.measurePeriods = std::max(1, std::min(50, spec.periodsPerSpeed / 2));
        if (spec.count == 1) spec.fmEnd = spec.fmStart;
        m_sweep->startSweep(scene, spec);
    }
}

void ResultViews::run(QObject* view) {
    Tab* tab = find(view);
    if (tab == nullptr) return;
    if (tab->view == m_response) m_haveTransient = true;
    refresh(*tab, true);
}

void ResultViews::showPoint(const Scene& sceneAtPoint, double fm) {
    // Remember the cell's axis values, so that edits rerun the transient at the same point.
    Point point;
    const StabilityChart& chart = m_window->stabilityTab()->chart();
    for (const ChartAxis* axis : {&chart.x, &chart.y}) {
        if (axis->isFm()) continue;
        if (const auto value = numericField(sceneAtPoint, axis->name)) point.fields.emplace_back(axis->name, *value);
    }
    m_point = point;
    m_haveTransient = true;
    m_responseFm->setValue(fm);
    updatePointNote();
    Tab& tab = *find(m_response);
    tab.stale = false;  // the switch below must not start a second run
    m_window->tabs()->setCurrentWidget(tab.panel);
    refresh(tab, true);
}

void ResultViews::updatePointNote() {
    if (m_pointNote == nullptr) return;
    if (!m_point) {
        m_pointNote->hide();
        m_sceneValues->hide();
        return;
    }
    static const std::pair<const char*, const char*> symbols[] = {
        {"mesh.epsilon", "\u03b5"},       {"friction.mu", "\u03bc"},  {"friction.beta", "\u03b2"},
        {"mesh.contact_ratio", "c"},      {"damping.zeta", "\u03b6"}, {"hill.a", "a"},
        {"hill.q", "q"}};
    const auto symbol = [](const std::string& path) {
        for (const auto& [p, sym] : symbols)
            if (path == p) return QString::fromUtf8(sym);
        return QString::fromStdString(path);
    };
    QStringList at, scene;
    for (const auto& [path, value] : m_point->fields) {
        at << QStringLiteral("%1 = %2").arg(symbol(path), numberText(value));
        if (const auto v = numericField(m_scene, path))
            scene << QStringLiteral("scene %1 = %2").arg(symbol(path), numberText(*v));
    }
    m_pointNote->setText(tr("Transient at the chart point %1 (%2); f_m from the box above.")
                             .arg(at.join(QStringLiteral(", ")), scene.join(QStringLiteral(", "))));
    m_pointNote->setToolTip(tr("A click on the stability chart runs the transient at the clicked point; "
                               "the scene editor keeps its values. \u201cUse the scene's values\u201d "
                               "runs it at the editor's values."));
    m_pointNote->show();
    m_sceneValues->show();
}

}  // namespace strutt::ui
