// Bad input at every entry point of the C ABI (table in docs/bad_input.md): NaN, Inf, negative, zero,
// NULL, mismatched sizes and wrong struct sizes each give their specific status, a message that names the
// parameter (and its value where it has one), and leave every output and state untouched.
// Laws come from the catalogue, so a new law is held to the same rules without an edit here.
#include <gtest/gtest.h>

#include <climits>
#include <cstddef>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include "law_test.hpp"

namespace {

using limits = std::numeric_limits<double>;
const double nan_ = limits::quiet_NaN(), inf_ = limits::infinity();

// The status, and every word in the message.
void expect_error(int32_t status, int32_t expected, const std::vector<std::string>& words, const std::string& what) {
    EXPECT_EQ(status, expected) << what << ": " << epc_last_error();
    const std::string message = epc_last_error();
    for (const auto& w : words)
        EXPECT_NE(message.find(w), std::string::npos) << what << ": '" << w << "' not in \"" << message << "\"";
}

template <class T>
std::vector<unsigned char> bytes_of(const T& x) {
    std::vector<unsigned char> b(sizeof x);
    std::memcpy(b.data(), &x, sizeof x);
    return b;
}

// "nan", "inf", "-1", "0": how format_value spells what the message must show.
std::string spelled(double v) {
    char buffer[40];
    std::snprintf(buffer, sizeof buffer, "%.17g", v);
    return buffer;
}

struct EntryPoints : stress::LawTest {
    stress::PairCase flat = stress::steel_on_flat();
    stress::PairCase spheres = stress::representative_pairs()[1];
    epc_law_config config(const stress::PairCase& p) const { return stress::make_config(law_case(), p); }
    // Does the law need σ_y > 0? (It reports a yield pressure.)
    bool yields() {
        auto law = stress::create_law(law_case(), flat);
        return law && stress::scales_of(law.get(), 1e-3).yield_pressure > 0;
    }
    int32_t parameter_count() const {
        int32_t k = 0;
        const char* name = nullptr;
        while (k < EPC_MAX_LAW_PARAMETERS && epc_law_parameter_name(law_case().id, k, &name) == EPC_OK) ++k;
        return k;
    }
    void expect_create_fails(const epc_law_config& c, int32_t status, const std::vector<std::string>& words,
                             const std::string& what) {
        epc_law* law = reinterpret_cast<epc_law*>(0x1);
        expect_error(epc_law_create(&c, &law), status, words, law_case().name + ", " + what);
        EXPECT_EQ(law, nullptr) << what << ": *law not reset to NULL";
        if (law && law != reinterpret_cast<epc_law*>(0x1)) epc_law_destroy(&law);
    }
};

}  // namespace

// ---------------------------------------------------------------------------------------------------- law config
TEST_P(EntryPoints, LawCreateRejectsEveryBadMaterialValue) {
    const bool needs_yield = yields();
    struct Field {
        const char* name;
        double epc_material::*member;
    };
    const Field fields[] = {{"youngs_modulus", &epc_material::youngs_modulus},
                            {"poisson_ratio", &epc_material::poisson_ratio},
                            {"yield_stress", &epc_material::yield_stress}};
    for (int body = 1; body <= 2; ++body) {
        for (const Field& f : fields) {
            std::vector<double> bad = {nan_, inf_, -inf_, -1.0};
            if (f.member == &epc_material::youngs_modulus) bad.push_back(0.0);
            if (f.member == &epc_material::poisson_ratio) bad.insert(bad.end(), {0.5, 0.50000001, -1e-300, 1.0});
            if (f.member == &epc_material::yield_stress && needs_yield) bad.push_back(0.0);
            for (double v : bad) {
                epc_law_config c = config(body == 1 ? flat : spheres);
                epc_material& m = body == 1 ? c.material1 : c.material2; // (not `(a ? b : c).*p`: GCC 12 copies)
                m.*f.member = v;
                const std::string param = std::string("material") + char('0' + body) + "." + f.name;
                expect_create_fails(c, EPC_ERR_INVALID_ARGUMENT, {param, spelled(v)}, param + " = " + spelled(v));
            }
        }
    }
    // A rigid flat ignores material2 entirely, even NaN.
    epc_law_config c = config(flat);
    c.material2 = epc_material{nan_, nan_, nan_};
    epc_law* law = nullptr;
    EXPECT_EQ(epc_law_create(&c, &law), EPC_OK) << epc_last_error();
    epc_law_destroy(&law);
    if (!needs_yield && law_case().state_size == 0) { // an elastic law ignores σ_y, but not a NaN: 0 is fine
        c = config(flat);
        c.material1.yield_stress = 0;
        EXPECT_EQ(epc_law_create(&c, &law), EPC_OK) << epc_last_error();
        epc_law_destroy(&law);
    }
}

TEST_P(EntryPoints, LawCreateRejectsBadConfigFields) {
    struct Case {
        std::function<void(epc_law_config&)> edit;
        int32_t status;
        std::vector<std::string> words;
        const char* what;
    };
    const int32_t n = parameter_count();
    std::vector<Case> cases = {
        {[](epc_law_config& c) { c.struct_size = 0; }, EPC_ERR_STRUCT_SIZE, {"epc_law_config.struct_size = 0"}, "size 0"},
        {[](epc_law_config& c) { c.struct_size = -1; }, EPC_ERR_STRUCT_SIZE, {"struct_size = -1"}, "size -1"},
        {[](epc_law_config& c) { c.struct_size = offsetof(epc_law_config, surface_energy) - 8; }, EPC_ERR_STRUCT_SIZE,
         {"struct_size"}, "a smaller struct than 0.1.0's"},
        {[](epc_law_config& c) { c.struct_size = offsetof(epc_law_config, surface_energy) + 4; }, EPC_ERR_STRUCT_SIZE,
         {"struct_size"}, "between the 0.1.0 and 0.2.0 sizes"},
        {[](epc_law_config& c) {
             c.struct_size = offsetof(epc_law_config, surface_energy);
             c.effects = EPC_EFFECT_ADHESION;
             c.surface_energy = 0.1;
         },
         EPC_ERR_STRUCT_SIZE, {"struct_size", "epc_law_config_init_v2"}, "adhesion in the 0.1.0 struct"},
        {[](epc_law_config& c) { c.effects = EPC_EFFECT_ADHESION; c.surface_energy = 0.1; c.adhesion_model = 3; },
         EPC_ERR_INVALID_ARGUMENT, {"adhesion_model = 3", "EPC_ADHESION_DMT"}, "unknown adhesion model"},
        {[](epc_law_config& c) { c.effects = EPC_EFFECT_ADHESION; c.surface_energy = 0.1; c.adhesion_model = -1; },
         EPC_ERR_INVALID_ARGUMENT, {"adhesion_model = -1"}, "adhesion model -1"},
        {[](epc_law_config& c) { c.adhesion_model = EPC_ADHESION_DMT; }, EPC_ERR_INVALID_ARGUMENT,
         {"adhesion_model = 2", "without the adhesion effect"}, "adhesion model without adhesion"},
        {[](epc_law_config& c) { c.effects = EPC_EFFECT_ADHESION; c.surface_energy = nan_; c.adhesion_model = 2; },
         EPC_ERR_INVALID_ARGUMENT, {"surface_energy = nan"}, "DMT with a NaN surface energy"},
        {[](epc_law_config& c) { c.struct_size += 8; }, EPC_ERR_STRUCT_SIZE, {"struct_size"}, "a newer, larger struct"},
        {[](epc_law_config& c) { c.law = 0; }, EPC_ERR_UNKNOWN_LAW, {"law id 0"}, "law 0"},
        {[](epc_law_config& c) { c.law = -1; }, EPC_ERR_UNKNOWN_LAW, {"-1"}, "law -1"},
        {[](epc_law_config& c) { c.law = INT32_MAX; }, EPC_ERR_UNKNOWN_LAW, {"2147483647"}, "law INT32_MAX"},
        {[](epc_law_config& c) { c.second_body = 0; }, EPC_ERR_INVALID_ARGUMENT, {"second_body = 0"}, "second body 0"},
        {[](epc_law_config& c) { c.second_body = 3; }, EPC_ERR_INVALID_ARGUMENT, {"second_body = 3"}, "second body 3"},
        {[](epc_law_config& c) { c.yield_pressure_factor = nan_; }, EPC_ERR_INVALID_ARGUMENT, {"yield_pressure_factor", "nan"}, "A_y NaN"},
        {[](epc_law_config& c) { c.yield_pressure_factor = -1; }, EPC_ERR_INVALID_ARGUMENT, {"yield_pressure_factor", "-1"}, "A_y < 0"},
        {[](epc_law_config& c) { c.yield_pressure_factor = 10.5; }, EPC_ERR_INVALID_ARGUMENT, {"yield_pressure_factor", "10.5"}, "A_y > 10"},
        {[](epc_law_config& c) { c.parameter_count = -1; }, EPC_ERR_INVALID_ARGUMENT, {"parameter_count = -1"}, "count -1"},
        {[n](epc_law_config& c) { c.parameter_count = n + 1; }, EPC_ERR_INVALID_ARGUMENT, {"parameter_count = " + std::to_string(n + 1)}, "one parameter too many"},
        {[](epc_law_config& c) { c.effects = 16; }, EPC_ERR_UNSUPPORTED, {"effects = 16"}, "unknown effect bit"},
        {[](epc_law_config& c) { c.effects = -1; }, EPC_ERR_UNSUPPORTED, {"effects = -1"}, "effects -1"},
        {[](epc_law_config& c) { c.effects = EPC_EFFECT_DAMPING; c.restitution = 0; }, EPC_ERR_INVALID_ARGUMENT, {"restitution = 0"}, "e = 0"},
        {[](epc_law_config& c) { c.effects = EPC_EFFECT_DAMPING; c.restitution = 1.5; }, EPC_ERR_INVALID_ARGUMENT, {"restitution = 1.5"}, "e > 1"},
        {[](epc_law_config& c) { c.effects = EPC_EFFECT_DAMPING; c.restitution = nan_; }, EPC_ERR_INVALID_ARGUMENT, {"restitution = nan"}, "e NaN"},
        {[](epc_law_config& c) { c.effects = EPC_EFFECT_TANGENTIAL; c.friction_coefficient = -0.1; }, EPC_ERR_INVALID_ARGUMENT, {"friction_coefficient = -0.1"}, "mu < 0"},
        {[](epc_law_config& c) { c.effects = EPC_EFFECT_TANGENTIAL; c.friction_coefficient = inf_; }, EPC_ERR_INVALID_ARGUMENT, {"friction_coefficient = inf"}, "mu Inf"},
        {[](epc_law_config& c) { c.effects = EPC_EFFECT_ROLLING; c.rolling_friction = nan_; }, EPC_ERR_INVALID_ARGUMENT, {"rolling_friction = nan"}, "mu_r NaN"},
        {[](epc_law_config& c) { c.effects = EPC_EFFECT_ROLLING; c.rolling_model = 0; }, EPC_ERR_INVALID_ARGUMENT, {"rolling_model = 0"}, "rolling model 0"},
        {[](epc_law_config& c) { c.effects = EPC_EFFECT_ROLLING; c.rolling_model = 3; }, EPC_ERR_INVALID_ARGUMENT, {"rolling_model = 3"}, "rolling model 3"},
        {[](epc_law_config& c) { c.effects = EPC_EFFECT_ADHESION; c.surface_energy = -0.1; }, EPC_ERR_INVALID_ARGUMENT, {"surface_energy = -0.1"}, "Gamma < 0"},
        {[](epc_law_config& c) { c.effects = EPC_EFFECT_ADHESION; c.surface_energy = nan_; }, EPC_ERR_INVALID_ARGUMENT, {"surface_energy = nan"}, "Gamma NaN"},
        {[](epc_law_config& c) { c.effects = EPC_EFFECT_ADHESION; c.surface_energy = inf_; }, EPC_ERR_INVALID_ARGUMENT, {"surface_energy = inf"}, "Gamma Inf"},
        {[](epc_law_config& c) { c.effects = EPC_EFFECT_ADHESION; c.surface_energy = 0; }, EPC_ERR_INVALID_ARGUMENT, {"surface_energy = 0"}, "Gamma 0 with the effect"},
        {[](epc_law_config& c) { c.effects = EPC_EFFECT_DAMPING; c.surface_energy = 0.1; }, EPC_ERR_INVALID_ARGUMENT, {"surface_energy = 0.1", "without the adhesion effect"}, "Gamma without the effect"},
    };
    if (n > 0) {
        const char* name = nullptr;
        epc_law_parameter_name(law_case().id, 0, &name);
        cases.push_back({[n](epc_law_config& c) { c.parameter_count = n; c.parameters[0] = nan_; },
                         EPC_ERR_INVALID_ARGUMENT, {"nan", name ? name : "parameters[0]"}, "parameters[0] NaN"});
    }
    for (const auto& k : cases) {
        epc_law_config c = config(flat);
        k.edit(c);
        expect_create_fails(c, k.status, k.words, k.what);
    }
    epc_law* law = reinterpret_cast<epc_law*>(0x1);
    expect_error(epc_law_create(nullptr, &law), EPC_ERR_NULL_POINTER, {"config"}, "config NULL");
    EXPECT_EQ(law, nullptr);
    const epc_law_config c = config(flat);
    expect_error(epc_law_create(&c, nullptr), EPC_ERR_NULL_POINTER, {"law"}, "law NULL");
    expect_error(epc_law_config_init(nullptr), EPC_ERR_NULL_POINTER, {"config"}, "init NULL");
}

// Inside the documented ranges a law is created, or refused with a documented status naming a parameter: never
// EPC_ERR_INTERNAL ("a bug"). A_y over (0, 10], E/σ_y from 10 to 1e5, ν over [0, 0.5), flat and sphere pairs.
TEST_P(EntryPoints, DocumentedRangesNeverGiveInternalErrors) {
    int internal = 0, tried = 0;
    for (double factor : {0.0, 1e-3, 0.01, 0.05, 0.1, 1.0, 10.0})
        for (double ratio : {10.0, 100.0, 1e3, 1e4, 1e5})
            for (double nu : {0.0, 0.3, 0.499})
                for (bool on_flat : {true, false}) {
                    epc_law_config c = config(on_flat ? flat : spheres);
                    c.material1 = epc_material{100e9, nu, 100e9 / ratio};
                    c.material2 = c.material1;
                    c.yield_pressure_factor = factor;
                    epc_law* law = nullptr;
                    const int32_t status = epc_law_create(&c, &law);
                    ++tried;
                    if (status == EPC_ERR_INTERNAL && internal++ < 3)
                        ADD_FAILURE() << law_case().name << ": EPC_ERR_INTERNAL at A_y = " << factor << ", E/σ_y = "
                                      << ratio << ", ν = " << nu << (on_flat ? " on a flat" : " sphere pair") << ": "
                                      << epc_last_error();
                    epc_law_destroy(&law);
                }
    EXPECT_EQ(internal, 0) << "of " << tried << " documented configurations";
}

// ------------------------------------------------------------------------------------------------- law queries
TEST_P(EntryPoints, LawQueriesRejectNullAndOutOfRange) {
    auto law = stress::create_law(law_case(), flat);
    ASSERT_NE(law, nullptr);
    int32_t i32 = 12345;
    int64_t i64 = 12345;
    const char* name = "untouched";
    expect_error(epc_law_id(nullptr, &i32), EPC_ERR_NULL_POINTER, {"law"}, "law_id");
    expect_error(epc_law_id(law.get(), nullptr), EPC_ERR_NULL_POINTER, {"id"}, "law_id");
    expect_error(epc_law_state_size(nullptr, &i64), EPC_ERR_NULL_POINTER, {"law"}, "state_size");
    expect_error(epc_law_state_size(law.get(), nullptr), EPC_ERR_NULL_POINTER, {"size"}, "state_size");
    expect_error(epc_law_effects(nullptr, &i32), EPC_ERR_NULL_POINTER, {"law"}, "effects");
    expect_error(epc_law_effects(law.get(), nullptr), EPC_ERR_NULL_POINTER, {}, "effects");
    EXPECT_EQ(i32, 12345);
    EXPECT_EQ(i64, 12345);
    const int64_t slots = law_case().state_size;
    for (int64_t slot : {int64_t{-1}, slots, int64_t{INT64_MAX}, int64_t{INT64_MIN}}) {
        expect_error(epc_law_state_slot_name(law.get(), slot, &name), EPC_ERR_INVALID_ARGUMENT,
                     {"slot = " + std::to_string(slot)}, "slot name");
        expect_error(epc_law_state_slot_swap_sign(law.get(), slot, &i32), EPC_ERR_INVALID_ARGUMENT,
                     {"slot = " + std::to_string(slot)}, "swap sign");
    }
    EXPECT_STREQ(name, "untouched");
    EXPECT_EQ(i32, 12345);
    expect_error(epc_law_state_slot_name(nullptr, 0, &name), EPC_ERR_NULL_POINTER, {"law"}, "slot name");
    expect_error(epc_law_state_slot_name(law.get(), 0, nullptr), EPC_ERR_NULL_POINTER, {"name"}, "slot name");

    epc_law_scales s;
    std::memset(&s, 0x5a, sizeof s);
    s.struct_size = sizeof s;
    const auto before = bytes_of(s);
    for (double r : {0.0, -0.0, -1.0, nan_, inf_, -inf_}) {
        expect_error(epc_law_scales_get(law.get(), r, &s), EPC_ERR_INVALID_ARGUMENT, {"effective_radius", spelled(r)},
                     "scales at R* = " + spelled(r));
        EXPECT_EQ(bytes_of(s), before);
    }
    s.struct_size = 8;
    expect_error(epc_law_scales_get(law.get(), 1e-3, &s), EPC_ERR_STRUCT_SIZE, {"epc_law_scales", "8"}, "scales size");
    expect_error(epc_law_scales_get(nullptr, 1e-3, &s), EPC_ERR_NULL_POINTER, {"law"}, "scales");
    expect_error(epc_law_scales_get(law.get(), 1e-3, nullptr), EPC_ERR_NULL_POINTER, {"scales"}, "scales");
}

TEST(EntryPointsCatalogue, InfoNameAndParameterLookupsRejectBadArguments) {
    epc_law_info info;
    std::memset(&info, 0x5a, sizeof info);
    info.struct_size = sizeof info;
    const auto before = bytes_of(info);
    for (int32_t index : {-1, epc_law_count(), INT32_MIN, INT32_MAX}) {
        expect_error(epc_law_info_get(index, &info), EPC_ERR_INVALID_ARGUMENT, {"index = " + std::to_string(index)},
                     "info");
        EXPECT_EQ(bytes_of(info), before);
    }
    info.struct_size = 0;
    expect_error(epc_law_info_get(0, &info), EPC_ERR_STRUCT_SIZE, {"epc_law_info"}, "info size");
    expect_error(epc_law_info_get(0, nullptr), EPC_ERR_NULL_POINTER, {"info"}, "info NULL");
    int32_t id = 777;
    const std::string long_name(10000, 'x');
    for (const char* name : {"", "Thornton", "thornton ", "no such law", long_name.c_str()}) {
        expect_error(epc_law_from_name(name, &id), EPC_ERR_UNKNOWN_LAW, {"is not known"}, std::string("name ") + name);
        EXPECT_EQ(id, 777);
    }
    expect_error(epc_law_from_name(nullptr, &id), EPC_ERR_NULL_POINTER, {"name"}, "name NULL");
    expect_error(epc_law_from_name("hertz", nullptr), EPC_ERR_NULL_POINTER, {"law"}, "out NULL");
    const char* name = "untouched";
    expect_error(epc_law_parameter_name(999, 0, &name), EPC_ERR_UNKNOWN_LAW, {"999"}, "parameter of law 999");
    expect_error(epc_law_parameter_name(EPC_LAW_THORNTON, -1, &name), EPC_ERR_INVALID_ARGUMENT, {"k = -1"}, "k -1");
    expect_error(epc_law_parameter_name(EPC_LAW_HERTZ, 0, nullptr), EPC_ERR_NULL_POINTER, {"name"}, "name NULL");
    EXPECT_STREQ(name, "untouched");
}

TEST(EntryPointsCatalogue, PairHelpersRejectEveryBadValue) {
    for (double bad : {0.0, -1.0, nan_, inf_, -inf_}) {
        double out = 42;
        expect_error(epc_effective_radius(bad, 1.0, &out), EPC_ERR_INVALID_ARGUMENT, {"radius1", spelled(bad)}, "R1");
        expect_error(epc_effective_radius(1.0, bad, &out), EPC_ERR_INVALID_ARGUMENT, {"radius2", spelled(bad)}, "R2");
        expect_error(epc_effective_mass(bad, 1.0, &out), EPC_ERR_INVALID_ARGUMENT, {"mass1", spelled(bad)}, "m1");
        expect_error(epc_effective_mass(1.0, bad, &out), EPC_ERR_INVALID_ARGUMENT, {"mass2", spelled(bad)}, "m2");
        EXPECT_EQ(out, 42);
    }
    expect_error(epc_effective_radius(1, 1, nullptr), EPC_ERR_NULL_POINTER, {"effective_radius"}, "R out");
    expect_error(epc_effective_mass(1, 1, nullptr), EPC_ERR_NULL_POINTER, {"effective_mass"}, "m out");
}

// ----------------------------------------------------------------------------------------------------- contacts
TEST_P(EntryPoints, ContactCreateRejectsBadRadiusMassAndNull) {
    auto law = stress::create_law(law_case(), flat);
    ASSERT_NE(law, nullptr);
    for (double r : {0.0, -0.0, -1e-3, nan_, inf_, -inf_}) {
        epc_contact* c = reinterpret_cast<epc_contact*>(0x1);
        expect_error(epc_contact_create(law.get(), r, 0.0, &c), EPC_ERR_INVALID_ARGUMENT,
                     {"effective_radius", spelled(r)}, "R* = " + spelled(r));
        EXPECT_EQ(c, nullptr);
    }
    for (double m : {-1.0, nan_, inf_, -inf_}) {
        epc_contact* c = reinterpret_cast<epc_contact*>(0x1);
        expect_error(epc_contact_create(law.get(), 1e-3, m, &c), EPC_ERR_INVALID_ARGUMENT,
                     {"effective_mass", spelled(m)}, "m* = " + spelled(m));
        EXPECT_EQ(c, nullptr);
    }
    epc_contact* c = reinterpret_cast<epc_contact*>(0x1);
    expect_error(epc_contact_create(nullptr, 1e-3, 0.0, &c), EPC_ERR_NULL_POINTER, {"law"}, "law NULL");
    EXPECT_EQ(c, nullptr);
    expect_error(epc_contact_create(law.get(), 1e-3, 0.0, nullptr), EPC_ERR_NULL_POINTER, {"contact"}, "out NULL");
    epc_contact_destroy(nullptr);
    epc_contact* none = nullptr;
    epc_contact_destroy(&none);
}

TEST_P(EntryPoints, ContactCallsRejectBadInputAndKeepState) {
    auto law = stress::create_law(law_case(), flat);
    ASSERT_NE(law, nullptr);
    const double R = 1e-3;
    const epc_law_scales s = stress::scales_of(law.get(), R);
    const double d = stress::reference_overlap(s, R);
    auto contact = stress::create_contact(law.get(), R);
    double f = 0;
    ASSERT_EQ(epc_contact_update(contact.get(), 10 * d, &f, nullptr, nullptr), EPC_OK);
    ASSERT_EQ(epc_contact_update(contact.get(), 5 * d, &f, nullptr, nullptr), EPC_OK);
    const int64_t n = law_case().state_size;
    const auto state = stress::get_state(contact.get(), n);
    const int32_t branch = stress::branch_of(contact.get());
    auto unchanged = [&](const std::string& what) {
        EXPECT_EQ(stress::get_state(contact.get(), n), state) << what;
        EXPECT_EQ(stress::branch_of(contact.get()), branch) << what;
    };
    for (double x : {nan_, inf_, -inf_}) {
        double out[3] = {1, 2, 3};
        expect_error(epc_contact_update(contact.get(), x, &out[0], &out[1], &out[2]), EPC_ERR_INVALID_ARGUMENT,
                     {"overlap", spelled(x)}, "overlap " + spelled(x));
        EXPECT_TRUE(out[0] == 1 && out[1] == 2 && out[2] == 3);
        unchanged("overlap " + spelled(x));
    }
    double out = 1;
    expect_error(epc_contact_update(contact.get(), std::nextafter(s.max_overlap, inf_), &out, nullptr, nullptr),
                 EPC_ERR_OVERLAP_RANGE, {"overlap", "exceeds"}, "beyond max_overlap");
    expect_error(epc_contact_update(nullptr, d, &out, nullptr, nullptr), EPC_ERR_NULL_POINTER, {"contact"}, "NULL");
    expect_error(epc_contact_update(contact.get(), d, nullptr, nullptr, nullptr), EPC_ERR_NULL_POINTER, {"force"}, "NULL");
    EXPECT_EQ(out, 1);
    unchanged("NULL force");

    // State copies: capacity and count must match the state size; values no update could produce are refused.
    std::vector<double> buffer(n + 2, -5.0);
    if (n > 0) {
        expect_error(epc_contact_get_state(contact.get(), buffer.data(), n - 1), EPC_ERR_CAPACITY,
                     {"capacity = " + std::to_string(n - 1)}, "capacity short");
        expect_error(epc_contact_get_state(contact.get(), nullptr, n), EPC_ERR_NULL_POINTER, {"state"}, "NULL state");
        expect_error(epc_contact_set_state(contact.get(), nullptr, n), EPC_ERR_NULL_POINTER, {"state"}, "NULL state");
    }
    expect_error(epc_contact_get_state(contact.get(), buffer.data(), -1), EPC_ERR_CAPACITY, {"capacity = -1"},
                 "capacity -1");
    for (double b : buffer) EXPECT_EQ(b, -5.0);
    for (int64_t count : {n + 1, n - 1, int64_t{-1}}) {
        if (count == n) continue;
        expect_error(epc_contact_set_state(contact.get(), buffer.data(), count), EPC_ERR_CAPACITY,
                     {"count = " + std::to_string(count)}, "set_state count");
        unchanged("set_state count");
    }
    for (int64_t k = 0; k < n; ++k) {
        const char* slot = nullptr;
        ASSERT_EQ(epc_law_state_slot_name(law.get(), k, &slot), EPC_OK);
        for (double x : {nan_, inf_, -inf_}) {
            std::vector<double> bad = state;
            bad[k] = x;
            const int32_t status = epc_contact_set_state(contact.get(), bad.data(), n);
            EXPECT_EQ(status, EPC_ERR_INVALID_STATE) << slot << " = " << x << ": " << epc_last_error();
            const std::string message = epc_last_error();
            EXPECT_TRUE(message.find(slot) != std::string::npos ||
                        message.find("slot " + std::to_string(k)) != std::string::npos)
                << "the message does not name slot " << k << " (" << slot << "): " << message;
            unchanged(std::string("set_state ") + slot);
        }
    }
    expect_error(epc_contact_get_state(nullptr, buffer.data(), n), EPC_ERR_NULL_POINTER, {"contact"}, "get NULL");
    expect_error(epc_contact_set_state(nullptr, buffer.data(), n), EPC_ERR_NULL_POINTER, {"contact"}, "set NULL");
    int32_t br = 99;
    expect_error(epc_contact_branch(nullptr, &br), EPC_ERR_NULL_POINTER, {"contact"}, "branch NULL");
    expect_error(epc_contact_branch(contact.get(), nullptr), EPC_ERR_NULL_POINTER, {"branch"}, "branch out NULL");
    EXPECT_EQ(br, 99);
    expect_error(epc_contact_reset(nullptr), EPC_ERR_NULL_POINTER, {"contact"}, "reset NULL");
    unchanged("the end");
}

TEST_P(EntryPoints, EffectUpdatesRejectBadEffectInputs) {
    epc_law_config c = config(flat);
    c.effects = EPC_EFFECT_DAMPING | EPC_EFFECT_TANGENTIAL | EPC_EFFECT_ROLLING;
    c.restitution = 0.5;
    c.friction_coefficient = 0.3;
    c.rolling_friction = 0.01;
    epc_law* raw = nullptr;
    ASSERT_EQ(epc_law_create(&c, &raw), EPC_OK) << epc_last_error();
    stress::LawPtr law(raw);
    const double R = 1e-3;
    const double d = stress::reference_overlap(stress::scales_of(law.get(), R), R);
    auto contact = stress::create_contact(law.get(), R, 1e-3);
    auto massless = stress::create_contact(law.get(), R, 0.0);
    int64_t n = 0;
    epc_law_state_size(law.get(), &n);
    double f = 0;
    expect_error(epc_contact_update(contact.get(), d, &f, nullptr, nullptr), EPC_ERR_UNSUPPORTED,
                 {"epc_contact_update_effects"}, "the bare update on a law with effects");
    epc_contact_input good{};
    good.struct_size = sizeof good;
    good.overlap = d;
    good.overlap_rate = 0.1;
    good.normal[2] = 1.0;
    epc_contact_output out;
    std::memset(&out, 0x5a, sizeof out);
    out.struct_size = sizeof out;
    ASSERT_EQ(epc_contact_update_effects(contact.get(), &good, &out), EPC_OK) << epc_last_error();
    const auto state = stress::get_state(contact.get(), n);
    std::memset(&out, 0x5a, sizeof out);
    out.struct_size = sizeof out;
    const auto out_before = bytes_of(out);
    struct Case {
        std::function<void(epc_contact_input&)> edit;
        std::vector<std::string> words;
    };
    const std::vector<Case> cases = {
        {[](epc_contact_input& i) { i.overlap = nan_; }, {"overlap", "nan"}},
        {[](epc_contact_input& i) { i.overlap_rate = nan_; }, {"overlap_rate", "nan"}},
        {[](epc_contact_input& i) { i.overlap_rate = inf_; }, {"overlap_rate", "inf"}},
        {[](epc_contact_input& i) { i.normal[2] = 0.0; }, {"normal", "unit"}},
        {[](epc_contact_input& i) { i.normal[2] = 2.0; }, {"normal", "unit"}},
        {[](epc_contact_input& i) { i.normal[0] = nan_; }, {"normal"}},
        {[](epc_contact_input& i) { i.tangential_increment[1] = inf_; }, {"tangential_increment"}},
        {[](epc_contact_input& i) { i.rotation_increment[0] = nan_; }, {"rotation_increment"}},
    };
    for (const auto& k : cases) {
        epc_contact_input in = good;
        k.edit(in);
        expect_error(epc_contact_update_effects(contact.get(), &in, &out), EPC_ERR_INVALID_ARGUMENT, k.words,
                     law_case().name + " with effects");
        EXPECT_EQ(bytes_of(out), out_before);
        EXPECT_EQ(stress::get_state(contact.get(), n), state);
    }
    expect_error(epc_contact_update_effects(massless.get(), &good, &out), EPC_ERR_INVALID_ARGUMENT,
                 {"effective_mass", "damping"}, "damping without a mass");
    epc_contact_input small = good;
    small.struct_size = 8;
    expect_error(epc_contact_update_effects(contact.get(), &small, &out), EPC_ERR_STRUCT_SIZE, {"epc_contact_input"}, "input size");
    epc_contact_output small_out = out;
    small_out.struct_size = 8;
    expect_error(epc_contact_update_effects(contact.get(), &good, &small_out), EPC_ERR_STRUCT_SIZE, {"epc_contact_output"}, "output size");
    expect_error(epc_contact_update_effects(contact.get(), nullptr, &out), EPC_ERR_NULL_POINTER, {"input"}, "NULL input");
    expect_error(epc_contact_update_effects(contact.get(), &good, nullptr), EPC_ERR_NULL_POINTER, {"output"}, "NULL output");
    expect_error(epc_contact_update_effects(nullptr, &good, &out), EPC_ERR_NULL_POINTER, {"contact"}, "NULL contact");
    EXPECT_EQ(bytes_of(out), out_before);
    EXPECT_EQ(stress::get_state(contact.get(), n), state);
}

// -------------------------------------------------------------------------------------------------------- batch
TEST_P(EntryPoints, BatchRejectsEveryBadShapeAndValueBeforeWriting) {
    auto law = stress::create_law(law_case(), flat);
    ASSERT_NE(law, nullptr);
    const int64_t n = 5, slots = law_case().state_size;
    const double R0 = 1e-3;
    const epc_law_scales s = stress::scales_of(law.get(), R0);
    const double d = stress::reference_overlap(s, R0);
    std::vector<double> overlap = {d, 2 * d, 3 * d, 4 * d, 5 * d}, radius(n, R0);
    std::vector<double> state(static_cast<size_t>(std::max<int64_t>(slots, 1) * n), 0.0);
    std::vector<double> force(n, -7), stiffness(n, -7), contact_radius(n, -7);
    std::vector<int32_t> branch(n, -7);
    epc_batch b;
    ASSERT_EQ(epc_batch_init(&b), EPC_OK);
    b.count = n;
    b.overlap = overlap.data();
    b.effective_radius = radius.data();
    b.state = slots > 0 ? state.data() : nullptr;
    b.state_slot_stride = n; // SoA
    b.state_contact_stride = 1;
    b.force = force.data();
    b.stiffness = stiffness.data();
    b.contact_radius = contact_radius.data();
    b.branch = branch.data();
    ASSERT_EQ(epc_batch_update(law.get(), &b), EPC_OK) << epc_last_error();
    const auto good_state = state;
    for (int64_t i = 0; i < n; ++i) overlap[i] *= 0.7; // the next call would unload: refused as a whole
    std::fill(force.begin(), force.end(), -7);
    std::fill(stiffness.begin(), stiffness.end(), -7);
    std::fill(contact_radius.begin(), contact_radius.end(), -7);
    std::fill(branch.begin(), branch.end(), -7);
    const epc_batch good = b;
    struct Case {
        std::function<void(epc_batch&, std::vector<double>&, std::vector<double>&, std::vector<double>&)> edit;
        int32_t status;
        std::vector<std::string> words;
        const char* what;
    };
    using V = std::vector<double>;
    std::vector<Case> cases = {
        {[](epc_batch& x, V&, V&, V&) { x.struct_size = 0; }, EPC_ERR_STRUCT_SIZE, {"epc_batch.struct_size = 0"}, "size 0"},
        {[](epc_batch& x, V&, V&, V&) { x.struct_size -= 8; }, EPC_ERR_STRUCT_SIZE, {"epc_batch"}, "older struct"},
        {[](epc_batch& x, V&, V&, V&) { x.count = -1; }, EPC_ERR_INVALID_ARGUMENT, {"count = -1"}, "count -1"},
        {[](epc_batch& x, V&, V&, V&) { x.overlap = nullptr; }, EPC_ERR_NULL_POINTER, {"overlap is NULL"}, "overlap NULL"},
        {[](epc_batch& x, V&, V&, V&) { x.effective_radius = nullptr; }, EPC_ERR_NULL_POINTER, {"effective_radius is NULL"}, "R NULL"},
        {[](epc_batch& x, V&, V&, V&) { x.force = nullptr; }, EPC_ERR_NULL_POINTER, {"force is NULL"}, "force NULL"},
        {[](epc_batch& x, V&, V&, V&) { x.overlap_stride = -1; }, EPC_ERR_INVALID_ARGUMENT, {"overlap_stride = -1"}, "stride -1"},
        {[](epc_batch& x, V&, V&, V&) { x.effective_radius_stride = -2; }, EPC_ERR_INVALID_ARGUMENT, {"effective_radius_stride = -2"}, "stride -2"},
        {[](epc_batch& x, V&, V&, V&) { x.force_stride = 0; }, EPC_ERR_INVALID_ARGUMENT, {"force_stride = 0"}, "output broadcast"},
        {[](epc_batch& x, V&, V&, V&) { x.stiffness_stride = 0; }, EPC_ERR_INVALID_ARGUMENT, {"stiffness_stride = 0"}, "output broadcast"},
        {[](epc_batch& x, V&, V&, V&) { x.contact_radius_stride = -1; }, EPC_ERR_INVALID_ARGUMENT, {"contact_radius_stride = -1"}, "stride -1"},
        {[](epc_batch& x, V&, V&, V&) { x.branch_stride = 0; }, EPC_ERR_INVALID_ARGUMENT, {"branch_stride = 0"}, "output broadcast"},
        {[](epc_batch&, V& o, V&, V&) { o[2] = nan_; }, EPC_ERR_INVALID_ARGUMENT, {"overlap[2]", "nan"}, "overlap NaN"},
        {[](epc_batch&, V& o, V&, V&) { o[4] = -inf_; }, EPC_ERR_INVALID_ARGUMENT, {"overlap[4]", "-inf"}, "overlap -Inf"},
        {[](epc_batch&, V& o, V&, V&) { o[3] = 2.0; }, EPC_ERR_OVERLAP_RANGE, {"overlap[3]", "exceeds"}, "beyond range"},
        {[](epc_batch&, V&, V& r, V&) { r[1] = 0.0; }, EPC_ERR_INVALID_ARGUMENT, {"effective_radius[1]", "= 0"}, "R 0"},
        {[](epc_batch&, V&, V& r, V&) { r[0] = -1e-3; }, EPC_ERR_INVALID_ARGUMENT, {"effective_radius[0]", "-0.001"}, "R < 0"},
        {[](epc_batch&, V&, V& r, V&) { r[4] = nan_; }, EPC_ERR_INVALID_ARGUMENT, {"effective_radius[4]", "nan"}, "R NaN"},
    };
    if (slots > 0) {
        cases.push_back({[](epc_batch& x, V&, V&, V&) { x.state = nullptr; }, EPC_ERR_NULL_POINTER, {"state is NULL"}, "state NULL"});
        cases.push_back({[](epc_batch& x, V&, V&, V&) { x.state_slot_stride = 1; x.state_contact_stride = 0; },
                         EPC_ERR_INVALID_ARGUMENT, {"state strides"}, "every contact on one state"});
        if (slots > 1)
            cases.push_back({[](epc_batch& x, V&, V&, V&) { x.state_slot_stride = 1; x.state_contact_stride = 1; },
                             EPC_ERR_INVALID_ARGUMENT, {"state strides"}, "contacts sharing slots"});
        cases.push_back({[](epc_batch& x, V&, V&, V&) { x.state_slot_stride = 0; x.state_contact_stride = 0; },
                         EPC_ERR_INVALID_ARGUMENT, {"state strides"}, "unset state strides"});
        cases.push_back({[n](epc_batch&, V&, V&, V& st) { st[1 + 0 * n] = nan_; }, EPC_ERR_INVALID_STATE, {"contact 1"}, "state NaN"});
    }
    for (const auto& k : cases) {
        std::fill(force.begin(), force.end(), -7); // a wrongly accepted case must not spoil the next ones
        std::fill(stiffness.begin(), stiffness.end(), -7);
        std::fill(contact_radius.begin(), contact_radius.end(), -7);
        std::fill(branch.begin(), branch.end(), -7);
        epc_batch x = good;
        std::vector<double> o = overlap, r = radius, st = good_state;
        x.overlap = o.data();
        x.effective_radius = r.data();
        if (slots > 0) x.state = st.data();
        k.edit(x, o, r, st);
        expect_error(epc_batch_update(law.get(), &x), k.status, k.words, law_case().name + ": " + k.what);
        std::vector<double> st_expected = good_state;
        if (std::string(k.what) == "state NaN") st_expected[1] = nan_;
        for (size_t q = 0; q < st.size(); ++q)
            EXPECT_TRUE(std::memcmp(&st[q], &st_expected[q], sizeof(double)) == 0) << k.what << ": state written";
        for (int64_t i = 0; i < n; ++i)
            EXPECT_TRUE(force[i] == -7 && stiffness[i] == -7 && contact_radius[i] == -7 && branch[i] == -7)
                << k.what << ": output " << i << " written";
    }
    expect_error(epc_batch_update(nullptr, &b), EPC_ERR_NULL_POINTER, {"law"}, "law NULL");
    expect_error(epc_batch_update(law.get(), nullptr), EPC_ERR_NULL_POINTER, {"batch"}, "batch NULL");
    expect_error(epc_batch_init(nullptr), EPC_ERR_NULL_POINTER, {"batch"}, "init NULL");
}

TEST_P(EntryPoints, BatchWithEffectsNamesEveryMissingEffectArray) {
    epc_law_config c = config(flat);
    c.effects = EPC_EFFECT_DAMPING | EPC_EFFECT_TANGENTIAL | EPC_EFFECT_ROLLING;
    c.restitution = 0.5;
    epc_law* raw = nullptr;
    ASSERT_EQ(epc_law_create(&c, &raw), EPC_OK) << epc_last_error();
    stress::LawPtr law(raw);
    int64_t slots = 0;
    epc_law_state_size(law.get(), &slots);
    const double R = 1e-3, d = 1e-7, m = 1e-3, rate = 0.1;
    const double normal[3] = {0, 0, 1}, dxt[3] = {1e-9, 0, 0}, dth[3] = {0, 1e-6, 0};
    std::vector<double> state(slots, 0.0), ft(3, -7), mr(3, -7);
    double force = -7;
    epc_batch b;
    epc_batch_init(&b);
    b.count = 1;
    b.overlap = &d;
    b.effective_radius = &R;
    b.effective_mass = &m;
    b.state = state.data();
    b.state_slot_stride = 1;
    b.state_contact_stride = slots;
    b.force = &force;
    b.overlap_rate = &rate;
    b.normal = normal;
    b.tangential_increment = dxt;
    b.rotation_increment = dth;
    b.tangential_force = ft.data();
    b.rolling_torque = mr.data();
    const epc_batch good = b;
    const char* names[] = {"effective_mass", "overlap_rate", "normal", "tangential_increment", "rotation_increment",
                           "tangential_force", "rolling_torque"};
    for (const char* name : names) {
        epc_batch x = good;
        const std::string s = name;
        if (s == "effective_mass") x.effective_mass = nullptr;
        if (s == "overlap_rate") x.overlap_rate = nullptr;
        if (s == "normal") x.normal = nullptr;
        if (s == "tangential_increment") x.tangential_increment = nullptr;
        if (s == "rotation_increment") x.rotation_increment = nullptr;
        if (s == "tangential_force") x.tangential_force = nullptr;
        if (s == "rolling_torque") x.rolling_torque = nullptr;
        expect_error(epc_batch_update(law.get(), &x), EPC_ERR_NULL_POINTER, {s + " is NULL"}, law_case().name);
        EXPECT_EQ(force, -7);
        for (double v : state) EXPECT_EQ(v, 0.0);
        for (int k = 0; k < 3; ++k) EXPECT_TRUE(ft[k] == -7 && mr[k] == -7);
    }
    const double zero_mass = 0.0;
    epc_batch x = good;
    x.effective_mass = &zero_mass;
    expect_error(epc_batch_update(law.get(), &x), EPC_ERR_INVALID_ARGUMENT, {"effective_mass[0]", "damping"}, "m* = 0");
    EXPECT_EQ(force, -7);
    EXPECT_EQ(epc_batch_update(law.get(), &good), EPC_OK) << epc_last_error();
}

// ------------------------------------------------------------------------------------------------------- impact
TEST_P(EntryPoints, ImpactRejectsBadArguments) {
    auto law = stress::create_law(law_case(), flat);
    ASSERT_NE(law, nullptr);
    epc_impact_result r;
    std::memset(&r, 0x5a, sizeof r);
    r.struct_size = sizeof r;
    const auto before = bytes_of(r);
    for (double bad : {0.0, -1.0, nan_, inf_}) {
        expect_error(epc_normal_impact(law.get(), bad, 1e-3, 1.0, 0.0, &r), EPC_ERR_INVALID_ARGUMENT,
                     {"effective_radius", spelled(bad)}, "R*");
        expect_error(epc_normal_impact(law.get(), 1e-3, bad, 1.0, 0.0, &r), EPC_ERR_INVALID_ARGUMENT,
                     {"effective_mass", spelled(bad)}, "m*");
        expect_error(epc_normal_impact(law.get(), 1e-3, 1e-3, bad, 0.0, &r), EPC_ERR_INVALID_ARGUMENT,
                     {"impact_velocity", spelled(bad)}, "v");
        if (bad != 0.0)
            expect_error(epc_normal_impact(law.get(), 1e-3, 1e-3, 1.0, bad, &r), EPC_ERR_INVALID_ARGUMENT,
                         {"time_step", spelled(bad)}, "dt");
        EXPECT_EQ(bytes_of(r), before);
    }
    // So fast that the overlap leaves the law's range: a defined failure, result untouched.
    expect_error(epc_normal_impact(law.get(), 1e-3, 1.0, 1e6, 0.0, &r), EPC_ERR_OVERLAP_RANGE, {"overlap"}, "1e6 m/s");
    EXPECT_EQ(bytes_of(r), before);
    r.struct_size = 0;
    expect_error(epc_normal_impact(law.get(), 1e-3, 1e-3, 1.0, 0.0, &r), EPC_ERR_STRUCT_SIZE, {"epc_impact_result"}, "size");
    expect_error(epc_normal_impact(nullptr, 1e-3, 1e-3, 1.0, 0.0, &r), EPC_ERR_NULL_POINTER, {"law"}, "law NULL");
    expect_error(epc_normal_impact(law.get(), 1e-3, 1e-3, 1.0, 0.0, nullptr), EPC_ERR_NULL_POINTER, {"result"}, "NULL");
}

STRESS_FOR_EVERY_LAW(EntryPoints);

// ---------------------------------------------------------------------------------- status, messages, table, scene
TEST(EntryPointsGlobal, StatusStringsNameTheirCodeAndNeverReturnNull) {
    const struct { int32_t code; const char* name; } codes[] = {
        {EPC_OK, "EPC_OK"}, {EPC_ERR_NULL_POINTER, "EPC_ERR_NULL_POINTER"}, {EPC_ERR_STRUCT_SIZE, "EPC_ERR_STRUCT_SIZE"},
        {EPC_ERR_INVALID_ARGUMENT, "EPC_ERR_INVALID_ARGUMENT"}, {EPC_ERR_UNKNOWN_LAW, "EPC_ERR_UNKNOWN_LAW"},
        {EPC_ERR_OVERLAP_RANGE, "EPC_ERR_OVERLAP_RANGE"}, {EPC_ERR_INVALID_STATE, "EPC_ERR_INVALID_STATE"},
        {EPC_ERR_ABI_VERSION, "EPC_ERR_ABI_VERSION"}, {EPC_ERR_UNSUPPORTED, "EPC_ERR_UNSUPPORTED"},
        {EPC_ERR_CAPACITY, "EPC_ERR_CAPACITY"}, {EPC_ERR_OUT_OF_MEMORY, "EPC_ERR_OUT_OF_MEMORY"},
        {EPC_ERR_NO_CONVERGENCE, "EPC_ERR_NO_CONVERGENCE"}, {EPC_ERR_INTERNAL, "EPC_ERR_INTERNAL"}};
    for (const auto& c : codes) EXPECT_EQ(std::string(epc_status_string(c.code)).rfind(c.name, 0), 0u) << c.code;
    for (int32_t unknown : {1, -12, -98, -100, INT32_MIN, INT32_MAX})
        EXPECT_EQ(std::string(epc_status_string(unknown)).rfind("EPC_ERR_UNKNOWN_STATUS", 0), 0u) << unknown;
}

TEST(EntryPointsGlobal, LastErrorIsPerThread) {
    double out;
    ASSERT_EQ(epc_effective_radius(-1.0, 1.0, &out), EPC_ERR_INVALID_ARGUMENT);
    std::string in_thread_before, in_thread_after;
    std::thread t([&] {
        in_thread_before = epc_last_error();
        epc_effective_mass(1.0, nan_, &out);
        in_thread_after = epc_last_error();
    });
    t.join();
    EXPECT_EQ(in_thread_before, "") << "a new thread sees another thread's message";
    EXPECT_NE(in_thread_after.find("mass2"), std::string::npos);
    EXPECT_NE(std::string(epc_last_error()).find("radius1"), std::string::npos) << "overwritten by another thread";
}

TEST(EntryPointsGlobal, FunctionTableVersionsAndCallsThroughIt) {
    for (int32_t v : {0, -1, EPC_ABI_VERSION + 1, INT32_MAX, INT32_MIN}) {
        const epc_api* table = reinterpret_cast<const epc_api*>(0x1);
        expect_error(epc_get_api(v, &table), EPC_ERR_ABI_VERSION, {"abi_version = " + std::to_string(v)}, "get_api");
        EXPECT_EQ(table, nullptr);
    }
    expect_error(epc_get_api(EPC_ABI_VERSION, nullptr), EPC_ERR_NULL_POINTER, {"table"}, "table NULL");
    const epc_api* api = nullptr;
    ASSERT_EQ(epc_get_api(EPC_ABI_VERSION, &api), EPC_OK);
    double f = 3;
    expect_error(api->contact_update(nullptr, 1e-6, &f, nullptr, nullptr), EPC_ERR_NULL_POINTER, {"contact"}, "via table");
    epc_law_config c;
    api->law_config_init(&c);
    c.material1.youngs_modulus = nan_;
    epc_law* law = reinterpret_cast<epc_law*>(0x1);
    expect_error(api->law_create(&c, &law), EPC_ERR_INVALID_ARGUMENT, {"material1.youngs_modulus", "nan"}, "via table");
    EXPECT_EQ(law, nullptr);
    EXPECT_EQ(f, 3);
}

TEST(EntryPointsGlobal, SceneLoadingRejectsBadInputAndNull) {
    const char* bad_json[] = {"", "{", "[]", "null", "{\"materials\": 3}", "{\"materials\": {}, \"interactions\": [{}]}",
                              "{\"materials\": {\"a\": {\"youngs_modulus\": -1, \"poisson_ratio\": 0.3}}}"};
    for (const char* json : bad_json) {
        epc_scene* scene = reinterpret_cast<epc_scene*>(0x1);
        const int32_t status = epc_scene_load_string(json, &scene);
        EXPECT_LT(status, 0) << json;
        EXPECT_NE(status, EPC_ERR_INTERNAL) << json << ": " << epc_last_error();
        EXPECT_STRNE(epc_last_error(), "") << json;
        EXPECT_EQ(scene, nullptr) << json;
    }
    epc_scene* scene = reinterpret_cast<epc_scene*>(0x1);
    expect_error(epc_scene_load_string(nullptr, &scene), EPC_ERR_NULL_POINTER, {"json"}, "json NULL");
    EXPECT_EQ(scene, nullptr);
    expect_error(epc_scene_load_string("{}", nullptr), EPC_ERR_NULL_POINTER, {"scene"}, "out NULL");
    expect_error(epc_scene_load_file("/nonexistent/scene.json", &scene), EPC_ERR_INVALID_ARGUMENT,
                 {"/nonexistent/scene.json"}, "missing file");
    expect_error(epc_scene_load_file(nullptr, &scene), EPC_ERR_NULL_POINTER, {"path"}, "path NULL");
    epc_scene_destroy(nullptr);
    epc_scene* none = nullptr;
    epc_scene_destroy(&none);
    int32_t count = 5;
    expect_error(epc_scene_material_count(nullptr, &count), EPC_ERR_NULL_POINTER, {"scene"}, "count");
    expect_error(epc_scene_material_get(nullptr, 0, nullptr, nullptr, nullptr, nullptr), EPC_ERR_NULL_POINTER,
                 {"scene"}, "material_get");
    const epc_law* law = reinterpret_cast<const epc_law*>(0x1);
    expect_error(epc_scene_law(nullptr, "a", "b", &law), EPC_ERR_NULL_POINTER, {"scene"}, "scene_law");
    EXPECT_EQ(law, nullptr);
    EXPECT_EQ(count, 5);
}

TEST(EntryPointsGlobal, SceneQueriesRejectUnknownNamesAndIndices) {
    const char* json = R"({"materials": {"steel": {"youngs_modulus": 210e9, "poisson_ratio": 0.3, "yield_stress": 1e9},
                                         "wall": {"rigid_flat": true}},
                          "interactions": [{"between": ["steel", "wall"], "law": "thornton"}]})";
    epc_scene* scene = nullptr;
    ASSERT_EQ(epc_scene_load_string(json, &scene), EPC_OK) << epc_last_error();
    for (int32_t index : {-1, 2, INT32_MAX}) {
        const char* name = "untouched";
        expect_error(epc_scene_material_get(scene, index, &name, nullptr, nullptr, nullptr), EPC_ERR_INVALID_ARGUMENT,
                     {"index = " + std::to_string(index)}, "material index");
        EXPECT_STREQ(name, "untouched");
    }
    const epc_law* law = reinterpret_cast<const epc_law*>(0x1);
    expect_error(epc_scene_law(scene, "steel", "glass", &law), EPC_ERR_INVALID_ARGUMENT, {"glass"}, "unknown material");
    EXPECT_EQ(law, nullptr);
    expect_error(epc_scene_law(scene, nullptr, "wall", &law), EPC_ERR_NULL_POINTER, {"material1"}, "NULL name");
    expect_error(epc_scene_law(scene, "steel", "wall", nullptr), EPC_ERR_NULL_POINTER, {"law"}, "NULL out");
    expect_error(epc_scene_material_count(scene, nullptr), EPC_ERR_NULL_POINTER, {"count"}, "NULL count");
    epc_scene_destroy(&scene);
    EXPECT_EQ(scene, nullptr);
}
