#pragma once
// The Expm method's segment kernels, fixed-size and free of heap allocation for the common
// state sizes: the converged block Taylor series of a polynomial segment and the exponential of
// a constant one. Shared by computeMonodromy (the reference path, which hands them the
// PeriodicSystem's dynamic matrices) and the chart cells' fast path (floquet_cell.cpp, which
// hands them fixed-size copies). Same arithmetic for both. Not installed.
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "floquet/floquet_expm.h"
#include "floquet/floquet_internal.h"

namespace strutt::detail {

inline double binomial(int n, int k) {
    double r = 1.0;
    for (int i = 1; i <= k; ++i) r = r * (n - k + i) / i;
    return r;
}

/// A segment transition in a fixed-size matrix (SegmentTransition's fields).
template <int N>
struct FixedTransition {
    Eigen::Matrix<double, N, N> phi;
    double logScale = 0.0;
    double relError = 0.0;
    Status status = Status::Ok;
    Cost cost;

    [[nodiscard]] SegmentTransition dynamic() const {
        SegmentTransition t;
        t.phi = phi;
        t.logScale = logScale;
        t.relError = relError;
        t.status = status;
        t.cost = cost;
        return t;
    }
};

/// Coefficients of a segment polynomial: deg + 1 matrices A_0 .. A_deg in any indexable
/// container (std::vector<MatrixXd> of PolySegment, std::array of fixed-size matrices).
/// shiftedCoefficients into out: A(tau0 + x) = sum_i x^i sum_{j >= i} C(j, i) tau0^(j-i) A_j.
/// The powers tau0^(j-i) by repeated multiplication (std::pow was ~2 % of a chart cell; for
/// j - i <= 1, i.e. the degree-1 and -2 segments of the gear model, the two are exact alike).
template <typename Coeffs>
void shiftCoefficients(const Coeffs& A, int deg, double tau0, Coeffs& out) {
    for (int i = 0; i <= deg; ++i) {
        out[static_cast<std::size_t>(i)].setZero(A[0].rows(), A[0].cols());
        double power = 1.0;
        for (int j = i; j <= deg; ++j) {
            out[static_cast<std::size_t>(i)] += binomial(j, i) * power * A[static_cast<std::size_t>(j)];
            power *= tau0;
        }
    }
}

/// Converged Taylor series of one sub-step using the second-order block structure
/// G' = [[0, s I], [-A(tau)/s, -B]]: only the D x 2D lower block needs products.
/// Psi_k = Phi_k h^k: P_{k+1} = s h Q_k / (k+1),
/// Q_{k+1} = (sum_j Ahat_j P_{k-j} + Bhat Q_k) / (k+1), Ahat_j = -(h/s) A_j h^j, Bhat = -h B.
/// Coeffs holds the segment's A_j (deg + 1 of them); shifted is a container of the same type
/// with room for deg + 1 matrices. rho = balancedNormBound of the segment over h.
template <int D, typename Coeffs>
FixedTransition<D == Eigen::Dynamic ? Eigen::Dynamic : 2 * D> blockTaylor(
    const Coeffs& A, int deg, double h, const Eigen::Matrix<double, D, D>& B, double s, double rho,
    const FloquetSettings& settings, Coeffs& shifted) {
    constexpr int N = D == Eigen::Dynamic ? Eigen::Dynamic : 2 * D;
    using MatD = Eigen::Matrix<double, D, D>;
    using MatDN = Eigen::Matrix<double, D, N>;
    using MatN = Eigen::Matrix<double, N, N>;
    const int d = static_cast<int>(B.rows());
    const int n = 2 * d;
    const double theta = settings.maxStepNorm > 0 ? settings.maxStepNorm : kTaylorStepNorm;
    const int nsub = subSteps(rho, h, theta);
    const double hs = h / nsub;

    FixedTransition<N> out;
    MatN total = MatN::Identity(n, n);
    double logScale = 0.0;
    double errSum = 0.0;
    constexpr int kRing = 8;  // ring buffer of P_k; deg + 1 <= kRing without heap
    std::array<MatD, kRing> AhatFixed;
    std::array<MatDN, kRing> PFixed;
    std::vector<MatD> AhatHeap;
    std::vector<MatDN> PHeap;
    MatD* Ahat = AhatFixed.data();
    MatDN* P = PFixed.data();
    if (deg + 1 > kRing || D == Eigen::Dynamic) {
        AhatHeap.assign(static_cast<std::size_t>(deg + 1), MatD::Zero(d, d));
        PHeap.assign(static_cast<std::size_t>(deg + 1), MatDN::Zero(d, n));
        Ahat = AhatHeap.data();
        P = PHeap.data();
    } else {
        for (int j = 0; j <= deg; ++j) P[j].setZero(d, n);
    }
    const MatD Bhat = -hs * B;
    MatDN Q = MatDN::Zero(d, n), Pn = Q, Qn = Q, sumP = Q, sumQ = Q;

    for (int sub = 0; sub < nsub; ++sub) {
        const double tau0 = sub * hs;
        if (tau0 != 0.0) shiftCoefficients(A, deg, tau0, shifted);
        const Coeffs& coeffs = tau0 == 0.0 ? A : shifted;
        double hp = hs / s;
        for (int j = 0; j <= deg; ++j) {
            Ahat[j] = -hp * coeffs[static_cast<std::size_t>(j)];
            hp *= hs;
        }
        P[0].setZero();
        P[0].leftCols(d).setIdentity();
        Q.setZero();
        Q.rightCols(d).setIdentity();
        sumP = P[0];
        sumQ = Q;
        double last = 1.0, previous = 0.0, sumAbs = 1.0;
        double maxQ = 1.0;  // max |Q_k| of the current Q
        bool converged = false;
        int k = 0;
        for (; k < kMaxSeriesTerms; ++k) {
            const int cur = k % (deg + 1);
            const double inv = 1.0 / (k + 1);
            Qn.noalias() = Ahat[0] * P[cur];
            for (int j = 1; j <= deg && j <= k; ++j)
                Qn.noalias() += Ahat[j] * P[(k - j) % (deg + 1)];
            Qn.noalias() += Bhat * Q;
            Qn *= inv;
            const double pScale = s * hs * inv;
            Pn = pScale * Q;
            P[(k + 1) % (deg + 1)] = Pn;
            Q = Qn;
            sumP += Pn;
            sumQ += Qn;
            previous = last;
            // max |Pn| = pScale max |Q_k| exactly (rounding is monotone, pScale > 0).
            const double maxPn = pScale * maxQ;
            maxQ = Qn.cwiseAbs().maxCoeff();
            last = std::max(maxPn, maxQ);
            sumAbs += last;
            // The stopping test last + previous <= tol * sumNorm, with sumNorm = max |sum|
            // formed only when the bound sumNorm <= sumAbs lets it pass: the same k stops.
            if (k >= deg && last + previous <= settings.tol * sumAbs * (1.0 + 1e-12)) {
                const double sumNorm =
                    std::max(sumP.cwiseAbs().maxCoeff(), sumQ.cwiseAbs().maxCoeff());
                if (last + previous <= settings.tol * sumNorm) {
                    converged = true;
                    ++k;
                    break;
                }
            }
        }
        out.cost.matrixProducts += static_cast<long long>(k) * (deg + 2) / 2;  // D x 2D blocks
        MatN phiSub(n, n);
        phiSub.topRows(d) = sumP;
        phiSub.bottomRows(d) = sumQ;
        const double subNorm = phiSub.cwiseAbs().maxCoeff();
        const double subErr = seriesError(last, previous, sumAbs, subNorm, n);
        if (!converged) out.status = Status::NotConverged;
        if (nsub == 1) {
            total = phiSub;
            errSum = subErr;
        } else {
            // Forward propagation as in ScaledProduct: rel_i ||Phi_i|| ||P_{i-1}|| / ||P_i||.
            const double before = total.cwiseAbs().maxCoeff();
            total = phiSub * total;
            ++out.cost.matrixProducts;
            const double tn = total.cwiseAbs().maxCoeff();
            errSum += subErr * std::max(1.0, subNorm * before / tn) + kEps;
            if (tn > 1e100 || tn < 1e-100) {
                total /= tn;
                logScale += std::log(tn);
            }
        }
    }
    out.cost.steps = nsub;
    out.phi = total;
    out.logScale = logScale;
    out.relError = errSum;
    return out;
}

/// exp(G h) as exp(G h 2^-k) squared k times, the running matrix kept as (matrix, log scale).
/// Each squaring at most doubles the relative error of the step.
template <int N>
FixedTransition<N> squaredExponential(const Eigen::Matrix<double, N, N>& G, double h,
                                      int squarings) {
    using MatN = Eigen::Matrix<double, N, N>;
    FixedTransition<N> out;
    MatN phi = expmAlMohyHigham<MatN>(G * std::ldexp(h, -squarings));
    double logScale = 0.0;
    for (int k = 0; k < squarings; ++k) {
        phi = (phi * phi).eval();
        logScale *= 2.0;
        const double pn = phi.cwiseAbs().maxCoeff();
        if (pn > 1e100 || pn < 1e-100) {
            phi /= pn;
            logScale += std::log(pn);
        }
    }
    out.cost.matrixProducts = 10 + squarings;
    out.cost.steps = squarings + 1;
    if (!phi.allFinite()) out.status = Status::Failed;
    out.phi = phi;
    out.logScale = logScale;
    out.relError =
        4.0 * std::sqrt(static_cast<double>(G.rows())) * kEps * std::ldexp(1.0, squarings);
    return out;
}

/// exp(G h) split into `pieces` equal steps (each an Al-Mohy-Higham exponential, see
/// floquet_expm.h), the running product kept as (matrix, log scale).
template <int N>
FixedTransition<N> piecewiseExponential(const Eigen::Matrix<double, N, N>& G, double h,
                                        int pieces) {
    using MatN = Eigen::Matrix<double, N, N>;
    FixedTransition<N> out;
    const MatN step = expmAlMohyHigham<MatN>(G * (h / pieces));
    out.cost.matrixProducts = 10;  // ~6-9 products + a solve, plus squarings
    out.cost.steps = pieces;
    MatN phi = step;
    for (int p = 1; p < pieces; ++p) {
        phi = step * phi;
        const double pn = phi.cwiseAbs().maxCoeff();
        if (pn > 1e100 || pn < 1e-100) {
            phi /= pn;
            out.logScale += std::log(pn);
        }
    }
    out.cost.matrixProducts += pieces - 1;
    out.phi = phi;
    out.relError = 4.0 * std::sqrt(static_cast<double>(G.rows())) * kEps * pieces;
    return out;
}

/// exp(G' h) of a constant balanced G' (Pade approximant with scaling and squaring,
/// floquet_expm.h): piecewise for up to kMaxLinearPieces steps of ||G'|| h <= kExpmStepNorm,
/// by repeated squaring beyond.
template <int N>
FixedTransition<N> constantExponential(const Eigen::Matrix<double, N, N>& G, double h) {
    const double rho = G.cwiseAbs().maxCoeff() * static_cast<double>(G.rows());
    const double pieces = rho * h / kExpmStepNorm;
    if (pieces > kMaxLinearPieces)
        return squaredExponential<N>(G, h, static_cast<int>(std::ceil(std::log2(pieces))));
    return piecewiseExponential<N>(G, h, subSteps(rho, h, kExpmStepNorm));
}

}  // namespace strutt::detail
