#pragma once
// Eigenvalues of a small fixed-size real matrix (the chart cell's monodromy, N = 2, 6, 10),
// without a dynamic-size eigen-solver and without heap allocation (issue #15, item 1):
//   1. Householder reduction to upper Hessenberg form (Golub & Van Loan, 4th ed., Alg. 7.4.2;
//      LAPACK dgehd2 with dlarfg's reflectors);
//   2. the Francis implicit double-shift QR iteration (Golub & Van Loan Alg. 7.5.1 (one step)
//      and 7.5.2 (the iteration with deflation)) in the form of LAPACK's dlahqr (3.10+) with
//      WANTT = WANTZ = false: only the active window's rows and columns are updated, since
//      neither Schur vectors nor the full quasi-triangular T are wanted. From dlahqr: the
//      conservative small-subdiagonal test of Ahues & Kressner (LAWN 2004, used by dlahqr),
//      the start of the bulge at two consecutive small subdiagonals, the exceptional shifts
//      (every 10th iteration of a window, i.e. iterations 10 and 20 first: 10 from the top
//      of the window, 20 from the bottom, constants 0.75 and -0.4375), and the iteration cap
//      30 max(10, N) per window;
//   3. each 2x2 block that deflates is standardised by LAPACK's dlanv2, which returns either
//      the two real eigenvalues (computed stably) or the conjugate pair a +- i sqrt(|bc|).
// When the cap is reached, or the input is not finite, *converged is set to false and the
// eigenvalues not found are NaN (the caller falls back to Eigen::EigenSolver).
// Eigenvalues are returned in the order of the diagonal (as dlahqr's WR, WI), not sorted; the
// members of a conjugate pair are adjacent, Im > 0 first, and exact conjugates of each other.
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <limits>

namespace strutt::detail {

namespace small_eigen {

constexpr double kUlp = std::numeric_limits<double>::epsilon();   // dlamch('P') = 2^-52
constexpr double kSafeMin = std::numeric_limits<double>::min();    // dlamch('S') = 2^-1022
constexpr double kSafeMinOverEps = kSafeMin / (0.5 * kUlp);        // dlarfg: dlamch('S')/('E')
constexpr double kSafeMin2 = 0x1p-485;  // dlanv2's SAFMN2 = 2^int(log2(dlamch('S')/('P'))/2)
constexpr double kSafeMax2 = 0x1p+485;

/// Fortran SIGN(a, b).
inline double sign(double a, double b) { return std::copysign(std::abs(a), b); }

/// LAPACK dlapy2: sqrt(x^2 + y^2) without unnecessary overflow.
inline double pythag(double x, double y) {
    const double xa = std::abs(x), ya = std::abs(y);
    const double w = std::max(xa, ya), z = std::min(xa, ya);
    if (z == 0.0 || !(w <= std::numeric_limits<double>::max())) return w;
    const double q = z / w;
    return w * std::sqrt(1.0 + q * q);
}

/// 2-norm of x[0..n) (dnrm2), scaled only when the plain sum of squares leaves the safe range.
inline double norm2(const double* x, int n) {
    double ss = 0.0;
    for (int i = 0; i < n; ++i) ss += x[i] * x[i];
    if (ss > 1e-290 && ss < 1e290) return std::sqrt(ss);
    double scale = 0.0;
    for (int i = 0; i < n; ++i) scale = std::max(scale, std::abs(x[i]));
    if (scale == 0.0 || !(scale <= std::numeric_limits<double>::max())) return scale;
    ss = 0.0;
    for (int i = 0; i < n; ++i) ss += (x[i] / scale) * (x[i] / scale);
    return scale * std::sqrt(ss);
}

/// LAPACK dlarfg: the reflector H = I - tau [1; v] [1; v]^T with H [alpha; x] = [beta; 0].
/// On return alpha = beta and x = v (n - 1 entries); returns tau (0: H = I).
inline double reflector(int n, double& alpha, double* x) {
    if (n <= 1) return 0.0;
    double xnorm = norm2(x, n - 1);
    if (xnorm == 0.0) return 0.0;
    double beta = -sign(pythag(alpha, xnorm), alpha);
    int knt = 0;
    if (std::abs(beta) < kSafeMinOverEps) {  // beta may be inaccurate: rescale, at most 20 times
        do {
            ++knt;
            for (int i = 0; i < n - 1; ++i) x[i] *= 1.0 / kSafeMinOverEps;
            beta *= 1.0 / kSafeMinOverEps;
            alpha *= 1.0 / kSafeMinOverEps;
        } while (std::abs(beta) < kSafeMinOverEps && knt < 20);
        xnorm = norm2(x, n - 1);
        beta = -sign(pythag(alpha, xnorm), alpha);
    }
    const double tau = (beta - alpha) / beta;
    const double scal = 1.0 / (alpha - beta);
    for (int i = 0; i < n - 1; ++i) x[i] *= scal;
    for (int j = 0; j < knt; ++j) beta *= kSafeMinOverEps;
    alpha = beta;
    return tau;
}

/// LAPACK dlanv2 (3.10): the eigenvalues of [a b; c d] from its standardised Schur form
/// (either upper triangular, or equal diagonal with b c < 0). The rotation itself is not
/// returned (no Schur vectors are wanted), only formed where the eigenvalues depend on it.
inline void standardise2x2(double a, double b, double c, double d, std::complex<double>& rt1,
                           std::complex<double>& rt2) {
    constexpr double kMultpl = 4.0;
    if (c == 0.0) {
    } else if (b == 0.0) {  // swap rows and columns
        std::swap(a, d);
        b = -c;
        c = 0.0;
    } else if (a - d == 0.0 && sign(1.0, b) != sign(1.0, c)) {
    } else {
        double temp = a - d;
        double p = 0.5 * temp;
        const double bcmax = std::max(std::abs(b), std::abs(c));
        const double bcmis = std::min(std::abs(b), std::abs(c)) * sign(1.0, b) * sign(1.0, c);
        double scale = std::max(std::abs(p), bcmax);
        double z = (p / scale) * p + (bcmax / scale) * bcmis;
        // If z is of the order of the machine accuracy, postpone the decision on the nature
        // of the eigenvalues.
        if (z >= kMultpl * kUlp) {  // real eigenvalues
            z = p + sign(std::sqrt(scale) * std::sqrt(z), p);
            a = d + z;
            d = d - (bcmax / z) * bcmis;
            b = b - c;
            c = 0.0;
        } else {  // complex, or real (almost) equal eigenvalues: make the diagonal equal
            double sigma = b + c;
            for (int count = 1; count <= 20; ++count) {
                scale = std::max(std::abs(temp), std::abs(sigma));
                if (scale >= kSafeMax2) {
                    sigma *= kSafeMin2;
                    temp *= kSafeMin2;
                    continue;
                }
                if (scale <= kSafeMin2) {
                    sigma *= kSafeMax2;
                    temp *= kSafeMax2;
                    continue;
                }
                break;
            }
            p = 0.5 * temp;
            const double tau = pythag(sigma, temp);
            const double cs = std::sqrt(0.5 * (1.0 + std::abs(sigma) / tau));
            const double sn = -(p / (tau * cs)) * sign(1.0, sigma);
            // [aa bb; cc dd] = [a b; c d] [cs -sn; sn cs]
            const double aa = a * cs + b * sn, bb = -a * sn + b * cs;
            const double cc = c * cs + d * sn, dd = -c * sn + d * cs;
            // [a b; c d] = [cs sn; -sn cs] [aa bb; cc dd]
            b = bb * cs + dd * sn;
            c = -aa * sn + cc * cs;
            temp = 0.5 * ((aa * cs + cc * sn) + (-bb * sn + dd * cs));
            a = d = temp;
            if (c != 0.0) {
                if (b != 0.0) {
                    if (sign(1.0, b) == sign(1.0, c)) {  // real: reduce to upper triangular
                        const double sab = std::sqrt(std::abs(b)), sac = std::sqrt(std::abs(c));
                        p = sign(sab * sac, c);
                        a = temp + p;
                        d = temp - p;
                        b = b - c;
                        c = 0.0;
                    }
                } else {
                    b = -c;
                    c = 0.0;
                }
            }
        }
    }
    if (c == 0.0) {
        rt1 = {a, 0.0};
        rt2 = {d, 0.0};
    } else {
        const double im = std::sqrt(std::abs(b)) * std::sqrt(std::abs(c));
        rt1 = {a, im};
        rt2 = {d, -im};
    }
}

/// Householder reduction to upper Hessenberg form in place (dgehd2; G&VL Alg. 7.4.2). The
/// entries below the subdiagonal are set to exact zeros; Q is not accumulated.
template <int N>
void hessenberg(Eigen::Matrix<double, N, N>& H) {
    std::array<double, N> v{}, w{};
    for (int k = 0; k + 2 < N; ++k) {
        const int m = N - k - 1;  // reflector order: rows k+1 .. N-1
        double alpha = H(k + 1, k);
        for (int i = 1; i < m; ++i) v[static_cast<std::size_t>(i)] = H(k + 1 + i, k);
        const double tau = reflector(m, alpha, v.data() + 1);
        H(k + 1, k) = alpha;
        for (int i = k + 2; i < N; ++i) H(i, k) = 0.0;
        if (tau == 0.0) continue;
        v[0] = 1.0;
        // From the right, H(:, k+1:N) := H(:, k+1:N) (I - tau v v^T): w = H(:, k+1:N) v.
        for (int i = 0; i < N; ++i) w[static_cast<std::size_t>(i)] = 0.0;
        for (int c = 0; c < m; ++c) {
            const double vc = v[static_cast<std::size_t>(c)];
            for (int i = 0; i < N; ++i) w[static_cast<std::size_t>(i)] += H(i, k + 1 + c) * vc;
        }
        for (int c = 0; c < m; ++c) {
            const double tv = tau * v[static_cast<std::size_t>(c)];
            for (int i = 0; i < N; ++i) H(i, k + 1 + c) -= w[static_cast<std::size_t>(i)] * tv;
        }
        // From the left, H(k+1:N, k+1:N) := (I - tau v v^T) H(k+1:N, k+1:N).
        for (int j = k + 1; j < N; ++j) {
            double s = 0.0;
            for (int i = 0; i < m; ++i) s += v[static_cast<std::size_t>(i)] * H(k + 1 + i, j);
            s *= tau;
            for (int i = 0; i < m; ++i) H(k + 1 + i, j) -= s * v[static_cast<std::size_t>(i)];
        }
    }
}

/// One Francis double-shift QR step on the active window l .. i (i - l >= 2) of the upper
/// Hessenberg H (dlahqr's loop body after the deflation check; I1 = l, I2 = i since T is not
/// wanted). kdefl counts the iterations since the last deflation (the exceptional shifts).
template <int N>
void doubleShiftStep(Eigen::Matrix<double, N, N>& H, int l, int i, int kdefl) {
    double h11, h12, h21, h22;
    if (kdefl % 20 == 0) {  // exceptional shift from the bottom
        const double s = std::abs(H(i, i - 1)) + std::abs(H(i - 1, i - 2));
        h11 = 0.75 * s + H(i, i);
        h12 = -0.4375 * s;
        h21 = s;
        h22 = h11;
    } else if (kdefl % 10 == 0) {  // exceptional shift from the top
        const double s = std::abs(H(l + 1, l)) + std::abs(H(l + 2, l + 1));
        h11 = 0.75 * s + H(l, l);
        h12 = -0.4375 * s;
        h21 = s;
        h22 = h11;
    } else {  // Francis' double shift: the trailing 2x2 block's eigenvalues
        h11 = H(i - 1, i - 1);
        h21 = H(i, i - 1);
        h12 = H(i - 1, i);
        h22 = H(i, i);
    }
    double rt1r = 0.0, rt1i = 0.0, rt2r = 0.0, rt2i = 0.0;
    {
        const double s = std::abs(h11) + std::abs(h12) + std::abs(h21) + std::abs(h22);
        if (s != 0.0) {
            h11 /= s;
            h21 /= s;
            h12 /= s;
            h22 /= s;
            const double tr = 0.5 * (h11 + h22);
            const double det = (h11 - tr) * (h22 - tr) - h12 * h21;
            const double rtdisc = std::sqrt(std::abs(det));
            if (det >= 0.0) {  // complex conjugate shifts
                rt1r = rt2r = tr * s;
                rt1i = rtdisc * s;
                rt2i = -rt1i;
            } else {  // real shifts: use only the one closer to h22, twice
                const double a = tr + rtdisc, b = tr - rtdisc;
                rt1r = rt2r = (std::abs(a - h22) <= std::abs(b - h22) ? a : b) * s;
            }
        }
    }
    // Look for two consecutive small subdiagonal elements: the first column of
    // (H - rt1)(H - rt2) started at row m, scaled against overflow.
    std::array<double, 3> v{};
    auto firstColumn = [&](int m) {
        double s = std::abs(H(m, m) - rt2r) + std::abs(rt2i) + std::abs(H(m + 1, m));
        const double h21s = H(m + 1, m) / s;
        v[0] = h21s * H(m, m + 1) + (H(m, m) - rt1r) * ((H(m, m) - rt2r) / s) -
               rt1i * (rt2i / s);
        v[1] = h21s * (H(m, m) + H(m + 1, m + 1) - rt1r - rt2r);
        v[2] = h21s * H(m + 2, m + 1);
        s = std::abs(v[0]) + std::abs(v[1]) + std::abs(v[2]);
        v[0] /= s;
        v[1] /= s;
        v[2] /= s;
    };
    int m = i - 2;
    for (; m > l; --m) {
        firstColumn(m);
        const double h00 = std::abs(H(m, m - 1)) * (std::abs(v[1]) + std::abs(v[2]));
        const double h01 = kUlp * std::abs(v[0]) *
                           (std::abs(H(m - 1, m - 1)) + std::abs(H(m, m)) +
                            std::abs(H(m + 1, m + 1)));
        if (h00 <= h01) break;
    }
    if (m == l) firstColumn(m);  // the loop ran down to the window's top without a break
    // The double-shift QR step (G&VL Alg. 7.5.1): chase the bulge from m to i.
    for (int kk = m; kk <= i - 1; ++kk) {
        const int nr = std::min(3, i - kk + 1);
        if (kk > m)
            for (int r = 0; r < nr; ++r) v[static_cast<std::size_t>(r)] = H(kk + r, kk - 1);
        const double t1 = reflector(nr, v[0], v.data() + 1);
        if (kk > m) {
            H(kk, kk - 1) = v[0];
            H(kk + 1, kk - 1) = 0.0;
            if (kk < i - 1) H(kk + 2, kk - 1) = 0.0;
        } else if (m > l) {
            // dlahqr: instead of H(k, k-1) = -H(k, k-1), against v(2), v(3) underflow.
            H(kk, kk - 1) *= (1.0 - t1);
        }
        const double v2 = v[1], t2 = t1 * v2;
        if (nr == 3) {
            const double v3 = v[2], t3 = t1 * v3;
            for (int j = kk; j <= i; ++j) {  // from the left, columns kk .. I2
                const double sum = H(kk, j) + v2 * H(kk + 1, j) + v3 * H(kk + 2, j);
                H(kk, j) -= sum * t1;
                H(kk + 1, j) -= sum * t2;
                H(kk + 2, j) -= sum * t3;
            }
            const int jEnd = std::min(kk + 3, i);
            for (int j = l; j <= jEnd; ++j) {  // from the right, rows I1 .. min(k+3, i)
                const double sum = H(j, kk) + v2 * H(j, kk + 1) + v3 * H(j, kk + 2);
                H(j, kk) -= sum * t1;
                H(j, kk + 1) -= sum * t2;
                H(j, kk + 2) -= sum * t3;
            }
        } else if (nr == 2) {
            for (int j = kk; j <= i; ++j) {
                const double sum = H(kk, j) + v2 * H(kk + 1, j);
                H(kk, j) -= sum * t1;
                H(kk + 1, j) -= sum * t2;
            }
            for (int j = l; j <= i; ++j) {
                const double sum = H(j, kk) + v2 * H(j, kk + 1);
                H(j, kk) -= sum * t1;
                H(j, kk + 1) -= sum * t2;
            }
        }
    }
}

}  // namespace small_eigen

/// The eigenvalues of the real N x N matrix A (see the head of this file). *converged (when
/// not null) is false when the QR iteration hit its cap or A is not finite; then the
/// eigenvalues not found are NaN.
template <int N>
std::array<std::complex<double>, N> eigenvaluesOf(const Eigen::Matrix<double, N, N>& A,
                                                  bool* converged) {
    using namespace small_eigen;
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    std::array<std::complex<double>, N> out;
    out.fill({nan, nan});
    auto result = [&](bool ok) {
        if (converged) *converged = ok;
        return out;
    };
    if (!A.allFinite()) return result(false);
    Eigen::Matrix<double, N, N> H = A;
    hessenberg<N>(H);

    // dlahqr, ILO = 0, IHI = N - 1 (0-based), WANTT = WANTZ = false.
    const double smlnum = kSafeMin * (static_cast<double>(N) / kUlp);
    const int itmax = 30 * std::max(10, N);
    int kdefl = 0;
    int i = N - 1;
    while (i >= 0) {
        int l = 0;
        bool split = false;
        for (int its = 0; its <= itmax; ++its) {
            // Look for a single small subdiagonal element (Ahues & Kressner's criterion).
            int k = i;
            for (; k > l; --k) {
                const double hkk1 = std::abs(H(k, k - 1));
                if (hkk1 <= smlnum) break;
                double tst = std::abs(H(k - 1, k - 1)) + std::abs(H(k, k));
                if (tst == 0.0) {
                    if (k - 2 >= 0) tst += std::abs(H(k - 1, k - 2));
                    if (k + 1 <= N - 1) tst += std::abs(H(k + 1, k));
                }
                if (hkk1 <= kUlp * tst) {
                    const double hk1k = std::abs(H(k - 1, k));
                    const double ab = std::max(hkk1, hk1k), ba = std::min(hkk1, hk1k);
                    const double hkk = std::abs(H(k, k));
                    const double diff = std::abs(H(k - 1, k - 1) - H(k, k));
                    const double aa = std::max(hkk, diff), bb = std::min(hkk, diff);
                    const double s = aa + ab;
                    if (ba * (ab / s) <= std::max(smlnum, kUlp * (bb * (aa / s)))) break;
                }
            }
            l = k;
            if (l > 0) H(l, l - 1) = 0.0;
            if (l >= i - 1) {  // a 1x1 or 2x2 block has split off
                split = true;
                break;
            }
            ++kdefl;
            if constexpr (N >= 3) doubleShiftStep<N>(H, l, i, kdefl);  // N <= 2 always splits
        }
        if (!split) return result(false);  // the window did not converge within itmax
        if (l == i) {
            out[static_cast<std::size_t>(i)] = {H(i, i), 0.0};
        } else {  // l == i - 1: a 2x2 block
            standardise2x2(H(i - 1, i - 1), H(i - 1, i), H(i, i - 1), H(i, i),
                           out[static_cast<std::size_t>(i - 1)], out[static_cast<std::size_t>(i)]);
        }
        kdefl = 0;
        i = l - 1;
    }
    return result(true);
}

}  // namespace strutt::detail
