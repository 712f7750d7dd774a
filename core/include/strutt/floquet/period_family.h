#pragma once
// A line of periodic systems along the period, prepared once: the chart cells of a line along
// the mesh frequency (floquet/period_family.cpp, docs/model.md "Chart lines along fm").
//
// GearPairModel::periodicSystem(fm) is one system in mesh phase, traversed in time T = 1 / fm:
// its segment lengths are h_i T and its coefficients A_ij T^-j, with B constant. On a piece
// v in [0, 1] of a segment the balanced state then obeys dx/dv = T F(v) x with F independent of
// T, so the piece's transition is an entire function of T,
//     Phi(T) = sum_m T^m D_m,   D_0 = I,  D_m = Phi_m(1),  Phi_m' = F Phi_{m-1},  Phi_m(0) = 0,
// whose coefficients D_m are formed once per line. A cell then costs one matrix power series
// per piece (36 multiply-adds per term for 6 states) instead of a Taylor recursion through the
// stiffness polynomial (~160), and no system is assembled.
#include <memory>
#include <optional>

#include "strutt/floquet/floquet.h"
#include "strutt/model/periodic_system.h"

namespace strutt {

class PeriodFamily {
  public:
    /// Prepares the line of systems `unit` time-scaled to the periods T in (0, maxPeriod], for
    /// cells evaluated with `settings` (method Auto or Expm; other methods get no family).
    /// `unit` is the system of period 1. Pieces are cut so that ||F|| T <= the cells' sub-step
    /// norm (cellTaylorStepNorm(tol), or settings.maxStepNorm) at maxPeriod; a line that would
    /// need more than maxPieces() pieces, or more than byteBudget bytes, covers only the periods
    /// up to where it fits (coveredPeriod()), possibly none. Deterministic: the result depends only
    /// on the arguments.
    PeriodFamily(const PeriodicSystem& unit, double maxPeriod, const FloquetSettings& settings,
                 std::size_t byteBudget = defaultByteBudget());
    ~PeriodFamily();
    PeriodFamily(PeriodFamily&&) noexcept;
    PeriodFamily& operator=(PeriodFamily&&) noexcept;

    /// computeFloquetSummary of the system at `period` (segments h_i T, coefficients A_ij T^-j),
    /// from the prepared series: r, its error estimate (series tails, round-off, the dropped
    /// terms of the preparation, the product's propagation and the multipliers' conditioning),
    /// verdict and pair indicator, equal to the reference to within the estimates. nullopt where
    /// the family does not answer -- the period is beyond coveredPeriod(), a piece's series does
    /// not reach the tolerance within the stored terms, or the monodromy's estimate exceeds tol
    /// -- and the caller evaluates the cell its usual way.
    [[nodiscard]] std::optional<FloquetSummary> summary(double period) const;

    /// The longest period the family answers for (0: none).
    [[nodiscard]] double coveredPeriod() const;
    /// Pieces over one period and the stored coefficient matrices, for costs and tests.
    [[nodiscard]] int pieces() const;
    [[nodiscard]] long long storedTerms() const;
    [[nodiscard]] std::size_t bytes() const;
    [[nodiscard]] static constexpr int maxPieces() { return 96; }
    /// Far more than maxPieces() pieces of the most terms take (< 2 MB for 6 states, ~8 MB for
    /// 10): the default does not limit one line.
    [[nodiscard]] static constexpr std::size_t defaultByteBudget() { return std::size_t{64} << 20; }

  private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

}  // namespace strutt
