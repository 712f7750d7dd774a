#include "strutt/ui/window/main_window.h"

#include <QAction>
#include <QApplication>
#include <QClipboard>
#include <QCloseEvent>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QSplitter>
#include <QStatusBar>
#include <QTabWidget>
#include <QTimer>
#include <QUndoStack>
#include <QWhatsThis>
#include <algorithm>
#include <cmath>
#include <exception>

#include "strutt/floquet/floquet.h"
#include "strutt/model/model.h"
#include "strutt/scene/scene_io.h"
#include "strutt/scene/scene_paths.h"
#include "strutt/ui/stability/chart_axis_panel.h"
#include "strutt/ui/stability/chart_job_runner.h"
#include "strutt/ui/plots/export_dialog.h"
#include "strutt/ui/plots/exportable_view.h"
#include "strutt/ui/plots/plot_view.h"
#include "strutt/ui/editor/scene_editor.h"
#include "strutt/ui/window/session.h"
#include "strutt/ui/stability/stability_chart_view.h"
#include "strutt/ui/stability/stability_tab.h"
#include "window/help_dialogs.h"
#include "stability/tongue_overlays.h"

namespace strutt::ui {
namespace {

constexpr int kProgressSteps = 1000;
constexpr int kDefaultAutosaveMs = 60 * 1000;
constexpr int kDefaultAutosaveDelayMs = 2000;

}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
    qRegisterMetaType<strutt::Scene>();
    m_undoStack = new QUndoStack(this);
    m_editor = new SceneEditor(m_undoStack, this);
    m_stability = new StabilityTab(this);
    m_tabs = new QTabWidget(this);
    m_tabs->setObjectName(QStringLiteral("resultTabs"));
    m_tabs->setDocumentMode(true);
    m_tabs->addTab(m_stability, tr("Stability"));
    m_views.push_back({m_stability, m_stability});
    m_runner = new ChartJobRunner(this);
    m_rerunTimer = new QTimer(this);
    m_rerunTimer->setSingleShot(true);
    m_rerunTimer->setInterval(kChartDebounceMs);
    m_autosaveTimer = new QTimer(this);
    m_autosaveTimer->setInterval(kDefaultAutosaveMs);
    // Debounced: a few seconds after the last edit (issue #13: an edit followed by a kill -9
    // ten seconds later must survive). AutosaveSlot::write is atomic (QSaveFile) and small.
    m_autosaveDelayTimer = new QTimer(this);
    m_autosaveDelayTimer->setSingleShot(true);
    m_autosaveDelayTimer->setInterval(kDefaultAutosaveDelayMs);
    m_autosave = std::make_unique<AutosaveSlot>(AutosaveSlot::defaultDirectory());

    auto* splitter = new QSplitter(Qt::Horizontal, this);
    splitter->setObjectName(QStringLiteral("mainSplitter"));
    splitter->addWidget(m_editor);
    splitter->addWidget(m_tabs);
    splitter->setStretchFactor(0, 0);
    splitter->setStretchFactor(1, 1);
    splitter->setCollapsible(1, false);
    splitter->setSizes({480, 920});
    setCentralWidget(splitter);

    buildMenus();
    buildStatusBar();

    connect(m_editor, &SceneEditor::sceneChanged, this, &MainWindow::onSceneEdited);
    connect(m_editor, &SceneEditor::editRejected, this,
            [this](const QString& message) {
                setMessage(message);
                m_rejectionShown = message;
            });
    // A corrected field takes its rejection out of the status bar (issue #13).
    connect(m_editor, &SceneEditor::errorsCleared, this, [this] {
        if (!m_rejectionShown.isEmpty() && m_messageLabel->text() == m_rejectionShown) setMessage(QString());
        m_rejectionShown.clear();
    });
    connect(axisPanel(), &ChartAxisPanel::specChanged, this, &MainWindow::scheduleChart);
    connect(m_rerunTimer, &QTimer::timeout, this, &MainWindow::runChart);
    connect(m_autosaveTimer, &QTimer::timeout, this, &MainWindow::autosaveNow);
    connect(m_autosaveDelayTimer, &QTimer::timeout, this, &MainWindow::autosaveNow);
    // The shared-pointer signals: the GUI thread never deep-copies a chart (docs/PERFORMANCE.md).
    connect(m_runner, &ChartJobRunner::partialReadyShared, this, &MainWindow::onPartial);
    connect(m_runner, &ChartJobRunner::finishedResult, this, &MainWindow::onFinished);
    connect(m_runner, &ChartJobRunner::failed, this, &MainWindow::onFailed);
    connect(m_runner, &ChartJobRunner::progress, this, &MainWindow::onProgress);
    wirePreview();
    connect(m_stability, &StabilityTab::cellHovered, this, &MainWindow::onCellHovered);
    connect(m_stability, &StabilityTab::pointClicked, this, &MainWindow::onPointClicked);
    // The chart's context menu: Copy image and Export… of the Stability tab (the tab shown).
    connect(chartView(), &StabilityChartView::copyImageRequested, this, [this] { copyImage(); });
    connect(chartView(), &StabilityChartView::exportRequested, this, &MainWindow::exportDialog);
    connect(m_undoStack, &QUndoStack::cleanChanged, this, [this] {
        updateTitle();
        updateAutosave();
    });

    resize(1400, 860);
    m_autosaveTimer->start();
    updateTitle();
}

MainWindow::~MainWindow() {
    // The children (undo stack, editor) signal while they are destroyed, after our members.
    disconnect(m_undoStack, nullptr, this, nullptr);
    disconnect(m_editor, nullptr, this, nullptr);
    if (!m_crashed) m_autosave->remove();
}

// --- Result views ---------------------------------------------------------------------------

bool MainWindow::addResultView(QWidget* view, const QString& title) {
    auto* exportable = dynamic_cast<ExportableView*>(view);
    if (view == nullptr || exportable == nullptr) {
        qWarning("MainWindow::addResultView: '%s' is not an ExportableView", qPrintable(title));
        return false;
    }
    m_tabs->addTab(view, title);
    m_views.push_back({view, exportable});
    for (auto* plot : view->findChildren<PlotView*>()) connect(plot, &PlotView::exportRequested, this, &MainWindow::exportDialog);
    return true;
}

QList<QWidget*> MainWindow::resultViews() const {
    QList<QWidget*> out;
    for (const auto& v : m_views) out.push_back(v.widget);
    return out;
}

ExportableView* MainWindow::currentExportableView() const {
    QWidget* current = m_tabs->currentWidget();
    for (const auto& v : m_views)
        if (v.widget == current) return v.exportable;
    return m_stability;
}

StabilityChartView* MainWindow::chartView() const { return m_stability->chartView(); }
ChartAxisPanel* MainWindow::axisPanel() const { return m_stability->axisPanel(); }

// --- Scene and files ------------------------------------------------------------------------

void MainWindow::setChartResolution(ChartResolution resolution) { m_resolution = resolution; }

void MainWindow::setScene(const strutt::Scene& scene) {
    m_undoStack->clear();
    m_recovered = false;
    axisPanel()->resetForScene(scene);
    m_editor->setScene(scene);  // emits sceneChanged
    scheduleChart();            // a new scene always reruns (a reload of the same one too)
    m_undoStack->setClean();
    m_autosaveDirty = false;
    updateAutosave();
    updateTitle();
}

bool MainWindow::loadPreset(const QString& name) {
    Scene preset;
    try {
        preset = presetScene(name.toStdString());
    } catch (const std::exception& e) {
        showError(tr("Unknown preset"), QString::fromStdString(e.what()));
        return false;
    }
    m_file.clear();
    setScene(preset);
    setMessage(tr("Preset %1").arg(name));
    return true;
}

bool MainWindow::openFile(const QString& path) {
    Scene loaded;
    try {
        loaded = loadScene(path.toStdString());
    } catch (const std::exception& e) {
        showError(tr("Cannot open scene"), QString::fromStdString(e.what()));
        return false;
    }
    if (const auto errors = strutt::validate(loaded); !errors.empty()) {
        showError(tr("Cannot open scene"),
                  QStringLiteral("%1: %2").arg(path, QString::fromStdString(formatErrors(errors))));
        return false;
    }
    m_file = QFileInfo(path).absoluteFilePath();
    setScene(loaded);
    addRecent(m_file);
    setMessage(tr("Opened %1").arg(path));
    return true;
}

bool MainWindow::saveFile(const QString& path) {
    try {
        saveScene(scene(), path.toStdString());
    } catch (const std::exception& e) {
        showError(tr("Cannot save scene"), QString::fromStdString(e.what()));
        return false;
    }
    m_file = QFileInfo(path).absoluteFilePath();
    m_recovered = false;
    m_undoStack->setClean();
    addRecent(m_file);
    updateAutosave();
    updateTitle();
    setMessage(tr("Saved %1").arg(path));
    return true;
}

bool MainWindow::requestOpenFile(const QString& path) {
    if (!maybeSave(tr("opening %1").arg(QFileInfo(path).fileName()))) return false;
    return openFile(path);
}

bool MainWindow::requestPreset(const QString& name) {
    if (!maybeSave(tr("loading the preset %1").arg(name))) return false;
    return loadPreset(name);
}

const strutt::Scene& MainWindow::scene() const { return m_editor->scene(); }

bool MainWindow::isModified() const { return !m_undoStack->isClean() || m_recovered; }

QString MainWindow::statusText() const { return m_statusLabel->text(); }

std::pair<strutt::Scene, double> MainWindow::sceneAtCell(int ix, int iy) const {
    const StabilityChart& chart = m_stability->chart();
    Scene s = m_shownScene;
    double fm = m_shownSpec.fm;
    const double x = chart.x.value(ix);
    const double y = chart.y.value(iy);
    if (chart.x.isFm())
        fm = x;
    else
        setNumericField(s, chart.x.name, x);
    if (chart.y.isFm())
        fm = y;
    else
        setNumericField(s, chart.y.name, y);
    return {s, fm};
}

// --- Session ----------------------------------------------------------------------------------

void MainWindow::setSettingsFile(const QString& iniFile) {
    m_settingsFile = iniFile;
    rebuildRecentMenu();
}

std::unique_ptr<QSettings> MainWindow::settings() const {
    if (!m_settingsFile.isEmpty())
        return std::make_unique<QSettings>(m_settingsFile, QSettings::IniFormat);
    return std::make_unique<QSettings>();
}

QStringList MainWindow::recentFiles() const {
    auto s = settings();
    return RecentFiles::list(*s);
}

void MainWindow::addRecent(const QString& path) {
    auto s = settings();
    RecentFiles::add(*s, path);
    rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
    if (m_recentMenu == nullptr) return;
    m_recentMenu->clear();
    const QStringList files = recentFiles();
    int index = 1;
    for (const QString& file : files) {
        QAction* action = m_recentMenu->addAction(
            QStringLiteral("&%1 %2").arg(index++).arg(QFileInfo(file).fileName()), this,
            [this, file] { requestOpenFile(file); });
        action->setToolTip(file);
        action->setStatusTip(file);
    }
    if (files.isEmpty()) m_recentMenu->addAction(tr("(none)"))->setEnabled(false);
    m_recentMenu->addSeparator();
    m_recentMenu->addAction(tr("Clear list"), this, [this] {
        auto s = settings();
        RecentFiles::clear(*s);
        rebuildRecentMenu();
    });
}

bool MainWindow::maybeSave(const QString& action) {
    if (!isModified()) return true;
    UnsavedChoice choice = UnsavedChoice::Cancel;
    if (m_unsavedDecider) {
        choice = m_unsavedDecider(action);
    } else {
        QMessageBox box(QMessageBox::Warning, tr("Unsaved changes"),
                        tr("The scene has unsaved changes. Save them before %1?").arg(action),
                        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, this);
        box.setDefaultButton(QMessageBox::Save);
        const int answer = box.exec();
        choice = answer == QMessageBox::Save      ? UnsavedChoice::Save
                 : answer == QMessageBox::Discard ? UnsavedChoice::Discard
                                                  : UnsavedChoice::Cancel;
    }
    switch (choice) {
    case UnsavedChoice::Save: return save();
    case UnsavedChoice::Discard: return true;
    case UnsavedChoice::Cancel: return false;
    }
    return false;
}

void MainWindow::setAutosaveDirectory(const QString& dir) {
    m_autosave->remove();
    m_autosave = std::make_unique<AutosaveSlot>(dir);
    m_autosaveDirty = true;
}

void MainWindow::setAutosaveInterval(int milliseconds) { m_autosaveTimer->start(milliseconds); }

QString MainWindow::autosaveFile() const { return m_autosave->scenePath(); }

void MainWindow::setAutosaveDelay(int milliseconds) { m_autosaveDelayTimer->setInterval(milliseconds); }

bool MainWindow::autosaveNow() {
    if (m_crashed || !isModified() || !m_autosaveDirty) return false;
    QString error;
    if (!m_autosave->write(scene(), m_file, &error)) {
        setMessage(tr("Autosave failed: %1").arg(error));
        return false;
    }
    m_autosaveDirty = false;
    return true;
}

void MainWindow::updateAutosave() {
    // Saved (or a new scene loaded): nothing to recover any more.
    if (!isModified() && !m_crashed) {
        m_autosave->remove();
        m_autosaveDirty = false;
    } else {
        m_autosaveDirty = true;
    }
}

bool MainWindow::offerRecovery() {
    const auto orphans = AutosaveSlot::orphans(m_autosave->directory());
    if (orphans.isEmpty()) return false;
    const auto& newest = orphans.front();
    bool recover = false;
    if (m_recoveryDecider) {
        recover = m_recoveryDecider(newest.scenePath, newest.sourceFile);
    } else {
        const QString what = newest.sourceFile.isEmpty()
                                 ? tr("an untitled scene")
                                 : QFileInfo(newest.sourceFile).fileName();
        recover = QMessageBox::question(
                      this, tr("Recover unsaved changes?"),
                      tr("Strutt did not exit cleanly while editing %1 (autosaved %2). "
                         "Recover those changes?")
                          .arg(what, QLocale().toString(newest.modified, QLocale::ShortFormat)),
                      QMessageBox::Yes | QMessageBox::Discard, QMessageBox::Yes) ==
                  QMessageBox::Yes;
    }
    bool restored = false;
    if (recover) {
        try {
            const Scene s = loadScene(newest.scenePath.toStdString());
            if (const auto errors = strutt::validate(s); !errors.empty())
                throw std::runtime_error(formatErrors(errors));
            m_file = newest.sourceFile;
            setScene(s);
            m_recovered = true;
            m_autosaveDirty = true;
            autosaveNow();
            updateTitle();
            setMessage(tr("Recovered the autosave of %1").arg(newest.scenePath));
            restored = true;
        } catch (const std::exception& e) {
            showError(tr("Cannot recover"), tr("The autosave %1 cannot be read: %2")
                                                .arg(newest.scenePath, QString::fromStdString(e.what())));
        }
    }
    for (const auto& orphan : orphans) AutosaveSlot::discard(orphan);
    return restored;
}

void MainWindow::simulateCrashForTesting() {
    m_crashed = true;
    m_autosaveTimer->stop();
    m_autosaveDelayTimer->stop();
    m_autosave->abandon();
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (!maybeSave(tr("closing"))) {
        event->ignore();
        return;
    }
    m_runner->cancel();
    if (!m_crashed) m_autosave->remove();
    event->accept();
}

// --- Export -----------------------------------------------------------------------------------

ExportDialog* MainWindow::createExportDialog() {
    QList<ExportDialog::Target> targets;
    int current = 0;
    for (int i = 0; i < m_views.size(); ++i) {
        targets.push_back({m_tabs->tabText(m_tabs->indexOf(m_views[i].widget)), m_views[i].exportable});
        if (m_views[i].widget == m_tabs->currentWidget()) current = i;
    }
    QSettings* store = settings().release();
    auto* dialog = new ExportDialog(targets, current, store, this);
    store->setParent(dialog);
    if (!m_file.isEmpty()) {
        const QFileInfo info(m_file);
        dialog->setFileName(info.absolutePath() + QLatin1Char('/') + info.completeBaseName() +
                            QLatin1Char('-') + targets[current].view->exportName() +
                            QStringLiteral(".png"));
    }
    return dialog;
}

void MainWindow::exportDialog() {
    ExportDialog* dialog = createExportDialog();
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    connect(dialog, &QDialog::accepted, this,
            [this, dialog] { setMessage(tr("Exported %1").arg(dialog->fileName())); });
    dialog->open();
}

bool MainWindow::copyImage() {
    const ExportableView* view = currentExportableView();
    if (!view->hasExportableResult()) {
        setMessage(tr("Nothing to copy yet: the %1 view has no result").arg(view->exportName()));
        return false;
    }
    auto s = settings();
    const QImage image =
        renderExportImage(*view, ExportDialog::rememberedSize(s.get()), ExportDialog::rememberedDpi(s.get()));
    if (image.isNull()) return false;
    QApplication::clipboard()->setImage(image);
    setMessage(tr("Copied the %1 view (%2 x %3 px)").arg(view->exportName()).arg(image.width()).arg(image.height()));
    return true;
}

// --- Menus and status bar -------------------------------------------------------------------

void MainWindow::buildMenus() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* open = file->addAction(tr("&Open..."), this, &MainWindow::openFileDialog);
    open->setShortcut(QKeySequence::Open);
    m_recentMenu = file->addMenu(tr("Open &Recent"));
    m_recentMenu->setObjectName(QStringLiteral("recentMenu"));
    connect(m_recentMenu, &QMenu::aboutToShow, this, &MainWindow::rebuildRecentMenu);
    rebuildRecentMenu();
    QAction* saveAction = file->addAction(tr("&Save"), this, &MainWindow::save);
    saveAction->setShortcut(QKeySequence::Save);
    QAction* saveAs = file->addAction(tr("Save &As..."), this, &MainWindow::saveFileAs);
    saveAs->setShortcut(QKeySequence::SaveAs);
    file->addSeparator();
    QAction* exportAction = file->addAction(tr("&Export..."), this, &MainWindow::exportDialog);
    exportAction->setShortcut(QKeySequence(tr("Ctrl+E")));
    file->addAction(tr("Export A&ll Tabs..."), this, &MainWindow::exportAllTabsDialog)
        ->setObjectName(QStringLiteral("exportAllTabs"));
    file->addSeparator();
    QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undo = m_undoStack->createUndoAction(this, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    QAction* redo = m_undoStack->createRedoAction(this, tr("&Redo"));
    redo->setShortcut(QKeySequence::Redo);
    edit->addAction(undo);
    edit->addAction(redo);
    edit->addSeparator();
    QAction* copy = edit->addAction(tr("&Copy image"), this, &MainWindow::copyImage);
    copy->setShortcut(QKeySequence(tr("Ctrl+Shift+C")));

    QMenu* view = menuBar()->addMenu(tr("&View"));
    m_resetZoomAction = view->addAction(tr("&Reset zoom"), this, [this] { chartView()->resetView(); });
    m_resetZoomAction->setObjectName(QStringLiteral("resetZoomAction"));
    m_resetZoomAction->setShortcut(QKeySequence(tr("Ctrl+0")));
    m_resetZoomAction->setToolTip(tr("Show the whole stability chart (also: double click, context menu)"));

    QMenu* presets = menuBar()->addMenu(tr("&Presets"));
    for (const auto& name : presetNames()) {
        const QString preset = QString::fromStdString(name);
        presets->addAction(preset, this, [this, preset] { requestPreset(preset); });
    }

    // Help (issue #13): the user guide and the CLI reference from the installed docs (or the
    // source tree), the shortcuts of every menu, About; F1 explains the focused field.
    QMenu* help = menuBar()->addMenu(tr("&Help"));
    QAction* guide = help->addAction(tr("&User guide"), this,
                                     [this] { showDocument(this, QStringLiteral("user-guide.md"), tr("Strutt user guide")); });
    guide->setObjectName(QStringLiteral("userGuideAction"));
    help->addAction(tr("strutt-cli &reference"), this,
                    [this] { showDocument(this, QStringLiteral("cli.md"), tr("strutt-cli reference")); });
    QAction* context = help->addAction(tr("&Context help"), this, [this] {
        QWidget* w = QApplication::focusWidget();
        if (w == nullptr || w->toolTip().isEmpty()) return;
        QWhatsThis::showText(w->mapToGlobal(w->rect().bottomLeft()), w->toolTip(), w);
    });
    context->setShortcut(QKeySequence::HelpContents);
    QAction* keys = help->addAction(tr("&Keyboard shortcuts"), this, [this] {
        QStringList rows;
        for (QAction* menu : menuBar()->actions())
            for (QAction* a : menu->menu() ? menu->menu()->actions() : QList<QAction*>{})
                if (!a->shortcut().isEmpty())
                    rows << a->text().remove(QLatin1Char('&')) + QLatin1Char('\t') +
                                a->shortcut().toString(QKeySequence::NativeText);
        rows << tr("Zoom the chart (Shift: y only, Ctrl: x only)\tWheel")
             << tr("Pan the chart\tDrag") << tr("Reset zoom\tDouble click");
        showShortcuts(this, rows);
    });
    keys->setObjectName(QStringLiteral("shortcutsAction"));
    help->addSeparator();
    help->addAction(tr("&About Strutt"), this, [this] { showAbout(this); });
}

void MainWindow::buildStatusBar() {
    m_messageLabel = new QLabel(this);
    m_messageLabel->setObjectName(QStringLiteral("messageLabel"));
    m_statusLabel = new QLabel(this);
    m_statusLabel->setObjectName(QStringLiteral("hoverLabel"));
    m_statusLabel->setMinimumWidth(360);
    m_progressBar = new QProgressBar(this);
    m_progressBar->setRange(0, kProgressSteps);
    m_progressBar->setMaximumWidth(200);
    m_progressBar->setTextVisible(true);
    // The status bar's bar is the stability chart's; the result tabs show their own beside
    // their status line. Named, so that 100 % here and 15 % in the Sweep do not contradict.
    m_progressBar->setObjectName(QStringLiteral("chartProgress"));
    m_progressBar->setFormat(tr("chart %p%"));
    m_progressBar->setToolTip(tr("Progress of the stability chart (the Response, Sweep and Accuracy "
                                 "tabs show their own progress in the tab)"));
    m_cancelButton = new QPushButton(tr("Cancel"), this);
    m_cancelButton->setObjectName(QStringLiteral("cancelButton"));
    m_cancelButton->setEnabled(false);
    statusBar()->addWidget(m_messageLabel, 1);
    statusBar()->addPermanentWidget(m_statusLabel);
    statusBar()->addPermanentWidget(m_progressBar);
    statusBar()->addPermanentWidget(m_cancelButton);
    connect(m_cancelButton, &QPushButton::clicked, this, [this] {
        m_rerunTimer->stop();
        m_runner->cancel();
        setRunning(false);
        setMessage(tr("Chart cancelled"));
    });
}

void MainWindow::setMessage(const QString& text) {
    m_messageLabel->setText(text);
    m_messageLabel->setToolTip(text);
}

void MainWindow::showError(const QString& title, const QString& text) {
    m_lastError = text;
    setMessage(text);
    // Not exec(): a window-modal box that does not block the caller (or the tests).
    auto* box = new QMessageBox(QMessageBox::Warning, title, text, QMessageBox::Ok, this);
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->setObjectName(QStringLiteral("errorMessageBox"));
    box->open();
}

void MainWindow::openFileDialog() {
    if (!maybeSave(tr("opening another scene"))) return;
    const QString start = m_file.isEmpty() ? QString() : QFileInfo(m_file).absolutePath();
    const QString path = QFileDialog::getOpenFileName(this, tr("Open scene"), start,
                                                      tr("Strutt scenes (*.json);;All files (*)"));
    if (!path.isEmpty()) openFile(path);
}

bool MainWindow::saveFileAs() {
    QString path = QFileDialog::getSaveFileName(this, tr("Save scene"), m_file,
                                                tr("Strutt scenes (*.json)"));
    if (path.isEmpty()) return false;
    if (QFileInfo(path).suffix().isEmpty()) path += QStringLiteral(".json");
    return saveFile(path);
}

bool MainWindow::save() { return m_file.isEmpty() ? saveFileAs() : saveFile(m_file); }

void MainWindow::updateTitle() {
    const QString name = m_file.isEmpty() ? QString::fromStdString(scene().name)
                                          : QFileInfo(m_file).fileName();
    setWindowTitle(QStringLiteral("%1%2 - Strutt")
                       .arg(name.isEmpty() ? tr("untitled") : name,
                            isModified() ? QStringLiteral(" *") : QString()));
}

}  // namespace strutt::ui
