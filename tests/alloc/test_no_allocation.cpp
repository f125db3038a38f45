// No allocation in the hot path (epcontact.h, "Threads"): every heap allocation of the process is counted by
// interposing malloc and its family in this executable (glibc resolves the shared library's and libstdc++'s calls
// to the definitions of the main program), and the batch and handle updates of every law, every effect combination
// and both rolling models, SoA and AoS, with the state read back and restored every step (get / set state, branch,
// reset), must make none. (Queries such as epc_law_scales_get are not in the hot path and do allocate today.) The counter is checked first: a failing call, which builds
// its message on the heap inside the library, must be seen.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "scenario.hpp"

extern "C" {
void* __libc_malloc(size_t);
void* __libc_calloc(size_t, size_t);
void* __libc_realloc(void*, size_t);
void* __libc_memalign(size_t, size_t);
void __libc_free(void*);
}

namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
void seen() {
    if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace

extern "C" {
void* malloc(size_t n) {
    seen();
    return __libc_malloc(n);
}
void* calloc(size_t n, size_t size) {
    seen();
    return __libc_calloc(n, size);
}
void* realloc(void* p, size_t n) {
    seen();
    return __libc_realloc(p, n);
}
void* memalign(size_t alignment, size_t n) {
    seen();
    return __libc_memalign(alignment, n);
}
void* aligned_alloc(size_t alignment, size_t n) {
    seen();
    return __libc_memalign(alignment, n);
}
int posix_memalign(void** p, size_t alignment, size_t n) {
    seen();
    *p = __libc_memalign(alignment, n);
    return *p ? 0 : 12; // ENOMEM
}
void free(void* p) { __libc_free(p); }
}

namespace {

// Allocations made while `work` runs.
template <class F>
long allocations_during(F&& work) {
    allocations.store(0);
    counting.store(true);
    work();
    counting.store(false);
    return allocations.load();
}

constexpr int64_t steps = 120; // the whole path of scenario::step: loading, unloading, separation, chattering
constexpr int64_t count = 16;

struct Case {
    scenario::LawEntry law;
    int32_t effects;
    bool flat;
    int32_t rolling_model;
};

std::vector<Case> cases() {
    std::vector<Case> all;
    for (const auto& law : scenario::catalogue())
        for (int32_t effects = 0; effects < scenario::effect_combinations; ++effects)
            for (bool flat : {false, true})
                for (int32_t model : {EPC_ROLLING_EPSD, EPC_ROLLING_CONSTANT_TORQUE})
                    if (model == EPC_ROLLING_EPSD || (effects & EPC_EFFECT_ROLLING))
                        all.push_back(Case{law, effects, flat, model});
    return all;
}

std::string case_name(const testing::TestParamInfo<Case>& info) {
    const Case& c = info.param;
    return c.law.name + "_effects" + std::to_string(c.effects) + (c.flat ? "_flat" : "_spheres") +
           (c.rolling_model == EPC_ROLLING_CONSTANT_TORQUE ? "_constant_torque" : "");
}

TEST(AllocationCounter, SeesAllocationsInsideTheLibrary) {
    epc_law_config c = scenario::config(EPC_LAW_THORNTON, 0, true);
    epc_law* law = scenario::create(c, nullptr);
    ASSERT_NE(law, nullptr);
    epc_contact* contact = nullptr;
    ASSERT_EQ(epc_contact_create(law, scenario::radius, 0, &contact), EPC_OK);
    double force = 0;
    int32_t status = EPC_OK;
    // A message longer than any small-string buffer, built inside the library.
    const long seen_by_failure =
        allocations_during([&] { status = epc_contact_update(contact, std::nan(""), &force, nullptr, nullptr); });
    EXPECT_EQ(status, EPC_ERR_INVALID_ARGUMENT);
    EXPECT_GT(seen_by_failure, 0) << "the counter does not see the library's allocations: the test below is blind";
    const long seen_by_vector = allocations_during([] { std::vector<double> v(1000, 1.0); (void)v; });
    EXPECT_GT(seen_by_vector, 0);
    epc_contact_destroy(&contact);
    epc_law_destroy(&law);
}

void PrintTo(const Case& c, std::ostream* os) {
    *os << c.law.name << ", effects " << c.effects << (c.flat ? ", flat" : ", spheres") << ", rolling model "
        << c.rolling_model;
}

struct HotPath : testing::TestWithParam<Case> {};

TEST_P(HotPath, BatchAndHandleUpdatesAllocateNothing) {
    const Case& c = GetParam();
    std::string message;
    epc_law* law = scenario::create(scenario::config(c.law.id, c.effects, c.flat, c.rolling_model), &message);
    ASSERT_NE(law, nullptr) << message;
    const double reference = scenario::reference_overlap(law);
    int64_t slots = 0;
    ASSERT_EQ(epc_law_state_size(law, &slots), EPC_OK);
    scenario::Batch soa(law, count, false), aos(law, count, true);
    std::vector<epc_contact*> plain(count, nullptr), effects(count, nullptr);
    for (int64_t i = 0; i < count; ++i) {
        ASSERT_EQ(epc_contact_create(law, scenario::radius, scenario::mass, &plain[i]), EPC_OK);
        ASSERT_EQ(epc_contact_create(law, scenario::radius, scenario::mass, &effects[i]), EPC_OK);
    }
    std::vector<double> state(static_cast<size_t>(slots) + 1);
    std::vector<int32_t> failures; // statuses other than EPC_OK, recorded outside the window
    failures.reserve(16);
    int64_t calls = 0;
    auto note = [&](int32_t status) {
        ++calls;
        if (status != EPC_OK && failures.size() < failures.capacity()) failures.push_back(status);
    };
    const long during = allocations_during([&] {
        for (int64_t k = 0; k < steps; ++k) {
            for (scenario::Batch* b : {&soa, &aos}) {
                b->fill(reference, k, 0, count);
                const epc_batch view = b->view(0, count);
                note(epc_batch_update(law, &view));
            }
            for (int64_t i = 0; i < count; ++i) {
                const scenario::Step s = scenario::step(reference, i, k);
                double f, kn, a;
                if (c.effects == 0) note(epc_contact_update(plain[i], s.overlap, &f, &kn, &a)); // bare laws only
                const epc_contact_input in = scenario::input(s);
                epc_contact_output out{};
                out.struct_size = sizeof out;
                note(epc_contact_update_effects(effects[i], &in, &out));
                int32_t branch;
                note(epc_contact_branch(effects[i], &branch));
                // A host checkpointing and restoring its history every step.
                note(epc_contact_get_state(effects[i], state.data(), static_cast<int64_t>(state.size())));
                note(epc_contact_set_state(effects[i], state.data(), slots));
            }
        }
        for (int64_t i = 0; i < count; ++i) note(epc_contact_reset(plain[i]));
    });
    EXPECT_TRUE(failures.empty()) << "a call failed with status " << failures.front() << ": " << epc_last_error();
    EXPECT_EQ(calls, steps * (2 + (c.effects == 0 ? 5 : 4) * count) + count);
    EXPECT_EQ(during, 0) << during << " allocations in " << calls << " calls";
    for (int64_t i = 0; i < count; ++i) {
        epc_contact_destroy(&plain[i]);
        epc_contact_destroy(&effects[i]);
    }
    epc_law_destroy(&law);
}

INSTANTIATE_TEST_SUITE_P(EveryLawAndEffect, HotPath, testing::ValuesIn(cases()), case_name);

}  // namespace
