// The JSON document <-> Scene mapping ("format": "strutt-scene/1"): field names, types and
// file order. Unknown keys and wrong types throw SceneError naming the dotted path.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "scene/scene_io_detail.h"
#include "strutt/scene/scene_geometry.h"

namespace strutt::sceneio {
namespace {

constexpr std::string_view kFormat = "strutt-scene/1";

template <typename E>
using EnumNames = std::initializer_list<std::pair<std::string_view, E>>;

const EnumNames<ModelKind> kModelNames = {{"gear-pair", ModelKind::GearPair},
                                          {"hill", ModelKind::Hill}};
const EnumNames<Units> kUnitNames = {{"SI", Units::SI}, {"dimensionless", Units::Dimensionless}};
const EnumNames<BendingForm> kBendingNames = {{"paper", BendingForm::Paper},
                                              {"per-pair", BendingForm::PerPair}};
const EnumNames<MomentSign> kMomentSignNames = {{"paper", MomentSign::Paper},
                                                {"physical", MomentSign::Physical}};
const EnumNames<StiffnessModel> kStiffnessModelNames = {
    {"iso6336", StiffnessModel::Iso6336}, {"potential-energy", StiffnessModel::PotentialEnergy}};
const EnumNames<FrictionArms> kFrictionArmNames = {{"contact-points", FrictionArms::ContactPoints},
                                                   {"paper", FrictionArms::Paper}};
const EnumNames<HillKind> kHillNames = {{"mathieu", HillKind::Mathieu},
                                        {"meissner", HillKind::Meissner},
                                        {"sawtooth", HillKind::Sawtooth}};

template <typename E>
std::string enumName(E value, EnumNames<E> names) {
    for (const auto& [name, v] : names)
        if (v == value) return std::string(name);
    return {};
}

/// One JSON object of the scene: rejects unknown keys and reads typed fields by name.
class Section {
  public:
    Section(const Json& object, std::string path, std::vector<std::string> keys)
        : m_object(object), m_path(std::move(path)), m_keys(std::move(keys)) {
        if (!m_object.is_object()) throw typeError(m_path, "an object", m_object);
        for (const auto& item : m_object.items()) {
            if (std::find(m_keys.begin(), m_keys.end(), item.key()) != m_keys.end()) continue;
            std::vector<std::string> known;
            for (const auto& key : m_keys) known.push_back(joinPath(m_path, key));
            const std::string full = joinPath(m_path, item.key());
            throw SceneError(full,
                             "unknown field '" + full + "'; known fields: " + joinList(known));
        }
    }

    [[nodiscard]] const Json* find(const std::string& key) const {
        const auto it = m_object.find(key);
        return it == m_object.end() ? nullptr : &*it;
    }
    [[nodiscard]] std::string path(const std::string& key) const { return joinPath(m_path, key); }

    void read(const std::string& key, double& out) const {
        if (const Json* value = find(key)) out = number(*value, path(key));
    }

    void read(const std::string& key, int& out) const {
        const Json* value = find(key);
        if (!value) return;
        if (!value->is_number_integer()) throw typeError(path(key), "an integer", *value);
        if (value->is_number_unsigned()
                ? value->get<std::uint64_t>() >
                      static_cast<std::uint64_t>(std::numeric_limits<int>::max())
                : (value->get<std::int64_t>() > std::numeric_limits<int>::max() ||
                   value->get<std::int64_t>() < std::numeric_limits<int>::min()))
            throw SceneError(path(key),
                             path(key) + " = " + describe(*value) + " does not fit an integer");
        out = value->get<int>();
    }

    void read(const std::string& key, bool& out) const {
        const Json* value = find(key);
        if (!value) return;
        if (!value->is_boolean()) throw typeError(path(key), "a boolean (true or false)", *value);
        out = value->get<bool>();
    }

    void read(const std::string& key, std::string& out) const {
        const Json* value = find(key);
        if (!value) return;
        if (!value->is_string()) throw typeError(path(key), "a string", *value);
        out = value->get<std::string>();
    }

    template <typename E>
    void readEnum(const std::string& key, E& out, EnumNames<E> names) const {
        const Json* value = find(key);
        if (!value) return;
        std::vector<std::string> quoted;
        for (const auto& [name, v] : names) quoted.push_back("\"" + std::string(name) + "\"");
        if (!value->is_string()) throw typeError(path(key), "one of " + joinList(quoted), *value);
        const auto& text = value->get_ref<const std::string&>();
        for (const auto& [name, v] : names)
            if (text == name) {
                out = v;
                return;
            }
        throw SceneError(
            path(key), path(key) + " = " + describe(*value) + " is not one of " + joinList(quoted));
    }

    [[nodiscard]] std::optional<Section> section(const std::string& key,
                                                 std::vector<std::string> keys) const {
        const Json* value = find(key);
        if (!value) return std::nullopt;
        return Section(*value, path(key), std::move(keys));
    }

    static double number(const Json& value, const std::string& path) {
        if (!value.is_number()) throw typeError(path, "a number", value);
        const double x = value.get<double>();
        if (!std::isfinite(x))
            throw SceneError(path, path + " = " + describe(value) + " is not a finite number");
        return x;
    }

  private:
    const Json& m_object;
    std::string m_path;
    std::vector<std::string> m_keys;
};

void readGear(const Section& top, const std::string& key, GearBody& body) {
    const auto section = top.section(key, {"teeth", "base_radius", "inertia", "mass", "kx", "ky"});
    if (!section) return;
    section->read("teeth", body.teeth);
    section->read("base_radius", body.baseRadius);
    section->read("inertia", body.inertia);
    section->read("mass", body.mass);
    section->read("kx", body.kx);
    section->read("ky", body.ky);
}

std::vector<double> readNumberArray(const Json& value, const std::string& path) {
    if (!value.is_array()) throw typeError(path, "an array of numbers", value);
    std::vector<double> out;
    out.reserve(value.size());
    for (std::size_t i = 0; i < value.size(); ++i)
        out.push_back(Section::number(value[i], indexPath(path, i)));
    return out;
}

StiffnessTable readTable(const Section& table) {
    StiffnessTable out;
    const Json* phase = table.find("phase");
    const Json* stiffness = table.find("stiffness");
    if (!phase) throw SceneError(table.path("phase"), table.path("phase") + " is missing");
    if (!stiffness)
        throw SceneError(table.path("stiffness"), table.path("stiffness") + " is missing");
    out.phase = readNumberArray(*phase, table.path("phase"));
    const std::string path = table.path("stiffness");
    if (!stiffness->is_array()) throw typeError(path, "an array of pair columns", *stiffness);
    for (std::size_t i = 0; i < stiffness->size(); ++i) {
        const std::string pairPath = indexPath(path, i);
        out.stiffness.push_back(readNumberArray((*stiffness)[i], pairPath));
        const auto& column = out.stiffness.back();
        if (column.size() != out.phase.size())
            throw SceneError(pairPath, pairPath + " has " + std::to_string(column.size()) +
                                           " values for " + std::to_string(out.phase.size()) +
                                           " phase nodes (ragged table)");
        for (std::size_t j = 0; j < column.size(); ++j)
            if (column[j] < 0.0)
                throw SceneError(indexPath(pairPath, j),
                                 indexPath(pairPath, j) + " = " + formatNumber(column[j]) +
                                     " is a negative stiffness: allowed >= 0");
    }
    return out;
}


/// A JSON array of exactly two numbers ([pinion, gear]).
std::array<double, 2> readNumberPair(const Json& value, const std::string& path) {
    const auto v = readNumberArray(value, path);
    if (v.size() != 2)
        throw SceneError(path, path + " must be [pinion, gear] (2 numbers), got " +
                                   std::to_string(v.size()));
    return {v[0], v[1]};
}

const std::vector<std::string> kGeometryKeys = {
    "module", "teeth", "pressure_angle_deg", "profile_shift", "addendum_coefficient",
    "dedendum_coefficient", "root_radius_coefficient", "face_width", "centre_distance",
    "tip_diameter", "bore_diameter", "material", "stiffness_model", "friction_arms"};

GeometrySpec readGeometry(const Section& g) {
    GeometrySpec spec;
    auto& d = spec.design;
    g.read("module", d.module);
    if (const Json* teeth = g.find("teeth")) {
        const std::string path = g.path("teeth");
        if (!teeth->is_array() || teeth->size() != 2)
            throw typeError(path, "[z1, z2] (two integers)", *teeth);
        for (std::size_t i = 0; i < 2; ++i) {
            const Json& z = (*teeth)[i];
            if (!z.is_number_integer() || std::abs(z.get<double>()) > 1e9)
                throw typeError(indexPath(path, i), "an integer", z);
            d.teeth[i] = z.get<int>();
        }
    }
    g.read("pressure_angle_deg", d.pressureAngleDeg);
    if (const Json* x = g.find("profile_shift")) d.profileShift = readNumberPair(*x, g.path("profile_shift"));
    g.read("addendum_coefficient", d.addendumCoefficient);
    g.read("dedendum_coefficient", d.dedendumCoefficient);
    g.read("root_radius_coefficient", d.rootRadiusCoefficient);
    g.read("face_width", d.faceWidth);
    if (const Json* a = g.find("centre_distance"); a && !a->is_null())
        d.centreDistance = Section::number(*a, g.path("centre_distance"));
    if (const Json* t = g.find("tip_diameter"); t && !t->is_null())
        d.tipDiameter = readNumberPair(*t, g.path("tip_diameter"));
    if (const Json* t = g.find("bore_diameter"); t && !t->is_null())
        d.boreDiameter = readNumberPair(*t, g.path("bore_diameter"));
    if (const auto m = g.section("material", {"youngs_modulus", "poisson_ratio", "density"})) {
        m->read("youngs_modulus", d.material.youngsModulus);
        m->read("poisson_ratio", d.material.poissonRatio);
        m->read("density", d.material.density);
    }
    g.readEnum("stiffness_model", spec.stiffnessModel, kStiffnessModelNames);
    g.readEnum("friction_arms", spec.frictionArms, kFrictionArmNames);
    return spec;
}

/// A geometry scene derives these: giving one by hand as well is an error naming both.
void rejectDerived(const Json& doc) {
    for (const auto& path : geometryDerivedPaths()) {
        const auto dot = path.find('.');
        const Json* value = &doc;
        if (dot == std::string::npos) {
            if (!doc.contains(path)) continue;
        } else {
            const std::string section = path.substr(0, dot);
            if (!doc.contains(section) || !doc[section].is_object() ||
                !doc[section].contains(path.substr(dot + 1)))
                continue;
            value = &doc[section][path.substr(dot + 1)];
            if (value->is_null()) continue;
        }
        throw SceneError(path, path + " and geometry are both given: " + path +
                                   " is derived from geometry (geometry.module, geometry.teeth, "
                                   "geometry.profile_shift, ...); remove one of them (strutt-cli "
                                   "show --lumped writes the derived values)");
    }
}

}  // namespace

Scene sceneFromJson(const Json& doc) {
    if (!doc.is_object()) throw typeError("", "a JSON object", doc);
    const auto format = doc.find("format");
    if (format == doc.end())
        throw SceneError("format",
                         "missing field 'format': expected \"" + std::string(kFormat) + "\"");
    if (!format->is_string()) throw typeError("format", "the string \"strutt-scene/1\"", *format);
    if (format->get_ref<const std::string&>() != kFormat)
        throw SceneError("format", "format = " + describe(*format) +
                                       " is not supported: expected \"" + std::string(kFormat) +
                                       "\"");

    const Section top(
        doc, "",
        {"format", "name", "description", "model", "units", "pinion", "gear", "pressure_angle_deg",
         "mesh", "friction", "damping", "load", "effects", "hill", "geometry"});
    Scene scene;
    if (const auto g = top.section("geometry", kGeometryKeys)) {
        rejectDerived(doc);
        scene.geometry = readGeometry(*g);
        for (std::size_t i = 0; i < 2; ++i) {
            const char* key = i == 0 ? "pinion" : "gear";
            const Json* body = top.find(key);
            if (body == nullptr || !body->is_object()) continue;
            if (const auto m = body->find("mass"); m != body->end())
                scene.geometry->mass[i] = Section::number(*m, std::string(key) + ".mass");
            if (const auto j = body->find("inertia"); j != body->end())
                scene.geometry->inertia[i] = Section::number(*j, std::string(key) + ".inertia");
        }
    }
    top.read("name", scene.name);
    top.read("description", scene.description);
    top.readEnum("model", scene.model, kModelNames);
    top.readEnum("units", scene.units, kUnitNames);
    readGear(top, "pinion", scene.pinion);
    readGear(top, "gear", scene.gear);
    top.read("pressure_angle_deg", scene.pressureAngleDeg);

    if (const auto mesh =
            top.section("mesh", {"k_mean", "epsilon", "contact_ratio", "alpha", "gamma",
                                 "bending_form", "stiffness_table", "surface_deviation"})) {
        mesh->read("k_mean", scene.mesh.kMean);
        mesh->read("epsilon", scene.mesh.epsilon);
        mesh->read("contact_ratio", scene.mesh.contactRatio);
        mesh->read("alpha", scene.mesh.alpha);
        mesh->read("gamma", scene.mesh.gamma);
        mesh->readEnum("bending_form", scene.mesh.bendingForm, kBendingNames);
        const Json* table = mesh->find("stiffness_table");
        if (table && !table->is_null())
            scene.mesh.table =
                readTable(Section(*table, mesh->path("stiffness_table"), {"phase", "stiffness"}));
        if (const Json* deviation = mesh->find("surface_deviation"))
            scene.mesh.surfaceDeviation =
                readNumberArray(*deviation, mesh->path("surface_deviation"));
    }
    if (const auto friction = top.section("friction", {"mu", "beta", "moment_sign"})) {
        friction->read("mu", scene.friction.mu);
        friction->read("beta", scene.friction.beta);
        friction->readEnum("moment_sign", scene.friction.momentSign, kMomentSignNames);
    }
    if (const auto damping = top.section("damping", {"zeta"}))
        damping->read("zeta", scene.damping.zeta);
    if (const auto load = top.section("load", {"torque", "backlash", "operating_fm"})) {
        load->read("torque", scene.load.torque);
        load->read("backlash", scene.load.backlash);
        load->read("operating_fm", scene.load.operatingFm);
    }
    if (const auto effects =
            top.section("effects", {"stiffness_variation", "friction_moment", "friction_bending",
                                    "translations", "contact_loss", "damping"})) {
        effects->read("stiffness_variation", scene.effects.stiffnessVariation);
        effects->read("friction_moment", scene.effects.frictionMoment);
        effects->read("friction_bending", scene.effects.frictionBending);
        effects->read("translations", scene.effects.translations);
        effects->read("contact_loss", scene.effects.contactLoss);
        effects->read("damping", scene.effects.damping);
    }
    if (const auto hill = top.section("hill", {"kind", "a", "q", "b", "period", "omega0"})) {
        hill->readEnum("kind", scene.hill.kind, kHillNames);
        hill->read("a", scene.hill.a);
        hill->read("q", scene.hill.q);
        hill->read("b", scene.hill.b);
        hill->read("period", scene.hill.period);
        hill->read("omega0", scene.hill.omega0);
    }
    // A geometry scene: the lumped values follow from it (bad geometry: validate() reports).
    if (scene.geometry) (void)applyGeometry(scene);
    return scene;
}

namespace {

Json numberJson(double value, const std::string& path) {
    if (!std::isfinite(value))
        throw SceneError(path, path + " = " + formatNumber(value) +
                                   " is not finite and cannot be written as JSON");
    return Json(value);
}

Json stringJson(const std::string& value, const std::string& path) {
    if (!isValidUtf8(value)) throw SceneError(path, path + " is not valid UTF-8");
    return Json(value);
}

Json gearJson(const GearBody& body, const std::string& path) {
    Json j = Json::object();
    j["teeth"] = body.teeth;
    j["base_radius"] = numberJson(body.baseRadius, path + ".base_radius");
    j["inertia"] = numberJson(body.inertia, path + ".inertia");
    j["mass"] = numberJson(body.mass, path + ".mass");
    j["kx"] = numberJson(body.kx, path + ".kx");
    j["ky"] = numberJson(body.ky, path + ".ky");
    return j;
}

Json pairJson(const std::array<double, 2>& v, const std::string& path) {
    return Json::array({numberJson(v[0], indexPath(path, 0)), numberJson(v[1], indexPath(path, 1))});
}

Json geometryJson(const GeometrySpec& spec) {
    const auto& d = spec.design;
    Json j = Json::object();
    j["module"] = numberJson(d.module, "geometry.module");
    j["teeth"] = Json::array({d.teeth[0], d.teeth[1]});
    j["pressure_angle_deg"] = numberJson(d.pressureAngleDeg, "geometry.pressure_angle_deg");
    j["profile_shift"] = pairJson(d.profileShift, "geometry.profile_shift");
    j["addendum_coefficient"] = numberJson(d.addendumCoefficient, "geometry.addendum_coefficient");
    j["dedendum_coefficient"] = numberJson(d.dedendumCoefficient, "geometry.dedendum_coefficient");
    j["root_radius_coefficient"] =
        numberJson(d.rootRadiusCoefficient, "geometry.root_radius_coefficient");
    j["face_width"] = numberJson(d.faceWidth, "geometry.face_width");
    if (d.centreDistance) j["centre_distance"] = numberJson(*d.centreDistance, "geometry.centre_distance");
    if (d.tipDiameter) j["tip_diameter"] = pairJson(*d.tipDiameter, "geometry.tip_diameter");
    if (d.boreDiameter) j["bore_diameter"] = pairJson(*d.boreDiameter, "geometry.bore_diameter");
    Json m = Json::object();
    m["youngs_modulus"] = numberJson(d.material.youngsModulus, "geometry.material.youngs_modulus");
    m["poisson_ratio"] = numberJson(d.material.poissonRatio, "geometry.material.poisson_ratio");
    m["density"] = numberJson(d.material.density, "geometry.material.density");
    j["material"] = std::move(m);
    j["stiffness_model"] = enumName(spec.stiffnessModel, kStiffnessModelNames);
    j["friction_arms"] = enumName(spec.frictionArms, kFrictionArmNames);
    return j;
}

/// A geometry scene's body: only what the geometry does not give (kx, ky, explicit mass/inertia).
Json geometryGearJson(const GearBody& body, const GeometrySpec& spec, std::size_t i,
                      const std::string& path) {
    Json j = Json::object();
    if (spec.inertia[i]) j["inertia"] = numberJson(*spec.inertia[i], path + ".inertia");
    if (spec.mass[i]) j["mass"] = numberJson(*spec.mass[i], path + ".mass");
    j["kx"] = numberJson(body.kx, path + ".kx");
    j["ky"] = numberJson(body.ky, path + ".ky");
    return j;
}

Json tableJson(const StiffnessTable& table) {
    const std::string path = "mesh.stiffness_table";
    Json j = Json::object();
    j["phase"] = Json::array();
    for (std::size_t i = 0; i < table.phase.size(); ++i)
        j["phase"].push_back(numberJson(table.phase[i], indexPath(path + ".phase", i)));
    j["stiffness"] = Json::array();
    for (std::size_t i = 0; i < table.stiffness.size(); ++i) {
        Json column = Json::array();
        for (std::size_t k = 0; k < table.stiffness[i].size(); ++k)
            column.push_back(
                numberJson(table.stiffness[i][k], indexPath(indexPath(path + ".stiffness", i), k)));
        j["stiffness"].push_back(std::move(column));
    }
    return j;
}

}  // namespace

Json sceneToJson(const Scene& scene, bool full) {
    const bool gearSections = full || scene.model == ModelKind::GearPair;
    Json j = Json::object();
    j["format"] = kFormat;
    j["name"] = stringJson(scene.name, "name");
    j["description"] = stringJson(scene.description, "description");
    j["model"] = enumName(scene.model, kModelNames);
    j["units"] = enumName(scene.units, kUnitNames);
    const GeometrySpec* geometry = scene.geometry ? &*scene.geometry : nullptr;
    if (gearSections && geometry) j["geometry"] = geometryJson(*geometry);
    if (gearSections) {
        if (geometry) {
            j["pinion"] = geometryGearJson(scene.pinion, *geometry, 0, "pinion");
            j["gear"] = geometryGearJson(scene.gear, *geometry, 1, "gear");
        } else {
            j["pinion"] = gearJson(scene.pinion, "pinion");
            j["gear"] = gearJson(scene.gear, "gear");
            j["pressure_angle_deg"] = numberJson(scene.pressureAngleDeg, "pressure_angle_deg");
        }
        Json mesh = Json::object();
        if (!geometry) {
            mesh["k_mean"] = numberJson(scene.mesh.kMean, "mesh.k_mean");
            mesh["epsilon"] = numberJson(scene.mesh.epsilon, "mesh.epsilon");
            mesh["contact_ratio"] = numberJson(scene.mesh.contactRatio, "mesh.contact_ratio");
            mesh["alpha"] = numberJson(scene.mesh.alpha, "mesh.alpha");
            mesh["gamma"] = numberJson(scene.mesh.gamma, "mesh.gamma");
        }
        mesh["bending_form"] = enumName(scene.mesh.bendingForm, kBendingNames);
        if (scene.mesh.table && !geometry) mesh["stiffness_table"] = tableJson(*scene.mesh.table);
        // Omitted when empty (all g_i = 0), so files without deviations stay as they were.
        if (!scene.mesh.surfaceDeviation.empty()) {
            Json deviation = Json::array();
            for (std::size_t i = 0; i < scene.mesh.surfaceDeviation.size(); ++i)
                deviation.push_back(numberJson(scene.mesh.surfaceDeviation[i],
                                               indexPath("mesh.surface_deviation", i)));
            mesh["surface_deviation"] = std::move(deviation);
        }
        j["mesh"] = std::move(mesh);
        Json friction = Json::object();
        friction["mu"] = numberJson(scene.friction.mu, "friction.mu");
        friction["beta"] = numberJson(scene.friction.beta, "friction.beta");
        friction["moment_sign"] = enumName(scene.friction.momentSign, kMomentSignNames);
        j["friction"] = std::move(friction);
    }
    Json hill = Json::object();
    hill["kind"] = enumName(scene.hill.kind, kHillNames);
    hill["a"] = numberJson(scene.hill.a, "hill.a");
    hill["q"] = numberJson(scene.hill.q, "hill.q");
    hill["b"] = numberJson(scene.hill.b, "hill.b");
    hill["period"] = numberJson(scene.hill.period, "hill.period");
    hill["omega0"] = numberJson(scene.hill.omega0, "hill.omega0");
    if (!gearSections) j["hill"] = hill;
    j["damping"] = Json::object({{"zeta", numberJson(scene.damping.zeta, "damping.zeta")}});
    if (gearSections) {
        Json load = Json::object();
        load["torque"] = numberJson(scene.load.torque, "load.torque");
        load["backlash"] = numberJson(scene.load.backlash, "load.backlash");
        // Written only when given, so scenes without one keep their files byte for byte.
        if (scene.load.operatingFm != 0.0) load["operating_fm"] = numberJson(scene.load.operatingFm, "load.operating_fm");
        j["load"] = std::move(load);
    }
    Json effects = Json::object();
    effects["stiffness_variation"] = scene.effects.stiffnessVariation;
    effects["friction_moment"] = scene.effects.frictionMoment;
    effects["friction_bending"] = scene.effects.frictionBending;
    effects["translations"] = scene.effects.translations;
    effects["contact_loss"] = scene.effects.contactLoss;
    effects["damping"] = scene.effects.damping;
    j["effects"] = std::move(effects);
    if (full) j["hill"] = std::move(hill);
    return j;
}

}  // namespace strutt::sceneio
