#pragma once
// The cell evaluation of a chart over its axes (private to stability/): the scene at the non-fm
// coordinates, fm, and per line along fm one GearPairModel and its PeriodFamily, built once on
// first use and shared by every evaluation on the line (grid, refinement, boundary search,
// narrow-tongue probe). Shared by the dense grid (chart.cpp) and the adaptive one
// (adaptive_chart.cpp), so that both evaluate a cell with the same calls and give bit-identical
// results for it: a cell's value depends only on its coordinates, never on which pass or thread
// asked first. Not installed.

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "strutt/floquet/period_family.h"

#include "strutt/model/model.h"
#include "strutt/scene/scene_paths.h"
#include "strutt/stability/chart.h"

namespace strutt::detail {

/// A chart cell from a Floquet summary (evaluateCell's fields).
inline ChartCell cellOf(const FloquetSummary& r) {
    ChartCell c;
    c.logSpectralRadius = r.logSpectralRadius;
    c.floquetExponent = r.floquetExponent;
    c.errorEstimate = r.errorEstimate;
    c.pairIndicator = r.pairIndicator;
    c.verdict = r.verdict;
    c.status = r.status;
    c.computed = true;
    return c;
}

/// What a line along fm shares: its model (null where the scene at the line is not valid) and
/// the family of its systems over the chart's fm range (period_family.h).
struct ChartLine {
    std::unique_ptr<GearPairModel> model;
    std::optional<PeriodFamily> family;
};

/// Memory the line families of one chart may take together: a line of a chart of n lines may
/// take min(PeriodFamily's default budget, this / n), counted at the most terms a piece can
/// store. Below ~260 lines no line is limited (96 pieces take < 2 MB); a chart of more lines
/// whose families would need more covers fewer periods with them and evaluates the rest of a
/// line's cells from its model (equal to within the estimates, docs/model.md).
constexpr std::size_t kLineFamilyBudget = std::size_t{512} << 20;

/// The family of a line model's systems for fm >= fmMin, as every chart line and study row
/// prepares it (none for a non-positive fmMin or a model it cannot take).
inline std::optional<PeriodFamily> lineFamily(const GearPairModel& model, double fmMin,
                                              const FloquetSettings& settings, int lineCount) {
    if (!(fmMin > 0) || !std::isfinite(fmMin)) return std::nullopt;
    const std::size_t share = kLineFamilyBudget / static_cast<std::size_t>(std::max(1, lineCount));
    try {
        return PeriodFamily(model.periodicSystem(1.0, model.defaultBlock()), 1.0 / fmMin, settings,
                            std::min(share, PeriodFamily::defaultByteBudget()));
    } catch (const std::exception&) {
        return std::nullopt;
    }
}

/// The cell at fm from a line's family (period 1 / fm); nullopt where it does not answer.
inline std::optional<ChartCell> familyCell(const PeriodFamily* family, double fm) {
    if (family == nullptr) return std::nullopt;
    const auto r = family->summary(1.0 / fm);
    return r ? std::optional<ChartCell>(cellOf(*r)) : std::nullopt;
}

/// A cell of a line along fm: from the line's family where it answers, else evaluateCell on the
/// model's system at fm.
inline ChartCell evaluateOnLine(const GearPairModel& model, const PeriodFamily* family, double fm,
                                const FloquetSettings& settings) {
    if (auto c = familyCell(family, fm)) return *c;
    return evaluateCell([&] { return model.periodicSystem(fm, model.defaultBlock()); }, settings);
}

/// A chart is a set of lines along the fm axis (one model per line) when an axis is fm, or of
/// independent cells otherwise.
class ChartEvaluator {
  public:
    ChartEvaluator(const Scene& scene, const ChartSpec& spec)
        : m_scene(scene),
          m_spec(spec),
          m_lineCount(fmLines() ? (spec.x.isFm() ? spec.y.count : spec.x.count) : 0),
          m_lines(static_cast<std::size_t>(m_lineCount)),
          m_lineOnce(static_cast<std::size_t>(m_lineCount)) {}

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

    /// Lines along fm: their count and the line of the grid cell (i, j).
    [[nodiscard]] int lineCount() const { return m_lineCount; }
    [[nodiscard]] int lineOf(int i, int j) const { return m_spec.x.isFm() ? j : i; }

    /// Line `index` (0 .. lineCount() - 1), built on first use (thread-safe); null without lines.
    /// Its family covers the periods of the whole fm axis, within its share of
    /// kLineFamilyBudget; the cells beyond what it covers take evaluateCell's path.
    [[nodiscard]] const ChartLine* line(int index) const {
        if (index < 0 || index >= m_lineCount) return nullptr;
        const auto l = static_cast<std::size_t>(index);
        std::call_once(m_lineOnce[l], [&] {
            auto cl = std::make_unique<ChartLine>();
            const ChartAxis& other = m_spec.x.isFm() ? m_spec.y : m_spec.x;
            const ChartAxis& fm = m_spec.x.isFm() ? m_spec.x : m_spec.y;
            const double ov = other.value(index);
            const auto start = std::chrono::steady_clock::now();
            cl->model = m_spec.x.isFm() ? lineModel(0.0, ov) : lineModel(ov, 0.0);
            if (cl->model) cl->family = lineFamily(*cl->model, std::min(fm.min, fm.max), m_spec.settings, m_lineCount);
            m_preparedLines.fetch_add(1);
            m_preparationNanoseconds.fetch_add(
                std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - start).count());
            m_lines[l] = std::move(cl);
        });
        return m_lines[l].get();
    }

    /// One cell of a line (or of no line: null), from the line's family where it answers.
    [[nodiscard]] ChartCell evaluate(double x, double y, const ChartLine* line) const {
        if (line == nullptr || !line->model) return evaluate(x, y, static_cast<const GearPairModel*>(nullptr));
        const double fm = fmAt(x, y);
        if (auto c = familyCell(line->family ? &*line->family : nullptr, fm)) {
            m_familyAnswers.fetch_add(1, std::memory_order_relaxed);
            return *c;
        }
        m_familyFallbacks.fetch_add(1, std::memory_order_relaxed);
        return evaluateOnLine(*line->model, nullptr, fm, m_spec.settings);
    }

    /// What the lines did so far (StabilityChart::family*).
    void reportLines(StabilityChart& chart) const {
        chart.familyLines = m_preparedLines.load();
        chart.familySeconds = 1e-9 * static_cast<double>(m_preparationNanoseconds.load());
        chart.familyEvaluations = m_familyAnswers.load();
        chart.familyFallbacks = m_familyFallbacks.load();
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
    int m_lineCount = 0;
    mutable std::vector<std::unique_ptr<ChartLine>> m_lines;
    mutable std::vector<std::once_flag> m_lineOnce;
    mutable std::atomic<int> m_preparedLines{0};
    mutable std::atomic<long long> m_preparationNanoseconds{0}, m_familyAnswers{0}, m_familyFallbacks{0};
};

}  // namespace strutt::detail
