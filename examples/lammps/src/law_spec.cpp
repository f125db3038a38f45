#include "law_spec.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace epc_lammps {
namespace {

bool parse_number(const std::string& word, double& value) {
    if (word.empty()) return false;
    char* end = nullptr;
    errno = 0;
    value = std::strtod(word.c_str(), &end);
    return end && *end == '\0' && errno == 0;
}

// Reads E nu [sigma_y] starting at words[k]; advances k.
std::string parse_material(const std::vector<std::string>& words, std::size_t& k, epc_material& m,
                           const std::string& what) {
    double e = 0.0, nu = 0.0;
    if (k + 1 >= words.size() || !parse_number(words[k], e) || !parse_number(words[k + 1], nu)) {
        std::string got = k >= words.size()       ? "end of line"
                          : k + 1 >= words.size() ? "'" + words[k] + "' then end of line"
                                                  : "'" + words[k] + " " + words[k + 1] + "'";
        return what + ": expected Young's modulus and Poisson ratio (two numbers), got " + got;
    }
    m.youngs_modulus = e;
    m.poisson_ratio = nu;
    m.yield_stress = 0.0;
    k += 2;
    double sy = 0.0;
    if (k < words.size() && parse_number(words[k], sy)) {
        m.yield_stress = sy;
        ++k;
    }
    return "";
}

}  // namespace

std::string parse_law_spec(const std::vector<std::string>& words, std::size_t first, int32_t second_body,
                           LawSpec& spec) {
    spec = LawSpec{};
    epc_law_config_init_v3(&spec.config);  // the whole struct: surface_energy and adhesion_model are read
    spec.config.second_body = second_body;
    if (first >= words.size()) return "missing law name";
    spec.law_name = words[first];
    int32_t id = 0;
    if (epc_law_from_name(spec.law_name.c_str(), &id) != EPC_OK)
        return "unknown epcontact law '" + spec.law_name + "': " + epc_last_error();
    spec.config.law = id;
    std::size_t k = first + 1;
    if (std::string err = parse_material(words, k, spec.config.material1, spec.law_name); !err.empty()) return err;
    spec.config.material2 = spec.config.material1;
    while (k < words.size()) {
        const std::string& key = words[k++];
        double v = 0.0;
        auto need_number = [&](const char* what) -> std::string {
            if (k >= words.size() || !parse_number(words[k], v))
                return key + ": expected " + what + ", got '" + (k < words.size() ? words[k] : "end of line") + "'";
            ++k;
            return "";
        };
        std::string err;
        if (key == "material2") {
            if (second_body == EPC_BODY_RIGID_FLAT) return "material2: a rigid flat takes no second material";
            err = parse_material(words, k, spec.config.material2, "material2");
            spec.material2_given = true;
        } else if (key == "yield_factor") {
            err = need_number("the yield pressure factor A_y");
            spec.config.yield_pressure_factor = v;
        } else if (key == "parameters") {
            err = need_number("the number of law parameters");
            const int n = static_cast<int>(v);
            if (err.empty() && (n < 0 || n > EPC_MAX_LAW_PARAMETERS || n != v))
                return "parameters: count " + words[k - 1] + " not in 0.." + std::to_string(EPC_MAX_LAW_PARAMETERS);
            for (int p = 0; err.empty() && p < n; ++p) {
                err = need_number("a law parameter");
                spec.config.parameters[p] = v;
            }
            spec.config.parameter_count = n;
        } else if (key == "damping") {
            err = need_number("the restitution coefficient e");
            spec.config.effects |= EPC_EFFECT_DAMPING;
            spec.config.restitution = v;
            if (err.empty() && k < words.size() && words[k] == "limit") {
                spec.config.limit_damping = 1;
                ++k;
            }
        } else if (key == "tangential") {
            err = need_number("the friction coefficient mu");
            spec.config.effects |= EPC_EFFECT_TANGENTIAL;
            spec.config.friction_coefficient = v;
        } else if (key == "rolling") {
            err = need_number("the rolling friction mu_r");
            spec.config.effects |= EPC_EFFECT_ROLLING;
            spec.config.rolling_friction = v;
            spec.config.rolling_model = EPC_ROLLING_EPSD;
            if (err.empty() && k < words.size() && (words[k] == "epsd" || words[k] == "constant")) {
                spec.config.rolling_model = words[k] == "epsd" ? EPC_ROLLING_EPSD : EPC_ROLLING_CONSTANT_TORQUE;
                ++k;
            }
        } else if (key == "adhesion") {
            err = need_number("the surface energy Gamma of each surface (J/m^2)");
            // A negative or NaN Gamma is refused here, naming the keyword; the range is the library's
            // (its message names surface_energy).
            if (err.empty() && !(std::isfinite(v) && v > 0.0))
                return "adhesion: the surface energy Gamma must be a finite number > 0 (J/m^2), got " + words[k - 1];
            spec.config.effects |= EPC_EFFECT_ADHESION;
            spec.config.surface_energy = v;
            spec.config.adhesion_model = EPC_ADHESION_JKR;
            if (err.empty() && k < words.size() && (words[k] == "jkr" || words[k] == "dmt")) {
                spec.config.adhesion_model = words[k] == "jkr" ? EPC_ADHESION_JKR : EPC_ADHESION_DMT;
                ++k;
            }
        } else {
            return "unknown keyword '" + key +
                   "' (expected material2, yield_factor, parameters, damping, tangential, rolling or adhesion)";
        }
        if (!err.empty()) return err;
    }
    return "";
}

std::string mix_law_specs(const LawSpec& ii, const LawSpec& jj, LawSpec& ij) {
    const epc_law_config &a = ii.config, &b = jj.config;
    if (a.law != b.law) return "the two types use different laws (" + ii.law_name + ", " + jj.law_name + ")";
    if (ii.material2_given || jj.material2_given) return "a self pair with material2 cannot be mixed";
    bool same = a.effects == b.effects && a.yield_pressure_factor == b.yield_pressure_factor &&
                a.parameter_count == b.parameter_count && a.restitution == b.restitution &&
                a.friction_coefficient == b.friction_coefficient && a.rolling_friction == b.rolling_friction &&
                a.rolling_model == b.rolling_model && a.limit_damping == b.limit_damping &&
                a.surface_energy == b.surface_energy && a.adhesion_model == b.adhesion_model;
    for (int p = 0; same && p < a.parameter_count; ++p) same = a.parameters[p] == b.parameters[p];
    if (!same) return "the two types differ in effects or law parameters";
    ij = ii;
    ij.config.material2 = b.material1;
    ij.material2_given = true;
    return "";
}

std::string create_law(const LawSpec& spec, epc_law** law) {
    const int32_t status = epc_law_create(&spec.config, law);
    if (status == EPC_OK) return "";
    return std::string(epc_status_string(status)) + ": " + epc_last_error();
}

}  // namespace epc_lammps
