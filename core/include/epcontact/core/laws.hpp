// The law registry: every law the library ships, listed once. A new law joins by adding its type to AllLaws
// (and its id to LawId); the C ABI, the CLI, the batch kernels and the test suites pick it up from here.
#pragma once

#include <cstdint>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>

#include "epcontact/core/composite.hpp"
#include "epcontact/core/effects.hpp"
#include "epcontact/core/error.hpp"
#include "epcontact/core/fem_table.hpp"
#include "epcontact/core/brake.hpp"
#include "epcontact/core/hertz.hpp"
#include "epcontact/core/jackson_green.hpp"
#include "epcontact/core/kogut_etsion.hpp"
#include "epcontact/core/law_setup.hpp"
#include "epcontact/core/luding.hpp"
#include "epcontact/core/rathbone.hpp"
#include "epcontact/core/thornton.hpp"
#include "epcontact/core/walton_braun.hpp"

namespace epcontact {

template <class... Laws>
struct LawList {
    using Parameters = std::variant<typename Laws::Parameters...>;
    static constexpr int size = sizeof...(Laws);
};

using AllLaws = LawList<Hertz, Thornton, Rathbone, JacksonGreen, Brake, KogutEtsion, WaltonBraun, Luding,
                         FemTable>;

template <class Law>
constexpr LawId law_id();
template <> constexpr LawId law_id<Hertz>() { return LawId::hertz; }
template <> constexpr LawId law_id<Thornton>() { return LawId::thornton; }
template <> constexpr LawId law_id<JacksonGreen>() { return LawId::jackson_green; }
template <> constexpr LawId law_id<Brake>() { return LawId::brake; }
template <> constexpr LawId law_id<KogutEtsion>() { return LawId::kogut_etsion; }
template <> constexpr LawId law_id<WaltonBraun>() { return LawId::walton_braun; }
template <> constexpr LawId law_id<Luding>() { return LawId::luding; }
template <> constexpr LawId law_id<Rathbone>() { return LawId::rathbone; }
template <> constexpr LawId law_id<FemTable>() { return LawId::fem_table; }

// Calls f(Law{}) for the law with this id; throws unknown_law if there is none.
template <class F, class... Laws>
decltype(auto) with_law_impl(LawId id, F&& f, LawList<Laws...>) {
    using R = decltype(f(std::declval<Hertz>()));
    if constexpr (std::is_void_v<R>) {
        bool found = ((id == law_id<Laws>() ? (f(Laws{}), true) : false) || ...);
        if (!found) fail(Status::unknown_law, "law id " + std::to_string(static_cast<int>(id)) + " is not known");
    } else {
        R result{};
        bool found = ((id == law_id<Laws>() ? (result = f(Laws{}), true) : false) || ...);
        if (!found) fail(Status::unknown_law, "law id " + std::to_string(static_cast<int>(id)) + " is not known");
        return result;
    }
}
template <class F>
decltype(auto) with_law(LawId id, F&& f) { return with_law_impl(id, std::forward<F>(f), AllLaws{}); }

// Calls f(index, Law{}) for every law in registry order.
template <class F, class... Laws>
void for_each_law_impl(F&& f, LawList<Laws...>) {
    int index = 0;
    (f(index++, Laws{}), ...);
}
template <class F>
void for_each_law(F&& f) { for_each_law_impl(std::forward<F>(f), AllLaws{}); }

// A law with its parameters and its effects, as a law handle holds it.
struct AnyLaw {
    LawId id = LawId::hertz;
    AllLaws::Parameters parameters;
    std::int32_t effects = 0;       // Effect bits chosen at creation
    std::int32_t rolling_model = rolling_none;
    EffectParameters effect_parameters;
    double max_overlap_ratio = 1.0; // updates beyond overlap = ratio · R* are rejected (see epc_law_scales)
};

AnyLaw make_law(const LawSetup& setup);

// Calls f(Law{}, parameters) with the concrete parameter type.
template <class F>
decltype(auto) visit_law(const AnyLaw& law, F&& f) {
    return std::visit(
        [&](const auto& p) -> decltype(auto) {
            using Law = typename std::decay_t<decltype(p)>::law;
            return f(Law{}, p);
        },
        law.parameters);
}

// Calls f(Composite<Law, Effects, Rolling>{}, law parameters) for the law with its effects: the one dispatch
// every path (handle, batch, impact) goes through before its loop.
template <class F>
decltype(auto) visit_composite(const AnyLaw& law, F&& f) {
    return visit_law(law, [&](auto tag, const auto& p) -> decltype(auto) {
        using Law = decltype(tag);
        return with_composite<Law>(law.effects, law.rolling_model, [&](auto composite) -> decltype(auto) {
            return f(composite, p);
        });
    });
}

}  // namespace epcontact
