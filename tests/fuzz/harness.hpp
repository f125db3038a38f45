// What every libFuzzer harness of this folder shares: the count of C ABI calls it makes (printed at exit, summed by
// campaign.sh: a campaign is measured in library calls, not inputs), the invariant check that aborts with the
// library's last message, and the statuses the header documents for a failing call.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "epcontact/epcontact.h"

namespace fuzz {

// Calls into the library made by this process. CALL(epc_x)(args) is epc_x(args), counted.
inline uint64_t& calls() {
    static uint64_t n = 0;
    return n;
}
inline void count_call() { ++calls(); }
#define CALL(f) (::fuzz::count_call(), f)

// Prints "epc_fuzz_calls <harness> <calls> <inputs>" when the process exits normally (libFuzzer's -runs and
// -max_total_time end with exit(), so every worker reports; a crashing one does not, and its input is the news).
inline uint64_t& inputs() {
    static uint64_t n = 0;
    return n;
}
inline void report_at_exit(const char* harness) {
    static const char* name = nullptr;
    if (name) return;
    name = harness;
    std::atexit([] {
        std::fprintf(stderr, "epc_fuzz_calls %s %llu %llu\n", name, static_cast<unsigned long long>(calls()),
                     static_cast<unsigned long long>(inputs()));
    });
}

// EPC_FUZZ_STRICT=1: no steering around the known open bugs (regressions/README.md lists them).
inline bool strict() {
    static const bool s = [] {
        const char* v = std::getenv("EPC_FUZZ_STRICT");
        return v && *v && *v != '0';
    }();
    return s;
}

// A harness may print what it was doing when an invariant breaks (its config, step, inputs).
inline void (*&context_printer())() {
    static void (*print)() = nullptr;
    return print;
}
// The libFuzzer entry point of a FuzzedDataProvider harness whose input is run by `run(FuzzedDataProvider&)`.
#define FUZZ_PROVIDER_ENTRY(harness, run)                                        \
    extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {   \
        ::fuzz::report_at_exit(harness);                                         \
        ++::fuzz::inputs();                                                      \
        FuzzedDataProvider provider(data, size);                                 \
        run(provider);                                                           \
        return 0;                                                                \
    }

[[noreturn]] inline void violated(const char* what, const char* file, int line) {
    std::fprintf(stderr, "fuzz invariant violated at %s:%d: %s\n  last library message: %s\n", file, line, what,
                 epc_last_error());
    if (context_printer()) context_printer()();
    std::abort();
}
#define FUZZ_REQUIRE(cond, what)                                            \
    do {                                                                    \
        if (!(cond)) ::fuzz::violated(what " [" #cond "]", __FILE__, __LINE__); \
    } while (0)

// A failing call's status: one the header documents (EPC_ERR_INTERNAL is a bug).
inline bool documented_status(int32_t s) {
    return s == EPC_ERR_NULL_POINTER || s == EPC_ERR_STRUCT_SIZE || s == EPC_ERR_INVALID_ARGUMENT ||
           s == EPC_ERR_UNKNOWN_LAW || s == EPC_ERR_OVERLAP_RANGE || s == EPC_ERR_INVALID_STATE ||
           s == EPC_ERR_UNSUPPORTED || s == EPC_ERR_CAPACITY || s == EPC_ERR_NO_CONVERGENCE;
}
inline void require_clear_failure(int32_t status) {
    FUZZ_REQUIRE(documented_status(status), "a failing call returned an undocumented status");
    FUZZ_REQUIRE(epc_last_error()[0] != '\0', "a failing call left no message");
}

// One contact's outputs after EPC_OK, and the promises of the header about them: force finite and >= 0 (unless the
// law's dashpot may pull, luding's opt-in cohesion or the adhesion effect), stiffness finite (and >= 0 but for those
// two) and contact radius finite >= 0, a branch code,
// effect outputs finite, |F_t| <= μ F_n and |M_r| <= μ_r R* F_n.
struct Outputs {
    double force, stiffness, radius, tangential[3], rolling[3];
    int32_t branch;
};

inline void check_ok_outputs(const Outputs& o, const epc_law_config& c, double radius) {
    const bool cohesive = (c.law == EPC_LAW_LUDING && c.parameter_count > 2 && c.parameters[2] > 0) ||
                          (c.effects & EPC_EFFECT_ADHESION);
    const bool may_pull = ((c.effects & EPC_EFFECT_DAMPING) && !c.limit_damping) || cohesive;
    FUZZ_REQUIRE(std::isfinite(o.force), "force not finite after EPC_OK");
    FUZZ_REQUIRE(o.force >= 0 || may_pull, "negative force after EPC_OK (no pulling dashpot)");
    FUZZ_REQUIRE(std::isfinite(o.stiffness) && (o.stiffness >= 0 || cohesive), "stiffness not finite >= 0 after EPC_OK");
    FUZZ_REQUIRE(std::isfinite(o.radius) && o.radius >= 0, "contact radius not finite >= 0 after EPC_OK");
    FUZZ_REQUIRE(o.branch >= EPC_BRANCH_SEPARATED && o.branch <= EPC_BRANCH_UNLOADING, "unknown branch code");
    for (int k = 0; k < 3; ++k)
        FUZZ_REQUIRE(std::isfinite(o.tangential[k]) && std::isfinite(o.rolling[k]), "effect output not finite");
    const double ft = std::hypot(o.tangential[0], o.tangential[1], o.tangential[2]); // no overflow in the squares
    const double mr = std::hypot(o.rolling[0], o.rolling[1], o.rolling[2]);
    const double fn = std::fmax(o.force, 0.0);
    // Caps hold to 1e-9 relative, and absolutely to 1e-150 N (N m): below that the library's vector norms
    // underflow in their squares and the ratios go subnormal, which no host can notice.
    if (c.effects & EPC_EFFECT_TANGENTIAL)
        FUZZ_REQUIRE(ft <= c.friction_coefficient * fn * (1 + 1e-9) + 1e-150, "|F_t| > μ F_n");
    if (c.effects & EPC_EFFECT_ROLLING) {
        const double rolling_limit = c.rolling_friction * radius * fn;
        const bool capped = mr <= rolling_limit * (1 + 1e-9) + 1e-150;
        if (!capped) std::fprintf(stderr, "|M_r| = %.17g, mu_r R* F_n = %.17g\n", mr, rolling_limit);
        FUZZ_REQUIRE(capped, "|M_r| > μ_r R* F_n");
    }
}

// The vector batch kernel computes jackson_green's and kogut_etsion's fits with its own exp, log and pow, within
// stated bounds of the handle's glibc results, not bit for bit (docs/architecture.md, "The vector batch kernel";
// tests/stress/test_vector_batch.cpp measures it). The harnesses hold the batch and the handles to the same bits,
// so for these two laws they run the scalar batch kernel, which has the handle's bits; for every other law the
// kernel the environment chose (the vector one by default).
inline void choose_batch_kernel(int32_t law) {
    static const char* const chosen = std::getenv("EPCONTACT_BATCH_KERNEL");
    if (law == EPC_LAW_JACKSON_GREEN || law == EPC_LAW_KOGUT_ETSION)
        setenv("EPCONTACT_BATCH_KERNEL", "scalar", 1);
    else if (chosen)
        setenv("EPCONTACT_BATCH_KERNEL", chosen, 1);
    else
        unsetenv("EPCONTACT_BATCH_KERNEL");
}

}  // namespace fuzz
