#pragma once
// Internals shared by the monodromy methods. Not installed.

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include <Eigen/Dense>

#include "strutt/floquet/floquet.h"
#include "strutt/model/periodic_system.h"

namespace strutt::detail {

constexpr double kEps = std::numeric_limits<double>::epsilon();

constexpr int kMaxSeriesTerms = 400;
constexpr double kTaylorStepNorm = 3.0;  ///< default ||G|| h of one Taylor sub-step
/// The chart cells' default sub-step norm at tolerance tol (computeFloquetSummary; the reference
/// computeMonodromy keeps kTaylorStepNorm). The terms of a series over ||G|| h = theta grow to
/// ~ e^theta / sqrt(2 pi theta) before they fall, so its round-off (seriesError's sumAbs term)
/// is ~ e^theta eps relative: theta = ln(tol / (1000 eps)) keeps it 1000x below tol. Fewer,
/// longer sub-steps need fewer terms in all (a series to 1e-10 takes ~7 terms per unit of
/// ||G|| h at theta = 3 and ~4.7 at theta = 8). Within [kTaylorStepNorm, 8]: beyond 8 the
/// saving is < 4 % (measured, docs/PERFORMANCE.md "Chart cells").
inline double cellTaylorStepNorm(double tol) {
    const double theta = std::log(tol / (1000.0 * kEps));
    return theta > 8.0 ? 8.0 : theta > kTaylorStepNorm ? theta : kTaylorStepNorm;
}
/// The chart cells' sub-step norm: settings.maxStepNorm when set, else cellTaylorStepNorm(tol).
inline double cellStepNorm(const FloquetSettings& settings) {
    return settings.maxStepNorm > 0 ? settings.maxStepNorm : cellTaylorStepNorm(settings.tol);
}
constexpr double kExpmStepNorm = 300.0;  ///< keep exp(G h) far from overflow
/// More pieces than this are formed by repeated squaring (exp(G h) = exp(G h / 2^k)^(2^k)):
/// the cost is then log2 of the period, not the period (slow speeds).
constexpr int kMaxLinearPieces = 16;

// computeMonodromy (Expm): up to this many sub-steps per period the series criterion's margin
// (its tail estimate is typically 10-100x below tol) covers their sum; beyond it each series is
// asked for tol divided by the excess, so that the sum of N sub-step errors still meets tol.
constexpr double kStepsWithinTol = 64.0;
constexpr double kStepTolFloor = 0.05 * kEps;  // below it a series only adds terms
constexpr int kMaxRetries = 2;

/// The tolerance each of `steps` sub-steps (or pieces) of a period is asked for, so that their
/// sum still meets tol (see kStepsWithinTol).
inline double stepTolerance(double tol, double steps) {
    return steps > kStepsWithinTol ? std::max(tol * kStepsWithinTol / steps, kStepTolFloor) : tol;
}

/// computeMonodromy's retries (Expm): the growth of the partial products amplifies the sub-step
/// errors by a factor the a-priori split cannot know, so while the product's estimate misses
/// tol, up to kMaxRetries more passes, each with the step tolerance cut by 0.25 tol / estimate.
/// Not for tolerances near round-off (tol <= 1e3 eps: a tighter series cannot help), and a
/// second retry only when the first halved the estimate. pass() runs one pass with stepTol and
/// updates estimate; it returns false to stop.
template <class Pass>
void retryWhileMissingTol(double tol, double& stepTol, const double& estimate, Pass&& pass) {
    double previous = std::numeric_limits<double>::infinity();
    for (int retry = 0; retry < kMaxRetries && tol > 1e3 * kEps && !(estimate <= tol) &&
                        stepTol > kStepTolFloor && std::isfinite(estimate) && estimate < 0.5 * previous;
         ++retry) {
        previous = estimate;
        stepTol = std::max(stepTol * 0.25 * tol / estimate, kStepTolFloor);
        if (!pass()) return;
    }
}

/// Relative tail and round-off estimate of a series that stopped at term magnitudes
/// last (index k) and previous (k - 1), with sum of term magnitudes sumAbs.
double seriesError(double last, double previous, double sumAbs, double sumNorm, int n);
/// ceil(normBound h / theta), at least 1, capped at 1e9.
int subSteps(double normBound, double h, double theta);

/// Balancing scale s: the state [x; x'/s] has G' = [[0, s I], [-A / s, -B]].
double balanceScale(const PeriodicSystem& system);

/// Coefficients of A(tau0 + sigma) in powers of sigma (Taylor shift of the segment polynomial).
std::vector<Eigen::MatrixXd> shiftedCoefficients(const std::vector<Eigen::MatrixXd>& A, double tau0);

/// Upper bound of ||G'(tau)||_inf over [0, h] for the balanced segment.
double balancedNormBound(const PolySegment& seg, const Eigen::MatrixXd& B, double s, double h);

/// Balanced first-order coefficient matrices G'_j (2n x 2n) of a segment polynomial.
std::vector<Eigen::MatrixXd> balancedFirstOrder(const std::vector<Eigen::MatrixXd>& A,
                                                const Eigen::MatrixXd& B, double s);

/// One segment's transition in the balanced basis.
struct SegmentTransition {
    Eigen::MatrixXd phi;      ///< = exp(logScale) * Phi_segment (balanced)
    double logScale = 0.0;
    double relError = 0.0;    ///< estimated ||dPhi|| / ||Phi||
    Status status = Status::Ok;
    Cost cost;
};

/// Running product Phi = Phi_k ... Phi_1 with log scaling and forward error propagation.
class ScaledProduct {
public:
    explicit ScaledProduct(int n) : m_phi(Eigen::MatrixXd::Identity(n, n)) {}
    void leftMultiply(const SegmentTransition& t);
    [[nodiscard]] const Eigen::MatrixXd& matrix() const { return m_phi; }
    [[nodiscard]] double logScale() const { return m_logScale; }
    [[nodiscard]] double relError() const { return m_relError; }

private:
    Eigen::MatrixXd m_phi;
    double m_logScale = 0.0;
    double m_relError = 0.0;
};

/// Sub-steps one segment takes with settings.method (Auto as Expm), in double: the work
/// estimate of estimateMonodromyWork. Consistent with the segment kernels below.
/// h < 0: the segment's own length; else a piece of it of length h (same coefficients).
double segmentWork(const PolySegment& seg, const Eigen::MatrixXd& B, double s, const FloquetSettings& settings,
                   double h = -1.0);

SegmentTransition expmSegment(const PolySegment& seg, const Eigen::MatrixXd& B, double s,
                              const FloquetSettings& settings);
SegmentTransition peanoBakerSegment(const PolySegment& seg, const Eigen::MatrixXd& B, double s,
                                    const FloquetSettings& settings);
SegmentTransition hsuSegment(const PolySegment& seg, const Eigen::MatrixXd& B, double s,
                             const FloquetSettings& settings);

// General first-order segments y' = G(tau) y, G(tau) = sum_j G_j tau^j on [0, h] (no second-
// order structure, no balancing): the kernels behind linear_periodic.h.
/// sum_j ||G_j||_inf h^j, a bound of ||G(tau)||_inf on [0, h].
double polynomialNormBound(const std::vector<Eigen::MatrixXd>& G, double h);
/// exp(G h) of a constant G (floquet_expm.h), halved until a step cannot overflow.
SegmentTransition generalConstantExponential(const Eigen::MatrixXd& G, double h);
/// Converged Taylor series on sub-steps with ||G|| h <= maxStepNorm (default 3).
SegmentTransition generalTaylorSegment(const std::vector<Eigen::MatrixXd>& G, double h,
                                       const FloquetSettings& settings);
SegmentTransition generalPeanoBakerSegment(const std::vector<Eigen::MatrixXd>& G, double h,
                                           const FloquetSettings& settings);
SegmentTransition generalHsuSegment(const std::vector<Eigen::MatrixXd>& G, double h,
                                    const FloquetSettings& settings);
/// ARKODE reference on [t0, t1] for a polynomial (G non-empty, local time) or a callable
/// (fn, absolute time t0 + tau); error estimate from a 10x looser run, as referenceSegment.
SegmentTransition generalReferenceSegment(const std::vector<Eigen::MatrixXd>& G,
                                          const std::function<Eigen::MatrixXd(double)>* fn,
                                          double t0, double t1, int n, const FloquetSettings& settings);

/// Multipliers below the formed product's reach (range > kSplitLogRange decades as ln) are
/// replaced by cyclicMultipliers(factors()) (computeFloquet's split path, shared).
FloquetResult withSplitMultipliers(FloquetResult r, const std::function<MonodromyFactors()>& factors);

/// ERKStepSetTableNum(erkMem, tableId) made safe for non-FSAL tables whose last abscissa is 1.
/// SUNDIALS 6.4 ERKStep reuses the last stage's derivative as f(t_{n+1}, y_{n+1}) whenever
/// c_s = 1, without checking that the last stage row equals b: Verner 8-5-6 then runs at order 3
/// and Fehlberg 13-7-8 at order 7 (docs/hard-cases.md). Such a table gets one appended stage
/// (A row = b, c = 1, zero weights), which makes the reuse exact; other tables load unchanged.
/// Returns the ARKODE flag.
int setErkTable(void* erkMem, int tableId);

/// The whole period with SUNDIALS ARKODE (reference method).
Monodromy referenceMonodromy(const PeriodicSystem& system, double s, const FloquetSettings& settings);
SegmentTransition referenceSegment(const PolySegment& seg, const Eigen::MatrixXd& B, double s,
                                   const FloquetSettings& settings);

}  // namespace strutt::detail
