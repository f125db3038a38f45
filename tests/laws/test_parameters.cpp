// Law parameters by name: the C ABI's queries against the table of docs/physics.md "Law parameters" (written by
// hand), named parameters against the positional slots and the laws' closed forms, and bad names and values.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "law_reference.hpp"

using namespace lawref;

namespace {

struct DocRow {
    std::string law, name, default_text, range_text;
    int slot = -1;
};

std::string trim(const std::string& s) {
    const size_t a = s.find_first_not_of(" `"), b = s.find_last_not_of(" `");
    return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

// The rows of the table under "## Law parameters" in docs/physics.md.
std::vector<DocRow> documented_parameters() {
    std::ifstream in(EPC_DOCS_DIR "/physics.md");
    EXPECT_TRUE(in) << EPC_DOCS_DIR "/physics.md";
    std::vector<DocRow> rows;
    std::string line;
    bool inside = false;
    while (std::getline(in, line)) {
        if (line.rfind("## ", 0) == 0) inside = line == "## Law parameters";
        if (!inside || line.rfind("| ", 0) != 0 || line.rfind("| law ", 0) == 0) continue;
        std::vector<std::string> cells;
        std::stringstream cells_in(line.substr(1));
        std::string cell;
        while (std::getline(cells_in, cell, '|')) cells.push_back(trim(cell));
        if (cells.size() < 6) continue;
        rows.push_back(DocRow{cells[0], cells[2], cells[3], cells[4], std::stoi(cells[1])});
    }
    return rows;
}

int32_t law_id(const std::string& name) {
    int32_t id = 0;
    EXPECT_EQ(epc_law_from_name(name.c_str(), &id), EPC_OK) << name;
    return id;
}

epc_law_parameter_info info(int32_t law, int32_t k) {
    epc_law_parameter_info p{};
    p.struct_size = sizeof p;
    EXPECT_EQ(epc_law_parameter_info_get(law, k, &p), EPC_OK) << epc_last_error();
    return p;
}

double number(const std::string& text) { return text == "inf" ? std::numeric_limits<double>::infinity() : std::stod(text); }

}  // namespace

TEST(LawParameters, EveryParameterIsDocumentedWithItsDefaultAndRange) {
    const std::vector<DocRow> rows = documented_parameters();
    ASSERT_EQ(rows.size(), 14u) << "the table in docs/physics.md \"Law parameters\"";
    int total = 0;
    for (int32_t i = 0; i < epc_law_count(); ++i) {
        epc_law_info law{};
        law.struct_size = sizeof law;
        ASSERT_EQ(epc_law_info_get(i, &law), EPC_OK);
        int32_t count = -1;
        ASSERT_EQ(epc_law_parameter_count(law.law, &count), EPC_OK);
        total += count;
        for (int32_t k = 0; k < count; ++k) {
            const epc_law_parameter_info p = info(law.law, k);
            SCOPED_TRACE(std::string(law.name) + "." + p.name);
            const DocRow* row = nullptr;
            for (const DocRow& r : rows)
                if (r.law == law.name && r.slot == k) row = &r;
            ASSERT_NE(row, nullptr) << "not in docs/physics.md";
            EXPECT_EQ(row->name, p.name);
            const char* positional = nullptr;
            ASSERT_EQ(epc_law_parameter_name(law.law, k, &positional), EPC_OK);
            EXPECT_STREQ(positional, p.name);
            int32_t index = -1;
            ASSERT_EQ(epc_law_parameter_index(law.law, p.name, &index), EPC_OK);
            EXPECT_EQ(index, k);
            if (row->default_text.rfind("derived", 0) == 0) {
                EXPECT_EQ(p.default_derived, 1);
                EXPECT_EQ(p.default_value, 0.0);
            } else {
                EXPECT_EQ(p.default_derived, 0);
                EXPECT_DOUBLE_EQ(p.default_value, std::stod(row->default_text));
            }
            const std::string& range = row->range_text;
            if (range.front() == '{') {  // a selector {0, 1, ...}
                EXPECT_EQ(p.kind, EPC_PARAMETER_CHOICE);
                EXPECT_EQ(p.minimum, 0.0);
                EXPECT_EQ(p.maximum, static_cast<double>(std::count(range.begin(), range.end(), ',')));
                EXPECT_EQ(p.minimum_inclusive + p.maximum_inclusive, 2);
            } else {
                EXPECT_EQ(p.kind, EPC_PARAMETER_REAL);
                const size_t comma = range.find(','), close = range.find_first_of(")]");
                EXPECT_EQ(p.minimum_inclusive, range[0] == '[' ? 1 : 0);
                EXPECT_EQ(p.maximum_inclusive, range[close] == ']' ? 1 : 0);
                EXPECT_EQ(p.minimum, number(trim(range.substr(1, comma - 1))));
                EXPECT_EQ(p.maximum, number(trim(range.substr(comma + 1, close - comma - 1))));
                const std::string unit = trim(range.substr(close + 1));
                EXPECT_EQ(unit.rfind(p.unit, 0), 0u) << "unit " << p.unit << " vs " << unit;
            }
            EXPECT_GT(std::strlen(p.description), 5u);
        }
    }
    EXPECT_EQ(total, static_cast<int>(rows.size()));
    // √(2/3), the documented default restitution of walton_braun.
    EXPECT_EQ(info(EPC_LAW_WALTON_BRAUN, 1).default_value, std::sqrt(2.0 / 3.0));
}

TEST(LawParameters, ANamedParameterGivesTheForceOfThePositionalOneAndOfTheClosedForm) {
    // walton_braun with K_L = 1e6 N/m and e = 0.5: load to δ_m, then F = K_U (δ − δ_res), K_U = K_L/e² = 4e6 N/m,
    // δ_res = δ_m (1 − e²) (docs/physics.md "walton_braun").
    const double kl = 1e6, e = 0.5, dmax = 1e-5, d = 0.9e-5;
    epc_law_config named = config(EPC_LAW_WALTON_BRAUN, steel_on_flat());
    ASSERT_EQ(epc_law_config_set_parameter(&named, "restitution", e), EPC_OK) << epc_last_error();
    ASSERT_EQ(epc_law_config_set_parameter(&named, "loading_stiffness_N_per_m", kl), EPC_OK) << epc_last_error();
    EXPECT_EQ(named.parameter_count, 2);
    epc_law* raw = nullptr;
    ASSERT_EQ(epc_law_create(&named, &raw), EPC_OK) << epc_last_error();
    const LawPtr by_name(raw);
    const LawPtr by_slot = make_law(EPC_LAW_WALTON_BRAUN, steel_on_flat(), {kl, e});
    const double expected_unloading = kl / (e * e) * (d - dmax * (1 - e * e));
    for (const epc_law* law : {by_name.get(), by_slot.get()}) {
        ContactPtr c = make_contact(law, 1e-3);
        EXPECT_DOUBLE_EQ(force_at(c.get(), dmax), kl * dmax);
        EXPECT_NEAR(force_at(c.get(), d), expected_unloading, 1e-12 * kl * dmax);
    }
    // luding's k2max/k1 by name = the same slot positionally: the unloading stiffness below a maximum beyond δ*
    // is k2max = ratio k1 (docs/physics.md "luding").
    epc_law_config ludings = config(EPC_LAW_LUDING, steel_on_flat());
    ASSERT_EQ(epc_law_config_set_parameter(&ludings, "max_stiffness_ratio", 3.0), EPC_OK);
    ASSERT_EQ(epc_law_config_set_parameter(&ludings, "loading_stiffness_N_per_m", kl), EPC_OK);
    ASSERT_EQ(ludings.parameter_count, 2);
    EXPECT_EQ(ludings.parameters[0], kl);
    EXPECT_EQ(ludings.parameters[1], 3.0);
    ASSERT_EQ(epc_law_create(&ludings, &raw), EPC_OK) << epc_last_error();
    const LawPtr luding(raw);
    const double R = 1e-3, limit = 3.0 / 2.0 * 0.05 * 2 * R;  // δ* = k2max/(k2max − k1) φ_f 2R*
    ContactPtr c = make_contact(luding.get(), R);
    update(c.get(), 2 * limit);
    EXPECT_NEAR(update(c.get(), 1.9 * limit).stiffness, 3.0 * kl, 1e-9 * kl);
}

TEST(LawParameters, SettingASlotPastTheCountDefaultsTheSlotsInBetween) {
    epc_law_config c = config(EPC_LAW_LUDING, steel_on_flat());
    c.parameter_count = 0;
    c.parameters[0] = 123.0;  // not in use: parameter_count = 0
    c.parameters[1] = -7.0;
    ASSERT_EQ(epc_law_config_set_parameter(&c, "cohesion_stiffness_ratio", 0.5), EPC_OK) << epc_last_error();
    EXPECT_EQ(c.parameter_count, 3);
    EXPECT_EQ(c.parameters[0], 0.0);
    EXPECT_EQ(c.parameters[1], 0.0);
    EXPECT_EQ(c.parameters[2], 0.5);
    ASSERT_EQ(epc_law_config_set_parameter(&c, "max_stiffness_ratio", 4.0), EPC_OK);
    EXPECT_EQ(c.parameter_count, 3);
    EXPECT_EQ(c.parameters[1], 4.0);
    EXPECT_EQ(c.parameters[2], 0.5);
}

TEST(LawParameters, BadNamesAndValuesNameThemAndLeaveTheConfigUntouched) {
    struct Case {
        int32_t law;
        const char* name;
        double value;
        int32_t status;
        std::vector<std::string> words;
    };
    const double nan = std::nan(""), inf = HUGE_VAL;
    const std::vector<Case> cases = {
        {EPC_LAW_WALTON_BRAUN, "restitution", 1.5, EPC_ERR_INVALID_ARGUMENT, {"restitution", "1.5", "(0, 1]"}},
        {EPC_LAW_WALTON_BRAUN, "restitution", 0.0, EPC_ERR_INVALID_ARGUMENT, {"restitution", "= 0"}},
        {EPC_LAW_WALTON_BRAUN, "restitution", nan, EPC_ERR_INVALID_ARGUMENT, {"restitution", "nan"}},
        {EPC_LAW_LUDING, "max_stiffness_ratio", 1.0, EPC_ERR_INVALID_ARGUMENT, {"max_stiffness_ratio", "= 1:"}},
        {EPC_LAW_LUDING, "loading_stiffness_N_per_m", 2e25, EPC_ERR_INVALID_ARGUMENT, {"2e+25", "1e+25] N/m"}},
        {EPC_LAW_BRAKE, "hardness_ratio", inf, EPC_ERR_INVALID_ARGUMENT, {"hardness_ratio", "inf"}},
        {EPC_LAW_JACKSON_GREEN, "unloading_model", 0.5, EPC_ERR_INVALID_ARGUMENT, {"unloading_model", "0.5", "0 or 1"}},
        {EPC_LAW_KOGUT_ETSION, "unloading_model", 2.0, EPC_ERR_INVALID_ARGUMENT, {"unloading_model", "= 2"}},
        {EPC_LAW_LUDING, "stiffness", 1.0, EPC_ERR_INVALID_ARGUMENT,
         {"\"stiffness\"", "luding", "max_stiffness_ratio", "plasticity_depth"}},
        {EPC_LAW_HERTZ, "restitution", 0.5, EPC_ERR_INVALID_ARGUMENT, {"\"restitution\"", "hertz has no parameters"}},
        {77, "restitution", 0.5, EPC_ERR_UNKNOWN_LAW, {"77"}},
    };
    for (const Case& k : cases) {
        SCOPED_TRACE(std::string(k.name) + " = " + std::to_string(k.value));
        epc_law_config c = config(k.law == 77 ? EPC_LAW_HERTZ : k.law, steel_on_flat(), {0.0, 0.0});
        c.law = k.law;
        epc_law_config before;
        std::memcpy(&before, &c, sizeof c);
        EXPECT_EQ(epc_law_config_set_parameter(&c, k.name, k.value), k.status);
        EXPECT_EQ(std::memcmp(&before, &c, sizeof c), 0) << "the config was modified";
        const std::string message = epc_last_error();
        for (const std::string& w : k.words) EXPECT_NE(message.find(w), std::string::npos) << message;
    }
    epc_law_config c = config(EPC_LAW_LUDING, steel_on_flat());
    EXPECT_EQ(epc_law_config_set_parameter(nullptr, "restitution", 0.5), EPC_ERR_NULL_POINTER);
    EXPECT_EQ(epc_law_config_set_parameter(&c, nullptr, 0.5), EPC_ERR_NULL_POINTER);
    c.parameter_count = 9;
    EXPECT_EQ(epc_law_config_set_parameter(&c, "max_stiffness_ratio", 2.0), EPC_ERR_INVALID_ARGUMENT);
    EXPECT_NE(std::string(epc_last_error()).find("parameter_count = 9"), std::string::npos) << epc_last_error();
    c.parameter_count = 0;
    c.struct_size = 8;
    EXPECT_EQ(epc_law_config_set_parameter(&c, "max_stiffness_ratio", 2.0), EPC_ERR_STRUCT_SIZE);
    epc_law_parameter_info p{};
    p.struct_size = sizeof p;
    EXPECT_EQ(epc_law_parameter_info_get(EPC_LAW_LUDING, 4, &p), EPC_ERR_INVALID_ARGUMENT);
    EXPECT_EQ(epc_law_parameter_info_get(EPC_LAW_HERTZ, 0, &p), EPC_ERR_INVALID_ARGUMENT);
    p.struct_size = 8;
    EXPECT_EQ(epc_law_parameter_info_get(EPC_LAW_LUDING, 0, &p), EPC_ERR_STRUCT_SIZE);
    int32_t k = 0;
    EXPECT_EQ(epc_law_parameter_index(EPC_LAW_LUDING, "nope", &k), EPC_ERR_INVALID_ARGUMENT);
    EXPECT_EQ(epc_law_parameter_count(0, &k), EPC_ERR_UNKNOWN_LAW);
}

TEST(LawParameters, AMaterialDependentLimitIsCheckedWhenTheLawIsCreated) {
    // brake: δ_p/δ_y must exceed 9 (H/p_y)², with H = 2.8 σ_y and p_y = A_y σ_y, A_y = 1.295 exp(0.736 ν).
    const double h = 2.8 / yield_factor(0.3), limit = 9 * h * h;
    epc_law_config c = config(EPC_LAW_BRAKE, steel_on_flat());
    ASSERT_EQ(epc_law_config_set_parameter(&c, "plastic_onset_ratio", 0.9 * limit), EPC_OK);  // in (1, inf)
    epc_law* law = nullptr;
    EXPECT_EQ(epc_law_create(&c, &law), EPC_ERR_INVALID_ARGUMENT);
    EXPECT_EQ(law, nullptr);
    EXPECT_NE(std::string(epc_last_error()).find("plastic_onset_ratio"), std::string::npos) << epc_last_error();
    ASSERT_EQ(epc_law_config_set_parameter(&c, "plastic_onset_ratio", 1.5 * limit), EPC_OK);
    ASSERT_EQ(epc_law_create(&c, &law), EPC_OK) << epc_last_error();
    epc_law_destroy(&law);
}

TEST(LawParameters, ScenesTakeParametersByName) {
    auto scene_force = [](const std::string& parameters) {
        const std::string json =
            R"({"materials": {"steel": {"youngs_modulus": 210e9, "poisson_ratio": 0.3, "yield_stress": 1e9},
                "wall": {"rigid_flat": true}},
                "interactions": [{"between": ["steel", "wall"], "law": "walton_braun", "parameters": )" +
            parameters + "}]}";
        epc_scene* scene = nullptr;
        EXPECT_EQ(epc_scene_load_string(json.c_str(), &scene), EPC_OK) << epc_last_error();
        const epc_law* law = nullptr;
        EXPECT_EQ(epc_scene_law(scene, "steel", "wall", &law), EPC_OK);
        ContactPtr c = make_contact(law, 1e-3);
        update(c.get(), 1e-5);
        const double f = force_at(c.get(), 0.9e-5);
        c.reset();
        epc_scene_destroy(&scene);
        return f;
    };
    // K_U (δ − δ_m (1 − e²)), K_U = K_L/e² = 4e6 N/m at e = 0.5.
    const double expected = 4e6 * (0.9e-5 - 1e-5 * 0.75);
    EXPECT_NEAR(scene_force(R"({"restitution": 0.5, "loading_stiffness_N_per_m": 1e6})"), expected, 1e-12);
    EXPECT_NEAR(scene_force("[1e6, 0.5]"), expected, 1e-12);
    epc_scene* scene = nullptr;
    const std::string bad =
        R"({"materials": {"steel": {"youngs_modulus": 210e9, "poisson_ratio": 0.3, "yield_stress": 1e9}},
            "interactions": [{"between": ["steel", "steel"], "law": "luding", "parameters": {"plasticity_depth": 2}}]})";
    EXPECT_EQ(epc_scene_load_string(bad.c_str(), &scene), EPC_ERR_INVALID_ARGUMENT);
    EXPECT_EQ(scene, nullptr);
    const std::string message = epc_last_error();
    EXPECT_NE(message.find("interactions[0].parameters.plasticity_depth"), std::string::npos) << message;
    EXPECT_NE(message.find("= 2"), std::string::npos) << message;
}
