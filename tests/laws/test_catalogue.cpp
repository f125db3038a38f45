// The comparison-set laws in the library's catalogue: stable ids, names, state slots and parameter names, as the
// C ABI, the CLI and the bindings see them.
#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

#include "law_reference.hpp"

namespace {

struct Expected {
    int32_t id;
    const char* name;
    std::vector<std::string> parameters;
};

const std::vector<Expected> expected = {
    {EPC_LAW_JACKSON_GREEN, "jackson_green", {"unloading_model"}},
    {EPC_LAW_BRAKE, "brake", {"hardness_ratio", "plastic_onset_ratio"}},
    {EPC_LAW_KOGUT_ETSION, "kogut_etsion", {"unloading_model"}},
    {EPC_LAW_WALTON_BRAUN, "walton_braun", {"loading_stiffness_N_per_m", "restitution"}},
    {EPC_LAW_LUDING, "luding",
     {"loading_stiffness_N_per_m", "max_stiffness_ratio", "cohesion_stiffness_ratio", "plasticity_depth"}},
};

}  // namespace

TEST(Catalogue, IdsAreTheHeadersNumbers) {
    EXPECT_EQ(EPC_LAW_JACKSON_GREEN, 4);
    EXPECT_EQ(EPC_LAW_BRAKE, 5);
    EXPECT_EQ(EPC_LAW_KOGUT_ETSION, 6);
    EXPECT_EQ(EPC_LAW_WALTON_BRAUN, 7);
    EXPECT_EQ(EPC_LAW_LUDING, 8);
}

TEST(Catalogue, EveryLawIsListedWithOneStateSlotAndItsParameters) {
    std::map<int32_t, epc_law_info> listed;
    for (int32_t i = 0; i < epc_law_count(); ++i) {
        epc_law_info info{};
        info.struct_size = sizeof info;
        ASSERT_EQ(epc_law_info_get(i, &info), EPC_OK);
        listed[info.law] = info;
    }
    for (const Expected& e : expected) {
        ASSERT_EQ(listed.count(e.id), 1u) << e.name;
        EXPECT_STREQ(listed[e.id].name, e.name);
        EXPECT_EQ(listed[e.id].state_size, 1);
        EXPECT_EQ(listed[e.id].closed_form, 1);
        EXPECT_GT(std::string(listed[e.id].source).size(), 10u);
        int32_t id = 0;
        ASSERT_EQ(epc_law_from_name(e.name, &id), EPC_OK);
        EXPECT_EQ(id, e.id);
        for (size_t k = 0; k < e.parameters.size(); ++k) {
            const char* name = nullptr;
            ASSERT_EQ(epc_law_parameter_name(e.id, static_cast<int32_t>(k), &name), EPC_OK);
            EXPECT_EQ(std::string(name), e.parameters[k]);
        }
        const char* none = nullptr;
        EXPECT_EQ(epc_law_parameter_name(e.id, static_cast<int32_t>(e.parameters.size()), &none), EPC_ERR_INVALID_ARGUMENT);
        auto law = lawref::make_law(e.id, lawref::steel_on_flat());
        const char* slot = nullptr;
        ASSERT_EQ(epc_law_state_slot_name(law.get(), 0, &slot), EPC_OK);
        EXPECT_STREQ(slot, "max_overlap_m");
        // Too many parameters: rejected, naming the count.
        std::vector<double> too_many(e.parameters.size() + 1, 0.0);
        EXPECT_EQ(lawref::create_status(e.id, lawref::steel_on_flat(), too_many), EPC_ERR_INVALID_ARGUMENT) << e.name;
        EXPECT_NE(std::string(epc_last_error()).find("parameter_count"), std::string::npos) << epc_last_error();
    }
}

TEST(Catalogue, OnlyTheElasticPlasticLawsReportAYieldOverlap) {
    // The linear hysteretic laws dissipate from the first touch: no yield point, so epc_law_scales reports none.
    for (int32_t id : {EPC_LAW_JACKSON_GREEN, EPC_LAW_BRAKE, EPC_LAW_KOGUT_ETSION, EPC_LAW_WALTON_BRAUN, EPC_LAW_LUDING}) {
        auto law = lawref::make_law(id, lawref::steel_on_flat());
        const epc_law_scales s = lawref::scales(law.get(), 1e-3);
        const bool yields = id == EPC_LAW_JACKSON_GREEN || id == EPC_LAW_BRAKE || id == EPC_LAW_KOGUT_ETSION;
        EXPECT_EQ(s.yield_overlap > 0, yields) << id;
        EXPECT_EQ(s.yield_pressure > 0, yields) << id;
        EXPECT_NEAR(s.effective_modulus, lawref::effective_modulus(lawref::steel_on_flat()), 1e-3) << id;
    }
}

TEST(Catalogue, LawsThatYieldRejectAMissingYieldStress) {
    const lawref::Pair elastic{{70e9, 0.22, 0.0}, true, {0, 0, 0}};
    for (int32_t id : {EPC_LAW_JACKSON_GREEN, EPC_LAW_BRAKE, EPC_LAW_KOGUT_ETSION}) {
        EXPECT_EQ(lawref::create_status(id, elastic, {}), EPC_ERR_INVALID_ARGUMENT) << id;
        EXPECT_NE(std::string(epc_last_error()).find("material1.yield_stress"), std::string::npos) << epc_last_error();
    }
}

TEST(Catalogue, NonFiniteParametersAreRejected) {
    for (const Expected& e : expected) {
        EXPECT_EQ(lawref::create_status(e.id, lawref::steel_on_flat(), {NAN}), EPC_ERR_INVALID_ARGUMENT) << e.name;
        EXPECT_NE(std::string(epc_last_error()).find("parameters[0]"), std::string::npos) << epc_last_error();
    }
}
