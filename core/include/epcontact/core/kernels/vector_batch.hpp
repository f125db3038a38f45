// The vector batch kernel (core/src/vector_batch.cpp): the laws with a lane-generic update (kernels/lanes.hpp), bare
// or with damping and the tangential spring, run several contacts per instruction on the best instruction set the
// CPU has; batch_update calls it after the view's shape was checked, and falls back to the scalar validation and
// run_batch when it declines (and to the scalar validation, which throws the first offending contact's message,
// when it finds an invalid contact).
// The environment variable EPCONTACT_BATCH_KERNEL, read at every batch call, selects the path: "scalar" the scalar
// kernel, "sse4", "avx2" or "avx512" at most that instruction set; unset (or any other value) the best the CPU
// has. Both paths give the same bits (lanes.hpp says why), so the variable changes speed, never results.
#pragma once

#include <cstdint>
#include <type_traits>
#include <utility>

#include "epcontact/core/kernels/batch.hpp"
#include "epcontact/core/laws/brake.hpp"
#include "epcontact/core/laws/hertz.hpp"
#include "epcontact/core/laws/jackson_green.hpp"
#include "epcontact/core/laws/kogut_etsion.hpp"
#include "epcontact/core/laws/luding.hpp"
#include "epcontact/core/laws/rathbone.hpp"
#include "epcontact/core/laws/thornton.hpp"
#include "epcontact/core/laws/walton_braun.hpp"

namespace epcontact {

inline constexpr const char* batch_kernel_variable = "EPCONTACT_BATCH_KERNEL";

enum class VectorLevel { scalar = 0, sse4 = 1, avx2 = 2, avx512 = 3 };

VectorLevel cpu_vector_level();        // the best the CPU has (scalar off x86-64)
VectorLevel requested_vector_level();  // that, capped by EPCONTACT_BATCH_KERNEL
const char* vector_level_name(VectorLevel level);

// declined: the scalar kernel was requested or no vector level is available; invalid: the vector validation pass
// found an invalid contact and nothing was written (the scalar validation then throws its message); done.
enum class VectorResult { declined, invalid, done };

// On the requested level: the vector validation pass over every contact (the fast rules of batch.hpp and the
// composite's state_valid, lane-generic) and, only if all are valid, the vector kernel. `effects`: 0, damping,
// the tangential spring, adhesion, or any of them together (rolling declines, and adhesion on jackson_green and
// kogut_etsion: vector_batch.cpp says why). The view's shape must have been checked.
VectorResult vector_batch(const Hertz::Parameters& p, std::int32_t effects, const EffectParameters& e,
                          double max_overlap_ratio, const BatchView& b);
VectorResult vector_batch(const Thornton::Parameters& p, std::int32_t effects, const EffectParameters& e,
                          double max_overlap_ratio, const BatchView& b);
VectorResult vector_batch(const Rathbone::Parameters& p, std::int32_t effects, const EffectParameters& e,
                          double max_overlap_ratio, const BatchView& b);
VectorResult vector_batch(const WaltonBraun::Parameters& p, std::int32_t effects, const EffectParameters& e,
                          double max_overlap_ratio, const BatchView& b);
VectorResult vector_batch(const Luding::Parameters& p, std::int32_t effects, const EffectParameters& e,
                          double max_overlap_ratio, const BatchView& b);
VectorResult vector_batch(const Brake::Parameters& p, std::int32_t effects, const EffectParameters& e,
                          double max_overlap_ratio, const BatchView& b);
VectorResult vector_batch(const KogutEtsion::Parameters& p, std::int32_t effects, const EffectParameters& e,
                          double max_overlap_ratio, const BatchView& b);
VectorResult vector_batch(const JacksonGreen::Parameters& p, std::int32_t effects, const EffectParameters& e,
                          double max_overlap_ratio, const BatchView& b);

// The effects of composite C as the bit set vector_batch takes.
template <class C>
constexpr std::int32_t vector_effects =
    (C::has_damping ? damping : 0) | (C::has_tangential ? tangential : 0) | (C::has_adhesion ? adhesion : 0);

// A composite has a vector kernel if its law has a vector_batch overload above and it has no rolling resistance
// (which stays on the scalar kernel): bare, or with damping, the tangential spring and adhesion (JKR or DMT).
template <class C, class Parameters, class = void>
struct has_vector_batch : std::false_type {};
template <class C, class Parameters>
struct has_vector_batch<C, Parameters,
                        std::void_t<decltype(vector_batch(std::declval<const Parameters&>(), 0,
                                                          std::declval<const EffectParameters&>(), 0.0,
                                                          std::declval<const BatchView&>()))>>
    : std::bool_constant<!C::has_rolling> {};

}  // namespace epcontact
