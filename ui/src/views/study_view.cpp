#include "strutt/ui/views/study_view.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFutureWatcher>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSpinBox>
#include <QTimer>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>
#include <cmath>
#include <limits>

#include "plots/plot_chart.h"
#include "plots/plot_render.h"
#include "strutt/scene/scene_paths.h"
#include "strutt/ui/jobs/qt_concurrent_executor.h"
#include "strutt/ui/plots/plot_view.h"
#include "strutt/ui/stability/chart_axis_panel.h"
#include "strutt/ui/stability/chart_defaults.h"

namespace strutt::ui {
namespace {

constexpr StudyMetric kMetrics[] = {StudyMetric::UnstableFraction, StudyMetric::Margin, StudyMetric::MaxSigma,
                                    StudyMetric::MaxURms, StudyMetric::ContactLossFraction};
const char* const kMetricTitles[] = {"unstable fraction", "margin", "max σ", "max u_rms", "contact loss"};
const char* const kMetricTips[] = {
    "fraction of the f_m range that is unstable (Floquet grid with located edges)",
    "distance of the operating f_m to the nearest unstable interval (0 inside one)",
    "largest Floquet exponent on the f_m grid",
    "largest RMS dynamic transmission error of nonlinear speed sweeps up and down (~0.5 s per design)",
    "largest contact-loss time fraction of nonlinear speed sweeps up and down (~0.5 s per design)"};
const char* const kNone = "(none)";

QDoubleSpinBox* numberBox(QWidget* parent, double lo, double hi, int decimals, const QString& tip) {
    auto* box = new QDoubleSpinBox(parent);
    box->setRange(lo, hi);
    box->setDecimals(decimals);
    box->setKeyboardTracking(false);
    box->setToolTip(tip);
    box->setMaximumWidth(110);
    return box;
}

QSpinBox* countBox(QWidget* parent, int lo, int hi, int value, const QString& tip) {
    auto* box = new QSpinBox(parent);
    box->setRange(lo, hi);
    box->setValue(value);
    box->setKeyboardTracking(false);
    box->setToolTip(tip);
    return box;
}

}  // namespace

StudyView::StudyView(QWidget* parent) : QWidget(parent) {
    buildControls();
    m_plot->setPlotChart(new detail::PlotChart(tr("Choose what to vary and press Run")));
}

StudyView::~StudyView() { cancel(); }

void StudyView::buildControls() {
    // The control rows scroll sideways in narrow windows (the tab fits 900 x 600, issue #13).
    auto* outer = new QVBoxLayout(this);
    outer->setContentsMargins(0, 0, 0, 0);
    auto* controls = new QWidget;
    auto* layout = new QVBoxLayout(controls);
    layout->setContentsMargins(4, 4, 4, 4);
    auto* grid = new QGridLayout;
    const QString rowTip = tr("a scene field varied over a full-factorial grid (count values from min to max)");
    for (int i = 0; i < 2; ++i) {
        Axis& a = m_axes[i];
        a.path = new QComboBox(this);
        a.path->setObjectName(QStringLiteral("studyPath%1").arg(i));
        a.path->setToolTip(rowTip);
        a.min = numberBox(this, -1e12, 1e12, 4, tr("lowest value"));
        a.max = numberBox(this, -1e12, 1e12, 4, tr("highest value"));
        a.count = countBox(this, 1, 1000, i == 0 ? 8 : 6, tr("values on this axis"));
        grid->addWidget(new QLabel(i == 0 ? tr("Vary") : tr("and"), this), i, 0);
        grid->addWidget(a.path, i, 1);
        a.minLabel = new QLabel(tr("from"), this);
        a.maxLabel = new QLabel(tr("to"), this);
        grid->addWidget(a.minLabel, i, 2);
        grid->addWidget(a.min, i, 3);
        grid->addWidget(a.maxLabel, i, 4);
        grid->addWidget(a.max, i, 5);
        grid->addWidget(new QLabel(tr("values"), this), i, 6);
        grid->addWidget(a.count, i, 7);
        connect(a.path, &QComboBox::currentTextChanged, this, [this, i] { resetRange(m_axes[i]); });
    }
    m_fmMin = numberBox(this, 1e-9, 1e12, 4, tr("lowest mesh frequency of the operating range"));
    m_fmMax = numberBox(this, 1e-9, 1e12, 4, tr("highest mesh frequency of the operating range"));
    m_fmCount = countBox(this, 2, 100000, 61, tr("Floquet grid points (and sweep speeds) along f_m"));
    m_operatingFm = numberBox(this, 0, 1e12, 4, tr("operating mesh frequency (for the margin)"));
    grid->addWidget(new QLabel(tr("f_m range"), this), 2, 0);
    grid->addWidget(m_operatingFm, 2, 1);
    grid->addWidget(new QLabel(tr("from"), this), 2, 2);
    grid->addWidget(m_fmMin, 2, 3);
    grid->addWidget(new QLabel(tr("to"), this), 2, 4);
    grid->addWidget(m_fmMax, 2, 5);
    grid->addWidget(new QLabel(tr("points"), this), 2, 6);
    grid->addWidget(m_fmCount, 2, 7);
    m_operatingFm->setPrefix(tr("operating "));
    m_operatingFm->setMaximumWidth(200);
    m_designKind = new QComboBox(this);
    m_designKind->setObjectName(QStringLiteral("studyDesignKind"));
    m_designKind->addItems({tr("full-factorial grid"), tr("random, uniform from .. to"), tr("random, normal (mean, sd)")});
    m_designKind->setToolTip(tr("grid: every combination of the values; random: samples drawn per path (seeded: the same "
                                "seed gives the same designs, whatever the thread count)"));
    m_samples = countBox(this, 1, 1000000, 100, tr("random designs"));
    m_seed = countBox(this, 0, 2000000000, 1, tr("seed of the random designs"));
    m_seed->setPrefix(tr("seed "));
    grid->addWidget(new QLabel(tr("Designs"), this), 3, 0);
    grid->addWidget(m_designKind, 3, 1);
    grid->addWidget(new QLabel(tr("samples"), this), 3, 2);
    grid->addWidget(m_samples, 3, 3);
    grid->addWidget(m_seed, 3, 5);
    connect(m_designKind, &QComboBox::currentIndexChanged, this, [this] { updateDesignKind(); });
    updateDesignKind();
    grid->setColumnStretch(8, 1);
    layout->addLayout(grid);

    auto* metrics = new QHBoxLayout;
    metrics->addWidget(new QLabel(tr("Metrics:"), this));
    for (int k = 0; k < 5; ++k) {
        m_metricBoxes[k] = new QCheckBox(tr(kMetricTitles[k]), this);
        m_metricBoxes[k]->setObjectName(QStringLiteral("studyMetric%1").arg(k));
        m_metricBoxes[k]->setChecked(k < 3);
        m_metricBoxes[k]->setToolTip(tr(kMetricTips[k]));
        metrics->addWidget(m_metricBoxes[k]);
    }
    metrics->addStretch(1);
    layout->addLayout(metrics);

    auto* runRow = new QHBoxLayout;
    m_runButton = new QPushButton(tr("Run study"), this);
    m_runButton->setObjectName(QStringLiteral("runStudy"));
    m_cancelButton = new QPushButton(tr("Cancel"), this);
    m_cancelButton->setEnabled(false);
    m_progress = new QProgressBar(this);
    m_progress->setRange(0, 1000);
    m_progress->setMaximumWidth(180);
    m_status = new QLabel(this);
    m_status->setWordWrap(true);
    runRow->addWidget(m_runButton);
    runRow->addWidget(m_cancelButton);
    runRow->addWidget(m_progress);
    runRow->addWidget(m_status, 1);
    layout->addLayout(runRow);
    connect(m_runButton, &QPushButton::clicked, this, [this] { run(); });
    connect(m_cancelButton, &QPushButton::clicked, this, &StudyView::cancel);

    auto* plotRow = new QHBoxLayout;
    m_xColumn = new QComboBox(this);
    m_yColumn = new QComboBox(this);
    m_colourColumn = new QComboBox(this);
    for (QComboBox* c : {m_xColumn, m_yColumn, m_colourColumn}) {
        c->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
        c->setMinimumContentsLength(14);
        connect(c, &QComboBox::currentTextChanged, this, [this] { refreshPlot(); });
    }
    m_plotKind = new QComboBox(this);
    m_plotKind->setObjectName(QStringLiteral("studyPlotKind"));
    m_plotKind->addItems({tr("scatter"), tr("parallel coordinates")});
    m_plotKind->setToolTip(tr("scatter: every design a point over the chosen x and y; parallel coordinates: every "
                              "design a line across all varied paths and metrics, each axis scaled to its range"));
    connect(m_plotKind, &QComboBox::currentIndexChanged, this, [this] {
        const bool scatter = plotKind() == PlotKind::Scatter;
        m_xColumn->setEnabled(scatter);
        m_yColumn->setEnabled(scatter);
        refreshPlot();
    });
    plotRow->addWidget(m_plotKind);
    plotRow->addWidget(new QLabel(tr("x"), this));
    plotRow->addWidget(m_xColumn);
    plotRow->addWidget(new QLabel(tr("y"), this));
    plotRow->addWidget(m_yColumn);
    plotRow->addWidget(new QLabel(tr("colour"), this));
    plotRow->addWidget(m_colourColumn);
    plotRow->addStretch(1);
    layout->addLayout(plotRow);
    auto* scroll = new QScrollArea(this);
    scroll->setWidget(controls);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAsNeeded);
    scroll->setFixedHeight(controls->sizeHint().height() + scroll->horizontalScrollBar()->sizeHint().height());
    outer->addWidget(scroll);
    m_plot = new PlotView(this);
    m_plot->setToolTip(tr("click a design to load it into the editor (undo: Ctrl+Z)"));
    outer->addWidget(m_plot, 1);
    connect(m_plot, &PlotView::picked, this, [this](QPointF value) {
        const long long d = designNear(value);
        if (d < 0 || !m_result) return;
        emit designChosen(m_resultSpec.designScene(m_resultScene, d), d);
        m_status->setText(tr("design %1 loaded into the editor (Edit → Undo returns)").arg(d));
    });
    // Progress polls the run's atomic fraction, only while a study runs.
    m_progressTimer = new QTimer(this);
    m_progressTimer->setInterval(100);
    connect(m_progressTimer, &QTimer::timeout, this, [this] {
        if (m_running && m_fraction) {
            const double f = m_fraction->load();
            m_progress->setValue(static_cast<int>(std::lround(1000 * f)));
            emit progressChanged(f);
        }
    });
}

void StudyView::fillPaths() {
    const QString keep0 = m_axes[0].path->currentText(), keep1 = m_axes[1].path->currentText();
    QStringList paths;
    for (const std::string& p : numericScenePaths(m_scene.model)) paths << QString::fromStdString(p);
    for (int i = 0; i < 2; ++i) {
        QComboBox* c = m_axes[i].path;
        const QSignalBlocker block(c);
        c->clear();
        if (i == 1) c->addItem(QString::fromLatin1(kNone));
        c->addItems(paths);
    }
    const QString d0 = paths.contains(QStringLiteral("mesh.contact_ratio")) ? QStringLiteral("mesh.contact_ratio") : paths.value(0);
    const QString d1 = paths.contains(QStringLiteral("friction.mu")) ? QStringLiteral("friction.mu") : QString::fromLatin1(kNone);
    m_axes[0].path->setCurrentText(paths.contains(keep0) ? keep0 : d0);
    m_axes[1].path->setCurrentText(keep1 == QLatin1String(kNone) || paths.contains(keep1) ? (keep1.isEmpty() ? d1 : keep1) : d1);
    resetRange(m_axes[0]);
    resetRange(m_axes[1]);
}

void StudyView::resetRange(Axis& a) {
    const std::string path = a.path->currentText().toStdString();
    const bool none = a.path->currentText() == QLatin1String(kNone) || path.empty();
    for (QWidget* w : {static_cast<QWidget*>(a.min), static_cast<QWidget*>(a.max), static_cast<QWidget*>(a.count)})
        w->setEnabled(!none);
    if (m_designKind != nullptr && m_designKind->currentIndex() != 0) a.count->setEnabled(false);
    if (none) return;
    // The chart's default range for the field (axis panel), else +-20 % about the scene's value.
    const ChartAxis axis = defaultAxisFor(path, m_scene);
    double lo = axis.min, hi = axis.max;
    if (!(hi > lo)) {
        const double v = numericField(m_scene, path).value_or(1.0);
        lo = v == 0.0 ? -1.0 : 0.8 * v;
        hi = v == 0.0 ? 1.0 : 1.2 * v;
        if (lo > hi) std::swap(lo, hi);
    }
    const bool normal = m_designKind != nullptr && m_designKind->currentIndex() == 2;
    a.min->setValue(normal ? 0.5 * (lo + hi) : lo);  // normal: mean and sd, mean +- 2 sd = the range
    a.max->setValue(normal ? (hi - lo) / 4.0 : hi);
}

void StudyView::setScene(const Scene& scene) {
    const bool modelChanged = scene.model != m_scene.model || m_axes[0].path->count() == 0;
    // A new scene (preset or file, not an edit): the ranges of its chart.
    const std::string key = scene.name + "|" + std::to_string(static_cast<int>(scene.units)) + "|" +
                            std::to_string(static_cast<int>(scene.model));
    const bool newScene = key != m_sceneKey;
    m_sceneKey = key;
    const double previousOperating = m_scene.load.operatingFm;
    m_scene = scene;
    for (QDoubleSpinBox* box : {m_fmMin, m_fmMax, m_operatingFm}) box->setSuffix(scene.units == Units::SI ? tr(" Hz") : QString());
    if (modelChanged) fillPaths();
    else if (newScene) resetRange(m_axes[0]), resetRange(m_axes[1]);
    if (newScene) {
        const ChartSpec chart = defaultChartSpec(scene, ChartResolution{});
        const ChartAxis& fm = chart.x.isFm() ? chart.x : chart.y;
        m_fmMin->setValue(fm.min > 0 ? fm.min : 1e-3);
        m_fmMax->setValue(fm.max);
        m_operatingFm->setValue(0.5 * (fm.min + fm.max));
    }
    // The scene's operating speed, when it has one, is the study's operating f_m.
    if (scene.load.operatingFm > 0.0 && (newScene || scene.load.operatingFm != previousOperating))
        m_operatingFm->setValue(scene.load.operatingFm);
}

void StudyView::updateDesignKind() {
    const int kind = m_designKind->currentIndex();
    const bool wasNormal = m_shownKind == 2, isNormal = kind == 2;
    m_shownKind = kind;
    for (Axis& a : m_axes) {
        // The same spread in the other form: from .. to <-> mean +- 2 sd.
        const double p = a.min->value(), q = a.max->value();
        if (!wasNormal && isNormal) a.min->setValue(0.5 * (p + q)), a.max->setValue(std::abs(q - p) / 4.0);
        if (wasNormal && !isNormal) a.min->setValue(p - 2.0 * q), a.max->setValue(p + 2.0 * q);
        const bool none = a.path->currentText() == QLatin1String(kNone) || a.path->currentText().isEmpty();
        a.count->setEnabled(kind == 0 && !none);
        a.minLabel->setText(kind == 2 ? tr("mean") : tr("from"));
        a.maxLabel->setText(kind == 2 ? tr("sd") : tr("to"));
    }
    m_samples->setEnabled(kind != 0);
    m_seed->setEnabled(kind != 0);
}

StudySpec StudyView::spec() const {
    StudySpec s;
    const int kind = m_designKind->currentIndex();
    for (const Axis& a : m_axes) {
        if (a.path->currentText() == QLatin1String(kNone) || a.path->currentText().isEmpty()) continue;
        if (kind == 0) {
            s.grid.push_back({a.path->currentText().toStdString(), a.min->value(), a.max->value(), a.count->value()});
        } else {
            StudyRandomAxis r;
            r.path = a.path->currentText().toStdString();
            r.distribution = kind == 1 ? StudyDistribution::Uniform : StudyDistribution::Normal;
            r.a = a.min->value();
            r.b = a.max->value();
            s.random.push_back(r);
        }
    }
    if (kind != 0) {
        s.samples = m_samples->value();
        s.seed = static_cast<std::uint64_t>(m_seed->value());
    }
    for (int k = 0; k < 5; ++k) {
        if (!m_metricBoxes[k]->isChecked()) continue;
        s.metrics.push_back(kMetrics[k]);
        if (kMetrics[k] == StudyMetric::MaxURms) s.metrics.push_back(StudyMetric::MaxURmsFm);
    }
    s.fmMin = m_fmMin->value();
    s.fmMax = m_fmMax->value();
    s.fmCount = m_fmCount->value();
    s.operatingFm = m_operatingFm->value();
    return s;
}

void StudyView::setSpec(const StudySpec& spec) {
    // The app shows one kind of design per study: the grid, else the random axes (uniform or
    // normal; truncated normal and CSV lists are strutt-cli's).
    const bool random = spec.grid.empty() && !spec.random.empty();
    m_designKind->setCurrentIndex(!random ? 0 : spec.random.front().distribution == StudyDistribution::Normal ? 2 : 1);
    if (random) {
        m_samples->setValue(static_cast<int>(std::min<long long>(spec.samples, m_samples->maximum())));
        m_seed->setValue(static_cast<int>(std::min<std::uint64_t>(spec.seed, static_cast<std::uint64_t>(m_seed->maximum()))));
    }
    const auto count = static_cast<int>(random ? spec.random.size() : spec.grid.size());
    for (int i = 0; i < 2; ++i) {
        Axis& a = m_axes[i];
        if (i < count) {
            a.path->setCurrentText(QString::fromStdString(random ? spec.random[i].path : spec.grid[i].path));
            a.min->setValue(random ? spec.random[i].a : spec.grid[i].min);
            a.max->setValue(random ? spec.random[i].b : spec.grid[i].max);
            if (!random) a.count->setValue(spec.grid[i].count);
        } else if (i == 1) {
            a.path->setCurrentText(QString::fromLatin1(kNone));
        }
    }
    for (int k = 0; k < 5; ++k)
        m_metricBoxes[k]->setChecked(std::find(spec.metrics.begin(), spec.metrics.end(), kMetrics[k]) != spec.metrics.end());
    m_fmMin->setValue(spec.fmMin);
    m_fmMax->setValue(spec.fmMax);
    m_fmCount->setValue(spec.fmCount);
    m_operatingFm->setValue(spec.operatingFm);
}

QString StudyView::message() const { return m_status->text(); }

bool StudyView::run() {
    const StudySpec s = spec();
    if (s.metrics.empty()) {
        m_status->setText(tr("Choose at least one metric."));
        return false;
    }
    if (const auto errors = s.validate(m_scene); !errors.empty()) {
        m_status->setText(tr("Cannot run: %1: %2")
                              .arg(QString::fromStdString(errors.front().path), QString::fromStdString(errors.front().message)));
        return false;
    }
    cancel();
    m_stop = std::make_shared<std::stop_source>();
    m_fraction = std::make_shared<std::atomic<double>>(0.0);
    auto executor = std::make_shared<QtConcurrentExecutor>();
    const quint64 generation = ++m_generation;
    const Scene base = m_scene;
    auto* watcher = new QFutureWatcher<StudyResult>(this);
    connect(watcher, &QFutureWatcher<StudyResult>::finished, this, [this, watcher, generation] {
        watcher->deleteLater();
        onFinished(watcher->future().result(), generation);
    });
    m_running = true;
    m_progressTimer->start();
    m_runButton->setEnabled(false);
    m_cancelButton->setEnabled(true);
    m_progress->setValue(0);
    m_status->setText(tr("Running %1 designs…").arg(s.designCount()));
    watcher->setFuture(QtConcurrent::run(QThreadPool::globalInstance(),
                                         [base, s, stop = m_stop->get_token(), fraction = m_fraction, executor] {
                                             StudyRunControl control;
                                             control.stop = stop;
                                             control.executor = executor.get();
                                             control.progress = [fraction](double f) { fraction->store(f); };
                                             StudyResult r;
                                             try {
                                                 r = runStudy(base, s, control);
                                             } catch (const std::exception& e) {
                                                 r.status = Status::Failed;
                                                 r.message = e.what();
                                             }
                                             return r;
                                         }));
    m_resultSpec = s;
    m_resultScene = base;
    return true;
}

void StudyView::cancel() {
    if (m_stop) m_stop->request_stop();
}

void StudyView::onFinished(StudyResult result, quint64 generation) {
    if (generation != m_generation) return;  // a newer run superseded this one
    m_running = false;
    m_progressTimer->stop();
    m_runButton->setEnabled(true);
    m_cancelButton->setEnabled(false);
    m_progress->setValue(result.status == Status::Ok ? 1000 : m_progress->value());
    QString text;
    if (result.status == Status::Failed) {
        text = tr("Study failed: %1").arg(QString::fromStdString(result.message));
    } else {
        text = tr("%1 of %2 designs in %3 s (%4 Floquet evaluations), %5 not ok%6")
                   .arg(result.computed)
                   .arg(m_resultSpec.designCount())
                   .arg(result.cost.seconds, 0, 'g', 3)
                   .arg(result.cost.floquetEvaluations)
                   .arg(result.failed)
                   .arg(result.status == Status::Cancelled ? tr(" — cancelled, finished designs kept") : QString());
    }
    m_status->setText(text);
    m_result = std::move(result);
    // Plot columns: the varied paths and the numeric metric columns.
    const QString x = m_xColumn->currentText(), y = m_yColumn->currentText(), c = m_colourColumn->currentText();
    const QStringList columns = plotColumns();
    for (QComboBox* box : {m_xColumn, m_yColumn, m_colourColumn}) {
        const QSignalBlocker block(box);
        box->clear();
        box->addItems(columns);
    }
    const auto paths = m_resultSpec.variedPaths();
    QStringList metrics;
    for (const auto& m : m_resultSpec.metricColumns())
        if (m != "margin_label") metrics << QString::fromStdString(m);
    const QString dx = columns.contains(x) ? x : columns.value(0);
    const QString dy = columns.contains(y) ? y : (paths.size() > 1 ? QString::fromStdString(paths[1]) : metrics.value(0));
    const QString dc = columns.contains(c) ? c : metrics.value(0);
    setPlotColumns(dx, dy, dc);
    emit resultChanged();
}

QStringList StudyView::plotColumns() const {
    QStringList out;
    if (!m_result) return out;
    for (const auto& p : m_resultSpec.variedPaths()) out << QString::fromStdString(p);
    for (const auto& m : m_resultSpec.metricColumns())
        if (m != "margin_label") out << QString::fromStdString(m);
    return out;
}

void StudyView::setPlotColumns(const QString& x, const QString& y, const QString& colour) {
    for (auto [box, text] : {std::pair{m_xColumn, x}, std::pair{m_yColumn, y}, std::pair{m_colourColumn, colour}}) {
        const QSignalBlocker block(box);
        box->setCurrentText(text);
    }
    refreshPlot();
}

std::optional<double> StudyView::columnValue(const StudyRow& row, const QString& column) const {
    const auto paths = m_resultSpec.variedPaths();
    for (std::size_t j = 0; j < paths.size(); ++j)
        if (column == QString::fromStdString(paths[j]) && j < row.values.size()) return row.values[j];
    if (row.status != DesignStatus::Ok && row.status != DesignStatus::NotConverged) return std::nullopt;
    const std::string c = column.toStdString();
    double v = std::numeric_limits<double>::quiet_NaN();
    if (c == "unstable_fraction") v = row.unstableFraction;
    else if (c == "margin") v = row.margin;
    else if (c == "max_sigma") v = row.maxSigma;
    else if (c == "max_u_rms") v = row.maxURms;
    else if (c == "max_u_rms_fm") v = row.maxURmsFm;
    else if (c == "contact_loss_fraction") v = row.contactLossFraction;
    else if (c.size() == 2 && c[0] == 'f' && c[1] >= '1' && c[1] <= '3' && row.frequencies.size() > static_cast<std::size_t>(c[1] - '1'))
        v = row.frequencies[static_cast<std::size_t>(c[1] - '1')];
    if (!std::isfinite(v)) return std::nullopt;
    return v;
}

QString StudyView::csvText() const {
    if (!m_result) return {};
    std::string out = studyCsvHeader(m_resultSpec);
    for (const StudyRow& row : m_result->rows) out += studyCsvRow(m_resultSpec, row);
    return QString::fromStdString(out);
}

}  // namespace strutt::ui
