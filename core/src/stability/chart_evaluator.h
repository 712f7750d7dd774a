#pragma once
// The cell evaluation of a chart over its axes (private to stability/): the scene at the non-fm
// coordinates, fm, and one cached GearPairModel per line along fm. Shared by the dense grid
// (chart.cpp) and the adaptive one (adaptive_chart.cpp), so that both evaluate a cell with the
// same calls and give bit-identical results for it. Not installed.

#include <memory>

#include "strutt/model/model.h"
#include "strutt/scene/scene_paths.h"
#include "strutt/stability/chart.h"

namespace strutt::detail {

/// A chart is a set of lines along the fm axis (one model per line) when an axis is fm, or of
/// independent cells otherwise.
class ChartEvaluator {
  public:
    ChartEvaluator(const Scene& scene, const ChartSpec& spec) : m_scene(scene), m_spec(spec) {}

    [[nodiscard]] bool fmLines() const {
        return m_scene.model == ModelKind::GearPair && (m_spec.x.isFm() || m_spec.y.isFm());
    }

    /// Scene at the non-fm coordinates (x, y).
    [[nodiscard]] Scene sceneAt(double x, double y) const {
        Scene s = m_scene;
        if (!m_spec.x.isFm()) setNumericField(s, m_spec.x.name, x);
        if (!m_spec.y.isFm()) setNumericField(s, m_spec.y.name, y);
        return s;
    }

    [[nodiscard]] double fmAt(double x, double y) const {
        if (m_spec.x.isFm()) return x;
        if (m_spec.y.isFm()) return y;
        return m_spec.fm;
    }

    /// One cell; model may be a cached GearPairModel of the same non-fm coordinates.
    [[nodiscard]] ChartCell evaluate(double x, double y, const GearPairModel* model) const {
        return evaluateCell(
            [&] {
                return model != nullptr ? model->periodicSystem(fmAt(x, y), model->defaultBlock())
                                        : periodicSystem(sceneAt(x, y), fmAt(x, y));
            },
            m_spec.settings);
    }

    [[nodiscard]] std::unique_ptr<GearPairModel> lineModel(double x, double y) const {
        if (!fmLines()) return nullptr;
        try {
            return std::make_unique<GearPairModel>(sceneAt(x, y));
        } catch (const std::exception&) {
            return nullptr;
        }
    }

    [[nodiscard]] const Scene& scene() const { return m_scene; }
    [[nodiscard]] const ChartSpec& spec() const { return m_spec; }

  private:
    const Scene& m_scene;
    const ChartSpec& m_spec;
};

}  // namespace strutt::detail
