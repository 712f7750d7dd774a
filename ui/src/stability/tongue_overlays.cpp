#include "stability/tongue_overlays.h"

#include <algorithm>
#include <exception>
#include <vector>

#include "strutt/stability/perturbation.h"

namespace strutt::ui {

QVector<ChartOverlayCurve> tongueOverlays(const Scene& scene, const ChartSpec& spec) {
    QVector<ChartOverlayCurve> out;
    if (scene.model != ModelKind::GearPair || !spec.x.isFm() || spec.y.isFm()) return out;
    PerturbationSettings settings;
    settings.orders = 3;
    settings.variant = PerturbationVariant::MeanCorrected;
    const int count = std::clamp(spec.y.count, 2, 41);
    std::vector<TongueEdges> edges;
    try {
        edges = tongueEdgesAlong(scene, spec.y.name, spec.y.min, spec.y.max, count, settings);
    } catch (const std::exception&) {
        return out;  // no averaged modes: the chart alone
    }
    const double lo = std::min(spec.x.min, spec.x.max), hi = std::max(spec.x.min, spec.x.max);
    for (const TongueEdges& e : edges)
        for (std::size_t k = 0; k < e.lowY.size(); ++k) {
            const auto inRange = [&](const std::vector<double>& fm) {
                return std::any_of(fm.begin(), fm.end(), [&](double f) { return f >= lo && f <= hi; });
            };
            if (!inRange(e.lowFm[k]) && !inRange(e.highFm[k])) continue;
            ChartOverlayCurve low{QString::fromStdString(e.label), {}, true};
            ChartOverlayCurve high{QString(), {}, true};
            for (std::size_t j = 0; j < e.lowY[k].size(); ++j) {
                low.points.push_back({e.lowFm[k][j], e.lowY[k][j]});
                high.points.push_back({e.highFm[k][j], e.highY[k][j]});
            }
            out.push_back(std::move(low));
            out.push_back(std::move(high));
        }
    return out;
}

}  // namespace strutt::ui
