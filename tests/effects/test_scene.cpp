// Scene files: a valid scene gives each listed pair its law and effects; unknown keys, missing values and
// impossible combinations are rejected at load time with the key path in the message.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "epcontact/epcontact.h"

namespace {

const char* valid = R"({
  "units": "SI",
  "materials": {
    "mcc": {"youngs_modulus": 8e9, "poisson_ratio": 0.3, "yield_stress": 60e6, "density": 1500},
    "steel": {"youngs_modulus": 210e9, "poisson_ratio": 0.29, "yield_stress": 1e9},
    "die": {"rigid_flat": true}
  },
  "interactions": [
    {"between": ["mcc", "mcc"], "law": "thornton", "effects": {"tangential": {"friction_coefficient": 0.3}}},
    {"between": ["die", "mcc"], "law": "thornton"},
    {"between": ["steel", "mcc"], "law": "hertz", "effects": {"damping": {"restitution": 0.5},
                                                             "rolling": {"model": "constant_torque", "friction": 0.01}}}
  ]
})";

std::string with(const std::string& from, const std::string& to) {
    std::string s = valid;
    const size_t at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return s.replace(at, from.size(), to);
}

}  // namespace

TEST(Scene, PairsGetTheirLawsAndEffects) {
    epc_scene* scene = nullptr;
    ASSERT_EQ(epc_scene_load_string(valid, &scene), EPC_OK) << epc_last_error();
    const epc_law* law = nullptr;
    int32_t id = 0, effects = -1;
    int64_t size = -1;
    ASSERT_EQ(epc_scene_law(scene, "mcc", "mcc", &law), EPC_OK);
    epc_law_id(law, &id);
    epc_law_effects(law, &effects);
    epc_law_state_size(law, &size);
    EXPECT_EQ(id, EPC_LAW_THORNTON);
    EXPECT_EQ(effects, EPC_EFFECT_TANGENTIAL);
    EXPECT_EQ(size, 2 + 4);
    ASSERT_EQ(epc_scene_law(scene, "mcc", "die", &law), EPC_OK);  // either order
    ASSERT_NE(law, nullptr);
    epc_law_scales s{};
    s.struct_size = sizeof s;
    epc_law_scales_get(law, 1e-4, &s);
    EXPECT_NEAR(s.effective_modulus, 8e9 / (1 - 0.09), 1.0);  // a rigid flat adds no compliance
    ASSERT_EQ(epc_scene_law(scene, "mcc", "steel", &law), EPC_OK);
    epc_law_effects(law, &effects);
    EXPECT_EQ(effects, EPC_EFFECT_DAMPING | EPC_EFFECT_ROLLING);
    epc_law_state_size(law, &size);
    EXPECT_EQ(size, 0);  // Hertz, damping and constant-torque rolling keep no history
    ASSERT_EQ(epc_scene_law(scene, "steel", "die", &law), EPC_OK);
    EXPECT_EQ(law, nullptr);  // not listed: no interaction
    EXPECT_EQ(epc_scene_law(scene, "steel", "glass", &law), EPC_ERR_INVALID_ARGUMENT);
    int32_t count = 0, rigid = -1;
    const char* name = nullptr;
    double density = -1;
    epc_scene_material_count(scene, &count);
    EXPECT_EQ(count, 3);
    for (int32_t k = 0; k < count; ++k) {
        epc_scene_material_get(scene, k, &name, nullptr, &density, &rigid);
        if (std::string(name) == "mcc") EXPECT_EQ(density, 1500);
        if (std::string(name) == "die") EXPECT_EQ(rigid, 1);
    }
    epc_scene_destroy(&scene);
    EXPECT_EQ(scene, nullptr);
}

TEST(Scene, BadScenesNameTheKeyPath) {
    const struct { std::string text; int32_t status; std::string words; } cases[] = {
        {with("\"units\": \"SI\",", "\"unit\": \"SI\","), EPC_ERR_INVALID_ARGUMENT, "scene.unit: unknown key"},
        {with("\"density\": 1500", "\"densty\": 1500"), EPC_ERR_INVALID_ARGUMENT, "materials.mcc.densty: unknown key"},
        {with("\"youngs_modulus\": 8e9, ", ""), EPC_ERR_INVALID_ARGUMENT, "materials.mcc.youngs_modulus: missing"},
        {with("\"poisson_ratio\": 0.3,", "\"poisson_ratio\": 0.5,"), EPC_ERR_INVALID_ARGUMENT, "materials.mcc: poisson_ratio = 0.5"},
        {with("\"friction_coefficient\": 0.3", "\"friction_coefficient\": -0.3"), EPC_ERR_INVALID_ARGUMENT,
         "interactions[0] (mcc–mcc): friction_coefficient = -0.29999999999999999"},
        {with("\"friction_coefficient\": 0.3", "\"friction\": 0.3"), EPC_ERR_INVALID_ARGUMENT,
         "interactions[0].effects.tangential.friction: unknown key"},
        {with("\"law\": \"hertz\"", "\"law\": \"hooke\""), EPC_ERR_UNKNOWN_LAW, "interactions[2].law: law \"hooke\" is not known"},
        {with("\"constant_torque\"", "\"viscous\""), EPC_ERR_INVALID_ARGUMENT, "interactions[2].effects.rolling.model"},
        {with("[\"die\", \"mcc\"]", "[\"die\", \"die\"]"), EPC_ERR_INVALID_ARGUMENT, "two rigid flats"},
        {with("[\"die\", \"mcc\"]", "[\"mcc\", \"mcc\"]"), EPC_ERR_INVALID_ARGUMENT, "interactions[1].between: the pair mcc–mcc is listed twice"},
        {with("[\"die\", \"mcc\"]", "[\"die\", \"glass\"]"), EPC_ERR_INVALID_ARGUMENT, "interactions[1].between[1]: \"glass\" is not one of"},
        {with("\"yield_stress\": 60e6, ", ""), EPC_ERR_INVALID_ARGUMENT, "interactions[0] (mcc–mcc): material1.yield_stress = 0"},
        {with("\"restitution\": 0.5", "\"restitution\": \"high\""), EPC_ERR_INVALID_ARGUMENT, "interactions[2].effects.damping.restitution: must be a number"},
        {"{\"materials\": {}, ", EPC_ERR_INVALID_ARGUMENT, "not valid JSON"},
        // a number beyond the double range is bad input, not an internal error
        {with("\"youngs_modulus\": 8e9", "\"youngs_modulus\": 8e400"), EPC_ERR_INVALID_ARGUMENT, "number overflow parsing '8e400'"},
    };
    for (const auto& k : cases) {
        epc_scene* scene = reinterpret_cast<epc_scene*>(0x1);
        EXPECT_EQ(epc_scene_load_string(k.text.c_str(), &scene), k.status) << k.words << ": " << epc_last_error();
        EXPECT_NE(std::string(epc_last_error()).find(k.words), std::string::npos) << epc_last_error();
        EXPECT_EQ(scene, nullptr);
    }
    epc_scene* scene = nullptr;
    EXPECT_EQ(epc_scene_load_file("/nonexistent/scene.json", &scene), EPC_ERR_INVALID_ARGUMENT);
    EXPECT_NE(std::string(epc_last_error()).find("/nonexistent/scene.json"), std::string::npos);
}
