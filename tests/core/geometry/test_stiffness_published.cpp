// The potential-energy tooth compliances against published closed forms (issue #12, "Potential
// energy: the stiffness curve against a published figure or table").
//
// No published table or figure with every input (m, z, alpha, x, h_a*, h_f*, rho_fP, b, E, nu,
// bore) AND its stiffness values could be found in the reachable sources (docs/model.md,
// "Potential energy against published values", lists the searches). What is checked instead is
// the published FORM of the potential-energy integrals: the angle-parametrised integrands of
// Tian (2004) -- X. Tian, "Dynamic simulation for system response of gearbox including localized
// gear faults", M.Sc. thesis, University of Alberta, 2004 (restated by Wu, Zuo & Parey, J. Sound
// Vib. 317 (2008) 608-624) -- for the involute part of the tooth, and the closed-form uniform
// (Timoshenko) cantilever for the straight part between the root and the base circle that Chen &
// Shao (2011) and Wan et al. (2014) add when r_f < r_b. Both are evaluated here independently of
// core/src/geometry/stiffness.cpp (another variable, another quadrature, the tooth geometry from
// the involute's own parametrisation, not from halfThicknessAngle), on Tian's gear pair:
// z 19/48, m 3.2 mm, alpha 20 deg, x = 0, b 16 mm, E 206.8 GPa, nu 0.3 (Tian 2004; Wu et al.
// 2008 Table 1). The pinion (z 19) has its root circle below the base circle (straight part),
// the gear (z 48) above it (the involute is clamped at r_f: Tian's integral up to r_f).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "strutt/geometry/stiffness.h"

using namespace strutt::geometry;

namespace {

constexpr double kPi = std::numbers::pi;

SpurPairDesign tianPair() {
    SpurPairDesign d;
    d.module = 3.2e-3;
    d.teeth = {19, 48};
    d.pressureAngleDeg = 20.0;
    d.faceWidth = 16e-3;
    d.material.youngsModulus = 2.068e11;
    d.material.poissonRatio = 0.3;
    return d;
}

struct Parts {
    double bending = 0, shear = 0, axial = 0;
};

/// Tian (2004) in the angle alpha of the involute point (alpha = theta - alpha_r: the section at
/// pressure angle alpha_r has tan alpha_r = alpha2 - alpha, half thickness
/// h = r_b [sin alpha + (alpha2 - alpha) cos alpha], and dx = r_b (alpha2 - alpha) cos alpha
/// dalpha along the centre line), loaded at alpha = -alpha1:
///   1/k_b = int 3 {1 + cos a1 [(a2 - a) sin a - cos a]}^2 (a2 - a) cos a / (2 E b [sin a + (a2 - a) cos a]^3)
///   1/k_s = int 1.2 (1 + nu) (a2 - a) cos a cos^2 a1 / (E b [sin a + (a2 - a) cos a])
///   1/k_a = int (a2 - a) cos a sin^2 a1 / (2 E b [sin a + (a2 - a) cos a])
/// from -alpha1 to `upper` (alpha2 at the base circle, less where the root circle is above it).
/// Composite Simpson, 4000 intervals: the integrands are smooth, the error ~ h^4 is < 1e-13.
Parts tianInvolute(double a1, double a2, double upper, double E, double nu, double b) {
    const auto f = [&](double a) {
        const double w = (a2 - a) * std::cos(a);
        const double den = std::sin(a) + (a2 - a) * std::cos(a);
        const double m = 1.0 + std::cos(a1) * ((a2 - a) * std::sin(a) - std::cos(a));
        return Parts{3.0 * m * m * w / (2.0 * E * b * den * den * den),
                     1.2 * (1.0 + nu) * w * std::cos(a1) * std::cos(a1) / (E * b * den),
                     w * std::sin(a1) * std::sin(a1) / (2.0 * E * b * den)};
    };
    constexpr int n = 4000;
    const double lo = -a1, h = (upper - lo) / n;
    Parts sum;
    for (int k = 0; k <= n; ++k) {
        const double wk = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
        const Parts v = f(lo + k * h);
        sum.bending += wk * v.bending;
        sum.shear += wk * v.shear;
        sum.axial += wk * v.axial;
    }
    return {sum.bending * h / 3.0, sum.shear * h / 3.0, sum.axial * h / 3.0};
}

/// A uniform cantilever of thickness 2 h_b from y0 (clamped) to y1, loaded at (y_c, h_c) with
/// load angle a1 to the transverse axis (M = F [cos a1 (y_c - y) - sin a1 h_c]), in closed form:
/// 1/k_b = [(cos a1 u1 - sin a1 h_c)^3 - (cos a1 u0 - sin a1 h_c)^3] / (3 cos a1 E I), u = y_c - y,
/// 1/k_s = 1.2 cos^2 a1 L / (G A), 1/k_a = sin^2 a1 L / (E A), L = y1 - y0, A = 2 h_b b,
/// I = (2 h_b)^3 b / 12 (Euler-Bernoulli bending plus Timoshenko shear with kappa = 1/1.2).
Parts uniformCantilever(double y0, double y1, double hb, double yc, double hc, double a1, double E,
                        double nu, double b) {
    const double ca = std::cos(a1), sa = std::sin(a1);
    const double A = 2.0 * hb * b, I = 2.0 * hb * hb * hb * b / 3.0;
    const double G = E / (2.0 * (1.0 + nu));
    const double m1 = ca * (yc - y0) - sa * hc, m0 = ca * (yc - y1) - sa * hc;
    return {(m1 * m1 * m1 - m0 * m0 * m0) / (3.0 * ca * E * I), 1.2 * ca * ca * (y1 - y0) / (G * A),
            sa * sa * (y1 - y0) / (E * A)};
}

/// The tooth of gear i loaded at s, from Tian's parametrisation alone: alpha2 = pi/(2z) + inv
/// alpha (x = 0), alpha1 = rho/r_b - alpha2 (rho: the contact point's distance from the tangent
/// point T_i), y_c = r_b [cos a1 + (a1 + a2) sin a1], h_c = r_b [(a1 + a2) cos a1 - sin a1].
Parts independentTooth(const SpurPairDesign& d, const SpurPairGeometry& g, int i, double s) {
    const auto u = static_cast<std::size_t>(i);
    const double E = d.material.youngsModulus, nu = d.material.poissonRatio, b = d.faceWidth;
    const double alpha = d.pressureAngleDeg * kPi / 180.0;
    const double z = d.teeth[u];
    const double rb = 0.5 * d.module * z * std::cos(alpha);
    const double rf = 0.5 * d.module * z - 1.25 * d.module;
    const double a2 = kPi / (2.0 * z) + std::tan(alpha) - alpha;
    const double rho = i == 0 ? g.rho1(s) : g.rho2(s);
    const double a1 = rho / rb - a2;
    Parts p;
    if (rf < rb) {
        p = tianInvolute(a1, a2, a2, E, nu, b);
        const double yc = rb * (std::cos(a1) + (a1 + a2) * std::sin(a1));
        const double hc = rb * ((a1 + a2) * std::cos(a1) - std::sin(a1));
        const double hb = rb * std::sin(a2), yb = rb * std::cos(a2);
        const double yRoot = std::sqrt(rf * rf - hb * hb);
        const Parts straight = uniformCantilever(yRoot, yb, hb, yc, hc, a1, E, nu, b);
        p.bending += straight.bending;
        p.shear += straight.shear;
        p.axial += straight.axial;
    } else {
        // The root circle's point of the involute: tan alpha_r = sqrt(r_f^2 - r_b^2) / r_b.
        const double upper = a2 - std::sqrt(rf * rf - rb * rb) / rb;
        p = tianInvolute(a1, a2, upper, E, nu, b);
    }
    return p;
}

/// Sainsot, Velex & Duverger (2004), Eq. (8) with the coefficients of their Table 1 (as reprinted
/// by Chen & Shao 2011, Table 1, and Ma et al. 2015), written out here once more, from Tian's
/// parametrisation of the tooth: theta_f the half tooth angle at the root circle, S_f = 2 r_f
/// theta_f, u_f the distance from the root section (y = r_f cos theta_f) to where the load line
/// cuts the centre line (y = y_c - h_c tan a1), h_f = r_f / r_int with the default bore r_f / 2.
double sainsotFoundation(const SpurPairDesign& d, const SpurPairGeometry& g, int i, double s) {
    const auto u = static_cast<std::size_t>(i);
    const double E = d.material.youngsModulus, b = d.faceWidth;
    const double alpha = d.pressureAngleDeg * kPi / 180.0;
    const double z = d.teeth[u];
    const double rb = 0.5 * d.module * z * std::cos(alpha);
    const double rf = 0.5 * d.module * z - 1.25 * d.module;
    const double a2 = kPi / (2.0 * z) + std::tan(alpha) - alpha;
    const double a1 = (i == 0 ? g.rho1(s) : g.rho2(s)) / rb - a2;
    const double yc = rb * (std::cos(a1) + (a1 + a2) * std::sin(a1));
    const double hc = rb * ((a1 + a2) * std::cos(a1) - std::sin(a1));
    // Below the base circle the flank is radial-parallel (half thickness r_b sin a2); above it the
    // involute's half angle at r_f is a2 - inv(alpha_f), cos alpha_f = r_b / r_f.
    double thetaF;
    if (rf < rb) {
        thetaF = std::asin(rb * std::sin(a2) / rf);
    } else {
        const double af = std::acos(rb / rf);
        thetaF = a2 - (std::tan(af) - af);
    }
    const double Sf = 2.0 * rf * thetaF;
    const double uf = yc - hc * std::tan(a1) - rf * std::cos(thetaF);
    const double hf = 2.0;  // r_f / (r_f / 2)
    struct Row {
        double A, B, C, D, E, F;
    };
    const auto X = [&](Row r) {
        return r.A / (thetaF * thetaF) + r.B * hf * hf + r.C * hf / thetaF + r.D / thetaF + r.E * hf + r.F;
    };
    const double L = X({-5.574e-5, -1.9986e-3, -2.3015e-4, 4.7702e-3, 0.0271, 6.8045});
    const double M = X({60.111e-5, 28.100e-3, -83.431e-4, -9.9256e-3, 0.1624, 0.9086});
    const double P = X({-50.952e-5, 185.50e-3, 0.0538e-4, 53.300e-3, 0.2895, 0.9236});
    const double Q = X({-6.2042e-5, 9.0889e-3, -4.0964e-4, 7.8297e-3, -0.1472, 0.6904});
    const double q = uf / Sf, t = std::tan(a1);
    return std::cos(a1) * std::cos(a1) / (E * b) * (L * q * q + M * q + P * (1.0 + Q * t * t));
}

}  // namespace

TEST(PotentialEnergyPublished, TianPairGeometryIsTheStandardOne) {
    const auto d = tianPair();
    const auto g = spurGeometry(d);
    ASSERT_TRUE(g.errors.empty());
    const double alpha = 20.0 * kPi / 180.0;
    // r_b = m z cos(alpha) / 2, r_f = m (z/2 - 1.25): the pinion's root circle is below its base
    // circle (26.400 < 28.567 mm), the gear's above (72.800 > 72.169 mm).
    EXPECT_NEAR(g.baseRadius[0], 28.566656e-3, 1e-9);  // 30.4 mm cos 20 deg
    EXPECT_NEAR(g.baseRadius[1], 72.168393e-3, 1e-9);  // 76.8 mm cos 20 deg
    EXPECT_NEAR(g.rootRadius[0], 26.4e-3, 1e-12);
    EXPECT_NEAR(g.rootRadius[1], 72.8e-3, 1e-12);
    // Tian's alpha2, the half tooth angle on the base circle, pi/(2z) + inv(alpha) for x = 0.
    for (int i : {0, 1}) {
        const double z = d.teeth[static_cast<std::size_t>(i)];
        EXPECT_NEAR(halfThicknessAngle(d, g, i, g.baseRadius[static_cast<std::size_t>(i)]),
                    kPi / (2.0 * z) + std::tan(alpha) - alpha, 1e-14);
    }
}

// Each component of each tooth along the whole path of contact, against Tian's integrals (plus
// the straight part in closed form for the pinion) and Sainsot's foundation. Both sides are quadratures converged far below
// the tolerance (the product's Gauss-Legendre at 64 panels to ~1e-12, see
// PotentialEnergyStiffness.ConvergesInTheIntegrationResolution; Simpson here to < 1e-13), so 1e-9
// is the agreement of two exact evaluations of the same published integrals, not a fit.
TEST(PotentialEnergyPublished, ToothCompliancesEqualTianAndSainsotAlongThePath) {
    const auto d = tianPair();
    const auto g = spurGeometry(d);
    ASSERT_TRUE(g.errors.empty());
    for (int k = 0; k <= 8; ++k) {
        const double s = g.path.A + (g.path.E - g.path.A) * k / 8.0;
        for (int i : {0, 1}) {
            const ToothCompliance c = toothCompliance(d, g, i, s, 64);
            const Parts t = independentTooth(d, g, i, s);
            EXPECT_NEAR(c.bending, t.bending, 1e-9 * t.bending) << "gear " << i << ", s = " << s;
            EXPECT_NEAR(c.shear, t.shear, 1e-9 * t.shear) << "gear " << i << ", s = " << s;
            EXPECT_NEAR(c.axial, t.axial, 1e-9 * t.axial) << "gear " << i << ", s = " << s;
            // The foundation: closed forms on both sides, 1e-12 is round-off.
            const double kf = sainsotFoundation(d, g, i, s);
            EXPECT_NEAR(c.foundation, kf, 1e-12 * kf) << "gear " << i << ", s = " << s;
        }
    }
}

// The pair stiffness is the series connection of Hertz (Yang & Lin 1987: k_h = pi E b /
// (4 (1 - nu^2)), independent of the contact point) and the two teeth.
TEST(PotentialEnergyPublished, PairIsHertzInSeriesWithBothTeeth) {
    const auto d = tianPair();
    const auto g = spurGeometry(d);
    const double kh = kPi * 2.068e11 * 16e-3 / (4.0 * (1.0 - 0.09));
    EXPECT_NEAR(hertzStiffness(d), kh, 1e-15 * kh);
    EXPECT_NEAR(kh, 2.85574e9, 1e4);  // 2.855e9 N/m: Hertz is ~ 5-8 % of the pair's compliance
    for (double s : {g.path.A, 0.0, g.path.E}) {
        const double compliance = 1.0 / kh + toothCompliance(d, g, 0, s, 32).total() +
                                  toothCompliance(d, g, 1, s, 32).total();
        EXPECT_NEAR(pairStiffness(d, g, s, 32), 1.0 / compliance, 1e-14 / compliance) << "s = " << s;
    }
}
