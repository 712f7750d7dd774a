#pragma once
// The result tabs of the main window beside the stability chart: Response, Sweep, Mesh, Modes
// and Accuracy, each a view class with a small control row (mesh frequency, periods, sweep range),
// and the rules that keep them current without doing work nobody looks at:
//  - an edit marks every tab stale; the visible tab recomputes at once (its own background job,
//    the superseded run cancelled), the others when they are next shown;
//  - a tab whose inputs did not change (same scene and settings as its last run) never reruns;
//  - a click on a chart cell runs the transient at that point and shows the Response tab; later
//    edits rerun it at the same point (the cell's axis values re-applied to the edited scene).
// GUI thread only.

#include <QObject>
#include <QString>
#include <optional>
#include <string>
#include <vector>

#include "strutt/scene/scene.h"

class QDoubleSpinBox;
class QPushButton;
class QLabel;
class QPushButton;
class QSpinBox;

namespace strutt::ui {

class AccuracyView;
class MainWindow;
class MeshView;
class ModesView;
class StudyView;
class ResponseView;
class SweepView;
class ViewPanel;

class ResultViews : public QObject {
    Q_OBJECT

public:
    /// Creates the views and adds them to window's tabs (after Stability). The views are owned
    /// by the window; this object is a child of it.
    explicit ResultViews(MainWindow* window);

    [[nodiscard]] MeshView* mesh() const { return m_mesh; }
    [[nodiscard]] ModesView* modes() const { return m_modes; }
    [[nodiscard]] StudyView* study() const { return m_study; }
    [[nodiscard]] ResponseView* response() const { return m_response; }
    [[nodiscard]] SweepView* sweep() const { return m_sweep; }
    [[nodiscard]] AccuracyView* accuracy() const { return m_accuracy; }
    /// The tab widget (a panel holding the view and its controls) of a view.
    [[nodiscard]] QWidget* tabOf(const QObject* view) const;
    /// True when the tab's result is out of date with the current scene.
    [[nodiscard]] bool isStale(const QObject* view) const;
    /// Number of runs started per view (tests: "an edit reruns only what is shown").
    [[nodiscard]] int runCount(const QObject* view) const;

    // Controls (tests drive them like a user).
    [[nodiscard]] QDoubleSpinBox* responseFm() const { return m_responseFm; }
    [[nodiscard]] QSpinBox* responsePeriods() const { return m_responsePeriods; }
    [[nodiscard]] QDoubleSpinBox* sweepFrom() const { return m_sweepFrom; }
    [[nodiscard]] QDoubleSpinBox* sweepTo() const { return m_sweepTo; }
    [[nodiscard]] QSpinBox* sweepCount() const { return m_sweepCount; }
    [[nodiscard]] QSpinBox* sweepPeriods() const { return m_sweepPeriods; }
    [[nodiscard]] QDoubleSpinBox* accuracyFm() const { return m_accuracyFm; }

    /// Runs a view now with its current controls, as its Run button does (Mesh, Modes: recompute).
    void run(QObject* view);
    /// Runs the transient at a chart point (as a click does) and shows the Response tab.
    void showPoint(const strutt::Scene& sceneAtPoint, double fm);

private:
    struct Tab {
        QObject* view = nullptr;
        ViewPanel* panel = nullptr;
        bool stale = true;
        int runs = 0;
        std::string lastInputs;  ///< scene JSON + settings of the last run
    };
    void onSceneChanged(const strutt::Scene& scene);
    void onCurrentChanged();
    void refresh(Tab& tab, bool force);
    [[nodiscard]] std::string inputsOf(const Tab& tab, strutt::Scene* sceneOut) const;
    void resetDefaults(const strutt::Scene& scene);
    /// The note above the transient: the chart point it runs at beside the scene's values.
    void updatePointNote();
    /// The unit beside each mesh frequency box: "Hz (2897.4 rpm)" for SI gear pairs.
    void updateSpeedLabels();
    Tab* find(const QObject* view);
    [[nodiscard]] const Tab* find(const QObject* view) const;

    MainWindow* m_window = nullptr;
    MeshView* m_mesh = nullptr;
    ModesView* m_modes = nullptr;
    StudyView* m_study = nullptr;
    QWidget* m_studyPanel = nullptr;
    ResponseView* m_response = nullptr;
    SweepView* m_sweep = nullptr;
    AccuracyView* m_accuracy = nullptr;
    std::vector<Tab> m_tabs;
    strutt::Scene m_scene;
    /// The clicked point: its axis paths and values, re-applied to edited scenes.
    struct Point {
        std::vector<std::pair<std::string, double>> fields;
    };
    std::optional<Point> m_point;
    bool m_haveTransient = false;
    std::string m_defaultsFor;  ///< scene name + units the control defaults were chosen for

    QDoubleSpinBox* m_responseFm = nullptr;
    QLabel* m_pointNote = nullptr;
    QPushButton* m_sceneValues = nullptr;  ///< forget the chart point: run at the scene's values
    QSpinBox* m_responsePeriods = nullptr;
    QDoubleSpinBox* m_sweepFrom = nullptr;
    QDoubleSpinBox* m_sweepTo = nullptr;
    QSpinBox* m_sweepCount = nullptr;
    QSpinBox* m_sweepPeriods = nullptr;
    QDoubleSpinBox* m_accuracyFm = nullptr;
};

}  // namespace strutt::ui
