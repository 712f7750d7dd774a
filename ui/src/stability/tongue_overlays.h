#pragma once
// The multiple-scales tongues over a stability chart (dashed edges with labels). Private to
// strutt_ui: MainWindow sets them on the Stability tab when a chart run starts.

#include <QVector>

#include "strutt/stability/chart.h"
#include "strutt/scene/scene.h"
#include "strutt/ui/stability/chart_render_options.h"

namespace strutt::ui {

/// The multiple-scales tongues (mean-corrected Eqs. 49-53, s <= 3: higher orders crowd the
/// labels) over a chart with fm on x and a scene parameter on y, as dashed edge curves: the low
/// edge carries the label, the high edge follows it unlabelled. At most 41 parameter values
/// (about 2 ms on the GUI thread); empty for other axes and Hill scenes.
QVector<ChartOverlayCurve> tongueOverlays(const Scene& scene, const ChartSpec& spec);

}  // namespace strutt::ui
