#pragma once
// The axes of the stability chart: x (fm or a numeric scene path), y (a numeric scene path),
// their ranges, the mesh frequency when neither axis is fm, and the unit of the fm axis.

#include <QString>
#include <QWidget>

#include "strutt/stability/chart.h"
#include "strutt/scene/scene.h"
#include "strutt/ui/stability/chart_defaults.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;

namespace strutt::ui {

/// How the fm axis is shown: Hz (SI scenes), pinion rpm = 60 fm / N1 (SI scenes), or the
/// dimensionless mesh frequency (dimensionless scenes: the only choice).
enum class FrequencyUnit { Hz, Rpm, Dimensionless };

/// Factor from fm to the displayed unit (1, 60 / N1, 1).
[[nodiscard]] double frequencyFactor(FrequencyUnit unit, const strutt::Scene& scene);

/// A compact row of combo and spin boxes above the chart. Every change that gives a valid spec
/// (ChartSpec::validate against the scene) emits specChanged(); an invalid one turns the field
/// red and shows the messages, and spec() keeps returning the last valid axes. Ranges of the fm
/// axis are entered in the displayed unit. GUI thread only.
class ChartAxisPanel : public QWidget {
    Q_OBJECT

public:
    explicit ChartAxisPanel(QWidget* parent = nullptr);

    /// A new scene (file or preset): the axes reset to defaultChartSpec.
    void resetForScene(const strutt::Scene& scene);
    /// The scene was edited: the axes stay, the rpm factor and the validation follow.
    void setScene(const strutt::Scene& scene);

    /// Axes of the last valid choice with the counts of resolution, and the default settings.
    [[nodiscard]] strutt::ChartSpec spec(ChartResolution resolution) const;
    /// Sets the axes (counts ignored) and fm; returns false (and shows why) when invalid.
    bool setAxes(const strutt::ChartAxis& x, const strutt::ChartAxis& y, double fm = 0.0);

    /// The chart view was zoomed or panned: the range boxes show the visible range (core
    /// units) without recomputing; editing a box then computes that range. whole: the view
    /// shows the whole chart again, and the boxes the chart's axes.
    void showViewRange(double xMin, double xMax, double yMin, double yMax, bool whole);

    void setFrequencyUnit(FrequencyUnit unit);
    [[nodiscard]] FrequencyUnit frequencyUnit() const { return m_unit; }
    /// The messages of the current invalid input; empty when valid.
    [[nodiscard]] QString errorText() const;

    [[nodiscard]] QComboBox* xPathBox() const { return m_xPath; }
    [[nodiscard]] QComboBox* yPathBox() const { return m_yPath; }
    [[nodiscard]] QComboBox* unitBox() const { return m_unitBox; }
    [[nodiscard]] QDoubleSpinBox* xMinBox() const { return m_xMin; }
    [[nodiscard]] QDoubleSpinBox* xMaxBox() const { return m_xMax; }
    [[nodiscard]] QDoubleSpinBox* yMinBox() const { return m_yMin; }
    [[nodiscard]] QDoubleSpinBox* yMaxBox() const { return m_yMax; }

signals:
    /// The axes or fm changed to a valid choice.
    void specChanged();
    /// The fm unit changed (the chart is redrawn, not recomputed).
    void frequencyUnitChanged(strutt::ui::FrequencyUnit unit);

private:
    void fillPaths();
    void showSpec();
    void onPathChanged(bool xAxis);
    void onEdited();
    /// Validates candidate against the scene, marks the boxes and shows the messages.
    bool check(const strutt::ChartSpec& candidate);
    [[nodiscard]] double factorFor(const std::string& path) const;

    strutt::Scene m_scene;
    strutt::ChartSpec m_spec;  ///< last valid choice (counts unused)
    FrequencyUnit m_unit = FrequencyUnit::Dimensionless;
    QComboBox* m_xPath = nullptr;
    QComboBox* m_yPath = nullptr;
    QComboBox* m_unitBox = nullptr;
    QDoubleSpinBox* m_xMin = nullptr;
    QDoubleSpinBox* m_xMax = nullptr;
    QDoubleSpinBox* m_yMin = nullptr;
    QDoubleSpinBox* m_yMax = nullptr;
    QDoubleSpinBox* m_fm = nullptr;
    QLabel* m_fmLabel = nullptr;
    QLabel* m_error = nullptr;
    bool m_updating = false;
    bool m_showingView = false;  ///< the range boxes show a zoomed view, not m_spec
};

/// A default range for a chart axis over a scene path (epsilon [0, 0.3], c [1, 2.5], ...;
/// other fields half to twice their current value).
[[nodiscard]] strutt::ChartAxis defaultAxisFor(const std::string& path, const strutt::Scene& scene);

}  // namespace strutt::ui
