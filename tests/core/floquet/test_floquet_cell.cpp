// The chart cells' fast path (computeFloquetSummary, floquet/floquet_cell.cpp) against the
// reference path (computeFloquet) and against today's results: the golden rows below are
// computeFloquet of commit 49fb5f6, before any kernel of issue #15 item 1 changed. The fast
// path must agree with both to within the error estimate it reports, and that estimate must
// bound its actual error (against expm at tol 1e-13).
#include <gtest/gtest.h>

#include <cmath>

#include "floquet_cell_cases.h"
#include "strutt/floquet/floquet.h"

namespace strutt {
namespace {

struct Golden {
    double logSpectralRadius, errorEstimate, monodromyError;
    Verdict verdict;
    Status status;
};

// computeFloquet at commit 49fb5f6 (ln r, error estimate of r, monodromy error, verdict,
// status), one row per cell_cases::cases() entry, in order.
// clang-format off
const Golden kGolden[] = {
    {-0.0096485276098375351, 6.067e-08, 4.547e-09, Verdict::Stable, Status::Ok},  // sec5 fm 1.000000
    {-0.0096485276098346208, 6.687e-10, 5.013e-11, Verdict::Stable, Status::Ok},  // sec5 fm 1.000000
    {0.011515170822741382, 1.303e-08, 1.988e-09, Verdict::Unstable, Status::Ok},  // sec5 fm 3.100000
    {0.011515170822060047, 1.008e-10, 1.538e-11, Verdict::Unstable, Status::Ok},  // sec5 fm 3.100000
    {-0.0021600070545569673, 2.601e-09, 1.570e-10, Verdict::Stable, Status::Ok},  // sec5 fm 6.900000
    {-0.0021600070545036727, 1.608e-11, 9.702e-13, Verdict::Stable, Status::Ok},  // sec5 fm 6.900000
    {0.13783077703183824, 1.015e-09, 1.405e-10, Verdict::Unstable, Status::Ok},  // sec5 fm 11.400000
    {0.13783077698987212, 1.214e-11, 1.682e-12, Verdict::Unstable, Status::Ok},  // sec5 fm 11.400000
    {-0.0007298355774561689, 1.172e-09, 6.321e-11, Verdict::Stable, Status::Ok},  // sec5 fm 13.000000
    {-0.00072983557745761327, 5.400e-12, 2.911e-13, Verdict::Stable, Status::Ok},  // sec5 fm 13.000000
    {-0.0048869515393812641, 4.198e-13, 1.823e-14, Verdict::Stable, Status::Ok},  // sec5 frictionless
    {0.13593320766696729, 5.436e-14, 7.193e-15, Verdict::Unstable, Status::Ok},  // sec5 frictionless
    {0.13907488481254016, 5.443e-14, 7.193e-15, Verdict::Unstable, Status::Ok},  // sec5 conservative
    {-0.0024526102412725792, 1.744e-08, 1.288e-09, Verdict::Stable, Status::Ok},  // sec5 c = 2
    {-0.00085430843324916736, 3.550e-09, 1.990e-10, Verdict::Stable, Status::Ok},  // sec5 c = 2
    {-0.0019026441611490418, 6.089e-09, 3.125e-10, Verdict::Stable, Status::Ok},  // sec5 epsilon 1e-9
    {0.027587247447766628, 7.953e-10, 1.029e-10, Verdict::Unstable, Status::Ok},  // sec5 epsilon 1e-9
    {0.027587247462825475, 3.986e-12, 5.159e-13, Verdict::Unstable, Status::Ok},  // sec5 epsilon 0
    {0.00080571807256116083, 6.022e-09, 1.958e-10, Verdict::Unstable, Status::Ok},  // sec5 translations
    {0.13783077703183494, 1.246e-09, 1.341e-10, Verdict::Unstable, Status::Ok},  // sec5 translations
    {-0.077348010508576287, 6.730e-09, 5.488e-10, Verdict::Stable, Status::Ok},  // table1
    {0.76386492389291927, 4.321e-14, 1.804e-14, Verdict::Unstable, Status::Ok},  // mathieu
    {0.33616459539403998, 1.058e-14, 4.677e-15, Verdict::Unstable, Status::Ok},  // meissner
    {1.224248166423086, 4.082e-12, 1.153e-12, Verdict::Unstable, Status::Ok},  // sawtooth
    {-0.024027563944204643, 1.131e-09, 5.311e-11, Verdict::Stable, Status::Ok},  // random 0
    {-0.027426800088351296, 4.752e-11, 3.005e-12, Verdict::Stable, Status::Ok},  // random 1
    {-0.027022256568009488, 5.327e-09, 2.569e-10, Verdict::Stable, Status::Ok},  // random 2
    {-0.025355656162998327, 6.347e-11, 3.059e-12, Verdict::Stable, Status::Ok},  // random 3
    {-0.012650912918631511, 4.273e-09, 2.270e-10, Verdict::Stable, Status::Ok},  // random 4
    {-0.055641446451754964, 5.237e-10, 3.803e-11, Verdict::Stable, Status::Ok},  // random 5
    {-0.03414205483479997, 5.142e-09, 2.125e-10, Verdict::Stable, Status::Ok},  // random 6
    {-0.024258624572739921, 1.424e-10, 1.363e-11, Verdict::Stable, Status::Ok},  // random 7
    {-0.043475249562052294, 3.706e-09, 1.639e-10, Verdict::Stable, Status::Ok},  // random 8
    {-0.12922400362875361, 3.601e-10, 1.233e-11, Verdict::Stable, Status::Ok},  // random 9
    {-0.057548492577708811, 2.236e-08, 1.753e-09, Verdict::Stable, Status::Ok},  // random 10
    {-0.058776634458402165, 4.490e-11, 3.649e-12, Verdict::Stable, Status::Ok},  // random 11
};
// clang-format on

/// The relative error bound of r a result reports.
double relativeEstimate(const FloquetSummary& s) {
    return s.errorEstimate / std::exp(s.logSpectralRadius);
}

bool compatible(Verdict a, Verdict b) {
    return a == b || a == Verdict::Marginal || b == Verdict::Marginal;
}

TEST(FloquetCell, GoldenCasesAreValidScenes) {
    const auto cs = cell_cases::cases();
    ASSERT_EQ(cs.size(), std::size(kGolden));
    for (const auto& c : cs) EXPECT_TRUE(validate(c.scene).empty()) << c.name;
}

TEST(FloquetCell, ReferencePathReproducesTodaysResults) {
    const auto cs = cell_cases::cases();
    for (std::size_t i = 0; i < cs.size(); ++i) {
        const FloquetResult r =
            computeFloquet(periodicSystem(cs[i].scene, cs[i].fm), cell_cases::settingsOf(cs[i]));
        const Golden& g = kGolden[i];
        EXPECT_EQ(r.status, g.status) << cs[i].name;
        EXPECT_EQ(r.verdict, g.verdict) << cs[i].name;
        EXPECT_NEAR(r.logSpectralRadius, g.logSpectralRadius, 1e-13) << cs[i].name;
        EXPECT_NEAR(r.errorEstimate, g.errorEstimate, 2e-3 * g.errorEstimate) << cs[i].name;
        EXPECT_NEAR(r.monodromyError, g.monodromyError, 2e-3 * g.monodromyError) << cs[i].name;
    }
}

TEST(FloquetCell, FastPathEqualsTodaysResultsToItsErrorEstimate) {
    const auto cs = cell_cases::cases();
    for (std::size_t i = 0; i < cs.size(); ++i) {
        const PeriodicSystem sys = periodicSystem(cs[i].scene, cs[i].fm);
        const FloquetSummary fast = computeFloquetSummary(sys, cell_cases::settingsOf(cs[i]));
        const FloquetSummary ref = summaryOf(computeFloquet(sys, cell_cases::settingsOf(cs[i])));
        const Golden& g = kGolden[i];
        const double bound = relativeEstimate(fast);
        EXPECT_EQ(fast.status, g.status) << cs[i].name;
        EXPECT_TRUE(compatible(fast.verdict, g.verdict)) << cs[i].name;
        EXPECT_EQ(fast.verdict, ref.verdict) << cs[i].name;
        // ln r to the reported relative estimate (|d ln r| <= d r / r to first order).
        EXPECT_LE(std::abs(fast.logSpectralRadius - g.logSpectralRadius), bound) << cs[i].name;
        EXPECT_LE(std::abs(fast.logSpectralRadius - ref.logSpectralRadius), bound) << cs[i].name;
        EXPECT_DOUBLE_EQ(fast.floquetExponent, fast.logSpectralRadius / sys.period) << cs[i].name;
        // The estimates themselves, with the reference's Taylor sub-steps (||G|| h <= 3; the
        // default cells take longer ones, LongerSubStepsKeepTheLineWithinTheEstimates): the same
        // quantities, not a loosened bound.
        FloquetSettings three = cell_cases::settingsOf(cs[i]);
        three.maxStepNorm = 3.0;
        const FloquetSummary fast3 = computeFloquetSummary(sys, three);
        EXPECT_LE(std::abs(fast3.logSpectralRadius - g.logSpectralRadius), relativeEstimate(fast3))
            << cs[i].name;
        EXPECT_NEAR(fast3.errorEstimate, g.errorEstimate, 0.05 * g.errorEstimate) << cs[i].name;
        EXPECT_NEAR(fast3.monodromyError, g.monodromyError, 0.05 * g.monodromyError) << cs[i].name;
        // With the default sub-steps the monodromy still meets the requested tolerance.
        EXPECT_LE(fast.monodromyError, cs[i].tol) << cs[i].name;
    }
}

TEST(FloquetCell, FastPathEstimateBoundsItsActualError) {
    const auto cs = cell_cases::cases();
    FloquetSettings tight;
    tight.tol = 1e-13;
    for (const auto& c : cs) {
        const PeriodicSystem sys = periodicSystem(c.scene, c.fm);
        const FloquetSummary fast = computeFloquetSummary(sys, cell_cases::settingsOf(c));
        const FloquetResult exact = computeFloquet(sys, tight);
        const double rFast = std::exp(fast.logSpectralRadius),
                     rExact = std::exp(exact.logSpectralRadius);
        EXPECT_LE(std::abs(rFast - rExact), fast.errorEstimate + exact.errorEstimate) << c.name;
    }
}

// The cells' longer Taylor sub-steps (cellTaylorStepNorm: ||G|| h up to 8 at tol 1e-8, 6.1 at
// 1e-10, the reference's 3 from ~1e-11.5 on) along a whole chart line of the Sec. 5 preset, f_m = 1
// .. 13 in 400 cells as bench_floquet's chartLine walks it: every cell converges (status Ok), r is
// within the sum of its estimate and that of a tol-1e-13 reference with sub-steps of ||G|| h <= 1,
// and the monodromy's error estimate meets the requested tolerance in every cell. (It is up to 12x
// larger than with ||G|| h <= 3, measured: the shorter sub-steps' series stop further below tol
// because each term gains more; both stay within tol, which is what tol promises.)
TEST(FloquetCell, LongerSubStepsKeepTheLineWithinTheEstimates) {
    const Scene sec5 = presetScene("liu-parker-sec5");
    FloquetSettings exact;
    exact.tol = 1e-13;
    exact.maxStepNorm = 1.0;
    for (double tol : {1e-8, 1e-10, 1e-12}) {
        FloquetSettings st;
        st.tol = tol;
        for (int k = 0; k < 400; ++k) {
            const double fm = 1.0 + 12.0 * k / 399.0;
            const PeriodicSystem sys = periodicSystem(sec5, fm);
            const FloquetSummary fast = computeFloquetSummary(sys, st);
            const FloquetSummary ref = summaryOf(computeFloquet(sys, exact));
            ASSERT_EQ(fast.status, Status::Ok) << "tol " << tol << ", fm " << fm;
            EXPECT_LE(std::abs(std::exp(fast.logSpectralRadius) - std::exp(ref.logSpectralRadius)),
                      fast.errorEstimate + ref.errorEstimate)
                << "tol " << tol << ", fm " << fm;
            EXPECT_LE(fast.monodromyError, tol) << "tol " << tol << ", fm " << fm;
        }
    }
}

TEST(FloquetCell, WorkLimitAndOtherMethodsAsTheReference) {
    const Scene sec5 = presetScene("liu-parker-sec5");
    const PeriodicSystem slow = periodicSystem(sec5, 1e-9);
    FloquetSettings st;
    const FloquetSummary refused = computeFloquetSummary(slow, st);
    EXPECT_EQ(refused.status, Status::Failed);
    EXPECT_TRUE(std::isnan(refused.logSpectralRadius));
    EXPECT_EQ(refused.verdict, Verdict::Marginal);
    // Methods without a fast path: exactly the reference.
    st.method = Method::PeanoBaker;
    st.tol = 1e-8;
    const PeriodicSystem sys = periodicSystem(sec5, 11.4);
    const FloquetSummary pb = computeFloquetSummary(sys, st);
    const FloquetSummary ref = summaryOf(computeFloquet(sys, st));
    EXPECT_EQ(pb.logSpectralRadius, ref.logSpectralRadius);
    EXPECT_EQ(pb.errorEstimate, ref.errorEstimate);
    EXPECT_EQ(pb.verdict, ref.verdict);
}

}  // namespace
}  // namespace strutt
