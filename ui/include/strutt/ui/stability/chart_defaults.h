#pragma once
// The chart the GUI computes for a scene, and how its axes are labelled.

#include <QString>

#include "strutt/stability/chart.h"
#include "strutt/scene/scene.h"
#include "strutt/ui/stability/chart_render_options.h"

namespace strutt::ui {

/// Grid resolution of the GUI's chart.
struct ChartResolution {
    int xCount = 240;
    int yCount = 60;
};

/// Gear pairs: fm up to 2.3 times the highest rotational natural frequency (from a thirteenth
/// of that, both rounded to 2 digits: [1, 13] for the Sec. 5 pair, as in the paper's Figs. 7-11)
/// x epsilon over [0, 0.3]; Hill scenes:
/// a over [-1, 10] x q over [0, 5] (the Ince-Strutt diagram). Tolerance 1e-8.
[[nodiscard]] strutt::ChartSpec defaultChartSpec(const strutt::Scene& scene,
                                                 ChartResolution resolution = {});

/// "mesh frequency f_m (dimensionless)", "mesh stiffness variation ε", ...
[[nodiscard]] QString axisLabel(const strutt::ChartAxis& axis, const strutt::Scene& scene);

/// Title and axis labels for a chart of the scene.
[[nodiscard]] ChartRenderOptions chartOptions(const strutt::StabilityChart& chart,
                                              const strutt::Scene& scene, bool preview);

}  // namespace strutt::ui
