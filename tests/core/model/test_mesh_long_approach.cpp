// Mesh waveform for an approach longer than one base pitch (entry phase gamma < 0, issue #12):
// the pair j = -1 entering at gamma + 1, sliding directions from the contact point's side of
// the pitch point, continuity through gamma = 0, and the pair numbering of the pieces.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "model/mesh_pairs.h"
#include "response/contact_levels.h"
#include "strutt/model/mesh.h"
#include "strutt/model/static_analysis.h"
#include "strutt/scene/scene_io.h"

namespace strutt {
namespace {

Scene withMesh(double gamma, double c, BendingForm form = BendingForm::Paper) {
    Scene s = presetScene("liu-parker-sec5");
    s.mesh.gamma = gamma;
    s.mesh.contactRatio = c;
    s.mesh.bendingForm = form;
    return s;
}

TEST(MeshLongApproach, PairRangeIsFloorGammaToCeilGammaPlusCMinusOne) {
    // Pairs j with entry gamma - j < 1 and exit gamma - j + c > 0.
    EXPECT_EQ(buildMeshWaveform(withMesh(-0.2, 1.9)).pairCount, 3);  // j = -1, 0, 1
    EXPECT_EQ(buildMeshWaveform(withMesh(-0.2, 2.4)).pairCount, 4);  // j = -1 .. 2
    EXPECT_EQ(buildMeshWaveform(withMesh(-0.7, 1.3)).pairCount, 2);  // j = -1, 0: no recess
    EXPECT_EQ(buildMeshWaveform(withMesh(0.3, 1.9)).pairCount, 3);   // j = 0, 1, 2
    EXPECT_EQ(trackedPairCount(withMesh(-0.2, 2.4).mesh), 4);
    EXPECT_EQ(trackedPairCount(withMesh(-0.7, 1.3).mesh), 2);
}

TEST(MeshLongApproach, SignIsTheContactPointsSideOfThePitchPoint) {
    // sgn v = +1 (approach) exactly when the contact point lies before C: l < rho0 = T1 C.
    for (double gamma : {-0.7, -0.2, 0.0, 0.3}) {
        for (double c : {1.3, 1.9, 2.4}) {
            const Scene s = withMesh(gamma, c);
            const MeshGeometry g = meshGeometry(s);
            const MeshWaveform w = buildMeshWaveform(s);
            const int first = static_cast<int>(std::floor(gamma));
            for (const auto& seg : w.segments) {
                for (std::size_t i = 0; i < seg.pairs.size(); ++i) {
                    const PairPiece& p = seg.pairs[i];
                    // Arm of pair j = i + floor(gamma): rho0 + p_b (p + j - 1).
                    const double j = static_cast<double>(static_cast<int>(i) + first);
                    EXPECT_NEAR(p.l0, g.rho0 + g.pb * (seg.phaseStart + j - 1.0), 1e-14);
                    EXPECT_EQ(p.l1, g.pb);
                    if (!p.inContact) continue;
                    const double lMid = p.l0 + p.l1 * 0.5 * seg.length();
                    EXPECT_EQ(p.sign, g.rho0 - lMid > 0 ? +1 : -1)
                        << "gamma " << gamma << " c " << c << " piece " << i;
                }
            }
        }
    }
}

TEST(MeshLongApproach, ShiftingTheEntryByAPeriodKeepsKmAndFlipsOnePairsSign) {
    // gamma and gamma + 1 enter the same pairs at the same phases (piece i of both enters at
    // gamma + 1 - i), so the frictionless stiffness is the same; the contact points of the gamma
    // waveform lie one base pitch earlier on the line of action, so piece 1 (at C at phase 1 for
    // gamma, at phase 0 for gamma + 1) approaches instead of receding, and every arm is p_b
    // shorter. By hand: with lever(l) = c0 + c1 l and signs s (gamma), s' (gamma + 1),
    //   Lmu - Lmu' = mu sum (s_i - s'_i) k_i = 2 mu k_1,
    //   Lm - Lm' = mu sum k_i [(s_i - s'_i)(c0 + c1 l'_i) - s_i c1 p_b].
    for (double gamma : {-0.7, -0.2, -0.05}) {
        for (double c : {1.3, 1.9, 2.4}) {
            for (auto form : {BendingForm::Paper, BendingForm::PerPair}) {
                Scene a = withMesh(gamma, c, form), b = withMesh(gamma + 1.0, c, form);
                a.friction.beta = b.friction.beta = 0.0;  // frictionless stiffness
                const double mu = a.friction.mu;
                const MeshGeometry g = meshGeometry(a);
                const MeshWaveform wa = buildMeshWaveform(a), wb = buildMeshWaveform(b);
                // ceil(gamma + c) + 1 pieces both: j = -1 .. and j = 0 .. ceil(gamma + 1 + c) - 1.
                ASSERT_EQ(wa.pairCount, wb.pairCount) << gamma << " " << c;
                const double c0 = g.leverConstant(), c1 = g.leverSlope();
                const double kb = a.mesh.kMean;
                for (double ph = 0.0037; ph < 1.0; ph += 0.0193) {
                    const MeshSample sa = sampleMesh(wa, g, mu, ph), sb = sampleMesh(wb, g, mu, ph);
                    EXPECT_NEAR(sa.km, sb.km, 1e-12 * kb) << gamma << " " << c << " " << ph;
                    double dLmu = 0.0, dLm = 0.0;
                    for (std::size_t i = 0; i < sb.k.size(); ++i) {
                        ASSERT_NEAR(sa.k[i], sb.k[i], 1e-12 * kb);  // the same piece numbering
                        EXPECT_NEAR(sa.l[i], sb.l[i] - g.pb, 1e-14);
                        const int s = i <= 1 ? +1 : -1, sp = i == 0 ? +1 : -1;
                        EXPECT_EQ(sa.sign[i], s);
                        EXPECT_EQ(sb.sign[i], sp);
                        dLmu += mu * (s - sp) * sb.k[i];
                        dLm += mu * sb.k[i] * ((s - sp) * (c0 + c1 * sb.l[i]) - s * c1 * g.pb);
                    }
                    EXPECT_NEAR(dLmu, 2.0 * mu * sb.k[1], 1e-15 * kb);
                    EXPECT_NEAR(sa.Lmu - sb.Lmu, dLmu, 1e-12 * kb)
                        << gamma << " " << c << " " << ph;
                    EXPECT_NEAR(sa.Lm - sb.Lm, dLm, 1e-12 * kb) << gamma << " " << c << " " << ph;
                }
            }
        }
    }
}

TEST(MeshLongApproach, ContinuousInGammaThroughZero) {
    // At gamma -> 0- the pair j = -1 enters at phase 1-: it carries nothing in the limit, and
    // the pairs j >= 0 are those of gamma = 0 with the same arms and signs.
    for (double c : {1.3, 1.5, 1.9, 2.0, 2.4}) {
        for (auto form : {BendingForm::Paper, BendingForm::PerPair}) {
            const Scene a = withMesh(-1e-9, c, form), b = withMesh(0.0, c, form);
            const MeshGeometry g = meshGeometry(a);
            const MeshWaveform wa = buildMeshWaveform(a), wb = buildMeshWaveform(b);
            for (double ph = 0.0011; ph < 0.999; ph += 0.0173) {
                const MeshSample sa = sampleMesh(wa, g, 0.1, ph), sb = sampleMesh(wb, g, 0.1, ph);
                const double kb = a.mesh.kMean;
                EXPECT_NEAR(sa.km, sb.km, 1e-6 * kb) << c << " " << ph;
                EXPECT_NEAR(sa.Lm, sb.Lm, 1e-6 * kb) << c << " " << ph;
                EXPECT_NEAR(sa.Lmu, sb.Lmu, 1e-6 * kb) << c << " " << ph;
                // Piece i + 1 of gamma = -1e-9 is piece i of gamma = 0 (both trailing index i).
                ASSERT_EQ(sa.k.size(), sb.k.size() + 1);
                EXPECT_EQ(sa.k[0], 0.0);
                for (std::size_t i = 0; i < sb.k.size(); ++i) {
                    EXPECT_NEAR(sa.k[i + 1], sb.k[i], 1e-6 * kb);
                    EXPECT_EQ(sa.sign[i + 1], sb.sign[i]);
                }
            }
        }
    }
}

TEST(MeshLongApproach, EveryPairIsContinuousAcrossThePeriodBoundary) {
    // Piece i at phase 1- is the physical pair of piece i + 1 at phase 0+ (one base pitch on).
    // Only the pair passing C (j = 0 at 1-, j = 1 at 0+) may jump, from approach to recess,
    // k (1 + beta) -> k (1 - beta) (the friction reversal of Fig. 3): always in the per-pair
    // form; in the paper form only when it is a single or a middle pair (both forms take the
    // instantaneous sign there), never as the newest or oldest pair of a load exchange, whose
    // factors the paper form fixes per contact interval.
    for (double gamma : {-0.7, -0.2, -0.05, 0.3}) {
        for (double c : {1.3, 1.9, 2.4}) {
            for (auto form : {BendingForm::Paper, BendingForm::PerPair}) {
                const Scene s = withMesh(gamma, c, form);
                const MeshGeometry g = meshGeometry(s);
                const MeshWaveform w = buildMeshWaveform(s);
                const double beta = s.friction.beta, kb = s.mesh.kMean;
                const auto& last = w.segments.back();
                const MeshSample a = sampleMesh(w, g, 0.1, 0.0);
                std::vector<std::size_t> inContact;
                for (std::size_t i = 0; i < last.pairs.size(); ++i)
                    if (last.pairs[i].inContact) inContact.push_back(i);
                for (std::size_t i = 0; i + 1 < last.pairs.size(); ++i) {
                    const PairPiece& p = last.pairs[i];
                    const double end = p.inContact ? p.k0 + p.k1 * last.length() : 0.0;
                    const int j = static_cast<int>(i) + static_cast<int>(std::floor(gamma));
                    const bool exchanging = inContact.size() >= 2 &&
                                            (i == inContact.front() || i == inContact.back());
                    const bool switches = form == BendingForm::PerPair || !exchanging;
                    const double jump =
                        j == 0 && end > 0.0 && switches ? (1.0 - beta) / (1.0 + beta) : 1.0;
                    EXPECT_NEAR(a.k[i + 1], end * jump, 1e-9 * kb)
                        << "gamma " << gamma << " c " << c << " piece " << i;
                }
            }
        }
    }
}

TEST(MeshLongApproach, PairNumbersOfThePieces) {
    // docs/model.md "Tooth surface deviation": pair 1 = j = 1, pair 2 = j = 0, then j = 2, 3,
    // then j = -1; piece i is j = i + floor(gamma).
    using detail::trailingIndicesByPairNumber;
    EXPECT_EQ(trailingIndicesByPairNumber(0, 2), (std::vector<int>{1, 0}));
    EXPECT_EQ(trailingIndicesByPairNumber(0, 3), (std::vector<int>{1, 0, 2}));
    EXPECT_EQ(trailingIndicesByPairNumber(0, 4), (std::vector<int>{1, 0, 2, 3}));
    EXPECT_EQ(trailingIndicesByPairNumber(-1, 3), (std::vector<int>{1, 0, -1}));
    EXPECT_EQ(trailingIndicesByPairNumber(-1, 4), (std::vector<int>{1, 0, 2, -1}));
    EXPECT_EQ(trailingIndicesByPairNumber(-1, 2), (std::vector<int>{0, -1}));  // no pair in recess
    // The surface deviations follow: g_4 on the pair j = -1 (piece 0) for gamma < 0, c = 2.4.
    Scene s = withMesh(-0.2, 2.4);
    s.mesh.surfaceDeviation = {1e-3, 2e-3, 3e-3, 4e-3};
    ASSERT_TRUE(validate(s).empty()) << formatErrors(validate(s));
    const MeshWaveform w = buildMeshWaveform(s);
    const detail::ContactLevels levels(s, w.pairCount);
    EXPECT_EQ(levels.deviation(0), 4e-3);  // j = -1: pair 4
    EXPECT_EQ(levels.deviation(1), 2e-3);  // j = 0: pair 2
    EXPECT_EQ(levels.deviation(2), 1e-3);  // j = 1: pair 1
    EXPECT_EQ(levels.deviation(3), 3e-3);  // j = 2: pair 3
    // Pair 4 (j = -1) carries load only after it enters at gamma + 1 = 0.8.
    const MeshGeometry g = meshGeometry(s);
    EXPECT_EQ(sampleMesh(w, g, 0.0, 0.5).k[0], 0.0);
    EXPECT_GT(sampleMesh(w, g, 0.0, 0.9).k[0], 0.0);
    // And the same pairs j >= 0 keep their numbers at gamma >= 0 (pieces are j).
    Scene t = withMesh(0.3, 2.4);
    t.mesh.surfaceDeviation = {1e-3, 2e-3, 3e-3};
    const detail::ContactLevels lt(t, buildMeshWaveform(t).pairCount);
    EXPECT_EQ(lt.deviation(0), 2e-3);
    EXPECT_EQ(lt.deviation(1), 1e-3);
    EXPECT_EQ(lt.deviation(2), 3e-3);
}

TEST(MeshLongApproach, StaticAnalysisReportsEveryPairByNumber) {
    // k1 .. k4 in pair numbers: their sum is k_m; pair 4 (j = -1) is in contact from 0.8 on.
    Scene s = withMesh(-0.2, 2.4);
    s.load.torque = 1.0;
    const StaticResult r = staticAnalysis(s, 50);
    ASSERT_EQ(r.pairCount, 4);
    const MeshWaveform w = buildMeshWaveform(s);
    const MeshGeometry g = meshGeometry(s);
    for (const auto& p : r.samples) {
        const MeshSample m = sampleMesh(w, g, 0.0, p.phase);
        EXPECT_NEAR(p.k1 + p.k2 + p.k3 + p.k4, m.km, 1e-12 * s.mesh.kMean) << p.phase;
        EXPECT_EQ(p.k1, m.k[2]);
        EXPECT_EQ(p.k2, m.k[1]);
        EXPECT_EQ(p.k3, m.k[3]);
        EXPECT_EQ(p.k4, m.k[0]);
        EXPECT_EQ(p.l1, m.l[2]);  // pair 1 at C at phase 0
        EXPECT_EQ(p.l4, m.l[0]);
        EXPECT_EQ(p.k4 > 0.0, p.phase >= 0.8 - 1e-12) << p.phase;
    }
    EXPECT_NEAR(r.samples[0].l1, g.rho0, 1e-15);
}

}  // namespace
}  // namespace strutt
