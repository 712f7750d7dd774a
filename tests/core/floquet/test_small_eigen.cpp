// detail::eigenvaluesOf (floquet/small_eigen.h), the fixed-size Hessenberg + Francis
// double-shift QR solver of the chart cell, against Eigen::EigenSolver and closed forms.
// Each eigenvalue is matched (as a multiset) within the first-order bound of two backward-
// stable solvers: |lambda - lambda_ref| <= c kappa_i eps ||A||_F, c = 10 N, kappa_i the
// eigenvalue's condition number ||y_i|| ||x_i|| / |y_i^H x_i| (Golub & Van Loan Sec. 7.2.2)
// from the reference's eigenvectors; closed forms add the round-off of forming A.
// Then the chart cell (computeFloquetSummary) with the new solver against its results with
// Eigen::EigenSolver (the rows of kBefore) on the cells of test_floquet_cell.cpp.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "floquet/small_eigen.h"
#include "floquet_cell_cases.h"
#include "strutt/floquet/floquet.h"
#include "strutt/model/model.h"
#include "strutt/scene/scene_io.h"

namespace strutt {
namespace {

using cd = std::complex<double>;
constexpr double kEps = std::numeric_limits<double>::epsilon();

template <int N>
using Mat = Eigen::Matrix<double, N, N>;

/// Reference eigenvalues and their bounds c kappa_i eps scale.
struct Reference {
    std::vector<cd> values;
    std::vector<double> bounds;
};

/// Eigen::EigenSolver's eigenvalues with kappa_i from its eigenvectors: with W = V^-1 the left
/// eigenvectors are W's rows and y_i^H x_i = 1, so kappa_i = ||W.row(i)|| ||V.col(i)||.
template <int N>
Reference eigenReference(const Mat<N>& A) {
    const Eigen::EigenSolver<Mat<N>> es(A, true);
    using MatC = Eigen::Matrix<cd, N, N>;
    const MatC V = es.eigenvectors();
    const MatC W = V.inverse();
    Reference ref;
    const double scale = 10.0 * N * kEps * A.norm();
    for (int i = 0; i < N; ++i) {
        ref.values.push_back(es.eigenvalues()(i));
        ref.bounds.push_back(scale * W.row(i).norm() * V.col(i).norm());
    }
    return ref;
}

/// Matches got to ref as multisets, the tightest bound first, each to the nearest unused value.
template <std::size_t N>
void expectMatches(const std::array<cd, N>& got, const Reference& ref, const std::string& what) {
    ASSERT_EQ(ref.values.size(), N) << what;
    std::vector<std::size_t> order(N);
    for (std::size_t i = 0; i < N; ++i) order[i] = i;
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return ref.bounds[a] < ref.bounds[b]; });
    std::array<bool, N> used{};
    for (std::size_t i : order) {
        double best = std::numeric_limits<double>::infinity();
        std::size_t bj = 0;
        for (std::size_t j = 0; j < N; ++j)
            if (!used[j] && std::abs(got[j] - ref.values[i]) < best) {
                best = std::abs(got[j] - ref.values[i]);
                bj = j;
            }
        used[bj] = true;
        EXPECT_LE(best, ref.bounds[i]) << what << ": lambda_ref = " << ref.values[i];
    }
}

template <int N>
std::array<cd, N> solve(const Mat<N>& A) {
    bool converged = false;
    const auto lambda = detail::eigenvaluesOf<N>(A, &converged);
    EXPECT_TRUE(converged);
    return lambda;
}

template <int N>
Mat<N> randomMatrix(std::mt19937& g) {
    std::normal_distribution<double> n(0.0, 1.0);
    Mat<N> A;
    for (int j = 0; j < N; ++j)
        for (int i = 0; i < N; ++i) A(i, j) = n(g);
    return A;
}

template <int N>
void randomAgainstEigen(unsigned seed) {
    std::mt19937 g(seed);
    for (int t = 0; t < 1000; ++t) {
        const Mat<N> A = randomMatrix<N>(g);
        expectMatches(solve<N>(A), eigenReference<N>(A), "random " + std::to_string(t));
    }
}

TEST(SmallEigen, Random2x2AgainstEigen) { randomAgainstEigen<2>(1); }
TEST(SmallEigen, Random6x6AgainstEigen) { randomAgainstEigen<6>(6); }
TEST(SmallEigen, Random10x10AgainstEigen) { randomAgainstEigen<10>(10); }

/// A = V D V^-1 for a real block-diagonal D of the given spectrum (a conjugate pair a +- ib as
/// the block [a b; -b a]), scaled by a power of two so that max |A_ij| is in [0.5, 1) as a chart
/// product is. The bound adds the round-off of forming A: ||dA|| <~ N eps ||V|| ||D|| ||V^-1||.
template <int N>
void knownSpectrum(const std::vector<cd>& spectrum, const Mat<N>& V, const std::string& what) {
    ASSERT_EQ(spectrum.size(), static_cast<std::size_t>(N));
    Mat<N> D = Mat<N>::Zero();
    for (int i = 0; i < N; ++i) {
        const cd z = spectrum[static_cast<std::size_t>(i)];
        if (z.imag() == 0.0) {
            D(i, i) = z.real();
        } else {  // z, then conj(z)
            ASSERT_GT(z.imag(), 0.0);
            ASSERT_EQ(spectrum[static_cast<std::size_t>(i + 1)], std::conj(z));
            D(i, i) = D(i + 1, i + 1) = z.real();
            D(i, i + 1) = z.imag();
            D(i + 1, i) = -z.imag();
            ++i;
        }
    }
    const Mat<N> Vinv = V.inverse();
    Mat<N> A = V * D * Vinv;
    const int e = std::ilogb(A.cwiseAbs().maxCoeff()) + 1;
    A = (A.array() * std::ldexp(1.0, -e)).matrix();
    // Eigenvectors of D: e_i for a real value, (e_i +- i e_{i+1}) / sqrt 2 for a + ib, a - ib
    // (P unitary); those of A are X = V P, its left ones the rows of X^-1 = P^H V^-1.
    using MatC = Eigen::Matrix<cd, N, N>;
    MatC P = MatC::Zero();
    for (int i = 0; i < N; ++i) {
        if (spectrum[static_cast<std::size_t>(i)].imag() == 0.0) {
            P(i, i) = 1.0;
            continue;
        }
        P(i, i) = P(i, i + 1) = std::sqrt(0.5);
        P(i + 1, i) = cd(0.0, std::sqrt(0.5));
        P(i + 1, i + 1) = cd(0.0, -std::sqrt(0.5));
        ++i;
    }
    const MatC X = V.template cast<cd>() * P;
    const MatC Y = P.adjoint() * Vinv.template cast<cd>();
    const double formed = std::ldexp(V.norm() * D.norm() * Vinv.norm(), -e);
    Reference ref;
    for (int i = 0; i < N; ++i) {
        const double kappa = X.col(i).norm() * Y.row(i).norm();
        ref.values.push_back(std::ldexp(1.0, -e) * spectrum[static_cast<std::size_t>(i)]);
        ref.bounds.push_back(10.0 * N * kEps * kappa * (A.norm() + formed));
    }
    expectMatches(solve<N>(A), ref, what);
    expectMatches(solve<N>(A), eigenReference<N>(A), what + " (Eigen)");
}

template <int N>
Mat<N> orthogonal(std::mt19937& g) {
    return Eigen::HouseholderQR<Mat<N>>(randomMatrix<N>(g)).householderQ();
}

TEST(SmallEigen, KnownSpectra) {
    std::mt19937 g(2026);
    const cd w = std::polar(1.0, 0.7), w2 = std::polar(1.0, 2.9);
    // Conjugate pairs, real pairs, reciprocal pairs lambda, 1/lambda (the monodromy of a
    // conservative system is symplectic), and moduli 1e-150 .. 1e150 as a chart meets them.
    const std::vector<std::vector<cd>> six = {
        {std::polar(1.2, 0.3), std::polar(1.2, -0.3), std::polar(0.9, 2.0), std::polar(0.9, -2.0),
         {0.0, 1.0}, {0.0, -1.0}},
        {3.0, -0.5, 2.0, 2.0001, -7.0, 0.25},
        {1e3, 1e-3, w, std::conj(w), -4.0, -0.25},
        {1e150, 1e-150, std::polar(1e50, 1.0), std::polar(1e50, -1.0), std::polar(1e-50, 2.5),
         std::polar(1e-50, -2.5)},
        {1.0 + 1e-9, 1.0 / (1.0 + 1e-9), w2, std::conj(w2), -1.0 - 1e-6, -1.0 / (1.0 + 1e-6)},
    };
    for (std::size_t c = 0; c < six.size(); ++c) {
        knownSpectrum<6>(six[c], randomMatrix<6>(g), "6x6 case " + std::to_string(c));
        knownSpectrum<6>(six[c], orthogonal<6>(g), "6x6 orthogonal case " + std::to_string(c));
    }
    const std::vector<cd> ten = {1e8,
                                 1e-8,
                                 w,
                                 std::conj(w),
                                 std::polar(5.0, 1.5),
                                 std::polar(5.0, -1.5),
                                 std::polar(0.2, 1.5),
                                 std::polar(0.2, -1.5),
                                 -3.0,
                                 -1.0 / 3.0};
    knownSpectrum<10>(ten, randomMatrix<10>(g), "10x10");
    knownSpectrum<10>(ten, orthogonal<10>(g), "10x10 orthogonal");
    knownSpectrum<2>({w, std::conj(w)}, randomMatrix<2>(g), "2x2 pair");
    knownSpectrum<2>({1e150, 1e-150}, orthogonal<2>(g), "2x2 reciprocal");
}

TEST(SmallEigen, SpanOfModuliKeepsTheDominantRelative) {
    // With an orthogonal V the dominant multiplier of a spectrum spanning 1e-150 .. 1e150 is
    // well-conditioned (kappa = 1): relative 1e-12 after the chart's scaling.
    std::mt19937 g(7);
    for (int t = 0; t < 20; ++t) {
        const Mat<6> Q = orthogonal<6>(g);
        Mat<6> D = Mat<6>::Zero();
        D.diagonal() << 1e150, -1e100, 1e20, 1e-20, -1e-100, 1e-150;
        D(0, 1) = 3e149;  // not normal
        Mat<6> A = Q * D * Q.transpose();
        A /= A.cwiseAbs().maxCoeff();
        const auto lambda = solve<6>(A);
        double r = 0.0;
        cd dominant;
        for (const cd& z : lambda)
            if (std::abs(z) > r) r = std::abs(dominant = z);
        const double exact = 1e150 / (Q * D * Q.transpose()).cwiseAbs().maxCoeff();
        EXPECT_NEAR(dominant.real(), exact, 1e-12 * exact);
        EXPECT_EQ(dominant.imag(), 0.0);
    }
}

TEST(SmallEigen, CompanionMatrices) {
    // x^N - 1: the cyclic shift, orthogonal, roots of unity (kappa = 1).
    Mat<10> P = Mat<10>::Zero();
    for (int i = 1; i < 10; ++i) P(i, i - 1) = 1.0;
    P(0, 9) = 1.0;
    Reference unity;
    for (int k = 0; k < 10; ++k) {
        unity.values.push_back(std::polar(1.0, 2.0 * std::numbers::pi * k / 10.0));
        unity.bounds.push_back(1e-13);
    }
    expectMatches(solve<10>(P), unity, "x^10 - 1");
    // prod (x - r_i), its coefficients expanded in double (relative error ~ N eps each, within
    // c eps ||A||): the companion matrix with first row -a_{N-1} .. -a_0.
    const std::vector<cd> roots = {0.5, -0.7, 1.3, {0.2, 0.9}, {0.2, -0.9}, 4.0};
    std::vector<cd> a = {1.0};  // a[k]: coefficient of x^k
    for (const cd& r : roots) {
        std::vector<cd> b(a.size() + 1, 0.0);
        for (std::size_t k = 0; k < a.size(); ++k) {
            b[k + 1] += a[k];
            b[k] -= r * a[k];
        }
        a = b;
    }
    Mat<6> C = Mat<6>::Zero();
    for (int j = 0; j < 6; ++j) C(0, j) = -a[static_cast<std::size_t>(5 - j)].real();
    for (int i = 1; i < 6; ++i) C(i, i - 1) = 1.0;
    Reference ref = eigenReference<6>(C);
    expectMatches(solve<6>(C), ref, "companion (Eigen)");
    ref.values = roots;
    expectMatches(solve<6>(C), ref, "companion (roots)");
}

TEST(SmallEigen, TriangularHessenbergZeroAndIdentity) {
    std::mt19937 g(3);
    // Upper triangular: nothing to reduce or deflate, the diagonal exactly.
    Mat<6> T = randomMatrix<6>(g).triangularView<Eigen::Upper>();
    auto lambda = solve<6>(T);
    std::vector<double> got, diag;
    for (int i = 0; i < 6; ++i) {
        EXPECT_EQ(lambda[static_cast<std::size_t>(i)].imag(), 0.0);
        got.push_back(lambda[static_cast<std::size_t>(i)].real());
        diag.push_back(T(i, i));
    }
    std::sort(got.begin(), got.end());
    std::sort(diag.begin(), diag.end());
    EXPECT_EQ(got, diag);
    // Upper Hessenberg already.
    for (int t = 0; t < 50; ++t) {
        Mat<10> H = randomMatrix<10>(g);
        for (int j = 0; j < 10; ++j)
            for (int i = j + 2; i < 10; ++i) H(i, j) = 0.0;
        expectMatches(solve<10>(H), eigenReference<10>(H), "Hessenberg " + std::to_string(t));
    }
    for (const cd& z : solve<6>(Mat<6>::Zero())) EXPECT_EQ(z, cd(0.0, 0.0));
    for (const cd& z : solve<10>(Mat<10>::Identity())) EXPECT_EQ(z, cd(1.0, 0.0));
}

TEST(SmallEigen, JordanBlockIsDefective) {
    // Q J_k(1/2) Q^T: the computed eigenvalues are those of A + E, ||E|| = delta ~ N eps ||A||,
    // which split the k-fold eigenvalue by ~delta^(1/k); their mean, trace(A + E) / k, stays
    // within ~k delta of 1/2.
    std::mt19937 g(11);
    Mat<6> J = 0.5 * Mat<6>::Identity();
    for (int i = 0; i + 1 < 6; ++i) J(i, i + 1) = 1.0;
    for (int t = 0; t < 10; ++t) {
        const Mat<6> Q = orthogonal<6>(g);
        const Mat<6> A = Q * J * Q.transpose();
        const double delta = 10.0 * 6 * kEps * A.norm();
        cd mean = 0.0;
        for (const cd& z : solve<6>(A)) {
            EXPECT_LE(std::abs(z - 0.5), std::pow(delta, 1.0 / 6.0)) << z;
            mean += z / 6.0;
        }
        EXPECT_LE(std::abs(mean - 0.5), 6.0 * delta);
    }
}

TEST(SmallEigen, NonFiniteInputReturnsAtOnce) {
    for (const double bad : {std::numeric_limits<double>::quiet_NaN(),
                             std::numeric_limits<double>::infinity()}) {
        Mat<6> A = Mat<6>::Identity();
        A(2, 3) = bad;
        bool converged = true;
        const auto lambda = detail::eigenvaluesOf<6>(A, &converged);
        EXPECT_FALSE(converged);
        for (const cd& z : lambda) EXPECT_TRUE(std::isnan(z.real()));
    }
    // Entries near the overflow threshold: the iteration may overflow; it must stop within
    // its cap and either flag it or agree with Eigen.
    std::mt19937 g(5);
    const Mat<6> A = 1e307 * randomMatrix<6>(g);
    bool converged = false;
    const auto lambda = detail::eigenvaluesOf<6>(A, &converged);
    // The reference on A 2^-1019 (exact; its Frobenius norm and V^-1 would overflow at A's
    // scale), scaled back: the backward-error bound scales with ||A||.
    if (converged) {
        Reference ref = eigenReference<6>((A.array() * std::ldexp(1.0, -1019)).matrix());
        for (cd& z : ref.values) z *= std::ldexp(1.0, 1019);
        for (double& b : ref.bounds) b = std::ldexp(b, 1019);
        expectMatches(lambda, ref, "near overflow");
    }
}

TEST(SmallEigen, Sec5MonodromiesAgainstEigen) {
    const Scene sec5 = presetScene("liu-parker-sec5");
    FloquetSettings st;
    st.tol = 1e-10;
    for (double fm : {1.0, 3.1, 6.9, 11.4, 13.0}) {
        const Monodromy mono = computeMonodromy(periodicSystem(sec5, fm), st);
        ASSERT_EQ(mono.phi.rows(), 6);
        const Mat<6> phi = mono.phi;
        expectMatches(solve<6>(phi), eigenReference<6>(phi), "sec5 fm " + std::to_string(fm));
    }
}

// The cells of test_floquet_cell.cpp through computeFloquetSummary with
// Eigen::EigenSolver<Matrix<double, N, N>> in analyze<N> (this branch's parent, 1231543):
// ln r, the error estimate of r, the pair indicator, verdict; one row per cell_cases::cases().
struct Before {
    double logSpectralRadius, errorEstimate, pairIndicator;
    Verdict verdict;
};
// clang-format off
const Before kBefore[] = {
    {-0.0096485276098375351, 6.0665548181814706e-08, -0.0017014257179126524, Verdict::Stable},  // sec5 fm 1.000000
    {-0.0096485276098346208, 6.6871769581370616e-10, -0.0017014153200172188, Verdict::Stable},  // sec5 fm 1.000000
    {0.011515170822741382, 1.303286128695078e-08, 8.6247056452215531e-07, Verdict::Unstable},  // sec5 fm 3.100000
    {0.011515170822060047, 1.0081408765251866e-10, 8.6246607211570847e-07, Verdict::Unstable},  // sec5 fm 3.100000
    {-0.0021600070545569673, 2.600804046411341e-09, -0.00011061159793891891, Verdict::Stable},  // sec5 fm 6.900000
    {-0.0021600070545036727, 1.6076045879935819e-11, -0.00011061150338146156, Verdict::Stable},  // sec5 fm 6.900000
    {0.13783077703183824, 1.0148911711825697e-09, 0.00012640070784186719, Verdict::Unstable},  // sec5 fm 11.400000
    {0.13783077698987212, 1.2143536378313331e-11, 0.00012640066906211, Verdict::Unstable},  // sec5 fm 11.400000
    {-0.0007298355774561689, 1.1723614814816149e-09, -2.8712026901728856e-05, Verdict::Stable},  // sec5 fm 13.000000
    {-0.00072983557745761327, 5.3996468038809603e-12, -2.871198631871014e-05, Verdict::Stable},  // sec5 fm 13.000000
    {-0.0048869515393812641, 4.1979823746774726e-13, -0.00070417535726784164, Verdict::Stable},  // sec5 frictionless
    {0.13593320766696729, 5.4363683249040511e-14, 0.00012090582494894697, Verdict::Unstable},  // sec5 frictionless
    {0.13907488481254016, 5.4429184934501166e-14, 1.9984014443252818e-15, Verdict::Unstable},  // sec5 conservative
    {-0.0024526102412725792, 1.7440540650336617e-08, -5.9012728253898805e-05, Verdict::Stable},  // sec5 c = 2
    {-0.00085430843324916736, 3.5496413331500796e-09, -3.1667656611444883e-06, Verdict::Stable},  // sec5 c = 2
    {-0.0019026441611490418, 6.0894268290054269e-09, -0.0005003211544092126, Verdict::Stable},  // sec5 epsilon 1e-9
    {0.027587247447766628, 7.9531772638473178e-10, 5.8313057995640349e-06, Verdict::Unstable},  // sec5 epsilon 1e-9
    {0.027587247462825475, 3.9863245131337865e-12, 5.8313042952118366e-06, Verdict::Unstable},  // sec5 epsilon 0
    {0.00080571807256116083, 6.0222156857412684e-09, -1.4623940740136898e-07, Verdict::Unstable},  // sec5 translations
    {0.13783077703183494, 1.2456064873060412e-09, -9.3834580819421309e-06, Verdict::Unstable},  // sec5 translations
    {-0.077348010508576287, 6.729800923447379e-09, -0.0047630416182556368, Verdict::Stable},  // table1
    {0.76386492389291927, 4.3209770239710706e-14, 5.3290705182007514e-14, Verdict::Unstable},  // mathieu
    {0.33616459539403998, 1.0578767795247451e-14, 2.2204460492503131e-15, Verdict::Unstable},  // meissner
    {1.224248166423086, 4.0815959910709593e-12, 1.5848211631919185e-11, Verdict::Unstable},  // sawtooth
    {-0.024027563944204643, 1.1305173209269227e-09, -0.002137439704515659, Verdict::Stable},  // random 0
    {-0.027426800088351296, 4.7519082209069177e-11, -0.0010755012569519662, Verdict::Stable},  // random 1
    {-0.027022256568009488, 5.3274718726041406e-09, -0.002046842356119849, Verdict::Stable},  // random 2
    {-0.025355656162998327, 6.3469473270708079e-11, -0.002226962791875467, Verdict::Stable},  // random 3
    {-0.012650912918631511, 4.2733034860698744e-09, -0.00081422180290446899, Verdict::Stable},  // random 4
    {-0.055641446451754964, 5.2366652673139432e-10, -0.0020416233539880535, Verdict::Stable},  // random 5
    {-0.03414205483479997, 5.1415622828151401e-09, -0.0015426071927578944, Verdict::Stable},  // random 6
    {-0.024258624572739921, 1.4235029181587163e-10, -7.0997620426338504e-05, Verdict::Stable},  // random 7
    {-0.043475249562052294, 3.7058001724976287e-09, -0.0036110358566264766, Verdict::Stable},  // random 8
    {-0.12922400362875361, 3.6011005300089254e-10, -0.005293090461608807, Verdict::Stable},  // random 9
    {-0.057548492577708811, 2.235845623121608e-08, -0.0012873541707170422, Verdict::Stable},  // random 10
    {-0.058776634458402165, 4.4896301217319804e-11, -0.0056742875523108638, Verdict::Stable},  // random 11
};
// clang-format on

TEST(SmallEigen, ChartCellsAsWithEigenSolver) {
    const auto cs = cell_cases::cases();
    ASSERT_EQ(cs.size(), std::size(kBefore));
    for (std::size_t i = 0; i < cs.size(); ++i) {
        const PeriodicSystem sys = periodicSystem(cs[i].scene, cs[i].fm);
        // kBefore was captured with the reference's Taylor sub-steps (||G|| h <= 3), before the
        // cells' default became cellTaylorStepNorm(tol): the same sub-steps here, so that only
        // the eigenvalue solver differs.
        FloquetSettings st = cell_cases::settingsOf(cs[i]);
        st.maxStepNorm = 3.0;
        const FloquetSummary s = computeFloquetSummary(sys, st);
        const Before& b = kBefore[i];
        // The relative estimate of r the cell reports bounds |d ln r| to first order.
        const double rel = s.errorEstimate / std::exp(s.logSpectralRadius);
        EXPECT_EQ(s.verdict, b.verdict) << cs[i].name;
        EXPECT_LE(std::abs(s.logSpectralRadius - b.logSpectralRadius), rel) << cs[i].name;
        // The estimate is the same quantity (condition numbers at eigenvalues that moved by
        // round-off): 1 %.
        EXPECT_NEAR(s.errorEstimate, b.errorEstimate, 0.01 * b.errorEstimate) << cs[i].name;
        // The indicator is a smooth function of the scaled multipliers (|z| <~ 1, derivative
        // <= ~4 in each): it moves by at most ~8 times their relative change.
        if (std::isnan(b.pairIndicator))
            EXPECT_TRUE(std::isnan(s.pairIndicator)) << cs[i].name;
        else
            EXPECT_LE(std::abs(s.pairIndicator - b.pairIndicator), 8.0 * rel) << cs[i].name;
    }
}

}  // namespace
}  // namespace strutt
