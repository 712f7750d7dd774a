// Segment transition matrices: exact exponentials and converged Taylor series (Expm),
// the Peano-Baker recursion of Eq. (24), and Hsu's method of Eq. (25).
#include <algorithm>
#include <array>
#include <cmath>
#include "floquet/floquet_kernels.h"

namespace strutt::detail {
namespace {

constexpr double kPeanoBakerStepNorm = 1.0;  // default ||G|| h of one Peano-Baker sub-step
constexpr int kMaxHsuDivisions = 1 << 16;

double maxAbs(const Eigen::MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }

/// The Taylor kernel (floquet_kernels.h) on the PeriodicSystem's own matrices.
template <int D>
SegmentTransition blockTaylorSegment(const PolySegment& seg, const Eigen::MatrixXd& B, double s,
                                     const FloquetSettings& settings) {
    std::vector<Eigen::MatrixXd> shifted(seg.A.size());
    const Eigen::Matrix<double, D, D> b = B;
    const double rho = balancedNormBound(seg, B, s, seg.h);
    return blockTaylor<D>(seg.A, seg.degree(), seg.h, b, s, rho, settings, shifted).dynamic();
}

/// exp(G' h) for a constant segment, fixed-size for the common state sizes.
template <int N>
SegmentTransition constantSegmentExponential(const PolySegment& seg, const Eigen::MatrixXd& B, double s) {
    const Eigen::Matrix<double, N, N> G = balancedFirstOrder(seg.A, B, s)[0];
    return constantExponential<N>(G, seg.h).dynamic();
}

/// The sub-step count of constantExponential (exponentials plus products / squarings) over a
/// length h. max |G'_ij| of G' = [[0, s I], [-A_0 / s, -B]] without forming G'.
double constantExponentialWork(const PolySegment& seg, const Eigen::MatrixXd& B, double s, double h) {
    double maxCoeff = std::max(s, seg.A[0].cwiseAbs().maxCoeff() / s);
    if (B.size()) maxCoeff = std::max(maxCoeff, B.cwiseAbs().maxCoeff());
    const double rho = maxCoeff * 2.0 * static_cast<double>(B.rows());
    const double pieces = rho * h / kExpmStepNorm;
    if (!(pieces <= kMaxLinearPieces)) return std::isfinite(pieces) ? std::ceil(std::log2(pieces)) + 1.0 : 1e300;
    return std::max(1.0, std::ceil(pieces));
}

/// Sub-steps of ceil(x h / theta) in double (no int overflow for periods of 1e300).
double subStepCount(double normBound, double h, double theta) {
    const double x = normBound * h / theta;
    return std::isfinite(x) ? std::max(1.0, std::ceil(x)) : 1e300;
}

}  // namespace

/// Relative tail and round-off estimate of a series that stopped at term magnitudes
/// last (index k) and previous (k - 1), with sum of term magnitudes sumAbs.
double seriesError(double last, double previous, double sumAbs, double sumNorm, int n) {
    double tail = last;
    if (previous > 0.0) {
        const double r = std::min(last / previous, 0.5);
        tail = last * r / (1.0 - r);
    }
    const double roundoff = 2.0 * std::sqrt(static_cast<double>(n)) * kEps * sumAbs;
    return (tail + roundoff) / std::max(sumNorm, std::numeric_limits<double>::min());
}

int subSteps(double normBound, double h, double theta) {
    const double x = normBound * h / theta;
    if (!(x < 1e9)) return 1000000000;
    return std::max(1, static_cast<int>(std::ceil(x)));
}

double balanceScale(const PeriodicSystem& system) {
    double acc = 0.0;
    for (const auto& seg : system.segments) acc = std::max(acc, seg.A[0].cwiseAbs().rowwise().sum().maxCoeff());
    const double s = std::sqrt(acc);
    return s > 0 && std::isfinite(s) ? s : 1.0;
}

std::vector<Eigen::MatrixXd> shiftedCoefficients(const std::vector<Eigen::MatrixXd>& A, double tau0) {
    std::vector<Eigen::MatrixXd> out(A.size());
    shiftCoefficients(A, static_cast<int>(A.size()) - 1, tau0, out);  // floquet_kernels.h
    return out;
}

double balancedNormBound(const PolySegment& seg, const Eigen::MatrixXd& B, double s, double h) {
    double a = 0.0, hp = 1.0;
    for (const auto& Aj : seg.A) {
        a += Aj.cwiseAbs().rowwise().sum().maxCoeff() * hp;
        hp *= h;
    }
    const double b = B.size() ? B.cwiseAbs().rowwise().sum().maxCoeff() : 0.0;
    return std::max(s, a / s + b);
}

std::vector<Eigen::MatrixXd> balancedFirstOrder(const std::vector<Eigen::MatrixXd>& A,
                                                const Eigen::MatrixXd& B, double s) {
    const auto d = A[0].rows();
    std::vector<Eigen::MatrixXd> G;
    for (std::size_t j = 0; j < A.size(); ++j) {
        Eigen::MatrixXd g = Eigen::MatrixXd::Zero(2 * d, 2 * d);
        g.bottomLeftCorner(d, d) = -A[j] / s;
        if (j == 0) {
            g.topRightCorner(d, d).setIdentity();
            g.topRightCorner(d, d) *= s;
            g.bottomRightCorner(d, d) = -B;
        }
        G.push_back(std::move(g));
    }
    return G;
}

void ScaledProduct::leftMultiply(const SegmentTransition& t) {
    const double before = std::log(maxAbs(m_phi)) + m_logScale;
    m_phi = t.phi * m_phi;
    m_logScale += t.logScale;
    const double pn = maxAbs(m_phi);
    if (pn > 1e100 || pn < 1e-100) {
        m_phi /= pn;
        m_logScale += std::log(pn);
    }
    const double after = std::log(maxAbs(m_phi)) + m_logScale;
    const double segNorm = std::log(maxAbs(t.phi)) + t.logScale;
    // ||Phi_after dPhi_i Phi_before|| / ||Phi|| ~ rel_i ||Phi_i|| ||P_{i-1}|| / ||P_i||.
    const double amplification = std::exp(std::min(segNorm + before - after, 700.0));
    m_relError = m_relError + t.relError * std::max(amplification, 1.0) + kEps;
}

SegmentTransition expmSegment(const PolySegment& seg, const Eigen::MatrixXd& B, double s,
                              const FloquetSettings& settings) {
    if (seg.isConstant()) {
        switch (B.rows()) {
            case 1: return constantSegmentExponential<2>(seg, B, s);
            case 3: return constantSegmentExponential<6>(seg, B, s);
            case 5: return constantSegmentExponential<10>(seg, B, s);
            default: return constantSegmentExponential<Eigen::Dynamic>(seg, B, s);
        }
    }
    switch (B.rows()) {
        case 1: return blockTaylorSegment<1>(seg, B, s, settings);
        case 3: return blockTaylorSegment<3>(seg, B, s, settings);
        case 5: return blockTaylorSegment<5>(seg, B, s, settings);
        default: return blockTaylorSegment<Eigen::Dynamic>(seg, B, s, settings);
    }
}

double segmentWork(const PolySegment& seg, const Eigen::MatrixXd& B, double s, const FloquetSettings& settings,
                   double h) {
    if (h < 0.0) h = seg.h;
    const double rho = balancedNormBound(seg, B, s, h);
    switch (settings.method) {
        case Method::PeanoBaker: {
            const double theta = settings.maxStepNorm > 0 ? settings.maxStepNorm : kPeanoBakerStepNorm;
            return settings.subdivide ? subStepCount(rho, h, theta) : 1.0;
        }
        case Method::Hsu:
            // Fixed divisions plus the Richardson half; adaptive: at most kMaxHsuDivisions doubled.
            return settings.divisions > 0 ? 1.5 * settings.divisions : 2.0 * kMaxHsuDivisions;
        case Method::Reference:
            // An 8th-order adaptive integrator takes at least ~one step per unit of ||G|| t.
            return subStepCount(rho, h, 1.0);
        default: {
            if (seg.isConstant()) return constantExponentialWork(seg, B, s, h);
            const double theta = settings.maxStepNorm > 0 ? settings.maxStepNorm : kTaylorStepNorm;
            return subStepCount(rho, h, theta);
        }
    }
}

namespace {

/// Eq. (24) on nsub sub-steps of length hs; coeffsAt(tau0) gives the coefficients G_j of
/// G(tau0 + sigma) in powers of sigma.
template <typename Coeffs>
SegmentTransition peanoBakerCore(int n, int deg, int nsub, double hs, const Coeffs& coeffsAt,
                                 const FloquetSettings& settings) {
    SegmentTransition out;
    out.cost.steps = nsub;
    ScaledProduct product(n);
    for (int sub = 0; sub < nsub; ++sub) {
        std::vector<Eigen::MatrixXd> G = coeffsAt(sub * hs);
        double hp = hs;
        for (auto& g : G) {  // Ghat_j = h^{j+1} G_j
            g *= hp;
            hp *= hs;
        }
        // Eq. (24): T_{m,i} = 1/(m+i-1) sum_j Ghat_j T_{m-1,i-j}, i = 1 .. deg*m + 1.
        std::vector<Eigen::MatrixXd> prev{Eigen::MatrixXd::Identity(n, n)};
        Eigen::MatrixXd sum = prev[0];
        double last = 1.0, previous = 0.0, sumAbs = 1.0;
        bool converged = false;
        const int maxTerms = settings.terms > 0 ? settings.terms : kMaxSeriesTerms;
        for (int m = 1; m <= maxTerms; ++m) {
            std::vector<Eigen::MatrixXd> cur(static_cast<std::size_t>(deg * m + 1),
                                             Eigen::MatrixXd::Zero(n, n));
            Eigen::MatrixXd term = Eigen::MatrixXd::Zero(n, n);
            for (int i = 1; i <= deg * m + 1; ++i) {
                auto& t = cur[static_cast<std::size_t>(i - 1)];
                for (int j = 0; j <= deg; ++j) {
                    const int src = i - j;  // index into T_{m-1}, 1-based
                    if (src < 1 || src > static_cast<int>(prev.size())) continue;
                    t.noalias() += G[static_cast<std::size_t>(j)] * prev[static_cast<std::size_t>(src - 1)];
                    ++out.cost.matrixProducts;
                }
                t /= (m + i - 1);
                term += t;
                sumAbs += maxAbs(t);
            }
            sum += term;
            prev = std::move(cur);
            previous = last;
            last = maxAbs(term);
            if (settings.terms == 0 && last + previous <= settings.tol * maxAbs(sum)) {
                converged = true;
                break;
            }
        }
        if (settings.terms > 0) converged = true;  // fixed order: the estimate speaks for it
        SegmentTransition st;
        st.phi = sum;
        st.relError = seriesError(last, previous, sumAbs, maxAbs(sum), n);
        if (!converged) out.status = Status::NotConverged;
        product.leftMultiply(st);
    }
    out.phi = product.matrix();
    out.logScale = product.logScale();
    out.relError = product.relError();
    return out;
}

}  // namespace

SegmentTransition peanoBakerSegment(const PolySegment& seg, const Eigen::MatrixXd& B, double s,
                                    const FloquetSettings& settings) {
    const int n = 2 * static_cast<int>(B.rows());
    const double theta = settings.maxStepNorm > 0 ? settings.maxStepNorm : kPeanoBakerStepNorm;
    const int nsub = settings.subdivide ? subSteps(balancedNormBound(seg, B, s, seg.h), seg.h, theta) : 1;
    const double hs = seg.h / nsub;
    return peanoBakerCore(n, seg.degree(), nsub, hs, [&](double tau0) {
        return balancedFirstOrder(tau0 == 0.0 ? seg.A : shiftedCoefficients(seg.A, tau0), B, s);
    }, settings);
}

SegmentTransition generalPeanoBakerSegment(const std::vector<Eigen::MatrixXd>& G, double h,
                                           const FloquetSettings& settings) {
    const int n = static_cast<int>(G[0].rows());
    const double theta = settings.maxStepNorm > 0 ? settings.maxStepNorm : kPeanoBakerStepNorm;
    const int nsub = settings.subdivide ? subSteps(polynomialNormBound(G, h), h, theta) : 1;
    const double hs = h / nsub;
    return peanoBakerCore(n, static_cast<int>(G.size()) - 1, nsub, hs, [&](double tau0) {
        return tau0 == 0.0 ? G : shiftedCoefficients(G, tau0);
    }, settings);
}

SegmentTransition generalTaylorSegment(const std::vector<Eigen::MatrixXd>& Gc, double h,
                                       const FloquetSettings& settings) {
    const int n = static_cast<int>(Gc[0].rows());
    const int deg = static_cast<int>(Gc.size()) - 1;
    const double theta = settings.maxStepNorm > 0 ? settings.maxStepNorm : kTaylorStepNorm;
    const int nsub = subSteps(polynomialNormBound(Gc, h), h, theta);
    const double hs = h / nsub;
    SegmentTransition out;
    out.cost.steps = nsub;
    ScaledProduct product(n);
    std::vector<Eigen::MatrixXd> Psi(static_cast<std::size_t>(deg + 1), Eigen::MatrixXd::Zero(n, n));
    for (int sub = 0; sub < nsub; ++sub) {
        // Psi_k = Phi_k hs^k: Psi_{k+1} = sum_j Ghat_j Psi_{k-j} / (k+1), Ghat_j = G_j hs^{j+1}.
        std::vector<Eigen::MatrixXd> Ghat = sub == 0 ? Gc : shiftedCoefficients(Gc, sub * hs);
        double hp = hs;
        for (auto& g : Ghat) {
            g *= hp;
            hp *= hs;
        }
        Psi[0].setIdentity();
        Eigen::MatrixXd sum = Psi[0], next(n, n);
        double last = 1.0, previous = 0.0, sumAbs = 1.0;
        bool converged = false;
        int k = 0;
        for (; k < kMaxSeriesTerms; ++k) {
            next.noalias() = Ghat[0] * Psi[static_cast<std::size_t>(k % (deg + 1))];
            for (int j = 1; j <= deg && j <= k; ++j)
                next.noalias() += Ghat[static_cast<std::size_t>(j)] * Psi[static_cast<std::size_t>((k - j) % (deg + 1))];
            next /= (k + 1);
            Psi[static_cast<std::size_t>((k + 1) % (deg + 1))] = next;
            sum += next;
            previous = last;
            last = maxAbs(next);
            sumAbs += last;
            if (k >= deg && last + previous <= settings.tol * maxAbs(sum)) {
                converged = true;
                ++k;
                break;
            }
        }
        out.cost.matrixProducts += static_cast<long long>(k) * (deg + 1);
        SegmentTransition st;
        st.phi = sum;
        st.relError = seriesError(last, previous, sumAbs, maxAbs(sum), n);
        if (!converged) out.status = Status::NotConverged;
        product.leftMultiply(st);
        ++out.cost.matrixProducts;
    }
    out.phi = product.matrix();
    out.logScale = product.logScale();
    out.relError = product.relError();
    return out;
}

SegmentTransition generalConstantExponential(const Eigen::MatrixXd& G, double h) {
    const int n = static_cast<int>(G.rows());
    // Halve the step until one step cannot overflow, then square back with log scaling.
    int halvings = 0;
    Eigen::MatrixXd E = expmAlMohyHigham<Eigen::MatrixXd>(G * h);
    while (halvings < 60 && !(E.allFinite() && maxAbs(E) < 1e200)) {
        ++halvings;
        E = expmAlMohyHigham<Eigen::MatrixXd>(G * std::ldexp(h, -halvings));
    }
    SegmentTransition out;
    out.cost.matrixProducts = 10 * (halvings + 1) + halvings;
    out.cost.steps = 1;
    double logScale = 0.0;
    for (int i = 0; i < halvings; ++i) {
        E = E * E;
        logScale *= 2.0;
        const double en = maxAbs(E);
        if (en > 1e100 || en < 1e-100) {
            E /= en;
            logScale += std::log(en);
        }
    }
    if (!E.allFinite()) out.status = Status::Failed;
    out.phi = std::move(E);
    out.logScale = logScale;
    // Each squaring at most doubles the relative error of the step.
    out.relError = 4.0 * std::sqrt(static_cast<double>(n)) * kEps * std::ldexp(1.0, halvings);
    return out;
}

double polynomialNormBound(const std::vector<Eigen::MatrixXd>& G, double h) {
    double a = 0.0, hp = 1.0;
    for (const auto& Gj : G) {
        a += Gj.cwiseAbs().rowwise().sum().maxCoeff() * hp;
        hp *= h;
    }
    return a;
}

namespace {

/// Eq. (25) with m equal divisions and a k-term (or converged) exponential series.
SegmentTransition hsuFixed(const std::vector<Eigen::MatrixXd>& G, double h, int m, int k, Cost& cost) {
    const int n = static_cast<int>(G[0].rows());
    if (!(h > 0.0)) {  // zero-length segment: identity (the division mean below would be 0 / 0)
        SegmentTransition id;
        id.phi = Eigen::MatrixXd::Identity(n, n);
        return id;
    }
    const double delta = h / m;
    ScaledProduct product(n);
    for (int i = 0; i < m; ++i) {
        const double a = i * delta, b = (i + 1) * delta;
        // C_i: mean of G over the division, exact for the polynomial.
        Eigen::MatrixXd C = Eigen::MatrixXd::Zero(n, n);
        double pa = a, pb = b;
        for (std::size_t j = 0; j < G.size(); ++j) {
            C += G[j] * ((pb - pa) / ((j + 1) * delta));
            pa *= a;
            pb *= b;
        }
        const Eigen::MatrixXd X = C * delta;
        // Truncated exponential series, Horner form: I + X (I + X/2 (I + X/3 ...)).
        int terms = k;
        if (terms <= 0) {
            const double x = maxAbs(X) * n;
            terms = 1;
            double t = 1.0;
            while (terms < 60 && (t *= x / terms) > kEps * 1e-2) ++terms;
        }
        Eigen::MatrixXd E = Eigen::MatrixXd::Identity(n, n);
        for (int q = terms; q >= 1; --q) E = Eigen::MatrixXd::Identity(n, n) + (X * E) / q;
        cost.matrixProducts += terms + 1;
        SegmentTransition st;
        st.phi = E;
        st.relError = 0.0;
        product.leftMultiply(st);
    }
    cost.steps += m;
    SegmentTransition out;
    out.phi = product.matrix();
    out.logScale = product.logScale();
    return out;
}

double relativeDifference(const SegmentTransition& a, const SegmentTransition& b) {
    // Both scaled: compare exp(logScale) * phi.
    const double shift = b.logScale - a.logScale;
    const Eigen::MatrixXd diff = a.phi - b.phi * std::exp(shift);
    return maxAbs(diff) / maxAbs(a.phi);
}

}  // namespace

SegmentTransition hsuSegment(const PolySegment& seg, const Eigen::MatrixXd& B, double s,
                             const FloquetSettings& settings) {
    return generalHsuSegment(balancedFirstOrder(seg.A, B, s), seg.h, settings);
}

SegmentTransition generalHsuSegment(const std::vector<Eigen::MatrixXd>& G, double h,
                                    const FloquetSettings& settings) {
    Cost cost;
    const int k = settings.terms;
    if (settings.divisions > 0) {
        const int m = settings.divisions;
        SegmentTransition fine = hsuFixed(G, h, m, k, cost);
        if (m >= 2) {
            // Richardson: the method is second order in the division size.
            const SegmentTransition coarse = hsuFixed(G, h, m / 2, k, cost);
            const double mf = m, mc = m / 2;  // error ~ m^-2: e_fine = diff mc^2 / (m^2 - mc^2)
            fine.relError = relativeDifference(fine, coarse) * mc * mc / (mf * mf - mc * mc);
        } else {
            fine.relError = 1.0;
        }
        fine.cost = cost;
        return fine;
    }
    int m = 8;
    SegmentTransition coarse = hsuFixed(G, h, m / 2, k, cost);
    for (;;) {
        SegmentTransition fine = hsuFixed(G, h, m, k, cost);
        const double est = relativeDifference(fine, coarse) / 3.0;
        if (est <= settings.tol || m >= kMaxHsuDivisions) {
            fine.relError = est;
            fine.status = est <= settings.tol ? Status::Ok : Status::NotConverged;
            fine.cost = cost;
            return fine;
        }
        coarse = std::move(fine);
        m *= 2;
    }
}

}  // namespace strutt::detail
