// A GoogleTest suite run once per law of the catalogue: TEST_P(Suite, Case) then STRESS_FOR_EVERY_LAW(Suite).
// The ctest names read "EveryLaw/Suite.Case/thornton".
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "law_catalogue.hpp"

namespace stress {

struct LawTest : ::testing::TestWithParam<LawCase> {
    const LawCase& law_case() const { return GetParam(); }
};

// EPC_STRESS_SCALE (default 1) scales the long loops (chattering, random paths): valgrind runs use 0.01.
inline double stress_scale() {
    const char* text = std::getenv("EPC_STRESS_SCALE");
    const double s = text ? std::atof(text) : 1.0;
    return s > 0 ? s : 1.0;
}

}  // namespace stress

#define STRESS_FOR_EVERY_LAW(Suite)                                                                   \
    INSTANTIATE_TEST_SUITE_P(EveryLaw, Suite, ::testing::ValuesIn(::stress::all_laws()),              \
                             [](const ::testing::TestParamInfo<::stress::LawCase>& info) {            \
                                 return ::stress::law_case_name(info.param);                          \
                             });                                                                      \
    GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(Suite)
