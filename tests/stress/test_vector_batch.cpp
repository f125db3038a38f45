// The vector batch kernel against the per-contact handle on every law and every pair of the stress suite's material
// grid — bit for bit, except for the laws whose vector path takes kernels/lane_math.hpp's exp, log and pow
// (jackson_green, kogut_etsion: within 1e-14 relative on the contact's scale, tests/support/vector_bound.hpp; their
// scalar batch, and their batch with adhesion, which the vector kernel declines, stay bit for bit): random overlap paths that put neighbouring contacts on different branches at every step
// (separated, elastic, plastic, unloading, re-loading, first step below a maximum), each contact with its own R*
// over four decades. Every instruction set the CPU has runs (EPCONTACT_BATCH_KERNEL = scalar, sse4, avx2, avx512;
// a level the CPU lacks runs the best below it, still compared), with SoA state and unit strides, with AoS state
// and interleaved inputs and outputs, and with R* and the overlap broadcast (stride 0). Laws without a vector
// kernel run the scalar kernel on every level and must agree all the same. A count that is no multiple of any
// vector width leaves a partial last vector. A rejected batch writes nothing on any level.
// The same with the effects the vector kernel runs (damping, with and without limit_damping, the tangential spring,
// adhesion JKR and DMT, together): every contact with its own mass, overlap rate (approaching and separating), a unit normal that turns a
// little every step and a tangential increment over four decades (sticking and sliding), against
// epc_contact_update_effects; the broadcast run gives every contact the same effect inputs too (stride 0).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <map>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "../support/vector_bound.hpp"
#include "law_test.hpp"

namespace {

struct VectorBatch : stress::LawTest {};

const char* const levels[] = {"scalar", "sse4", "avx2", "avx512"};

// Sets the kernel for the batch calls that follow; restores the default when the test ends.
struct KernelLevel {
    explicit KernelLevel(const char* level) { setenv("EPCONTACT_BATCH_KERNEL", level, 1); }
    ~KernelLevel() { unsetenv("EPCONTACT_BATCH_KERNEL"); }
};

using vector_bound::same_bits;

// The largest difference measured per law and quantity (vector_bound::difference) over every test of this binary,
// printed after each comparison run of a law that has a bound.
struct Worst {
    double value = 0.0;
    std::string at;
    void add(double d, const std::string& where) {
        if (d > value) {
            value = d;
            at = where;
        }
    }
};
struct LawWorst {
    Worst force, damped_force, stiffness, contact_radius, state, effect_state, tangential_force;
};
LawWorst& worst_of(const std::string& law) {
    static std::map<std::string, LawWorst> all;
    return all[law];
}

// The effect combinations compared (the law's restitution 0.5 and μ 0.4).
struct EffectCase {
    const char* name;
    int32_t effects;
    bool limit_damping;
    double surface_energy = 0.0;  // adhesion: Γ, J/m²
    int32_t adhesion_model = 0;
};
const EffectCase bare{"bare", 0, false};
const EffectCase effect_cases[] = {{"damping", EPC_EFFECT_DAMPING, false},
                                   {"damping limited", EPC_EFFECT_DAMPING, true},
                                   {"tangential", EPC_EFFECT_TANGENTIAL, false},
                                   {"damping + tangential", EPC_EFFECT_DAMPING | EPC_EFFECT_TANGENTIAL, false}};
// Adhesion on the vector kernel: JKR and DMT, alone and with the other effects, Γ from a weak to a strong surface.
constexpr int32_t adhesive = EPC_EFFECT_ADHESION;
const EffectCase adhesion_cases[] = {
    {"JKR", adhesive, false, 0.3, EPC_ADHESION_JKR},
    {"DMT", adhesive, false, 0.3, EPC_ADHESION_DMT},
    {"JKR weak + damping limited", adhesive | EPC_EFFECT_DAMPING, true, 0.005, EPC_ADHESION_JKR},
    {"JKR strong + damping + tangential", adhesive | EPC_EFFECT_DAMPING | EPC_EFFECT_TANGENTIAL, false, 3.0,
     EPC_ADHESION_JKR},
    {"DMT + damping + tangential", adhesive | EPC_EFFECT_DAMPING | EPC_EFFECT_TANGENTIAL, false, 0.3, EPC_ADHESION_DMT},
    {"JKR + tangential", adhesive | EPC_EFFECT_TANGENTIAL, false, 0.3, 0}};

// One copy of every contact's state and outputs, advanced by epc_batch_update with one layout.
struct Layout {
    enum Kind { soa, aos, broadcast } kind;
    int64_t count, slots;
    std::vector<double> state, overlap, radius, force, stiffness, contact_radius;
    std::vector<int32_t> branch;
    std::vector<double> mass, rate, normal, increment, tangential_force;

    // Inputs and outputs interleaved with unused elements for aos (stride 2 or 3; 4 for vectors).
    int64_t in_stride() const { return kind == aos ? 2 : 1; }
    int64_t out_stride() const { return kind == aos ? 3 : 1; }
    int64_t vector_stride() const { return kind == aos ? 4 : 3; }
    // Effect inputs: element 0 for every contact in a broadcast run.
    int64_t effect_stride(int64_t stride) const { return kind == broadcast ? 0 : stride; }

    Layout(Kind k, int64_t n, int64_t s, const std::vector<double>& radii, const std::vector<double>& masses)
        : kind(k), count(n), slots(s), state(static_cast<size_t>(n * s), 0.0),
          overlap(static_cast<size_t>(n * 2), -1.0), radius(static_cast<size_t>(n * 2), -1.0),
          force(static_cast<size_t>(n * 3), -7.0), stiffness(static_cast<size_t>(n * 3), -7.0),
          contact_radius(static_cast<size_t>(n * 3), -7.0), branch(static_cast<size_t>(n * 3), -7),
          mass(static_cast<size_t>(n * 2), -1.0), rate(static_cast<size_t>(n * 2), -1.0),
          normal(static_cast<size_t>(n * 4), -1.0), increment(static_cast<size_t>(n * 4), -1.0),
          tangential_force(static_cast<size_t>(n * 4), -7.0) {
        for (int64_t i = 0; i < n; ++i) {
            radius[static_cast<size_t>(i * in_stride())] = radii[static_cast<size_t>(i)];
            mass[static_cast<size_t>(i * in_stride())] = masses[static_cast<size_t>(i)];
        }
    }

    epc_batch batch() {
        epc_batch b;
        epc_batch_init(&b);
        b.count = count;
        b.overlap = overlap.data();
        b.overlap_stride = in_stride();
        b.effective_radius = radius.data();
        b.effective_radius_stride = kind == broadcast ? 0 : in_stride();
        b.state = slots > 0 ? state.data() : nullptr;
        b.state_slot_stride = kind == aos ? 1 : count;
        b.state_contact_stride = kind == aos ? slots : 1;
        b.force = force.data();
        b.force_stride = out_stride();
        b.stiffness = stiffness.data();
        b.stiffness_stride = out_stride();
        b.contact_radius = contact_radius.data();
        b.contact_radius_stride = kind == aos ? 2 : 1;
        b.branch = branch.data();
        b.branch_stride = out_stride();
        b.effective_mass = mass.data();
        b.effective_mass_stride = effect_stride(in_stride());
        b.overlap_rate = rate.data();
        b.overlap_rate_stride = effect_stride(in_stride());
        b.normal = normal.data();
        b.normal_stride = effect_stride(vector_stride());
        b.tangential_increment = increment.data();
        b.tangential_increment_stride = effect_stride(vector_stride());
        b.tangential_force = tangential_force.data();
        b.tangential_force_stride = vector_stride();
        return b;
    }
    double slot(int64_t i, int64_t k) const {
        return state[static_cast<size_t>(kind == aos ? i * slots + k : k * count + i)];
    }
};

// A random unit vector (normalised in double: its length is 1 within an ulp or two).
std::array<double, 3> unit_vector(std::mt19937_64& rng) {
    std::normal_distribution<double> g(0.0, 1.0);
    std::array<double, 3> v{g(rng), g(rng), g(rng)};
    const double length = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    for (double& x : v) x /= length;
    return v;
}

// The next overlap of one contact: anything from deep loading to separation, so that the branches of
// neighbouring contacts are in random order.
double next_overlap(std::mt19937_64& rng, double previous, double reference, double top) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double kind = u(rng);
    if (kind < 0.1) return -reference * u(rng);                                    // separated
    if (kind < 0.4) return std::min(top, reference * 1e-3 * std::pow(top / (reference * 1e-3), u(rng)));
    if (kind < 0.7) return std::min(top, previous * (0.8 + 0.4 * u(rng)));         // small unload or re-load
    if (kind < 0.85) return std::min(top, previous * (1.0 - 1e-6 * u(rng)));       // just below the maximum
    return std::min(top, reference * (0.5 + 3.0 * u(rng)));                         // about yield
}

// The effect inputs of one contact for one step.
struct EffectInput {
    double rate = 0.0;
    std::array<double, 3> normal{0.0, 0.0, 1.0}, increment{0.0, 0.0, 0.0};
};

// Parameters other than the defaults, by name.
using ParameterChoice = std::vector<std::pair<const char*, double>>;

void compare_all(const stress::LawCase& c, const stress::PairCase& pair, int64_t count, int steps, bool broadcast,
                 const EffectCase& effects = bare, const ParameterChoice& parameters = {}) {
    std::string what = c.name + " on " + pair.name + " (" + effects.name + (broadcast ? ", broadcast)" : ")");
    epc_law_config config = stress::make_config(c, pair);
    for (const auto& [name, value] : parameters) {
        ASSERT_EQ(epc_law_config_set_parameter(&config, name, value), EPC_OK) << what << ": " << epc_last_error();
        what += std::string(", ") + name + " = " + std::to_string(value);
    }
    config.effects = effects.effects;
    config.restitution = 0.5;
    config.friction_coefficient = 0.4;
    config.limit_damping = effects.limit_damping ? 1 : 0;
    config.surface_energy = effects.surface_energy;
    config.adhesion_model = effects.adhesion_model;
    epc_law* raw = nullptr;
    if (epc_law_create(&config, &raw) != EPC_OK) return;  // a law may refuse a material (tests/stress, materials)
    stress::LawPtr law(raw);
    int64_t slots = 0;
    ASSERT_EQ(epc_law_state_size(law.get(), &slots), EPC_OK);
    const bool damped = (effects.effects & EPC_EFFECT_DAMPING) != 0, tangential = (effects.effects & EPC_EFFECT_TANGENTIAL) != 0,
               with_adhesion = (effects.effects & EPC_EFFECT_ADHESION) != 0;
    const double R0 = pair.effective_radius();
    std::mt19937_64 rng(7919ull * static_cast<uint64_t>(c.id) + std::hash<std::string>{}(pair.name) % 1000 + count +
                        101ull * static_cast<uint64_t>(effects.effects));
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<double> radii(static_cast<size_t>(count)), masses(radii), current(static_cast<size_t>(count), 0.0);
    for (auto& r : radii) r = broadcast ? R0 : R0 * std::pow(10.0, 2.0 * u(rng) - 1.0);
    // Masses of steel spheres of about that radius, within a decade either way.
    for (size_t i = 0; i < masses.size(); ++i)
        masses[i] = (broadcast && i > 0) ? masses[0] : 3.3e4 * std::pow(radii[i], 3.0) * std::pow(10.0, 2.0 * u(rng) - 1.0);
    std::vector<stress::ContactPtr> handles;
    for (int64_t i = 0; i < count; ++i)
        handles.push_back(stress::create_contact(law.get(), radii[static_cast<size_t>(i)], damped ? masses[static_cast<size_t>(i)] : 0.0));
    std::vector<Layout> layouts;
    for (size_t level = 0; level < std::size(levels); ++level)
        for (Layout::Kind kind : {broadcast ? Layout::broadcast : Layout::soa, Layout::aos})
            layouts.emplace_back(kind, count, slots, radii, masses);
    std::vector<EffectInput> inputs(static_cast<size_t>(count));
    for (auto& in : inputs) in.normal = unit_vector(rng);
    // The laws with a bound: each contact's scale per quantity, the largest magnitude the handle gave it so far
    // (tests/support/vector_bound.hpp says why).
    const bool bounded = vector_bound::takes_vector_math(c.name);
    LawWorst& worst = worst_of(c.name);
    struct Scale {
        double force = 0.0, stiffness = 0.0, contact_radius = 0.0, tangential_force = 0.0;
        std::vector<double> state;
    };
    std::vector<Scale> scales(static_cast<size_t>(count));
    for (Scale& sc : scales) sc.state.assign(static_cast<size_t>(slots), 0.0);
    for (int step = 0; step < steps; ++step) {
        // The second half of a broadcast run gives every contact the same overlap (stride 0), from the different
        // states the first half left.
        const bool same_overlap = broadcast && step >= steps / 2;
        for (int64_t i = 0; i < count; ++i) {
            double& d = current[static_cast<size_t>(i)];
            EffectInput& in = inputs[static_cast<size_t>(i)];
            if (broadcast && i > 0) in = inputs[0];
            if (same_overlap && i > 0) {
                d = current[0];
                continue;
            }
            const double R = radii[static_cast<size_t>(i)];
            const epc_law_scales s = stress::scales_of(law.get(), R);
            const double reference = stress::reference_overlap(s, R);
            const double previous = d;
            d = next_overlap(rng, d > 0 ? d : reference, reference, s.max_overlap);
            // An adhesive contact also goes just apart, into its neck at negative overlap and past its end.
            if ((effects.effects & EPC_EFFECT_ADHESION) && u(rng) < 0.2) d = -1e-1 * reference * std::pow(10.0, -4.0 * u(rng));
            if (broadcast && i > 0) continue;
            // A rate of the step's sign at 1e-3 to 10 m/s; a normal turned by up to about 0.1 rad; a tangential
            // increment of 1e-4 to 1 times the reference overlap, with a component along the normal.
            in.rate = (d >= previous ? 1.0 : -1.0) * std::pow(10.0, 4.0 * u(rng) - 3.0);
            const std::array<double, 3> turn = unit_vector(rng), direction = unit_vector(rng);
            std::array<double, 3> n{};
            for (int k = 0; k < 3; ++k) n[static_cast<size_t>(k)] = in.normal[static_cast<size_t>(k)] + 0.1 * u(rng) * turn[static_cast<size_t>(k)];
            const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
            for (int k = 0; k < 3; ++k) in.normal[static_cast<size_t>(k)] = n[static_cast<size_t>(k)] / length;
            const double size = reference * std::pow(10.0, 4.0 * u(rng) - 4.0);
            for (int k = 0; k < 3; ++k) in.increment[static_cast<size_t>(k)] = size * direction[static_cast<size_t>(k)];
        }
        std::vector<double> force(static_cast<size_t>(count)), stiffness(force), radius(force), tforce(static_cast<size_t>(count * 3));
        for (int64_t i = 0; i < count; ++i) {
            const size_t j = static_cast<size_t>(i);
            if (effects.effects == 0) {
                ASSERT_EQ(epc_contact_update(handles[j].get(), current[j], &force[j], &stiffness[j], &radius[j]), EPC_OK)
                    << what << ": " << epc_last_error();
                continue;
            }
            epc_contact_input in{};
            in.struct_size = sizeof in;
            in.overlap = current[j];
            in.overlap_rate = inputs[j].rate;
            for (int k = 0; k < 3; ++k) {
                in.normal[k] = inputs[j].normal[static_cast<size_t>(k)];
                in.tangential_increment[k] = inputs[j].increment[static_cast<size_t>(k)];
            }
            epc_contact_output out{};
            out.struct_size = sizeof out;
            ASSERT_EQ(epc_contact_update_effects(handles[j].get(), &in, &out), EPC_OK) << what << ": " << epc_last_error();
            force[j] = out.force;
            stiffness[j] = out.stiffness;
            radius[j] = out.contact_radius;
            for (int k = 0; k < 3; ++k) tforce[j * 3 + static_cast<size_t>(k)] = out.tangential_force[k];
        }
        std::vector<std::vector<double>> states(static_cast<size_t>(count));
        for (int64_t i = 0; i < count; ++i) {
            const size_t j = static_cast<size_t>(i);
            states[j] = stress::get_state(handles[j].get(), slots);
            Scale& sc = scales[j];
            sc.force = std::max(sc.force, std::fabs(force[j]));
            sc.stiffness = std::max(sc.stiffness, std::fabs(stiffness[j]));
            sc.contact_radius = std::max(sc.contact_radius, std::fabs(radius[j]));
            for (size_t k = 0; k < 3; ++k) sc.tangential_force = std::max(sc.tangential_force, std::fabs(tforce[j * 3 + k]));
            for (size_t k = 0; k < static_cast<size_t>(slots); ++k) sc.state[k] = std::max(sc.state[k], std::fabs(states[j][k]));
        }
        for (size_t l = 0; l < layouts.size(); ++l) {
            Layout& layout = layouts[l];
            // The scalar batch runs the handle's code with T = double: bit for bit for every law; so does an adhesive
            // batch of the bounded laws, which the vector kernel declines (core/src/vector_batch.cpp).
            const bool within_bound = bounded && std::string(levels[l / 2]) != "scalar" && !with_adhesion;
            const KernelLevel level(levels[l / 2]);
            for (int64_t i = 0; i < count; ++i) {
                const size_t j = static_cast<size_t>(i), in = static_cast<size_t>(i * layout.in_stride()),
                             v = static_cast<size_t>(i * layout.vector_stride());
                layout.overlap[in] = current[j];
                layout.rate[in] = inputs[j].rate;
                for (size_t k = 0; k < 3; ++k) {
                    layout.normal[v + k] = inputs[j].normal[k];
                    layout.increment[v + k] = inputs[j].increment[k];
                }
            }
            epc_batch b = layout.batch();
            if (same_overlap) b.overlap_stride = 0;
            ASSERT_EQ(epc_batch_update(law.get(), &b), EPC_OK) << what << ": " << epc_last_error();
            for (int64_t i = 0; i < count; ++i) {
                const size_t j = static_cast<size_t>(i), o = static_cast<size_t>(i * layout.out_stride()),
                             a = static_cast<size_t>(i * b.contact_radius_stride);
                const std::string at = what + ", " + levels[l / 2] + (layout.kind == Layout::aos ? " AoS" : " SoA") +
                                       ", step " + std::to_string(step) + ", contact " + std::to_string(i);
                const std::vector<double>& state = states[j];
                const Scale& sc = scales[j];
                ASSERT_EQ(layout.branch[o], stress::branch_of(handles[j].get())) << at << ": branch";
                if (within_bound) {
                    auto check = [&](Worst& w, double got, double want, double scale, double bound,
                                     const std::string& what_value) {
                        const double d = vector_bound::difference(got, want, scale);
                        w.add(d, at + ", " + what_value);
                        ASSERT_LE(d, bound) << at << ": " << what_value << " " << got << " vs " << want << " (scale "
                                            << scale << ")";
                    };
                    using namespace vector_bound;
                    // The tangential force's scale includes the Coulomb limit μ F of the contact's force scale.
                    const double force_scale = sc.force;
                    Worst& force_worst = damped ? worst.damped_force : worst.force;
                    check(force_worst, layout.force[o], force[j], force_scale, damped ? damped_force_bound : force_bound,
                          "force");
                    check(worst.stiffness, layout.stiffness[o], stiffness[j], sc.stiffness, stiffness_bound, "stiffness");
                    check(worst.contact_radius, layout.contact_radius[a], radius[j], sc.contact_radius,
                          contact_radius_bound, "contact radius");
                    // An effect's slots (the tangential spring's force) on the Coulomb limit's scale too, as the
                    // tangential force they are.
                    for (int64_t k = 0; k < slots; ++k) {
                        const bool law_slot = k < c.state_size;
                        const double slot_scale = law_slot ? sc.state[static_cast<size_t>(k)]
                                                           : std::max(sc.state[static_cast<size_t>(k)], 0.4 * force_scale);
                        check(law_slot ? worst.state : worst.effect_state, layout.slot(i, k), state[static_cast<size_t>(k)],
                              slot_scale, law_slot ? state_bound : effect_state_bound,
                              "state slot " + std::to_string(k));
                    }
                    if (tangential)
                        for (size_t k = 0; k < 3; ++k)
                            check(worst.tangential_force, layout.tangential_force[static_cast<size_t>(i * b.tangential_force_stride) + k],
                                  tforce[j * 3 + k], std::max(sc.tangential_force, 0.4 * force_scale), tangential_force_bound,
                                  "tangential force " + std::to_string(k));
                    if (::testing::Test::HasFatalFailure()) return;
                } else {
                    ASSERT_TRUE(same_bits(layout.force[o], force[j])) << at << ": force " << layout.force[o] << " vs " << force[j];
                    ASSERT_TRUE(same_bits(layout.stiffness[o], stiffness[j])) << at << ": stiffness";
                    ASSERT_TRUE(same_bits(layout.contact_radius[a], radius[j])) << at << ": contact radius";
                    for (int64_t k = 0; k < slots; ++k)
                        ASSERT_TRUE(same_bits(layout.slot(i, k), state[static_cast<size_t>(k)])) << at << ": state slot " << k;
                    if (tangential)
                        for (size_t k = 0; k < 3; ++k)
                            ASSERT_TRUE(same_bits(layout.tangential_force[static_cast<size_t>(i * b.tangential_force_stride) + k],
                                                  tforce[j * 3 + k]))
                                << at << ": tangential force " << k << " " << layout.tangential_force[static_cast<size_t>(i * b.tangential_force_stride) + k]
                                << " vs " << tforce[j * 3 + k];
                }
                // The elements between strided outputs are never written.
                if (layout.kind == Layout::aos) {
                    ASSERT_EQ(layout.force[o + 1], -7.0) << at;
                    ASSERT_EQ(layout.tangential_force[static_cast<size_t>(i * 4 + 3)], -7.0) << at;
                }
            }
        }
    }
    if (bounded) {
        auto line = [](const char* name, const Worst& w) {
            std::cout << "  " << name << " " << w.value << (w.value > 0.0 ? " at " + w.at : std::string()) << "\n";
        };
        std::cout << "[vector bound] " << c.name << ", largest relative difference so far (vector vs handle, on the "
                  << "contact's scale):\n";
        line("force", worst.force);
        line("force with damping", worst.damped_force);
        line("stiffness", worst.stiffness);
        line("contact radius", worst.contact_radius);
        line("law state", worst.state);
        line("effect state", worst.effect_state);
        line("tangential force", worst.tangential_force);
    }
}

}  // namespace

TEST_P(VectorBatch, EveryInstructionSetGivesTheHandlesBitsOnRandomBranchOrder) {
    const int steps = std::max(4, static_cast<int>(40 * stress::stress_scale()));
    for (const auto& pair : stress::representative_pairs()) {
        compare_all(law_case(), pair, 203, steps, false);
        if (HasFatalFailure()) return;
    }
}

TEST_P(VectorBatch, EveryInstructionSetGivesTheHandlesBitsAcrossTheMaterialGrid) {
    const int steps = std::max(4, static_cast<int>(12 * stress::stress_scale()));
    for (const auto& pair : stress::material_grid()) {
        compare_all(law_case(), pair, 37, steps, false);
        if (HasFatalFailure()) return;
    }
}

TEST_P(VectorBatch, BroadcastRadiusAndOverlapGiveTheHandlesBits) {
    const int steps = std::max(4, static_cast<int>(24 * stress::stress_scale()));
    for (const auto& pair : stress::representative_pairs()) {
        compare_all(law_case(), pair, 19, steps, true);
        if (HasFatalFailure()) return;
    }
}

// The choices the defaults do not reach: a fixed loading stiffness and another restitution (walton_braun), the
// cohesive branch with its reset maximum, with δ* near the yield-sized overlaps (luding), another hardness and onset
// of full plasticity (brake), the other unloading model (kogut_etsion, jackson_green).
std::vector<ParameterChoice> parameter_choices(const std::string& law) {
    if (law == "walton_braun") return {{{"loading_stiffness_N_per_m", 3e7}, {"restitution", 0.3}}};
    if (law == "luding")
        return {{{"cohesion_stiffness_ratio", 0.5}},
                {{"cohesion_stiffness_ratio", 2.0}, {"max_stiffness_ratio", 20.0}, {"plasticity_depth", 1e-4}}};
    if (law == "brake") return {{{"hardness_ratio", 2.2}, {"plastic_onset_ratio", 60.0}}};
    if (law == "kogut_etsion" || law == "jackson_green") return {{{"unloading_model", 1.0}}};
    return {};
}

TEST_P(VectorBatch, ParameterChoicesGiveTheHandlesBits) {
    const std::vector<ParameterChoice> choices = parameter_choices(law_case().name);
    if (choices.empty()) GTEST_SKIP() << "no parameter choice beyond the defaults";
    const int steps = std::max(4, static_cast<int>(24 * stress::stress_scale()));
    for (const ParameterChoice& choice : choices)
        for (const auto& pair : stress::representative_pairs()) {
            compare_all(law_case(), pair, 203, steps, false, bare, choice);
            if (HasFatalFailure()) return;
            compare_all(law_case(), pair, 19, steps, true, bare, choice);
            if (HasFatalFailure()) return;
            compare_all(law_case(), pair, 37, steps, false, effect_cases[3], choice);
            if (HasFatalFailure()) return;
        }
}

// An invalid contact in the last, partial vector: the batch is refused on every level and nothing is written.
TEST_P(VectorBatch, RejectedBatchWritesNothingOnAnyLevel) {
    const auto pair = stress::steel_on_flat();
    auto law = stress::create_law(law_case(), pair);
    ASSERT_NE(law, nullptr);
    const int64_t count = 21;
    const double R = pair.effective_radius();
    const double dy = stress::reference_overlap(stress::scales_of(law.get(), R), R);
    for (const char* name : levels) {
        const KernelLevel level(name);
        Layout layout(Layout::soa, count, law_case().state_size, std::vector<double>(static_cast<size_t>(count), R),
                      std::vector<double>(static_cast<size_t>(count), 0.0));
        for (int64_t i = 0; i < count; ++i) layout.overlap[static_cast<size_t>(i)] = dy * (1.0 + 0.1 * static_cast<double>(i));
        layout.overlap[static_cast<size_t>(count - 2)] = std::nan("");
        const std::vector<double> state_before = layout.state;
        epc_batch b = layout.batch();
        EXPECT_EQ(epc_batch_update(law.get(), &b), EPC_ERR_INVALID_ARGUMENT) << name;
        EXPECT_NE(std::string(epc_last_error()).find("overlap[19]"), std::string::npos) << name << ": " << epc_last_error();
        for (int64_t i = 0; i < count; ++i) {
            EXPECT_EQ(layout.force[static_cast<size_t>(i)], -7.0) << name << ", contact " << i;
            EXPECT_EQ(layout.branch[static_cast<size_t>(i)], -7) << name << ", contact " << i;
        }
        EXPECT_EQ(layout.state, state_before) << name;
    }
}

TEST_P(VectorBatch, EffectsGiveTheHandlesBitsOnRandomBranchOrder) {
    const int steps = std::max(4, static_cast<int>(24 * stress::stress_scale()));
    for (const EffectCase& effects : effect_cases)
        for (const auto& pair : stress::representative_pairs()) {
            compare_all(law_case(), pair, 203, steps, false, effects);
            if (HasFatalFailure()) return;
        }
}

TEST_P(VectorBatch, EffectsGiveTheHandlesBitsAcrossTheMaterialGrid) {
    const int steps = std::max(4, static_cast<int>(8 * stress::stress_scale()));
    for (const EffectCase& effects : effect_cases)
        for (const auto& pair : stress::material_grid()) {
            compare_all(law_case(), pair, 37, steps, false, effects);
            if (HasFatalFailure()) return;
        }
}

TEST_P(VectorBatch, BroadcastEffectInputsGiveTheHandlesBits) {
    const int steps = std::max(4, static_cast<int>(16 * stress::stress_scale()));
    for (const EffectCase& effects : effect_cases)
        for (const auto& pair : stress::representative_pairs()) {
            compare_all(law_case(), pair, 19, steps, true, effects);
            if (HasFatalFailure()) return;
        }
}

TEST_P(VectorBatch, AdhesionGivesTheHandlesBitsOnRandomBranchOrder) {
    const int steps = std::max(4, static_cast<int>(24 * stress::stress_scale()));
    for (const EffectCase& effects : adhesion_cases)
        for (const auto& pair : stress::representative_pairs()) {
            compare_all(law_case(), pair, 203, steps, false, effects);
            if (HasFatalFailure()) return;
            compare_all(law_case(), pair, 19, steps, true, effects);
            if (HasFatalFailure()) return;
        }
}

TEST_P(VectorBatch, AdhesionGivesTheHandlesBitsAcrossTheMaterialGrid) {
    const int steps = std::max(4, static_cast<int>(8 * stress::stress_scale()));
    for (const EffectCase& effects : {adhesion_cases[0], adhesion_cases[1], adhesion_cases[3]})
        for (const auto& pair : stress::material_grid()) {
            compare_all(law_case(), pair, 37, steps, false, effects);
            if (HasFatalFailure()) return;
        }
}

// A contact with a normal of length 1.1 (then with a mass of 0) in the last, partial vector of a batch with damping
// and the tangential spring: refused on every level with the contact's message, nothing written.
TEST_P(VectorBatch, RejectedBatchWithEffectsWritesNothingOnAnyLevel) {
    const auto pair = stress::steel_on_flat();
    epc_law_config config = stress::make_config(law_case(), pair);
    config.effects = EPC_EFFECT_DAMPING | EPC_EFFECT_TANGENTIAL;
    config.restitution = 0.5;
    config.friction_coefficient = 0.4;
    epc_law* raw = nullptr;
    const int32_t created = epc_law_create(&config, &raw);
    if (created == EPC_ERR_UNSUPPORTED) GTEST_SKIP() << epc_last_error();
    ASSERT_EQ(created, EPC_OK) << epc_last_error();
    stress::LawPtr law(raw);
    int64_t slots = 0;
    ASSERT_EQ(epc_law_state_size(law.get(), &slots), EPC_OK);
    const int64_t count = 21;
    const double R = pair.effective_radius();
    const double dy = stress::reference_overlap(stress::scales_of(law.get(), R), R);
    for (const char* bad : {"normal", "effective_mass"})
        for (const char* name : levels) {
            const KernelLevel level(name);
            Layout layout(Layout::soa, count, slots, std::vector<double>(static_cast<size_t>(count), R),
                          std::vector<double>(static_cast<size_t>(count), 1e-3));
            for (int64_t i = 0; i < count; ++i) {
                const size_t j = static_cast<size_t>(i);
                layout.overlap[j] = dy * (1.0 + 0.1 * static_cast<double>(i));
                layout.rate[j] = 0.1;
                layout.normal[j * 3] = 0.0;
                layout.normal[j * 3 + 1] = 0.0;
                layout.normal[j * 3 + 2] = 1.0;
                layout.increment[j * 3] = 1e-3 * dy;
                layout.increment[j * 3 + 1] = layout.increment[j * 3 + 2] = 0.0;
            }
            if (std::string(bad) == "normal")
                layout.normal[(count - 2) * 3 + 2] = 1.1;
            else
                layout.mass[static_cast<size_t>(count - 2)] = 0.0;
            const std::vector<double> state_before = layout.state;
            epc_batch b = layout.batch();
            EXPECT_EQ(epc_batch_update(law.get(), &b), EPC_ERR_INVALID_ARGUMENT) << name;
            EXPECT_NE(std::string(epc_last_error()).find(std::string(bad) + "[19]"), std::string::npos)
                << name << ": " << epc_last_error();
            for (int64_t i = 0; i < count; ++i) {
                EXPECT_EQ(layout.force[static_cast<size_t>(i)], -7.0) << name << ", contact " << i;
                EXPECT_EQ(layout.tangential_force[static_cast<size_t>(i * 3)], -7.0) << name << ", contact " << i;
            }
            EXPECT_EQ(layout.state, state_before) << name;
        }
}

STRESS_FOR_EVERY_LAW(VectorBatch);
