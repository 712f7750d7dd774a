#pragma once
// Per-tooth-pair mesh stiffness, moment arms and sliding directions over one mesh period
// (Liu & Parker Eqs. 4-5, 13, 15-17 as corrected in MODEL-NOTES.md).
//
// Mesh phase p = t / T in [0, 1). Pair j entered contact at phase gamma - j, gamma in (-1, 1),
// and stays c periods; pair j passes the pitch point C at phase 1 - j (j = 1 at p = 0), so its
// side of C is fixed per period: approach (sgn v = +1) for j <= 0, recess (-1) for j >= 1.
// pairs[i] is j = i + floor(gamma): gamma < 0 (an approach longer than a base pitch) adds the
// pair j = -1 entering at gamma + 1 (model/mesh_pairs.h maps the 1-based pair numbers). Within
// a period there are at most three events: 0 (pitch point), gamma (entry) and
// frac(gamma + c) (exit). For c < 2, 0 <= gamma and gamma + c < 2 this is the paper's Fig. 2:
// segment 1 [0, gamma) single contact, segment 2 [gamma, c - 1 + gamma) double, segment 3
// single.

#include <vector>

#include "strutt/scene/scene.h"

namespace strutt {

/// Gear-pair geometry derived from the scene (lengths in scene units).
struct MeshGeometry {
    double r1 = 1.0;     ///< pinion base radius
    double r2 = 1.0;     ///< gear base radius
    double D = 0.0;      ///< line-of-action length (r1 + r2) tan(phi)
    double rho0 = 0.0;   ///< friction arm at the pitch point, r1 tan(phi)
    double pb = 0.0;     ///< base pitch 2 pi r1 / N1: advance of the contact per mesh period
    double eta = 0.0;    ///< r1^2 J2 / (r2^2 J1 + r1^2 J2)
    double Je = 0.0;     ///< J1 J2 / (r2^2 J1 + r1^2 J2)
    /// Lever of the friction force of a pair with arm l in the DTE equation (Eq. 12):
    /// eta l / r1 + (1 - eta)(D - l) / r2, affine in l.
    [[nodiscard]] double lever(double l) const { return eta * l / r1 + (1.0 - eta) * (D - l) / r2; }
    /// +1 for friction.moment_sign = paper (L_m of Eq. 13 as printed), -1 for physical (Eq. 2).
    double momentSign = 1.0;
    /// The friction-moment lever as it enters L_m, momentSign * lever(l) = leverConstant() +
    /// leverSlope() l. Every dynamic use of the friction moment goes through these two.
    [[nodiscard]] double leverConstant() const { return momentSign * (1.0 - eta) * D / r2; }
    [[nodiscard]] double leverSlope() const { return momentSign * (eta / r1 - (1.0 - eta) / r2); }
};
[[nodiscard]] MeshGeometry meshGeometry(const Scene& scene);

/// One tooth pair during one segment, as functions of the local phase s = p - phaseStart:
/// stiffness k(s) = k0 + k1 s (with friction bending applied), arm l(s) = l0 + l1 s.
struct PairPiece {
    bool inContact = false;
    int sign = 0;  ///< sgn of the nominal sliding velocity: -1 recess, +1 approach
    double k0 = 0.0, k1 = 0.0;
    double l0 = 0.0, l1 = 0.0;
};

struct MeshSegment {
    double phaseStart = 0.0;
    double phaseEnd = 0.0;
    std::vector<PairPiece> pairs;  ///< index = j - floor(gamma) (0 = newest)
    [[nodiscard]] double length() const { return phaseEnd - phaseStart; }
};

/// Polynomial coefficients (ascending powers of the local phase s) of the three mesh
/// functions of Eq. (13) with all Gamma_i = 1 on one segment.
struct MeshPolynomials {
    double km[3] = {0, 0, 0};   ///< sum k_i
    double Lm[3] = {0, 0, 0};   ///< mu sum lever(l_i) sgn(v_i) k_i
    double Lmu[3] = {0, 0, 0};  ///< mu sum sgn(v_i) k_i
};

struct MeshWaveform {
    std::vector<MeshSegment> segments;  ///< contiguous, covering [0, 1), none of zero length
    int pairCount = 0;  ///< ceil(gamma + c) - floor(gamma) tracked pairs (some idle)
};

/// Builds the waveform for the scene's effects: epsilon is used only when
/// effects.stiffnessVariation, beta only when effects.frictionBending. Friction does not
/// enter the stiffness except through beta. Precondition: validate(scene) is empty.
[[nodiscard]] MeshWaveform buildMeshWaveform(const Scene& scene);

/// km, Lm, Lmu of one segment (mu = 0 when the friction moment is switched off).
[[nodiscard]] MeshPolynomials meshPolynomials(const MeshSegment& segment,
                                              const MeshGeometry& geometry, double mu);

/// Pointwise evaluation for plots and the static analysis.
struct MeshSample {
    double phase = 0.0;
    double km = 0.0, Lm = 0.0, Lmu = 0.0;
    std::vector<double> k;  ///< per pair (0 out of contact)
    std::vector<double> l;  ///< per pair arm (meaningful in contact)
    std::vector<int> sign;
};
[[nodiscard]] MeshSample sampleMesh(const MeshWaveform& waveform, const MeshGeometry& geometry,
                                    double mu, double phase);

}  // namespace strutt
