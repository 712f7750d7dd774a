#pragma once
// Scene: the value type describing one gear pair (or one Hill equation) and the effects
// switched on. Field names mirror the JSON of ../shared/docs/CLI.md ("strutt-scene/1").
// A Scene is a plain aggregate: copy it freely, share it across threads as const.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "strutt/geometry/spur.h"

namespace strutt {

enum class ModelKind { GearPair, Hill };
enum class Units { SI, Dimensionless };
enum class HillKind { Mathieu, Meissner, Sawtooth };

/// How the friction-bending factor enters the double-contact ramp (Eq. 5).
/// Paper: per-pair stiffness ramps linearly from kappa2 to kappa3 (and back), so the total
///        stiffness is constant in the ramp, exactly as Eqs. (5) and (16) print it.
/// PerPair: k_i = k~_i (1 + sgn(v_i) beta) at every instant (the first-order form of Eq. 4).
/// Both agree in single-contact segments and for beta = 0.
enum class BendingForm { Paper, PerPair };
/// Sign of the friction moments about the gear centres (docs/model.md, "The sign of the friction
/// moment"). Paper: L_m of Eqs. (6)-(7) and (13) as printed (the paper's stability figures were
/// computed with it). Physical: the free-body sign of Eq. (2) and Sec. 2 (in approach the friction
/// moment aids T1), i.e. L_m with the opposite sign. Only the moments change; the friction force
/// on the translations (L_mu) and the static analysis (always Eq. 2) are the same in both.
enum class MomentSign { Paper, Physical };

struct GearBody {
    int teeth = 38;
    double baseRadius = 1.0;  ///< r, m (or dimensionless)
    double inertia = 1.0;     ///< J, kg m^2
    double mass = 1.0;        ///< m, kg
    double kx = 1.0;          ///< bearing stiffness off the line of action, N/m
    double ky = 1.0;          ///< bearing stiffness along the line of action, N/m
    bool operator==(const GearBody&) const = default;
};

/// Tabulated frictionless per-tooth-pair stiffness over one mesh period (e.g. from a finite
/// element run). phase in [0, 1] ascending, starting at 0 and ending at 1; stiffness[i][j]
/// is the stiffness of tooth pair i+1 at phase[j]: pair 1 is the pair at the pitch point at
/// phase 0 (recess), pair 2 the one a base pitch behind (approach). Linear between nodes.
struct StiffnessTable {
    std::vector<double> phase;
    std::vector<std::vector<double>> stiffness;
    bool operator==(const StiffnessTable&) const = default;
};

struct MeshParams {
    double kMean = 1.0;         ///< k-bar, mean frictionless mesh stiffness
    double epsilon = 0.0;       ///< peak-to-peak / mean stiffness
    double contactRatio = 1.5;  ///< c, 1 <= c < 3
    double alpha = 0.6;         ///< load share of the leaving pair when double contact starts
    double gamma = 0.28;        ///< entry phase of pair 2, -1 < gamma < 1 (< 0: approach > p_b)
    BendingForm bendingForm = BendingForm::Paper;
    std::optional<StiffnessTable> table;  ///< replaces the rectangular waveform when set
    /// Tooth surface deviation g_i of Eq. (13), one constant per tooth pair, in length units (m
    /// for SI). Entry n is pair n + 1 in the stiffness-table numbering: pair 1 is at the pitch
    /// point at phase 0 (recess), pair 2 the approaching one a base pitch behind, then the pairs
    /// ahead of pair 1, then (gamma < 0) the one two behind (docs/model.md). Pair i touches when
    /// delta > g_i and on the back side when delta < g_i - B, so g_i > 0 is material removed.
    /// Missing entries are 0; empty (the paper's study) means all g_i = 0. JSON
    /// mesh.surface_deviation. Used by the transient response and the sweeps (both models: the
    /// linear one keeps every pair in drive contact with force k_i (delta - g_i)); the Floquet
    /// analysis never reads it.
    std::vector<double> surfaceDeviation;
    bool operator==(const MeshParams&) const = default;
};

struct FrictionParams {
    double mu = 0.0;    ///< Coulomb friction coefficient
    double beta = 0.0;  ///< friction bending factor beta = beta~ mu (Eq. 5)
    MomentSign momentSign = MomentSign::Paper;  ///< JSON friction.moment_sign: paper | physical
    bool operator==(const FrictionParams&) const = default;
};

struct DampingParams {
    double zeta = 0.0;  ///< modal damping ratio, all modes
    bool operator==(const DampingParams&) const = default;
};

struct LoadParams {
    double torque = 0.0;    ///< T1 on the pinion, N m
    double backlash = 0.0;  ///< B, m
    /// The design's operating mesh frequency (per time unit: Hz for SI scenes, f_m = z1 n1 / 60);
    /// 0: not given. Read by the GUI (design point on the chart, read-out, study default), never
    /// by an analysis.
    double operatingFm = 0.0;
    bool operator==(const LoadParams&) const = default;
};

/// Which physical effects the engine assembles. Off means absent, not merely zero.
struct Effects {
    bool stiffnessVariation = true;  ///< epsilon acts (off: epsilon = 0)
    bool frictionMoment = true;      ///< L_m and L_mu (friction force moments and forces)
    bool frictionBending = true;     ///< beta acts (off: beta = 0)
    bool translations = false;       ///< x1, x2 (off the line of action) are simulated
    bool contactLoss = false;        ///< Gamma_i of Eq. (13) in nonlinear response
    bool damping = true;             ///< modal damping matrix C
    bool operator==(const Effects&) const = default;
};

/// x'' + 2 zeta omega0 x' + k(t) x = 0.
struct HillParams {
    HillKind kind = HillKind::Mathieu;
    double a = 1.0;
    double q = 0.0;
    double b = 0.0;
    double period = 1.0;  ///< sawtooth only; Mathieu has pi, Meissner 2 pi
    double omega0 = 1.0;  ///< reference frequency of the damping term
    bool operator==(const HillParams&) const = default;
};

/// Which mesh stiffness the geometry gives (JSON geometry.stiffness_model).
/// Iso6336: ISO 6336-1 method B, the paper's rectangular waveform (k-bar = c_gamma_alpha b,
/// single contact c' b). PotentialEnergy: the per-pair curve of the potential-energy method as
/// mesh.stiffness_table.
enum class StiffnessModel { Iso6336, PotentialEnergy };
/// Friction arms of a geometry scene (JSON geometry.friction_arms). ContactPoints: the
/// pressure angle of the arms is the working pressure angle alpha_w, so l_j(p) is the distance
/// of the actual contact point from T1. Paper: the reference pressure angle alpha, as the paper
/// (and every lumped preset) takes phi.
enum class FrictionArms { ContactPoints, Paper };

/// A gear pair given by its drawing (JSON "geometry"). When a Scene has one, the tooth counts,
/// base radii, pressure angle and the mesh waveform (k_mean, epsilon, contact_ratio, alpha,
/// gamma, stiffness_table) are derived from it (applyGeometry in scene_geometry.h), and masses
/// and inertias too unless given here.
struct GeometrySpec {
    geometry::SpurPairDesign design;
    StiffnessModel stiffnessModel = StiffnessModel::Iso6336;
    FrictionArms frictionArms = FrictionArms::ContactPoints;
    std::array<std::optional<double>, 2> mass;     ///< explicit pinion/gear mass (real bodies)
    std::array<std::optional<double>, 2> inertia;  ///< explicit pinion/gear polar inertia
    bool operator==(const GeometrySpec&) const = default;
};

struct Scene {
    std::string name;
    std::string description;
    ModelKind model = ModelKind::GearPair;
    Units units = Units::SI;
    GearBody pinion;
    GearBody gear;
    double pressureAngleDeg = 20.0;
    MeshParams mesh;
    FrictionParams friction;
    DampingParams damping;
    LoadParams load;
    Effects effects;
    HillParams hill;
    /// The gear drawing the lumped values above are derived from (nullopt: lumped scene).
    std::optional<GeometrySpec> geometry;

    bool operator==(const Scene&) const = default;
    /// Hill period (pi, 2 pi or hill.period); only meaningful for ModelKind::Hill.
    [[nodiscard]] double hillPeriod() const;
};

/// One invalid field: its dotted JSON path and a message naming value and allowed range.
struct FieldError {
    std::string path;
    std::string message;
    bool operator==(const FieldError&) const = default;
};

/// Every problem with the scene, one entry per bad field; empty when the scene is valid.
[[nodiscard]] std::vector<FieldError> validate(const Scene& scene);

/// Tooth pairs a scene's mesh tracks, i.e. the entries mesh.surfaceDeviation may have: the
/// columns of the stiffness table when one is set (whether or not effects.stiffnessVariation
/// uses it), else ceil(gamma + c) - floor(gamma) of the rectangular waveform (c within 1e-12 of
/// an integer counts as that integer). 0 when the rectangular waveform is undefined (c outside
/// [1, 3) or gamma outside (-1, 1), e.g. NaN).
[[nodiscard]] int trackedPairCount(const MeshParams& mesh);

/// Human-readable multi-line summary of validate() errors.
[[nodiscard]] std::string formatErrors(const std::vector<FieldError>& errors);

}  // namespace strutt
