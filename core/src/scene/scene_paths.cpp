#include "strutt/scene/scene_paths.h"

#include <array>

#include "strutt/scene/scene_geometry.h"

namespace strutt {
namespace {

struct Field {
    std::string_view path;
    ModelKind model;
    double* (*get)(Scene&);
};

#define STRUTT_FIELD(P, MODEL, EXPR) \
    Field { P, ModelKind::MODEL, [](Scene& s) -> double* { return &(EXPR); } }

const std::array kFields = {
    STRUTT_FIELD("mesh.epsilon", GearPair, s.mesh.epsilon),
    STRUTT_FIELD("mesh.contact_ratio", GearPair, s.mesh.contactRatio),
    STRUTT_FIELD("mesh.alpha", GearPair, s.mesh.alpha),
    STRUTT_FIELD("mesh.gamma", GearPair, s.mesh.gamma),
    STRUTT_FIELD("mesh.k_mean", GearPair, s.mesh.kMean),
    STRUTT_FIELD("friction.mu", GearPair, s.friction.mu),
    STRUTT_FIELD("friction.beta", GearPair, s.friction.beta),
    STRUTT_FIELD("damping.zeta", GearPair, s.damping.zeta),
    STRUTT_FIELD("load.torque", GearPair, s.load.torque),
    STRUTT_FIELD("load.backlash", GearPair, s.load.backlash),
    STRUTT_FIELD("load.operating_fm", GearPair, s.load.operatingFm),
    STRUTT_FIELD("pressure_angle_deg", GearPair, s.pressureAngleDeg),
    STRUTT_FIELD("pinion.base_radius", GearPair, s.pinion.baseRadius),
    STRUTT_FIELD("pinion.inertia", GearPair, s.pinion.inertia),
    STRUTT_FIELD("pinion.mass", GearPair, s.pinion.mass),
    STRUTT_FIELD("pinion.kx", GearPair, s.pinion.kx),
    STRUTT_FIELD("pinion.ky", GearPair, s.pinion.ky),
    STRUTT_FIELD("gear.base_radius", GearPair, s.gear.baseRadius),
    STRUTT_FIELD("gear.inertia", GearPair, s.gear.inertia),
    STRUTT_FIELD("gear.mass", GearPair, s.gear.mass),
    STRUTT_FIELD("gear.kx", GearPair, s.gear.kx),
    STRUTT_FIELD("gear.ky", GearPair, s.gear.ky),
    STRUTT_FIELD("hill.a", Hill, s.hill.a),
    STRUTT_FIELD("hill.q", Hill, s.hill.q),
    STRUTT_FIELD("hill.b", Hill, s.hill.b),
    STRUTT_FIELD("hill.period", Hill, s.hill.period),
    STRUTT_FIELD("hill.omega0", Hill, s.hill.omega0),
    STRUTT_FIELD("damping.zeta", Hill, s.damping.zeta),
};

#undef STRUTT_FIELD

/// Real-valued geometry fields (chart axes over the drawing); setting one re-derives the lumped
/// values. Tooth counts are integers and so not chart axes (use --set geometry.teeth).
struct GeometryField {
    std::string_view path;
    double* (*get)(GeometrySpec&);
};
#define STRUTT_GEOMETRY(P, EXPR) \
    GeometryField { P, [](GeometrySpec& g) -> double* { return &(EXPR); } }
const std::array kGeometryFields = {
    STRUTT_GEOMETRY("geometry.module", g.design.module),
    STRUTT_GEOMETRY("geometry.pressure_angle_deg", g.design.pressureAngleDeg),
    STRUTT_GEOMETRY("geometry.profile_shift.1", g.design.profileShift[0]),
    STRUTT_GEOMETRY("geometry.profile_shift.2", g.design.profileShift[1]),
    STRUTT_GEOMETRY("geometry.addendum_coefficient", g.design.addendumCoefficient),
    STRUTT_GEOMETRY("geometry.dedendum_coefficient", g.design.dedendumCoefficient),
    STRUTT_GEOMETRY("geometry.root_radius_coefficient", g.design.rootRadiusCoefficient),
    STRUTT_GEOMETRY("geometry.face_width", g.design.faceWidth),
    STRUTT_GEOMETRY("geometry.material.youngs_modulus", g.design.material.youngsModulus),
    STRUTT_GEOMETRY("geometry.material.poisson_ratio", g.design.material.poissonRatio),
    STRUTT_GEOMETRY("geometry.material.density", g.design.material.density),
};
#undef STRUTT_GEOMETRY

double* geometryField(const Scene& scene, std::string_view path) {
    if (!scene.geometry) return nullptr;
    auto& spec = const_cast<GeometrySpec&>(*scene.geometry);
    for (const auto& f : kGeometryFields)
        if (f.path == path) return f.get(spec);
    if (path == "geometry.centre_distance" && spec.design.centreDistance)
        return &*spec.design.centreDistance;
    return nullptr;
}

const Field* find(ModelKind model, std::string_view path) {
    for (const auto& f : kFields)
        if (f.model == model && f.path == path) return &f;
    return nullptr;
}

}  // namespace

std::vector<std::string> numericScenePaths(ModelKind model) {
    std::vector<std::string> out;
    for (const auto& f : kFields)
        if (f.model == model) out.emplace_back(f.path);
    if (model == ModelKind::GearPair) {
        for (const auto& f : kGeometryFields) out.emplace_back(f.path);
        out.emplace_back("geometry.centre_distance");
    }
    return out;
}

bool setNumericField(Scene& scene, std::string_view path, double value) {
    if (double* g = geometryField(scene, path)) {
        *g = value;
        (void)applyGeometry(scene);  // bad geometry: validate() names the field
        return true;
    }
    // A derived lumped field (mesh.epsilon of a geometry scene) is set on the derived values:
    // a chart axis over it asks "what if epsilon were ..." of this pair. Files and --set reject
    // it (an error naming both); a later geometry edit re-derives it.
    const Field* f = find(scene.model, path);
    if (f == nullptr) return false;
    *f->get(scene) = value;
    return true;
}

std::optional<double> numericField(const Scene& scene, std::string_view path) {
    if (const double* g = geometryField(scene, path)) return *g;
    const Field* f = find(scene.model, path);
    if (f == nullptr) return std::nullopt;
    return *f->get(const_cast<Scene&>(scene));  // read only
}

}  // namespace strutt
