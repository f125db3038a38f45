// The stress suites take their laws from the catalogue: check first that the catalogue itself is whole, so that no
// law can drop out of them silently.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "law_catalogue.hpp"

TEST(Catalogue, EveryEntryIsReadableAndNamesRoundTrip) {
    const int32_t n = epc_law_count();
    ASSERT_GE(n, 2) << "the library ships at least Hertz and Thornton";
    std::set<int32_t> ids;
    std::set<std::string> names;
    for (int32_t i = 0; i < n; ++i) {
        epc_law_info info{};
        info.struct_size = sizeof info;
        ASSERT_EQ(epc_law_info_get(i, &info), EPC_OK) << epc_last_error();
        ASSERT_NE(info.name, nullptr);
        ASSERT_NE(info.source, nullptr);
        EXPECT_TRUE(ids.insert(info.law).second) << "law id " << info.law << " listed twice";
        EXPECT_TRUE(names.insert(info.name).second) << "law name " << info.name << " listed twice";
        int32_t id = 0;
        EXPECT_EQ(epc_law_from_name(info.name, &id), EPC_OK) << epc_last_error();
        EXPECT_EQ(id, info.law);
        EXPECT_GE(info.state_size, 0);
    }
    EXPECT_EQ(static_cast<int32_t>(stress::all_laws().size()), n);
}

TEST(Catalogue, EveryLawRunsOnItsDefaultParametersForEveryPair) {
    for (const auto& law : stress::all_laws()) {
        for (const auto& pair : stress::representative_pairs()) {
            auto handle = stress::create_law(law, pair);
            ASSERT_NE(handle, nullptr);
            int64_t size = -1;
            ASSERT_EQ(epc_law_state_size(handle.get(), &size), EPC_OK);
            EXPECT_EQ(size, law.state_size) << law.name << ": epc_law_state_size and epc_law_info disagree";
            const epc_law_scales s = stress::scales_of(handle.get(), pair.effective_radius());
            EXPECT_TRUE(std::isfinite(s.max_overlap) && s.max_overlap > 0) << law.name << " on " << pair.name;
        }
    }
}
