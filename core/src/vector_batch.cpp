// The vector batch kernel: the lane-generic law code (kernels/lanes.hpp) instantiated with a SIMD vector of
// doubles, compiled once per x86 instruction set by Google Highway's foreach_target (SSE4, AVX2, AVX-512) and
// chosen at run time for the CPU it runs on (vector_batch.hpp). Only Highway's headers are used: the choice below
// reads the CPU's features with the compiler's __builtin_cpu_supports, so the library gains no run-time
// dependency (a dlopen host, the static archive and the Python extension link exactly as before).
//
// Why Highway (docs/architecture.md "The vector batch kernel"): the laws need only + − × ÷, √, compare and select
// on doubles — each correctly rounded, so the vector lanes give the scalar code's bits — plus a few transcendental
// functions: the cube root, written with glibc's algorithm on every lane (libm's bits); exp, log and pow of
// jackson_green's and kogut_etsion's fits, Highway's algorithms without FMA (kernels/lane_math.hpp: within the
// bounds stated there of the handle's glibc results); and rathbone's pow and adhesion's expm1 and log1p, libm lane
// by lane (where_each). The vector libraries do not reproduce glibc's last bits: over 10⁶ log-uniform arguments in
// (1e-30, 1e30), SLEEF 3.5's Sleef_cbrt_u10 differs from glibc's cbrt on 54 % of them, xsimd 8.1's cbrt on 55 %
// (measured on Debian 12). What remains is the SIMD layer and the dispatch: Highway compiles one source for every
// instruction set in one translation unit, each in its own namespace (N_SSE4, N_AVX2, N_AVX3), header-only; xsimd
// 8.1 needs a translation unit per architecture for the same, and SLEEF has no compare/select/load layer.
#include "epcontact/core/kernels/vector_batch.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <type_traits>
#include <utility>

#include "epcontact/core/kernels/composite.hpp"
#include "epcontact/core/kernels/lanes.hpp"
#include "epcontact/core/laws/brake.hpp"
#include "epcontact/core/laws/hertz.hpp"
#include "epcontact/core/laws/jackson_green.hpp"
#include "epcontact/core/laws/kogut_etsion.hpp"
#include "epcontact/core/laws/luding.hpp"
#include "epcontact/core/laws/rathbone.hpp"
#include "epcontact/core/laws/thornton.hpp"
#include "epcontact/core/laws/walton_braun.hpp"

#if defined(__x86_64__) && !defined(EPC_NO_VECTOR)
#define EPC_HAVE_VECTOR 1
// Highway's debug assertions would call into libhwy; the kernel's indices are checked here.
#define HWY_IS_DEBUG_BUILD 0
// The instruction sets that get the kernels: all three unless the build leaves some out (CMake EPC_VECTOR_TARGETS;
// the ThreadSanitizer and fuzzing steps compile AVX2 alone, tests/sanitize.sh). A level not compiled runs the best
// compiled one below it (run_at), as a level the CPU lacks does.
#ifndef EPC_VECTOR_SSE4
#define EPC_VECTOR_SSE4 1
#endif
#ifndef EPC_VECTOR_AVX2
#define EPC_VECTOR_AVX2 1
#endif
#ifndef EPC_VECTOR_AVX512
#define EPC_VECTOR_AVX512 1
#endif
#define HWY_TARGETS \
    ((EPC_VECTOR_AVX512 ? HWY_AVX3 : 0) | (EPC_VECTOR_AVX2 ? HWY_AVX2 : 0) | (EPC_VECTOR_SSE4 ? HWY_SSE4 : 0) | HWY_STATIC_TARGET)
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "vector_batch.cpp"
#include <cpuid.h>
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

// Highway also compiles the baseline it must have (HWY_STATIC_TARGET: without -msse4 in the flags, its emulated
// 128-bit target), which the dispatch below never calls: a CPU without SSE4 takes the scalar batch path. Its copy
// of the kernels would be a quarter of this file's compile time in every build (release, sanitizers, fuzzing).
#if (HWY_TARGET == HWY_SSE4 && EPC_VECTOR_SSE4) || (HWY_TARGET == HWY_AVX2 && EPC_VECTOR_AVX2) || \
    (HWY_TARGET == HWY_AVX3 && EPC_VECTOR_AVX512)
#define EPC_VECTOR_TARGET 1
#else
#define EPC_VECTOR_TARGET 0
#endif

#if EPC_VECTOR_TARGET
HWY_BEFORE_NAMESPACE();
namespace epcontact {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;
using D = hn::ScalableTag<double>;
constexpr std::size_t max_lanes = HWY_MAX_BYTES / sizeof(double);

struct PackMask {
    hn::Mask<D> m;
};

// The T of the lane-generic laws: one double per lane, with the operations kernels/lanes.hpp lists. The laws'
// templates are defined outside this file's per-target region, so they cannot inline a function of a wider
// instruction set (GCC refuses: target mismatch); these operations are therefore plain inline functions, and
// run_lanes, which has the target, is flattened: everything, the law included, is inlined into it.
struct Pack {
    using Mask = PackMask;
    hn::Vec<D> v;
    Pack() = default;
    Pack(hn::Vec<D> x) : v(x) {}
    Pack(double x) : v(hn::Set(D(), x)) {}
};

inline Pack operator+(Pack a, Pack b) { return Pack(hn::Add(a.v, b.v)); }
inline Pack operator-(Pack a, Pack b) { return Pack(hn::Sub(a.v, b.v)); }
inline Pack operator*(Pack a, Pack b) { return Pack(hn::Mul(a.v, b.v)); }
inline Pack operator/(Pack a, Pack b) { return Pack(hn::Div(a.v, b.v)); }
inline Pack operator-(Pack a) { return Pack(hn::Neg(a.v)); }
inline PackMask operator<(Pack a, Pack b) { return PackMask{hn::Lt(a.v, b.v)}; }
inline PackMask operator>(Pack a, Pack b) { return PackMask{hn::Gt(a.v, b.v)}; }
inline PackMask operator<=(Pack a, Pack b) { return PackMask{hn::Le(a.v, b.v)}; }
inline PackMask operator>=(Pack a, Pack b) { return PackMask{hn::Ge(a.v, b.v)}; }
inline PackMask operator==(Pack a, Pack b) { return PackMask{hn::Eq(a.v, b.v)}; }
inline PackMask operator&(PackMask a, PackMask b) { return PackMask{hn::And(a.m, b.m)}; }
inline PackMask operator|(PackMask a, PackMask b) { return PackMask{hn::Or(a.m, b.m)}; }
inline PackMask operator!(PackMask a) { return PackMask{hn::Not(a.m)}; }
inline Pack root(Pack x) { return Pack(hn::Sqrt(x.v)); }
inline Pack absolute(Pack x) { return Pack(hn::Abs(x.v)); }
inline PackMask finite(Pack x) { return PackMask{hn::IsFinite(x.v)}; }
inline Pack choose(PackMask mask, Pack a, Pack b) { return Pack(hn::IfThenElse(mask.m, a.v, b.v)); }
inline bool any(PackMask) { return true; }  // kernels/lanes.hpp: every branch computed for a vector
inline bool some(PackMask mask) { return !hn::AllFalse(D(), mask.m); }  // kernels/lanes.hpp: tested for real
inline Pack truncate(Pack x) { return Pack(hn::Trunc(x.v)); }

// kernels/lanes.hpp's log_reduce, frexp_normal and exp2_integer, the same integer operations on 64-bit lanes
// (kernels/lane_math.hpp's exp, log and cube root).
inline Pack log_reduce(Pack x, Pack& k) {
    const hn::RebindToUnsigned<D> du;
    const auto bits = hn::BitCast(du, x.v);
    const auto shifted = hn::Add(bits, hn::Set(du, 0x00095F6200000000ull));
    const auto kbits = hn::Or(hn::ShiftRight<52>(shifted), hn::Set(du, 0x4330000000000000ull));
    k = Pack(hn::Sub(hn::BitCast(D(), kbits), hn::Set(D(), 4503599627371519.0)));
    const auto ybits = hn::Or(hn::And(bits, hn::Set(du, 0xFFFFFFFFull)),
                              hn::Add(hn::And(shifted, hn::Set(du, 0x000FFFFF00000000ull)),
                                      hn::Set(du, 0x3FE6A09E00000000ull)));
    return Pack(hn::BitCast(D(), ybits));
}
inline Pack frexp_normal(Pack x, Pack& e) {
    const hn::RebindToUnsigned<D> du;
    const auto bits = hn::BitCast(du, x.v);
    const auto ebits = hn::Or(hn::ShiftRight<52>(bits), hn::Set(du, 0x4330000000000000ull));
    e = Pack(hn::Sub(hn::BitCast(D(), ebits), hn::Set(D(), 4503599627371518.0)));
    const auto mbits = hn::Or(hn::And(bits, hn::Set(du, 0x000FFFFFFFFFFFFFull)), hn::Set(du, 0x3FE0000000000000ull));
    return Pack(hn::BitCast(D(), mbits));
}
inline Pack exp2_integer(Pack q) {
    const hn::RebindToUnsigned<D> du;
    const auto t = hn::Add(q.v, hn::Set(D(), 4503599627371519.0));
    return Pack(hn::BitCast(D(), hn::ShiftLeft<52>(hn::BitCast(du, t))));
}

template <class F, class... V, std::size_t... I>
inline void call_lane(F& f, double (&lanes)[sizeof...(V)][max_lanes], std::size_t j, std::index_sequence<I...>) {
    f(lanes[I][j]...);
}

// The lanes where `mask` holds go through f one by one (the rare libm steps); the others are left as they are.
template <class F, class... V>
inline void where_each(PackMask mask, F&& f, V&... values) {
    const D d;
    if (hn::AllFalse(d, mask.m)) return;
    HWY_ALIGN double lanes[sizeof...(V)][max_lanes];
    std::size_t k = 0;
    ((hn::Store(values.v, d, lanes[k++])), ...);
    std::uint8_t bits[(max_lanes + 7) / 8] = {};
    hn::StoreMaskBits(d, mask.m, bits);
    for (std::size_t j = 0; j < hn::Lanes(d); ++j)
        if ((bits[j / 8] >> (j % 8)) & 1) call_lane<F, V...>(f, lanes, j, std::index_sequence_for<V...>{});
    k = 0;
    ((values.v = hn::Load(d, lanes[k++])), ...);
}

// Element i·stride of `base` for the n contacts from `first` (n ≤ lanes); the lanes past n repeat the last contact,
// a valid input, and are never stored. Stride 0 is a broadcast.
HWY_INLINE Pack load(const double* base, std::int64_t stride, std::int64_t first, std::int64_t n) {
    const D d;
    const std::int64_t lanes = static_cast<std::int64_t>(hn::Lanes(d));
    if (stride == 1 && n == lanes) return Pack(hn::LoadU(d, base + first));
    HWY_ALIGN double buffer[max_lanes];
    for (std::int64_t j = 0; j < lanes; ++j) buffer[j] = base[(first + std::min(j, n - 1)) * stride];
    return Pack(hn::Load(d, buffer));
}

HWY_INLINE void store(Pack value, double* base, std::int64_t stride, std::int64_t first, std::int64_t n) {
    const D d;
    if (stride == 1 && n == static_cast<std::int64_t>(hn::Lanes(d))) return hn::StoreU(value.v, d, base + first);
    HWY_ALIGN double buffer[max_lanes];
    hn::Store(value.v, d, buffer);
    for (std::int64_t j = 0; j < n; ++j) base[(first + j) * stride] = buffer[j];
}

// State slots first_slot … first_slot + N − 1 of the n contacts from i.
template <std::size_t N>
HWY_INLINE void load_slots(const BatchView& b, int first_slot, std::int64_t i, std::int64_t n, std::array<Pack, N>& s) {
    for (std::size_t k = 0; k < N; ++k)
        s[k] = load(b.state + (first_slot + static_cast<int>(k)) * b.state_slot_stride, b.state_contact_stride, i, n);
}
template <std::size_t N>
HWY_INLINE void store_slots(const std::array<Pack, N>& s, const BatchView& b, int first_slot, std::int64_t i, std::int64_t n) {
    for (std::size_t k = 0; k < N; ++k)
        store(s[k], b.state + (first_slot + static_cast<int>(k)) * b.state_slot_stride, b.state_contact_stride, i, n);
}

// A vector input (3 consecutive doubles per contact, `stride` between contacts) and output. Packed vectors
// (stride 3, the usual layout) of a whole vector of contacts move with one interleaved load or store: per-lane
// loads through a buffer would each stall on store-to-load forwarding.
HWY_INLINE Triple<Pack> load3(const double* base, std::int64_t stride, std::int64_t i, std::int64_t n) {
    const D d;
    if (stride == 3 && n == static_cast<std::int64_t>(hn::Lanes(d))) {
        hn::Vec<D> x, y, z;
        hn::LoadInterleaved3(d, base + 3 * i, x, y, z);
        return {Pack(x), Pack(y), Pack(z)};
    }
    return {load(base, stride, i, n), load(base + 1, stride, i, n), load(base + 2, stride, i, n)};
}
HWY_INLINE void store3(const Triple<Pack>& v, double* base, std::int64_t stride, std::int64_t i, std::int64_t n) {
    if (stride == 3 && n == static_cast<std::int64_t>(hn::Lanes(D()))) return hn::StoreInterleaved3(v.x.v, v.y.v, v.z.v, D(), base + 3 * i);
    store(v.x, base, stride, i, n);
    store(v.y, base + 1, stride, i, n);
    store(v.z, base + 2, stride, i, n);
}

// The vector path runs a law bare or with damping, the tangential spring, adhesion, or any of them together:
// Composite<Law, Effects, rolling_none> (kernels/composite.hpp), whose state is the law's slots, then the
// spring's, then adhesion's. Its update is Composite::update's, step for step: the law, adhesion on the law's
// response, the dashpot on that force and stiffness, the spring on its contact radius and the damped force.
template <class Law, std::int32_t Effects>
struct Layout {
    using C = Composite<Law, Effects, rolling_none>;
    static constexpr bool damped = C::has_damping, tangential = C::has_tangential, adhesive = C::has_adhesion;
    static_assert(!C::has_rolling, "rolling stays on the scalar kernel");
    static constexpr int spring_slots = tangential ? TangentialSpring::state_size : 0;
};

// The fast validation pass (batch.hpp's contact_inputs_valid and effect_input_rules, the composite's state_valid)
// over all contacts, a vector at a time: true if every contact is valid. The view's shape was checked by
// batch_update. Out of line (as run_lanes), one call per batch, so that a profile splits the validation's time from
// the update's (bench/README.md, "Validation's share").
template <class Law, std::int32_t Effects>
[[gnu::flatten, gnu::noinline]] bool valid_lanes(const typename Law::Parameters& p, double max_overlap_ratio, const BatchView& b) {
    using L = Layout<Law, Effects>;
    const D d;
    const std::int64_t lanes = static_cast<std::int64_t>(hn::Lanes(d));
    std::array<Pack, Law::state_size> s;
    std::array<Pack, L::spring_slots> spring;
    std::array<Pack, Adhesion::state_size> adhesion_slots;
    PackMask valid{hn::FirstN(d, hn::Lanes(d))};
    for (std::int64_t i = 0; i < b.count; i += lanes) {
        const std::int64_t n = std::min(lanes, b.count - i);
        const Pack radius = load(b.effective_radius, b.effective_radius_stride, i, n);
        valid = valid & contact_inputs_valid(max_overlap_ratio, load(b.overlap, b.overlap_stride, i, n), radius);
        if constexpr (Law::state_size > 0) {
            load_slots(b, 0, i, n, s);
            valid = valid & Law::state_valid(p, radius, s);
        }
        if constexpr (L::damped)
            valid = valid & mass_valid(load(b.effective_mass, b.effective_mass_stride, i, n)) &
                    rate_valid(load(b.overlap_rate, b.overlap_rate_stride, i, n));
        if constexpr (L::tangential) {
            load_slots(b, L::C::tangential_offset, i, n, spring);
            for (const Pack& slot : spring) valid = valid & effect_slot_valid(slot);
            valid = valid & TangentialSpring::previous_radius_valid(spring[3]) &
                    normal_valid(load3(b.normal, b.normal_stride, i, n)) &
                    increment_valid(load3(b.tangential_increment, b.tangential_increment_stride, i, n));
        }
        if constexpr (L::adhesive) {
            load_slots(b, L::C::adhesion_offset, i, n, adhesion_slots);
            for (const Pack& slot : adhesion_slots) valid = valid & effect_slot_valid(slot);
            valid = valid & Adhesion::state_valid(radius, adhesion_slots, 0);
        }
    }
    return hn::AllTrue(d, valid.m);
}

// The batch loop, a vector of contacts per step, after valid_lanes: the same loads, the lane-generic updates, the
// same stores as the scalar run_batch.
template <class Law, std::int32_t Effects>
[[gnu::flatten, gnu::noinline]] void run_lanes(const typename Law::Parameters& p, const EffectParameters& e, const BatchView& b) {
    using L = Layout<Law, Effects>;
    const std::int64_t lanes = static_cast<std::int64_t>(hn::Lanes(D()));
    std::array<Pack, Law::state_size> s;
    std::array<Pack, L::spring_slots> spring;
    std::array<Pack, Adhesion::state_size> adhesion_slots;
    for (std::int64_t i = 0; i < b.count; i += lanes) {
        const std::int64_t n = std::min(lanes, b.count - i);
        load_slots(b, 0, i, n, s);
        const Pack radius = load(b.effective_radius, b.effective_radius_stride, i, n);
        const Pack overlap = load(b.overlap, b.overlap_stride, i, n);
        LaneResponse<Pack> r = Law::update_lanes(p, radius, overlap, s);
        store_slots(s, b, 0, i, n);
        if constexpr (L::adhesive) {
            load_slots(b, L::C::adhesion_offset, i, n, adhesion_slots);
            r = Adhesion::update_lanes(e, p.pair.effective_modulus, r, overlap, radius, adhesion_slots, [&](Pack at) {
                std::array<Pack, Law::state_size> fresh;  // the law's loading curve: from a fresh state
                fresh.fill(Pack(0.0));
                return Law::update_lanes(p, radius, at, fresh);
            });
            store_slots(adhesion_slots, b, L::C::adhesion_offset, i, n);
        }
        Pack force = r.force;
        if constexpr (L::damped) {
            const Pack mass = load(b.effective_mass, b.effective_mass_stride, i, n);
            const Pack rate = load(b.overlap_rate, b.overlap_rate_stride, i, n);
            if constexpr (L::adhesive)
                force = damped_adhesive_force_lanes(e, r.force, r.stiffness, r.branch, mass, rate);
            else
                force = damped_normal_force_lanes(e, r.force, r.stiffness, mass, rate);
        }
        if constexpr (L::tangential) {
            load_slots(b, L::C::tangential_offset, i, n, spring);
            const Triple<Pack> tangential_force = TangentialSpring::update_lanes(
                e, r.contact_radius, force, load3(b.normal, b.normal_stride, i, n),
                load3(b.tangential_increment, b.tangential_increment_stride, i, n), spring, 0);
            store_slots(spring, b, L::C::tangential_offset, i, n);
            store3(tangential_force, b.tangential_force, b.tangential_force_stride, i, n);
        }
        store(force, b.force, b.force_stride, i, n);
        if (b.stiffness) store(r.stiffness, b.stiffness, b.stiffness_stride, i, n);
        if (b.contact_radius) store(r.contact_radius, b.contact_radius, b.contact_radius_stride, i, n);
        if (b.branch) {
            HWY_ALIGN double code[max_lanes];
            hn::Store(r.branch.v, D(), code);
            for (std::int64_t j = 0; j < n; ++j) b.branch[(i + j) * b.branch_stride] = static_cast<std::int32_t>(code[j]);
        }
    }
}

template <class Law, std::int32_t Effects>
VectorResult validate_and_run(const typename Law::Parameters& p, const EffectParameters& e, double max_overlap_ratio,
                              const BatchView& b) {
    if (!valid_lanes<Law, Effects>(p, max_overlap_ratio, b)) return VectorResult::invalid;
    run_lanes<Law, Effects>(p, e, b);
    return VectorResult::done;
}

// jackson_green and kogut_etsion with adhesion are declined (the batch takes the scalar kernel, bit for bit with
// the handle): their vector fits differ from glibc's by a few ulp (kernels/lane_math.hpp), and the JKR/DMT curve
// ends where the contact radius goes as the square root of the overlap's distance to the pull-off point, which
// turns that ulp into about √ε (measured 2.3e-8 of the force, against 1e-14 allowed between the paths).
template <class Law>
inline constexpr bool declines_adhesion = std::is_same_v<Law, JacksonGreen> || std::is_same_v<Law, KogutEtsion>;

template <class Law>
VectorResult law_batch(const typename Law::Parameters& p, std::int32_t effects, const EffectParameters& e,
                       double ratio, const BatchView& b) {
    if constexpr (declines_adhesion<Law>)
        if (effects & adhesion) return VectorResult::declined;
    switch (effects) {
        case 0: return validate_and_run<Law, 0>(p, e, ratio, b);
        case damping: return validate_and_run<Law, damping>(p, e, ratio, b);
        case tangential: return validate_and_run<Law, tangential>(p, e, ratio, b);
        case damping | tangential: return validate_and_run<Law, damping | tangential>(p, e, ratio, b);
        case adhesion: return validate_and_run<Law, adhesion>(p, e, ratio, b);
        case adhesion | damping: return validate_and_run<Law, adhesion | damping>(p, e, ratio, b);
        case adhesion | tangential: return validate_and_run<Law, adhesion | tangential>(p, e, ratio, b);
        case adhesion | damping | tangential: return validate_and_run<Law, adhesion | damping | tangential>(p, e, ratio, b);
        default: return VectorResult::declined;
    }
}

VectorResult hertz_batch(const Hertz::Parameters& p, std::int32_t effects, const EffectParameters& e, double ratio,
                         const BatchView& b) {
    return law_batch<Hertz>(p, effects, e, ratio, b);
}
VectorResult thornton_batch(const Thornton::Parameters& p, std::int32_t effects, const EffectParameters& e,
                            double ratio, const BatchView& b) {
    return law_batch<Thornton>(p, effects, e, ratio, b);
}
VectorResult rathbone_batch(const Rathbone::Parameters& p, std::int32_t effects, const EffectParameters& e,
                            double ratio, const BatchView& b) {
    return law_batch<Rathbone>(p, effects, e, ratio, b);
}
VectorResult walton_braun_batch(const WaltonBraun::Parameters& p, std::int32_t effects, const EffectParameters& e,
                                double ratio, const BatchView& b) {
    return law_batch<WaltonBraun>(p, effects, e, ratio, b);
}
VectorResult luding_batch(const Luding::Parameters& p, std::int32_t effects, const EffectParameters& e, double ratio,
                          const BatchView& b) {
    return law_batch<Luding>(p, effects, e, ratio, b);
}
VectorResult brake_batch(const Brake::Parameters& p, std::int32_t effects, const EffectParameters& e, double ratio,
                         const BatchView& b) {
    return law_batch<Brake>(p, effects, e, ratio, b);
}
VectorResult kogut_etsion_batch(const KogutEtsion::Parameters& p, std::int32_t effects, const EffectParameters& e,
                                double ratio, const BatchView& b) {
    return law_batch<KogutEtsion>(p, effects, e, ratio, b);
}
VectorResult jackson_green_batch(const JacksonGreen::Parameters& p, std::int32_t effects, const EffectParameters& e,
                                 double ratio, const BatchView& b) {
    return law_batch<JacksonGreen>(p, effects, e, ratio, b);
}

}  // namespace HWY_NAMESPACE
}  // namespace epcontact
HWY_AFTER_NAMESPACE();
#endif  // EPC_VECTOR_TARGET
#undef EPC_VECTOR_TARGET
#endif  // x86-64

#if !defined(EPC_HAVE_VECTOR) || HWY_ONCE
namespace epcontact {

// mask_t<Pack> is the nested Mask of each target's Pack (kernels/lanes.hpp's primary template).

namespace {

#if defined(EPC_HAVE_VECTOR)
// F16C from CPUID leaf 1 (ECX bit 29): clang 14's __builtin_cpu_supports does not know "f16c".
bool cpu_has_f16c() {
    unsigned eax = 0, ebx = 0, ecx = 0, edx = 0;
    return __get_cpuid(1, &eax, &ebx, &ecx, &edx) && ((ecx >> 29) & 1u) != 0;
}
#endif

// The best instruction set the CPU has among those compiled (Highway's requirements for each target:
// hwy/ops/set_macros-inl.h, HWY_TARGET_STR_*).
VectorLevel cpu_level() {
#if defined(EPC_HAVE_VECTOR)
    __builtin_cpu_init();
    const bool sse4 = __builtin_cpu_supports("ssse3") && __builtin_cpu_supports("sse4.1") &&
                      __builtin_cpu_supports("sse4.2") && __builtin_cpu_supports("pclmul") &&
                      __builtin_cpu_supports("aes");
    const bool avx2 = sse4 && __builtin_cpu_supports("avx") && __builtin_cpu_supports("avx2") &&
                      __builtin_cpu_supports("bmi") && __builtin_cpu_supports("bmi2") &&
                      __builtin_cpu_supports("fma") && cpu_has_f16c();
    const bool avx512 = avx2 && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
                        __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512bw");
    return avx512 ? VectorLevel::avx512 : avx2 ? VectorLevel::avx2 : sse4 ? VectorLevel::sse4 : VectorLevel::scalar;
#else
    return VectorLevel::scalar;
#endif
}

template <class Parameters>
using BatchFunction = VectorResult (*)(const Parameters&, std::int32_t, const EffectParameters&, double, const BatchView&);

template <class Parameters>
VectorResult run_at(VectorLevel level, BatchFunction<Parameters> sse4, BatchFunction<Parameters> avx2,
                    BatchFunction<Parameters> avx512, const Parameters& p, std::int32_t effects,
                    const EffectParameters& e, double ratio, const BatchView& b) {
    // The requested level, or the best compiled one below it (a null function: not compiled).
    BatchFunction<Parameters> f = nullptr;
    if (level >= VectorLevel::avx512) f = avx512;
    if (!f && level >= VectorLevel::avx2) f = avx2;
    if (!f && level >= VectorLevel::sse4) f = sse4;
    return f ? f(p, effects, e, ratio, b) : VectorResult::declined;
}

}  // namespace

VectorLevel cpu_vector_level() {
    static const VectorLevel level = cpu_level();
    return level;
}

VectorLevel requested_vector_level() {
    const VectorLevel best = cpu_vector_level();
    const char* value = std::getenv(batch_kernel_variable);
    if (!value) return best;
    const VectorLevel asked = std::strcmp(value, "scalar") == 0   ? VectorLevel::scalar
                              : std::strcmp(value, "sse4") == 0   ? VectorLevel::sse4
                              : std::strcmp(value, "avx2") == 0   ? VectorLevel::avx2
                                                                  : VectorLevel::avx512;
    return std::min(asked, best);
}

const char* vector_level_name(VectorLevel level) {
    switch (level) {
        case VectorLevel::sse4: return "sse4";
        case VectorLevel::avx2: return "avx2";
        case VectorLevel::avx512: return "avx512";
        default: return "scalar";
    }
}

#if defined(EPC_HAVE_VECTOR)
#if EPC_VECTOR_SSE4
#define EPC_SSE4_BATCH(law) N_SSE4::law##_batch
#else
#define EPC_SSE4_BATCH(law) nullptr
#endif
#if EPC_VECTOR_AVX2
#define EPC_AVX2_BATCH(law) N_AVX2::law##_batch
#else
#define EPC_AVX2_BATCH(law) nullptr
#endif
#if EPC_VECTOR_AVX512
#define EPC_AVX512_BATCH(law) N_AVX3::law##_batch
#else
#define EPC_AVX512_BATCH(law) nullptr
#endif
#define EPC_VECTOR_BATCH(law, Law)                                                                                  \
    VectorResult vector_batch(const Law::Parameters& p, std::int32_t effects, const EffectParameters& e,           \
                              double max_overlap_ratio, const BatchView& b) {                                      \
        return run_at<Law::Parameters>(requested_vector_level(), EPC_SSE4_BATCH(law), EPC_AVX2_BATCH(law),         \
                                       EPC_AVX512_BATCH(law), p, effects, e, max_overlap_ratio, b);                 \
    }
#else
#define EPC_VECTOR_BATCH(law, Law)                                                                                 \
    VectorResult vector_batch(const Law::Parameters&, std::int32_t, const EffectParameters&, double, const BatchView&) { \
        return VectorResult::declined;                                                                             \
    }
#endif
EPC_VECTOR_BATCH(hertz, Hertz)
EPC_VECTOR_BATCH(thornton, Thornton)
EPC_VECTOR_BATCH(rathbone, Rathbone)
EPC_VECTOR_BATCH(walton_braun, WaltonBraun)
EPC_VECTOR_BATCH(luding, Luding)
EPC_VECTOR_BATCH(brake, Brake)
EPC_VECTOR_BATCH(kogut_etsion, KogutEtsion)
EPC_VECTOR_BATCH(jackson_green, JacksonGreen)
#undef EPC_VECTOR_BATCH
#undef EPC_SSE4_BATCH
#undef EPC_AVX2_BATCH
#undef EPC_AVX512_BATCH

}  // namespace epcontact
#endif  // HWY_ONCE
