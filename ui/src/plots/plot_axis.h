#pragma once
// A Qt Charts axis with Strutt's ticks (issue #14): QValueAxis and QLogValueAxis cannot place
// 1-2-5 ticks that follow zoom, nor write "−0.5" or "1e-5" (QT-CHARTS.md §2, §5), so TickAxis is
// a QCategoryAxis whose labels sit on values, rebuilt from niceTicks() / decadeTicks() whenever
// the range or the plot's length changes. A log axis carries log10 of the data (toAxis()).

#include <QCategoryAxis>

#include "plots/chart_ticks.h"
#include "plots/plot_data.h"

QT_BEGIN_NAMESPACE
class QChart;
QT_END_NAMESPACE

namespace strutt::ui::detail {

class TickAxis : public QCategoryAxis {
public:
    TickAxis(AxisSpec spec, Qt::Orientation orientation, QObject* parent = nullptr);

    /// Adds the axis to chart (bottom or left) and keeps its ticks in step with zoom and resize.
    void install(QChart& chart);
    /// The home range (what "Reset zoom" returns to) from the data extent, set now.
    void setData(const Extent& data);
    /// The home range only; the range shown stays (the caller sets it next, e.g. a kept zoom).
    void setHome(const Extent& data);
    void resetRange();
    [[nodiscard]] double homeMin() const { return m_home0; }
    [[nodiscard]] double homeMax() const { return m_home1; }

    [[nodiscard]] const AxisSpec& spec() const { return m_spec; }
    [[nodiscard]] bool isLog() const { return m_spec.log; }
    [[nodiscard]] Qt::Orientation orientation() const { return m_orientation; }
    /// Data value -> axis coordinate (log10 on a log axis) and back.
    [[nodiscard]] double toAxis(double v) const;
    [[nodiscard]] double fromAxis(double a) const;
    /// Finite, and positive on a log axis.
    [[nodiscard]] bool accepts(double v) const;
    /// The tick values (data units) and labels now shown.
    [[nodiscard]] const TickValues& ticks() const { return m_ticks; }
    /// Recomputes the ticks for the current range and plot length (called by the signals).
    void rebuild();

private:
    AxisSpec m_spec;
    Qt::Orientation m_orientation;
    QChart* m_chart = nullptr;
    double m_home0 = 0, m_home1 = 1;
    double m_builtLength = -1, m_built0 = 0, m_built1 = 0;
    bool m_rebuilding = false;
    TickValues m_ticks;
};

}  // namespace strutt::ui::detail
