// The SceneEditor's field catalogue: every numeric field's path, group, label, tooltip (the
// paper's symbol and equation, the allowed range) and unit, how it reads and writes the scene,
// and the effect switches.
#include <QChar>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstddef>
#include <limits>
#include <string>

#include "editor/scene_editor_field.h"
#include "strutt/scene/scene_geometry.h"
#include "strutt/scene/scene_paths.h"
#include "strutt/ui/editor/scene_editor.h"

namespace strutt::ui {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// value x 10^exponent through its shortest decimal text, so that the SI value 0.08246 m shows
/// as 82.46 mm (not 82.46000000000001) and 82.46 typed gives back exactly 0.08246.
double shifted(double value, double factor) {
    if (factor == 1.0 || !std::isfinite(value)) return value;
    const int exponent = static_cast<int>(std::lround(std::log10(factor)));
    char buffer[64];
    // Shortest round trip in scientific form, "2.06e+11": the exponent is shifted exactly.
    const auto end = std::to_chars(buffer, buffer + 40, value, std::chars_format::scientific).ptr;
    const std::string text(buffer, end);
    const auto e = text.find('e');
    const std::string shiftedText =
        text.substr(0, e) + "e" + std::to_string(std::stoi(text.substr(e + 1)) + exponent);
    return std::strtod(shiftedText.c_str(), nullptr);
}

/// 0 or 1 for "geometry.teeth.1" / ".2" style paths with the given stem, else -1.
int geometryIndex(const QString& path, const QString& stem) {
    if (path == stem + QStringLiteral(".1")) return 0;
    if (path == stem + QStringLiteral(".2")) return 1;
    return -1;
}

}  // namespace

double SceneEditor::Field::get(const Scene& scene) const {
    if (geometry) {
        if (!scene.geometry) return kNaN;
        const auto& d = scene.geometry->design;
        if (const int i = geometryIndex(path, QStringLiteral("geometry.teeth")); i >= 0)
            return d.teeth[static_cast<std::size_t>(i)];
        if (const int i = geometryIndex(path, QStringLiteral("geometry.tip_diameter")); i >= 0)
            return d.tipDiameter ? shifted((*d.tipDiameter)[static_cast<std::size_t>(i)], displayFactor)
                                 : kNaN;
        const auto v = numericField(scene, path.toStdString());
        return v ? shifted(*v, displayFactor) : kNaN;
    }
    if (pair > 0) {
        const auto& g = scene.mesh.surfaceDeviation;
        return static_cast<std::size_t>(pair) <= g.size() ? g[static_cast<std::size_t>(pair - 1)]
                                                          : 0.0;  // missing entries are 0
    }
    if (path == QStringLiteral("pinion.teeth")) return scene.pinion.teeth;
    if (path == QStringLiteral("gear.teeth")) return scene.gear.teeth;
    Scene probe = scene;
    probe.model = hill ? ModelKind::Hill : (path == QStringLiteral("damping.zeta") ? scene.model
                                                                                 : ModelKind::GearPair);
    return numericField(probe, path.toStdString())
        .value_or(std::numeric_limits<double>::quiet_NaN());
}

void SceneEditor::Field::set(Scene& scene, double value) const {
    if (geometry) {
        if (!scene.geometry) return;
        auto& d = scene.geometry->design;
        if (const int i = geometryIndex(path, QStringLiteral("geometry.teeth")); i >= 0) {
            d.teeth[static_cast<std::size_t>(i)] = static_cast<int>(value);
        } else if (const int j = geometryIndex(path, QStringLiteral("geometry.tip_diameter"));
                   j >= 0) {
            if (!d.tipDiameter) return;  // optional: editable only when the drawing gives it
            (*d.tipDiameter)[static_cast<std::size_t>(j)] = shifted(value, 1.0 / displayFactor);
        } else {
            setNumericField(scene, path.toStdString(), shifted(value, 1.0 / displayFactor));
            return;  // re-derived by setNumericField
        }
        (void)applyGeometry(scene);  // bad geometry: validate() names the field
        return;
    }
    if (pair > 0) {
        auto& g = scene.mesh.surfaceDeviation;
        const auto index = static_cast<std::size_t>(pair - 1);
        if (g.size() <= index) g.resize(index + 1, 0.0);
        g[index] = value;
        while (!g.empty() && g.back() == 0.0) g.pop_back();
    } else if (path == QStringLiteral("pinion.teeth")) {
        scene.pinion.teeth = static_cast<int>(value);
    } else if (path == QStringLiteral("gear.teeth")) {
        scene.gear.teeth = static_cast<int>(value);
    } else {
        const ModelKind model = scene.model;
        scene.model = hill ? ModelKind::Hill
                           : (path == QStringLiteral("damping.zeta") ? model
                                                                      : ModelKind::GearPair);
        setNumericField(scene, path.toStdString(), value);
        scene.model = model;
    }
}

std::string SceneEditor::Field::validatePath() const {
    if (pair > 0) return "mesh.surface_deviation[" + std::to_string(pair - 1) + "]";
    return path.toStdString();
}

void SceneEditor::buildFields() {
    const auto add = [this](QString path, QString group, QString label, QString tooltip,
                            QString siUnit, bool physical) -> Field& {
        Field f;
        f.path = std::move(path);
        f.group = std::move(group);
        f.label = std::move(label);
        f.tooltip = std::move(tooltip);
        f.siUnit = std::move(siUnit);
        f.physical = physical;
        m_fields.push_back(std::move(f));
        return m_fields.back();
    };
    const auto slider = [](Field& f, double lo, double hi) {
        f.hasSlider = true;
        f.sliderMin = lo;
        f.sliderMax = hi;
    };

    // The gear drawing (geometry scenes only): ISO 21771 symbols, mm / degrees / GPa shown,
    // SI in the scene (docs/model.md, "From a gear drawing to the lumped model").
    const auto geo = [&](QString path, QString label, QString tooltip, QString unit,
                         double factor) -> Field& {
        Field& f = add(std::move(path), kGeometry, std::move(label), std::move(tooltip),
                       std::move(unit), false);
        f.geometry = true;
        f.displayFactor = factor;
        return f;
    };
    const QString mm = QStringLiteral("mm");
    geo(QStringLiteral("geometry.module"), tr("Module m"),
        tr("m_n \u2014 normal module (ISO 21771 Sec. 4.2): reference diameter d = m z, base "
           "pitch p_b = \u03c0 m cos \u03b1; allowed m > 0"),
        mm, 1e3);
    for (int i = 1; i <= 2; ++i) {
        const QString who = i == 1 ? tr("pinion") : tr("gear");
        geo(QStringLiteral("geometry.teeth.%1").arg(i), tr("Teeth z%1").arg(i),
            tr("z%1 \u2014 number of teeth of the %2 (ISO 21771): d%1 = m z%1, "
               "d_b%1 = d%1 cos \u03b1; undercut below z_min = 2 (h_aP* \u2212 x) / sin\u00b2\u03b1")
                .arg(i)
                .arg(who),
            QString(), 1.0)
            .integer = true;
    }
    geo(QStringLiteral("geometry.pressure_angle_deg"), tr("Pressure angle \u03b1"),
        tr("\u03b1_n \u2014 reference pressure angle of the basic rack (ISO 53); working angle "
           "from inv \u03b1_w = inv \u03b1 + 2 (x1 + x2) tan \u03b1 / (z1 + z2); allowed "
           "10\u00b0 \u2264 \u03b1 \u2264 35\u00b0"),
        QStringLiteral("\u00b0"), 1.0);
    for (int i = 1; i <= 2; ++i)
        geo(QStringLiteral("geometry.profile_shift.%1").arg(i), tr("Profile shift x%1").arg(i),
            tr("x%1 \u2014 profile shift coefficient of the %2 (ISO 21771 Sec. 4.4): "
               "r_f = r \u2212 m (h_fP* \u2212 x), r_a = r + m (h_aP* + x + k)")
                .arg(i)
                .arg(i == 1 ? tr("pinion") : tr("gear")),
            QString(), 1.0);
    geo(QStringLiteral("geometry.addendum_coefficient"), tr("Addendum h_aP*"),
        tr("h_aP* = h_aP / m \u2014 addendum coefficient of the basic rack (ISO 53, default 1); "
           "allowed 0.5 \u2264 h_aP* \u2264 2"),
        QString(), 1.0);
    geo(QStringLiteral("geometry.dedendum_coefficient"), tr("Dedendum h_fP*"),
        tr("h_fP* = h_fP / m \u2014 dedendum coefficient of the basic rack (ISO 53, default "
           "1.25): r_f = r \u2212 m (h_fP* \u2212 x); allowed 0.5 \u2264 h_fP* \u2264 2.5"),
        QString(), 1.0);
    geo(QStringLiteral("geometry.root_radius_coefficient"), tr("Root radius \u03c1_fP*"),
        tr("\u03c1_fP* = \u03c1_fP / m \u2014 root fillet radius coefficient of the basic rack "
           "(ISO 53, default 0.38); allowed 0 \u2264 \u03c1_fP* \u2264 0.6"),
        QString(), 1.0);
    geo(QStringLiteral("geometry.face_width"), tr("Face width b"),
        tr("b \u2014 face width: mesh stiffness c_\u03b3\u03b1 b (ISO 6336-1 Eq. 9.1) and disc "
           "masses \u03c1 \u03c0 r\u00b2 b; allowed b > 0"),
        mm, 1e3);
    geo(QStringLiteral("geometry.centre_distance"), tr("Centre distance a"),
        tr("a \u2014 working centre distance (optional): a cos \u03b1_w = (r_b1 + r_b2), and "
           "x1 + x2 must agree with inv \u03b1_w (ISO 21771 Eq. 4.26); editable when the scene "
           "gives it, else it follows from x1 + x2"),
        mm, 1e3);
    for (int i = 1; i <= 2; ++i)
        geo(QStringLiteral("geometry.tip_diameter.%1").arg(i), tr("Tip diameter d_a%1").arg(i),
            tr("d_a%1 \u2014 tip diameter (optional, overrides the addendum rule "
               "d_a = d + 2 m (h_aP* + x + k), ISO 21771 Eq. 4.13); editable when the scene "
               "gives it")
                .arg(i),
            mm, 1e3);
    geo(QStringLiteral("geometry.material.youngs_modulus"), tr("Young's modulus E"),
        tr("E \u2014 Young's modulus of both gears: c' scales with E / E_steel (ISO 6336-1 "
           "Sec. 9.3), Hertzian and tooth energies of the potential-energy model; allowed E > 0"),
        QStringLiteral("GPa"), 1e-9);
    geo(QStringLiteral("geometry.material.poisson_ratio"), tr("Poisson ratio \u03bd"),
        tr("\u03bd \u2014 Poisson ratio (potential-energy model: shear modulus "
           "G = E / 2(1 + \u03bd)); allowed 0 \u2264 \u03bd \u2264 0.49"),
        QString(), 1.0);
    geo(QStringLiteral("geometry.material.density"), tr("Density \u03c1"),
        tr("\u03c1 \u2014 density: disc masses m = \u03c1 \u03c0 (r\u00b2 \u2212 r_bore\u00b2) b and "
           "inertias J = m (r\u00b2 + r_bore\u00b2) / 2, unless explicit; allowed \u03c1 > 0"),
        QStringLiteral("kg/m\u00b3"), 1.0);

    for (const QString& body : {QStringLiteral("pinion"), QStringLiteral("gear")}) {
        const QString i = body == QStringLiteral("pinion") ? QStringLiteral("1") : QStringLiteral("2");
        const QString who = body == QStringLiteral("pinion") ? tr("pinion") : tr("gear");
        add(body + QStringLiteral(".teeth"), kGears, tr("Teeth N%1").arg(i),
            tr("N%1 \u2014 number of teeth of the %2; base pitch p_b = 2\u03c0 r1 / N1 and "
               "rpm = 60 f_m / N1 (Sec. 2); allowed 6 \u2264 N \u2264 1000")
                .arg(i, who),
            QString(), false)
            .integer = true;
        add(body + QStringLiteral(".base_radius"), kGears, tr("Base radius r%1").arg(i),
            tr("r%1 \u2014 base radius of the %2: lever of the mesh force in the rotational "
               "equations, Eq. (13); allowed r > 0").arg(i, who),
            QStringLiteral("m"), true);
        add(body + QStringLiteral(".inertia"), kGears, tr("Inertia J%1").arg(i),
            tr("J%1 \u2014 polar mass moment of inertia of the %2, mass matrix M of Eq. (13); "
               "allowed J > 0").arg(i, who),
            QStringLiteral("kg m\u00b2"), true);
        add(body + QStringLiteral(".mass"), kGears, tr("Mass m%1").arg(i),
            tr("m%1 \u2014 mass of the %2 (translations x%1, y%1), mass matrix M of Eq. (13); "
               "allowed m > 0").arg(i, who),
            QStringLiteral("kg"), true);
        add(body + QStringLiteral(".kx"), kGears, tr("Bearing k_x%1").arg(i),
            tr("k_x%1 \u2014 bearing stiffness of the %2 off the line of action, K_b of "
               "Eq. (13); allowed k > 0").arg(i, who),
            QStringLiteral("N/m"), true);
        add(body + QStringLiteral(".ky"), kGears, tr("Bearing k_y%1").arg(i),
            tr("k_y%1 \u2014 bearing stiffness of the %2 along the line of action, K_b of "
               "Eq. (13); allowed k > 0").arg(i, who),
            QStringLiteral("N/m"), true);
    }

    add(QStringLiteral("mesh.k_mean"), kMesh, tr("Mean stiffness k\u0304"),
        tr("k\u0304 \u2014 mean frictionless mesh stiffness, k = k\u0304 [1 + \u03b5 (n \u2212 c)], "
           "Eq. (5); allowed k\u0304 > 0"),
        QStringLiteral("N/m"), true);
    slider(add(QStringLiteral("mesh.epsilon"), kMesh, tr("Stiffness variation \u03b5"),
               tr("\u03b5 \u2014 mesh stiffness variation (peak-to-peak / mean), Eq. (5); "
                  "allowed 0 \u2264 \u03b5 \u2264 1"),
               QString(), false),
           0.0, 0.5);
    slider(add(QStringLiteral("mesh.contact_ratio"), kMesh, tr("Contact ratio c"),
               tr("c \u2014 contact ratio, mean number of tooth pairs in contact, Eq. (5); "
                  "allowed 1 \u2264 c < 3"),
               QString(), false),
           1.0, 2.5);
    add(QStringLiteral("mesh.alpha"), kMesh, tr("Load share \u03b1"),
        tr("\u03b1 \u2014 load share of the leaving pair when double contact starts (Fig. 2, "
           "Eq. 5); allowed 0 \u2264 \u03b1 \u2264 1"),
        QString(), false);
    add(QStringLiteral("mesh.gamma"), kMesh, tr("Entry phase \u03b3"),
        tr("\u03b3 \u2014 mesh phase at which the next pair enters contact (Fig. 2, Eq. 5); "
           "allowed \u22121 < \u03b3 < 1 (\u03b3 < 0: an approach longer than one base "
           "pitch)"),
        QString(), false);
    add(QStringLiteral("pressure_angle_deg"), kMesh, tr("Pressure angle \u03c6"),
        tr("\u03c6 \u2014 pressure angle: length of the line of action and the friction "
           "levers, Eqs. (6)\u2013(7); allowed 10\u00b0 \u2264 \u03c6 \u2264 35\u00b0"),
        QStringLiteral("\u00b0"), false);
    // One row of g_1 .. g_4; the editor shows as many as the mesh tracks tooth pairs.
    for (int i = 1; i <= kDeviationPairs; ++i) {
        const QString g = QStringLiteral("g") + QChar(0x2080 + i);  // g₁, g₂, ...
        add(QStringLiteral("mesh.surface_deviation.%1").arg(i), kMesh,
            tr("Surface deviation %1").arg(g),
            tr("%1 \u2014 tooth surface deviation g_i of tooth pair %2, Eq. (13); g_i > 0 = "
               "material removed (pair i touches when \u03b4 > g_i, on the back side when "
               "\u03b4 < g_i \u2212 B); used by the response and sweep (linear: a static transmission error), not by stability. Pair 1 "
               "is at the pitch point at phase 0, pair 2 the approaching one behind it, pairs 3 "
               "and 4 ahead of pair 1; any finite value, one per tooth pair the mesh tracks")
                .arg(g)
                .arg(i),
            QStringLiteral("m"), true)
            .pair = i;
    }

    slider(add(QStringLiteral("friction.mu"), kFriction, tr("Friction coefficient \u03bc"),
               tr("\u03bc \u2014 Coulomb friction coefficient in the friction moments L_m, L_\u03bc, "
                  "Eq. (13); allowed 0 \u2264 \u03bc \u2264 1"),
               QString(), false),
           0.0, 0.5);
    slider(add(QStringLiteral("friction.beta"), kFriction, tr("Friction bending \u03b2"),
               tr("\u03b2 \u2014 friction bending factor \u03b2 = \u03b2\u0303 \u03bc, Eq. (5); "
                  "allowed 0 \u2264 \u03b2 < 1"),
               QString(), false),
           0.0, 0.5);

    slider(add(QStringLiteral("damping.zeta"), kDamping, tr("Damping ratio \u03b6"),
               tr("\u03b6 \u2014 modal damping ratio of every mode, damping matrix C of Eq. (13); "
                  "allowed 0 \u2264 \u03b6 < 1"),
               QString(), false),
           0.0, 0.2);

    add(QStringLiteral("load.torque"), kLoad, tr("Torque T1"),
        tr("T1 \u2014 torque on the pinion: static load of the mesh, Eq. (13); allowed T1 \u2265 0"),
        QStringLiteral("N m"), true);
    add(QStringLiteral("load.backlash"), kLoad, tr("Backlash B"),
        tr("B \u2014 backlash: contact loss \u0393_i of Eq. (13) in the nonlinear response; "
           "allowed B \u2265 0"),
        QStringLiteral("m"), true);
    add(QStringLiteral("load.operating_fm"), kLoad, tr("Operating f_m"),
        tr("the design's operating mesh frequency f_m = z1 n1 / 60 (pinion speed n1 in rpm): marked "
           "on the stability chart with its distance to the nearest boundary; 0 = not given; "
           "allowed f_m \u2265 0"),
        QStringLiteral("Hz"), true);

    const auto hill = [&](QString path, QString label, QString tooltip) {
        add(std::move(path), kHill, std::move(label), std::move(tooltip), QString(), false).hill =
            true;
    };
    hill(QStringLiteral("hill.a"), tr("a"),
         tr("a \u2014 constant part of the Hill stiffness k(t); any finite value"));
    hill(QStringLiteral("hill.q"), tr("q"),
         tr("q \u2014 amplitude of the periodic part of k(t) (Mathieu: a \u2212 2q cos 2t); any "
            "finite value"));
    hill(QStringLiteral("hill.b"), tr("b"),
         tr("b \u2014 second parameter of the Meissner / sawtooth waveform; any finite value"));
    hill(QStringLiteral("hill.period"), tr("Period"),
         tr("period of the sawtooth waveform (Mathieu: \u03c0, Meissner: 2\u03c0); allowed > 0"));
    hill(QStringLiteral("hill.omega0"), tr("\u03c9\u2080"),
         tr("\u03c9\u2080 \u2014 reference frequency of the damping term 2\u03b6\u03c9\u2080x'; "
            "allowed > 0"));

    m_effects = {
        {QStringLiteral("effects.stiffness_variation"), tr("Stiffness variation"),
         tr("\u03b5 acts (off: \u03b5 = 0, constant mesh stiffness k\u0304), Eq. (5)"),
         &Effects::stiffnessVariation},
        {QStringLiteral("effects.friction_moment"), tr("Friction moments"),
         tr("L_m and L_\u03bc, the friction force moments and forces, Eq. (13)"),
         &Effects::frictionMoment},
        {QStringLiteral("effects.friction_bending"), tr("Friction bending"),
         tr("\u03b2 acts (off: \u03b2 = 0), Eq. (5)"), &Effects::frictionBending},
        {QStringLiteral("effects.translations"), tr("Translations"),
         tr("x1, x2 off the line of action are simulated, Eq. (13)"), &Effects::translations},
        {QStringLiteral("effects.contact_loss"), tr("Contact loss"),
         tr("\u0393_i of Eq. (13) in the nonlinear response (backlash B)"), &Effects::contactLoss},
        {QStringLiteral("effects.damping"), tr("Damping"),
         tr("modal damping matrix C, Eq. (13)"), &Effects::damping},
    };
}

}  // namespace strutt::ui
