// PeriodFamily (floquet/period_family.cpp): a line of systems along the period from power
// series in T prepared once. Against Meissner's equation in closed form, against the reference
// computeFloquet at tol 1e-13 on the cell cases (gear pairs, 6 and 10 states) and a whole Sec. 5
// line at three tolerances, and for what it must refuse: periods beyond its coverage, a budget
// that holds fewer pieces, and the work bound of computeFloquetSummary.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "floquet_cell_cases.h"
#include "strutt/floquet/floquet.h"
#include "strutt/floquet/period_family.h"
#include "strutt/model/model.h"
#include "strutt/scene/scene_io.h"

namespace strutt {
namespace {

/// x'' + w^2 (1 + d) x = 0 on the first half of the period, (1 - d) on the second: the unit
/// system (period 1), which the family scales to period T.
PeriodicSystem meissnerUnit(double w, double d) {
    PeriodicSystem sys;
    sys.dofs = 1;
    sys.period = 1.0;
    sys.B = Eigen::MatrixXd::Zero(1, 1);
    for (double sign : {1.0, -1.0}) {
        PolySegment seg;
        seg.h = 0.5;
        seg.A = {Eigen::MatrixXd::Constant(1, 1, w * w * (1.0 + sign * d))};
        sys.segments.push_back(seg);
    }
    return sys;
}

/// ln r of Meissner's equation at period T: the trace of the product of the two rotations,
/// tr = 2 c1 c2 - (w1 / w2 + w2 / w1) s1 s2, det = 1.
double meissnerLogRadius(double w, double d, double T) {
    const double w1 = w * std::sqrt(1.0 + d), w2 = w * std::sqrt(1.0 - d);
    const double a1 = w1 * T / 2.0, a2 = w2 * T / 2.0;
    const double tr = 2.0 * std::cos(a1) * std::cos(a2) - (w1 / w2 + w2 / w1) * std::sin(a1) * std::sin(a2);
    if (std::abs(tr) <= 2.0) return 0.0;
    return std::log((std::abs(tr) + std::sqrt(tr * tr - 4.0)) / 2.0);
}

TEST(PeriodFamily, MeissnerAgreesWithTheClosedFormWithinItsEstimate) {
    const double w = 2.0 * std::numbers::pi, d = 0.3;
    FloquetSettings st;
    st.tol = 1e-10;
    const PeriodFamily family(meissnerUnit(w, d), 2.5, st);
    ASSERT_EQ(family.coveredPeriod(), 2.5);
    int unstable = 0;
    for (int i = 0; i < 200; ++i) {
        const double T = 0.05 + 2.45 * i / 199.0;  // through the tongues at T = 1/2, 1, 3/2, 2
        const auto r = family.summary(T);
        ASSERT_TRUE(r.has_value()) << "T " << T;
        ASSERT_EQ(r->status, Status::Ok) << "T " << T;
        const double exact = meissnerLogRadius(w, d, T);
        const double rel = r->errorEstimate / std::exp(r->logSpectralRadius);
        // On the unit circle the pair is a conservative system's: r = 1 to rounding.
        EXPECT_LE(std::abs(r->logSpectralRadius - exact), rel + 1e-14) << "T " << T;
        EXPECT_LE(rel, 1e-8) << "T " << T;
        if (exact > 1e-3) {
            ++unstable;
            EXPECT_EQ(r->verdict, Verdict::Unstable) << "T " << T;
        }
    }
    EXPECT_EQ(unstable, 23);  // the closed form's count: the axis crosses the tongues at T = 1/2 .. 2
}

/// |ln r - ln r_ref| within both estimates, against computeFloquet at tol 1e-13 (sub-steps of
/// ||G|| h <= 1).
void expectWithinEstimates(const FloquetSummary& r, const PeriodicSystem& sys, double tol, const std::string& what) {
    FloquetSettings ref;
    ref.tol = 1e-13;
    ref.maxStepNorm = 1.0;  // as FloquetCell.LongerSubStepsKeepTheLineWithinTheEstimates
    const FloquetResult x = computeFloquet(sys, ref);
    // (The reference's own status may be not_converged: its estimate a little above 1e-13.)
    ASSERT_EQ(r.status, Status::Ok) << what;
    const double e = r.errorEstimate / std::exp(r.logSpectralRadius);
    const double eRef = x.errorEstimate / std::exp(x.logSpectralRadius);
    EXPECT_LE(std::abs(r.logSpectralRadius - x.logSpectralRadius), e + eRef) << what;
    EXPECT_LE(r.monodromyError, tol) << what;
    if (r.verdict != Verdict::Marginal && x.verdict != Verdict::Marginal) {
        EXPECT_EQ(r.verdict, x.verdict) << what;
    }
    // The pair indicator is a smooth function of the multipliers: equal to their accuracy.
    if (std::isfinite(r.pairIndicator) && std::isfinite(x.logSpectralRadius)) {
        EXPECT_NEAR(r.pairIndicator, summaryOf(x).pairIndicator, 1e-6) << what;
    }
}

TEST(PeriodFamily, GearCellsAgreeWithTheReferenceWithinTheEstimates) {
    int checked = 0;
    for (const cell_cases::Case& c : cell_cases::cases()) {
        if (c.scene.model != ModelKind::GearPair || c.fm > 100.0) continue;  // lines along fm in 1 .. 13
        const GearPairModel model(c.scene);
        const FloquetSettings st = cell_cases::settingsOf(c);
        const PeriodFamily family(model.periodicSystem(1.0, model.defaultBlock()), 1.0, st);
        ASSERT_EQ(family.coveredPeriod(), 1.0) << c.name;
        const auto r = family.summary(1.0 / c.fm);
        ASSERT_TRUE(r.has_value()) << c.name;
        expectWithinEstimates(*r, model.periodicSystem(c.fm, model.defaultBlock()), c.tol, c.name);
        ++checked;
    }
    EXPECT_EQ(checked, 32);
}

TEST(PeriodFamily, ASecFiveLineAgreesWithTheReferenceAtThreeTolerances) {
    const GearPairModel model(presetScene("liu-parker-sec5"));
    for (double tol : {1e-8, 1e-10, 1e-12}) {
        FloquetSettings st;
        st.tol = tol;
        const PeriodFamily family(model.periodicSystem(1.0, model.defaultBlock()), 1.0, st);
        EXPECT_LE(family.pieces(), PeriodFamily::maxPieces());
        for (int i = 0; i < 40; ++i) {
            const double fm = 1.0 + 12.0 * i / 39.0;
            const auto r = family.summary(1.0 / fm);
            ASSERT_TRUE(r.has_value()) << "tol " << tol << " fm " << fm;
            expectWithinEstimates(*r, model.periodicSystem(fm, model.defaultBlock()), tol,
                                  "tol " + std::to_string(tol) + " fm " + std::to_string(fm));
        }
    }
}

// Seeded random variants of the Sec. 5 preset: epsilon to 0.6, mu to 0.15, contact ratios
// 1.05 .. 2.95, damping off in some and the 10-state block in others, lines from fm_min =
// 0.01 .. 3 (periods up to 100, beyond the 96 pieces' reach: those cells are the caller's) at
// tol 1e-8, 1e-10 and 1e-12. Every answer within both estimates of the reference.
TEST(PeriodFamily, RandomLinesAgreeWithTheReferenceWithinTheEstimates) {
    const Scene sec5 = presetScene("liu-parker-sec5");
    std::mt19937 random(20261225);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int answered = 0;
    for (int k = 0; k < 40; ++k) {
        Scene s = sec5;
        s.mesh.epsilon = 0.6 * u(random);
        s.friction.mu = 0.15 * u(random);
        s.friction.beta = s.friction.mu * u(random);
        s.mesh.contactRatio = 1.05 + 1.9 * u(random);
        s.mesh.gamma = 0.9 * u(random);
        s.damping.zeta = 0.05 * u(random);
        s.effects.translations = k % 5 == 0;
        s.effects.damping = k % 7 != 0;
        const double fmMin = std::pow(10.0, -2.0 + 2.5 * u(random));
        FloquetSettings st;
        st.tol = k % 3 == 0 ? 1e-8 : k % 3 == 1 ? 1e-10 : 1e-12;
        const GearPairModel model(s);
        const PeriodFamily family(model.periodicSystem(1.0, model.defaultBlock()), 1.0 / fmMin, st);
        for (int i = 0; i < 5; ++i) {
            const double fm = fmMin + (14.0 - fmMin) * u(random);
            const auto r = family.summary(1.0 / fm);
            if (!r) {
                EXPECT_GT(1.0 / fm, 0.5 * family.coveredPeriod()) << "scene " << k << " fm " << fm;
                continue;
            }
            ++answered;
            expectWithinEstimates(*r, model.periodicSystem(fm, model.defaultBlock()), st.tol,
                                  "scene " + std::to_string(k) + " fm " + std::to_string(fm));
        }
    }
    EXPECT_GE(answered, 190);
}

// Stiff bearings (k x 1e4, docs/hard-cases.md): the balancing scale grows ~100x, so 96 pieces
// cover only fm >= ~1.9 of the line; within that, the answers agree with the Runge-Kutta
// reference (ARKODE, independent of the series) within both estimates, with status ok.
TEST(PeriodFamily, StiffBearingsAgreeWithTheRungeKuttaReference) {
    Scene s = presetScene("liu-parker-sec5");
    for (GearBody* b : {&s.pinion, &s.gear}) {
        b->kx *= 1e4;
        b->ky *= 1e4;
    }
    const GearPairModel model(s);
    FloquetSettings st;
    st.tol = 1e-8;
    const PeriodFamily family(model.periodicSystem(1.0, model.defaultBlock()), 1.0, st);
    EXPECT_EQ(family.pieces(), PeriodFamily::maxPieces());
    EXPECT_LT(family.coveredPeriod(), 1.0);
    EXPECT_GT(family.coveredPeriod(), 0.25);
    FloquetSettings ref;
    ref.method = Method::Reference;
    ref.tol = 1e-10;
    for (double fm : {4.0, 7.0, 11.4}) {
        const auto r = family.summary(1.0 / fm);
        ASSERT_TRUE(r.has_value()) << "fm " << fm;
        ASSERT_EQ(r->status, Status::Ok) << "fm " << fm;
        const FloquetResult x = computeFloquet(model.periodicSystem(fm, model.defaultBlock()), ref);
        const double e = r->errorEstimate / std::exp(r->logSpectralRadius) + x.errorEstimate / std::exp(x.logSpectralRadius);
        EXPECT_LE(std::abs(r->logSpectralRadius - x.logSpectralRadius), e) << "fm " << fm;
        EXPECT_LE(r->monodromyError, st.tol) << "fm " << fm;
    }
}

TEST(PeriodFamily, AnswersOnlyWithinWhatItCovers) {
    const GearPairModel model(presetScene("liu-parker-sec5"));
    const PeriodicSystem unit = model.periodicSystem(1.0, model.defaultBlock());
    FloquetSettings st;
    st.tol = 1e-8;
    const PeriodFamily family(unit, 0.5, st);
    EXPECT_EQ(family.coveredPeriod(), 0.5);
    EXPECT_TRUE(family.summary(0.5).has_value());
    EXPECT_FALSE(family.summary(0.5 * (1.0 + 1e-12)).has_value());
    EXPECT_FALSE(family.summary(0.0).has_value());
    EXPECT_FALSE(family.summary(std::nan("")).has_value());

    // A long period needs more pieces than the cap: the family covers less, up to the cap.
    const PeriodFamily slow(unit, 1e3, st);
    EXPECT_GT(slow.coveredPeriod(), 0.0);
    EXPECT_LT(slow.coveredPeriod(), 1e3);
    EXPECT_LE(slow.pieces(), PeriodFamily::maxPieces());
    ASSERT_TRUE(slow.summary(slow.coveredPeriod()).has_value());
    EXPECT_FALSE(slow.summary(2.0 * slow.coveredPeriod()).has_value());

    // A budget that holds one piece per segment covers less than the whole line.
    const PeriodFamily small(unit, 1.0, st, 3 * 65 * (36 * 8 + 24));
    EXPECT_LE(small.pieces(), 3);
    EXPECT_LT(small.coveredPeriod(), 1.0);
    EXPECT_LE(small.bytes(), std::size_t{3 * 65 * (36 * 8 + 24)});
    // ... and none below that.
    EXPECT_EQ(PeriodFamily(unit, 1.0, st, 1000).coveredPeriod(), 0.0);

    // Other methods get no family.
    FloquetSettings hsu = st;
    hsu.method = Method::Hsu;
    EXPECT_EQ(PeriodFamily(unit, 1.0, hsu).coveredPeriod(), 0.0);
}

TEST(PeriodFamily, RefusesWhatTheCellsFastPathRefuses) {
    const GearPairModel model(presetScene("liu-parker-sec5"));
    FloquetSettings st;
    st.tol = 1e-8;
    st.maxSteps = 5;  // below the work of a period at fm = 1
    const PeriodFamily family(model.periodicSystem(1.0, model.defaultBlock()), 1.0, st);
    const auto r = family.summary(1.0);
    ASSERT_TRUE(r.has_value());
    const FloquetSummary ref = computeFloquetSummary(model.periodicSystem(1.0, model.defaultBlock()), st);
    EXPECT_EQ(ref.status, Status::Failed);
    EXPECT_EQ(r->status, Status::Failed);
}

}  // namespace
}  // namespace strutt
