#include "stability/adaptive_chart.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
#include <mutex>
#include <numbers>
#include <vector>

#include "strutt/stability/perturbation.h"

namespace strutt::detail {
namespace {

/// A block of the grid between its corner cells (i0, j0) and (i1, j1), inclusive; i along x.
struct Block {
    int i0, j0, i1, j1;
};

/// Verdict classes that must agree over a block: a failed or unconverged cell never does.
int verdictClass(const ChartCell& c) {
    if (c.status != Status::Ok) return -1;
    return static_cast<int>(c.verdict);
}

/// Within 100 error estimates of r = 1 (a verdict that a small change could flip): the
/// indicator is near its zero, so a boundary may pass between the corners unseen.
bool nearUnit(const ChartCell& c) {
    return c.verdict != Verdict::Marginal &&
           std::abs(c.logSpectralRadius) <= 100.0 * c.errorEstimate;
}

/// sigma changes fast over the (stable, damped) corners: the least damped pair is about to
/// split off its plateau, as it does next to a tongue (crossing.h).
bool sigmaChangesFast(const std::vector<const ChartCell*>& corners) {
    double lo = corners[0]->floquetExponent, hi = lo, mag = 0.0;
    for (const ChartCell* c : corners) {
        if (c->verdict != Verdict::Stable) return false;
        lo = std::min(lo, c->floquetExponent);
        hi = std::max(hi, c->floquetExponent);
        mag = std::max(mag, std::abs(c->floquetExponent));
    }
    return hi - lo > 0.5 * mag;
}

class AdaptiveGrid {
  public:
    AdaptiveGrid(StabilityChart& chart, const ChartEvaluator& eval, Executor& exec,
                 const RunControl& control)
        : m_chart(chart),
          m_eval(eval),
          m_exec(exec),
          m_control(control),
          m_nx(chart.x.count),
          m_ny(chart.y.count),
          m_fmOnX(eval.spec().x.isFm()),
          m_lineCount(m_fmOnX ? m_ny : m_nx),
          m_evaluated(static_cast<std::size_t>(m_nx) * static_cast<std::size_t>(m_ny), 0),
          m_queued(m_evaluated.size(), 0),
          m_seeded(m_evaluated.size(), 0) {}

    void run(const std::function<void()>& coarseDone) {
        // Every line is used (the border is evaluated in full): prepare them all in parallel
        // first. Built on demand instead, the two threads of a phase ask for the same line at
        // once (the nodes come in grid order) and one waits for the other's preparation.
        m_exec.parallelFor(m_lineCount, [&](int l) {
            if (!stopped()) (void)line(l);
        });
        const int sx = adaptiveStride(m_nx), sy = adaptiveStride(m_ny);
        m_dilation = m_fmOnX ? sy : sx;
        std::vector<Block> pending;
        for (int j0 = 0; j0 + 1 < m_ny; j0 += sy)
            for (int i0 = 0; i0 + 1 < m_nx; i0 += sx)
                pending.push_back(
                    {i0, j0, std::min(i0 + sx, m_nx - 1), std::min(j0 + sy, m_ny - 1)});
        std::vector<int> toEvaluate;
        for (const Block& b : pending) queueCorners(b, toEvaluate);
        // The chart's border in full (2 (nx + ny) cells): a tongue that enters the chart
        // through it is then found there and followed inwards by the edge check, whatever the
        // theory says (on Sec. 5 at 1600 x 800 a second-order tongue tip at the top edge).
        queueBorder(toEvaluate);
        seedFromTheory(toEvaluate);
        evaluate(toEvaluate);
        if (stopped()) return;
        indexSeeds();
        coarseDone();

        std::vector<Block> uniform;  // leaves whose cells are inferred
        while (!pending.empty()) {
            std::vector<Block> next;
            toEvaluate.clear();
            for (const Block& b : pending) {
                if (b.i1 - b.i0 <= 1 && b.j1 - b.j0 <= 1) continue;  // every cell is a corner
                if (!mustRefine(b)) {
                    uniform.push_back(b);
                    continue;
                }
                const int mi = b.i1 - b.i0 > 1 ? b.i0 + (b.i1 - b.i0) / 2 : -1;
                const int mj = b.j1 - b.j0 > 1 ? b.j0 + (b.j1 - b.j0) / 2 : -1;
                for (const auto& [ia, ib] :
                     mi < 0 ? std::vector<std::pair<int, int>>{{b.i0, b.i1}}
                            : std::vector<std::pair<int, int>>{{b.i0, mi}, {mi, b.i1}})
                    for (const auto& [ja, jb] :
                         mj < 0 ? std::vector<std::pair<int, int>>{{b.j0, b.j1}}
                                : std::vector<std::pair<int, int>>{{b.j0, mj}, {mj, b.j1}}) {
                        next.push_back({ia, ja, ib, jb});
                        queueCorners(next.back(), toEvaluate);
                    }
            }
            evaluate(toEvaluate);
            if (stopped()) return;
            // A cell evaluated for a neighbour may lie on the edge of a uniform leaf: reopen
            // the leaf when it disagrees, so that no inferred cell borders a cell of another
            // verdict (every verdict change of the map then lies between evaluated cells).
            std::vector<Block> keep;
            for (const Block& u : uniform) (edgeDisagrees(u) ? next : keep).push_back(u);
            uniform = std::move(keep);
            pending = std::move(next);
            if (m_control.progress) {
                long long open = 0;
                for (const Block& b : pending)
                    open += static_cast<long long>(b.i1 - b.i0) * (b.j1 - b.j0);
                m_control.progress(
                    std::max(0.0, 1.0 - static_cast<double>(open) /
                                            (static_cast<double>(m_nx - 1) * (m_ny - 1))));
            }
        }
        for (const Block& u : uniform) infer(u);
        m_chart.computedCells = static_cast<int>(m_done.load());
        int inferred = 0;
        for (const ChartCell& c : m_chart.cells) inferred += c.inferred;
        m_chart.inferredCells = inferred;
    }

    [[nodiscard]] int evaluatedCells() const { return static_cast<int>(m_done.load()); }

  private:
    [[nodiscard]] bool stopped() const { return m_control.stop.stop_requested(); }
    [[nodiscard]] int index(int i, int j) const { return j * m_nx + i; }
    [[nodiscard]] const ChartCell& cell(int i, int j) const {
        return m_chart.cells[static_cast<std::size_t>(index(i, j))];
    }
    [[nodiscard]] bool evaluated(int i, int j) const {
        return m_evaluated[static_cast<std::size_t>(index(i, j))] != 0;
    }

    void queueCorners(const Block& b, std::vector<int>& out) {
        for (int j : {b.j0, b.j1})
            for (int i : {b.i0, b.i1}) {
                const auto k = static_cast<std::size_t>(index(i, j));
                if (m_evaluated[k] || m_queued[k]) continue;
                m_queued[k] = 1;
                out.push_back(index(i, j));
            }
    }

    void queueBorder(std::vector<int>& out) {
        const Block all{0, 0, m_nx - 1, m_ny - 1};
        (void)anyOnEdges(all, [&](int i, int j) {
            const auto k = static_cast<std::size_t>(index(i, j));
            if (!m_evaluated[k] && !m_queued[k]) {
                m_queued[k] = 1;
                out.push_back(index(i, j));
            }
            return false;
        });
    }

    /// Line l (fm varies along it): the evaluator's, built once on first use.
    const ChartLine* line(int l) const { return m_eval.line(l); }

    void evaluate(const std::vector<int>& nodes) {
        m_exec.parallelFor(static_cast<int>(nodes.size()), [&](int k) {
            if (stopped()) return;
            const int idx = nodes[static_cast<std::size_t>(k)];
            const int i = idx % m_nx, j = idx / m_nx;
            m_chart.cells[static_cast<std::size_t>(idx)] =
                m_eval.evaluate(m_chart.x.value(i), m_chart.y.value(j), line(m_fmOnX ? j : i));
            m_evaluated[static_cast<std::size_t>(idx)] = 1;
            ++m_done;
        });
    }

    /// Calls f(i, j) for every cell on the edges of b (corners included), until f is true.
    template <class F>
    bool anyOnEdges(const Block& b, F f) const {
        for (int i = b.i0; i <= b.i1; ++i)
            if (f(i, b.j0) || f(i, b.j1)) return true;
        for (int j = b.j0 + 1; j < b.j1; ++j)
            if (f(b.i0, j) || f(b.i1, j)) return true;
        return false;
    }

    [[nodiscard]] bool edgeDisagrees(const Block& b) const {
        const int ref = verdictClass(cell(b.i0, b.j0));
        return anyOnEdges(b, [&](int i, int j) {
            return evaluated(i, j) &&
                   (verdictClass(cell(i, j)) != ref || cell(i, j).status != Status::Ok);
        });
    }

    [[nodiscard]] bool mustRefine(const Block& b) const {
        if (edgeDisagrees(b)) return true;
        if (verdictClass(cell(b.i0, b.j0)) < 0) return true;
        const std::vector<const ChartCell*> corners{&cell(b.i0, b.j0), &cell(b.i1, b.j0),
                                                    &cell(b.i0, b.j1), &cell(b.i1, b.j1)};
        for (const ChartCell* c : corners)
            if (nearUnit(*c)) return true;
        if (sigmaChangesFast(corners)) return true;
        if (seedDisagrees(b, verdictClass(cell(b.i0, b.j0)))) return true;
        return false;
    }

    /// Seeds from the multiple-scales theory (mean-corrected, harmonics s = 1 .. max(6, the
    /// last s whose 2 f_max / s is on the axis, <= 32)), evaluated with the coarse grid on every
    /// k-th line along fm (k a quarter of the coarse stride across the lines), for each tongue
    /// with backbone b and margin m = max(h, 0.015 b) (h one cell along fm; first-order
    /// backbones are off by up to ~0.8 % of fm on the Sec. 5 pair, also at eps = 0 through the
    /// friction terms, and on random scene 27 of the tests):
    ///   - predicted, narrower than 2 h: every cell in [fm_low - max(w, m), fm_high + max(w, m)]
    ///     (such a tongue holds at most a few cells of the grid, which no coarse corner sees);
    ///   - predicted, wider: the cell nearest the backbone;
    ///   - not predicted but within a factor 2 of existing (critical damping ratio >= zeta / 2,
    ///     damped scenes): every cell in [b - m, b + m].
    /// A seed of another verdict than its block's corners splits the block (mustRefine), and the
    /// edge check then follows the tongue from block to block, also to the lines in between.
    void seedFromTheory(std::vector<int>& out) {
        const ChartAxis& fa = m_fmOnX ? m_chart.x : m_chart.y;
        const double h = (fa.max - fa.min) / (fa.count - 1);
        const int k = std::max(1, m_dilation / 4);
        std::vector<int> lines;
        for (int l = 0; l < m_lineCount; l += k) lines.push_back(l);
        if (lines.back() != m_lineCount - 1) lines.push_back(m_lineCount - 1);
        std::vector<std::vector<int>> seeds(lines.size());
        m_exec.parallelFor(static_cast<int>(lines.size()), [&](int n) {
            if (stopped()) return;
            const ChartLine* cl = line(lines[static_cast<std::size_t>(n)]);
            const GearPairModel* m = cl != nullptr ? cl->model.get() : nullptr;
            if (m == nullptr) return;
            PerturbationResult pr;
            try {
                pr = computePerturbation(*m, {6, PerturbationVariant::MeanCorrected});
                // Every harmonic whose principal tongue 2 f_max / s falls on the axis (up to 32).
                const double fMax = pr.modes.omega.maxCoeff() / (2.0 * std::numbers::pi);
                const int orders = static_cast<int>(std::min(32.0, std::ceil(2.0 * fMax / fa.min)));
                if (orders > 6)
                    pr = computePerturbation(*m, {orders, PerturbationVariant::MeanCorrected});
            } catch (const std::exception&) {
                return;  // the averaged system flutters: no prediction on this line
            }
            auto& mine = seeds[static_cast<std::size_t>(n)];
            const double zeta = pr.modes.zeta;  // of this line (an axis may be damping.zeta)
            auto addRange = [&](double lo, double hi) {
                const double k0 = std::max(0.0, std::ceil((lo - fa.min) / h));
                const double k1 = std::min(fa.count - 1.0, std::floor((hi - fa.min) / h));
                for (double kk = k0; kk <= k1; ++kk) mine.push_back(static_cast<int>(kk));
            };
            for (const Tongue& t : pr.tongues) {
                const double b = t.fmBackbone;
                if (!std::isfinite(b) || b < fa.min - 0.02 * std::abs(b) ||
                    b > fa.max + 0.02 * std::abs(b))
                    continue;
                const double margin = std::max(h, 0.015 * std::abs(b));
                if (t.boundary.exists && t.boundary.bounded && std::isfinite(t.fmLow) &&
                    std::isfinite(t.fmHigh)) {
                    const double w = t.fmHigh - t.fmLow;
                    if (w < 2 * h) {
                        addRange(t.fmLow - std::max(w, margin), t.fmHigh + std::max(w, margin));
                    } else if (const double kk = std::round((b - fa.min) / h);
                               kk >= 0 && kk <= fa.count - 1) {
                        mine.push_back(static_cast<int>(kk));
                    }
                } else if (!t.boundary.exists && zeta > 0 && t.criticalZeta >= 0.5 * zeta) {
                    addRange(b - margin, b + margin);
                }
            }
        });
        if (stopped()) return;
        for (std::size_t n = 0; n < lines.size(); ++n)
            for (int kk : seeds[n]) {
                const int idx = m_fmOnX ? index(kk, lines[n]) : index(lines[n], kk);
                if (m_evaluated[static_cast<std::size_t>(idx)] ||
                    m_queued[static_cast<std::size_t>(idx)])
                    continue;
                m_queued[static_cast<std::size_t>(idx)] = 1;
                m_seeded[static_cast<std::size_t>(idx)] = 1;
                out.push_back(idx);
            }
    }

    /// Prefix sums over the grid of the seeds, all and per verdict class, for O(1) block queries.
    void indexSeeds() {
        const std::size_t n =
            static_cast<std::size_t>(m_nx + 1) * static_cast<std::size_t>(m_ny + 1);
        for (auto& p : m_seedSum) p.assign(n, 0);
        for (int j = 0; j < m_ny; ++j)
            for (int i = 0; i < m_nx; ++i) {
                const auto at = [&](int ii, int jj) {
                    return static_cast<std::size_t>(jj) * (m_nx + 1) + ii;
                };
                for (int c = 0; c < 5; ++c) {
                    int v = 0;
                    if (m_seeded[static_cast<std::size_t>(index(i, j))])
                        v = c == 4 ? 1 : verdictClass(cell(i, j)) + 1 == c;
                    auto& p = m_seedSum[static_cast<std::size_t>(c)];
                    p[at(i + 1, j + 1)] = p[at(i, j + 1)] + p[at(i + 1, j)] - p[at(i, j)] + v;
                }
            }
    }

    /// Seeds inside b (edges included) whose verdict class differs from ref.
    [[nodiscard]] bool seedDisagrees(const Block& b, int ref) const {
        const auto at = [&](int ii, int jj) {
            return static_cast<std::size_t>(jj) * (m_nx + 1) + ii;
        };
        auto count = [&](int c) {
            const auto& p = m_seedSum[static_cast<std::size_t>(c)];
            return p[at(b.i1 + 1, b.j1 + 1)] - p[at(b.i0, b.j1 + 1)] - p[at(b.i1 + 1, b.j0)] +
                   p[at(b.i0, b.j0)];
        };
        return count(4) != count(ref + 1);
    }

    /// The cells of a uniform leaf that were not evaluated: its verdict, the range of sigma over
    /// its evaluated cells, and for display the bilinear interpolation of its corners.
    void infer(const Block& b) {
        double lo = INFINITY, hi = -INFINITY, err = 0.0;
        anyOnEdges(b, [&](int i, int j) {
            if (evaluated(i, j)) {
                lo = std::min(lo, cell(i, j).floquetExponent);
                hi = std::max(hi, cell(i, j).floquetExponent);
                err = std::max(err, cell(i, j).errorEstimate);
            }
            return false;
        });
        const ChartCell &c00 = cell(b.i0, b.j0), &c10 = cell(b.i1, b.j0), &c01 = cell(b.i0, b.j1),
                        &c11 = cell(b.i1, b.j1);
        auto lerp2 = [&](double u, double v, double ChartCell::*field) {
            return (1 - u) * (1 - v) * c00.*field + u * (1 - v) * c10.*field +
                   (1 - u) * v * c01.*field + u * v * c11.*field;
        };
        for (int j = b.j0; j <= b.j1; ++j)
            for (int i = b.i0; i <= b.i1; ++i) {
                if (evaluated(i, j)) continue;
                ChartCell& c = m_chart.cells[static_cast<std::size_t>(index(i, j))];
                if (c.inferred) continue;  // on an edge shared with a leaf inferred before
                const double u = b.i1 > b.i0 ? static_cast<double>(i - b.i0) / (b.i1 - b.i0) : 0.0;
                const double v = b.j1 > b.j0 ? static_cast<double>(j - b.j0) / (b.j1 - b.j0) : 0.0;
                c.computed = true;
                c.inferred = true;
                c.verdict = c00.verdict;
                c.status = Status::Ok;
                c.sigmaMin = lo;
                c.sigmaMax = hi;
                c.errorEstimate = err;
                c.floquetExponent = lerp2(u, v, &ChartCell::floquetExponent);
                c.logSpectralRadius = lerp2(u, v, &ChartCell::logSpectralRadius);
            }
    }

    StabilityChart& m_chart;
    const ChartEvaluator& m_eval;
    Executor& m_exec;
    const RunControl& m_control;
    int m_nx, m_ny;
    bool m_fmOnX;
    int m_lineCount;
    int m_dilation = 1;
    std::vector<char> m_evaluated;  // written by the workers of one evaluate() at distinct cells
    std::vector<char> m_queued;
    std::vector<char> m_seeded;
    std::vector<int>
        m_seedSum[5];  // prefix sums: seeds of verdict class c - 1 (c < 4), all seeds (c = 4)
    std::atomic<long long> m_done{0};
};

}  // namespace

int adaptiveStride(int count) {
    int s = 1;
    while (s < 16 && (count - 1) / (2 * s) >= 8) s *= 2;
    return s;
}

void computeAdaptiveCells(StabilityChart& chart, const ChartEvaluator& eval, Executor& exec,
                          const RunControl& control, const std::function<void()>& coarseDone) {
    AdaptiveGrid grid(chart, eval, exec, control);
    grid.run([&] {
        chart.computedCells = grid.evaluatedCells();
        coarseDone();
    });
    chart.computedCells = grid.evaluatedCells();
}

}  // namespace strutt::detail
