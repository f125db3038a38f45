// libFuzzer target over the C ABI. One input = one law from a fuzzed config, a few contacts, and a
// fuzzed path driven through BOTH the per-contact handles and one batch call per step. Checked on every call:
//   - no crash, no sanitizer report (the build adds ASan + UBSan);
//   - a failing call returns a documented status, sets a message, and leaves outputs and state untouched;
//   - whenever EPC_OK is returned: force finite and >= 0 (unless the law has damping without limit_damping,
//     whose dashpot may pull, as the header says), stiffness and contact radius finite >= 0, a branch code,
//     tangential force within Coulomb (|F_t| <= μ F_n), rolling torque within μ_r R* F_n, all finite, and the
//     new state accepted back by epc_contact_set_state;
//   - handle and batch agree bit for bit (outputs and state), and on the status when the batch fails.
// A violated invariant prints what happened and aborts, so libFuzzer saves the input: copy it into
// tests/fuzz/regressions/ and the ctest `fuzz.regressions` replays it from then on.
// Only the public header is used; the same file builds the libFuzzer binary (clang) and the replay driver (any
// compiler, replay_main.cpp).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "epcontact/epcontact.h"
#include "fuzz_input.hpp"
#include "harness.hpp"

namespace {

// Known bugs (K1, K5; the list and the history of the others is in regressions/README.md): unless
// EPC_FUZZ_STRICT=1 the fuzzer steers around them, so that a bounded run still hunts for new ones; ctest
// fuzz.regressions replays an input for each strictly.
const bool strict = [] {
    const char* s = std::getenv("EPC_FUZZ_STRICT");
    return s && *s && *s != '0';
}();
const bool trace = std::getenv("EPC_FUZZ_TRACE") != nullptr; // EPC_FUZZ_TRACE=1: print configs and updates

// What the failing call was about, printed with a violation (kept as numbers: formatting on every call is slow).
struct Context {
    const epc_law_config* config = nullptr;
    int step = -1;
    long long contact = -1;
    double radius = 0, mass = 0, overlap = 0, rate = 0;
    const double *normal = nullptr, *tangential = nullptr, *rotation = nullptr;
} context;

void print_config(const epc_law_config* c) {
    if (c)
        std::fprintf(stderr,
                     "  law %d, second body %d, E1 %.17g nu1 %.17g sy1 %.17g, E2 %.17g nu2 %.17g sy2 %.17g, A_y %.17g,\n"
                     "  parameters %d, effects %d (e %.17g, mu %.17g, mu_r %.17g, rolling model %d, limit %d, Gamma %.17g)\n",
                     c->law, c->second_body, c->material1.youngs_modulus, c->material1.poisson_ratio,
                     c->material1.yield_stress, c->material2.youngs_modulus, c->material2.poisson_ratio,
                     c->material2.yield_stress, c->yield_pressure_factor, c->parameter_count, c->effects,
                     c->restitution, c->friction_coefficient, c->rolling_friction, c->rolling_model, c->limit_damping,
                     c->struct_size >= static_cast<int64_t>(sizeof *c) ? c->surface_energy : 0.0);
    if (c)
        for (int32_t k = 0; k < c->parameter_count && k < EPC_MAX_LAW_PARAMETERS; ++k)
            std::fprintf(stderr, "  parameters[%d] = %.17g\n", k, c->parameters[k]);
}

void print_context() {
    print_config(context.config);
    std::fprintf(stderr, "  step %d, contact %lld: R* %.17g m, m* %.17g kg, overlap %.17g m, rate %.17g m/s\n",
                 context.step, context.contact, context.radius, context.mass, context.overlap, context.rate);
    if (context.normal)
        std::fprintf(stderr, "  normal (%.17g, %.17g, %.17g), tangential increment (%.17g, %.17g, %.17g) m,\n"
                             "  rotation increment (%.17g, %.17g, %.17g) rad\n",
                     context.normal[0], context.normal[1], context.normal[2], context.tangential[0],
                     context.tangential[1], context.tangential[2], context.rotation[0], context.rotation[1],
                     context.rotation[2]);
}
#define FUZZ_CHECK FUZZ_REQUIRE
using fuzz::check_ok_outputs;
using fuzz::Outputs;
void check_failure(int32_t status) { fuzz::require_clear_failure(status); }

bool same_bits(const void* a, const void* b, size_t bytes) { return std::memcmp(a, b, bytes) == 0; }

epc_material fuzz_material(fuzz::Input& in) {
    epc_material m;
    m.youngs_modulus = in.positive(1e5, 1e12);
    m.poisson_ratio = in.chance(16) ? in.special() : 0.4999 * in.unit();
    m.yield_stress = in.chance(8) ? in.special() : m.youngs_modulus * std::pow(10.0, -1.0 - 4.0 * in.unit());
    return m;
}

epc_law_config fuzz_config(fuzz::Input& in) {
    epc_law_config c;
    CALL(epc_law_config_init_v3)(&c);
    // By id, not by catalogue index: ids are stable and never reused, so a committed input keeps meaning the same
    // law when laws are added. Ids 1..12 (those not shipped fail EPC_ERR_UNKNOWN_LAW), now and then any int32.
    const uint8_t which = in.byte();
    c.law = which % 16 == 15 ? in.i32() : 1 + which % 12;
    const uint8_t body = in.byte();
    c.second_body = body % 32 == 31 ? in.i32() : body % 2 ? EPC_BODY_SPHERE : EPC_BODY_RIGID_FLAT;
    c.material1 = fuzz_material(in);
    c.material2 = in.chance(64) ? c.material1 : fuzz_material(in);
    c.yield_pressure_factor = in.chance(200) ? 0.0 : in.chance(200) ? 10.0 * in.unit() : in.special();
    if (in.chance(24)) {
        c.parameter_count = static_cast<int32_t>(in.byte() % 11) - 1;
        for (double& p : c.parameters) p = in.chance(128) ? in.unit() * 10 : in.special();
    }
    const uint8_t effects = in.byte();
    c.effects = effects % 64 == 63 ? in.i32() : effects % 16;
    c.restitution = in.chance(224) ? 0.05 + 0.95 * in.unit() : in.special();
    c.friction_coefficient = in.chance(224) ? in.unit() : in.special();
    c.rolling_friction = in.chance(224) ? 0.1 * in.unit() : in.special();
    c.rolling_model = in.chance(240) ? (in.byte() % 2 ? EPC_ROLLING_CONSTANT_TORQUE : EPC_ROLLING_EPSD) : in.i32();
    c.limit_damping = in.byte() % 2;
    if (c.effects & EPC_EFFECT_ADHESION) c.surface_energy = in.chance(224) ? 2.0 * in.unit() : in.special();
    if (in.chance(4)) c.struct_size = in.chance(128) ? 0 : static_cast<int64_t>(in.u32() % 4096);
    // Last, so that the bytes of the fields above decode as before: JKR (0, 1), DMT (2), now and then any int32.
    if (c.effects & EPC_EFFECT_ADHESION) c.adhesion_model = in.chance(16) ? in.i32() : in.byte() % 3;
    return c;
}

struct Shape { // what the fuzzed law accepts, for picking overlaps
    double reference, max;
};

double fuzz_overlap(fuzz::Input& in, const Shape& s, double previous) {
    const double u = in.unit();
    switch (in.byte() % 16) {
        case 0: case 1: case 2: case 3: case 4: case 5: return 20 * s.reference * u;
        case 6: case 7: return previous * (1 + (in.byte() % 2 ? 1 : -1) * std::pow(10.0, -15 * u));
        case 8: return previous; // chatter with ε = 0
        case 9: return std::nextafter(previous, in.byte() % 2 ? 1e300 : -1e300);
        case 10: return s.max * u;
        case 11: return in.byte() % 2 ? s.max : std::nextafter(s.max, 1e300);
        case 12: return -s.reference * u;
        case 13: return in.special();
        case 14: return 1e-320 * std::pow(s.max / 1e-320, u);
        default: return 0.0;
    }
}

void fuzz_vector(fuzz::Input& in, double* v, double scale) {
    for (int k = 0; k < 3; ++k) v[k] = in.chance(248) ? scale * (2 * in.unit() - 1) : in.special();
}

// A unit normal most of the time; sometimes not quite unit, zero, or hostile.
void fuzz_normal(fuzz::Input& in, double* n) {
    const double theta = M_PI * in.unit(), phi = 2 * M_PI * in.unit();
    n[0] = std::sin(theta) * std::cos(phi);
    n[1] = std::sin(theta) * std::sin(phi);
    n[2] = std::cos(theta);
    if (in.chance(12)) {
        const double f = in.chance(128) ? 1 + 1e-3 * (2 * in.unit() - 1) : in.special();
        for (int k = 0; k < 3; ++k) n[k] *= f;
    }
}

// Bad batch shapes: each must fail with its status before anything is written.
void probe_bad_batch_shapes(fuzz::Input& in, const epc_law* law, int64_t slots, bool effects) {
    if (2 * slots > 32) return;
    double overlap[2] = {1e-9, 2e-9}, radius = 1e-3, force[2] = {-7, -7}, state[32] = {0};
    epc_batch b;
    CALL(epc_batch_init)(&b);
    b.count = 2;
    b.overlap = overlap;
    b.effective_radius = &radius;
    b.effective_radius_stride = 0;
    b.state = state;
    b.state_slot_stride = 1;
    b.state_contact_stride = slots;
    b.force = force;
    int32_t expected = EPC_ERR_INVALID_ARGUMENT;
    switch (in.byte() % 6) {
        case 0: b.struct_size = in.chance(128) ? 0 : b.struct_size - 8; expected = EPC_ERR_STRUCT_SIZE; break;
        case 1: b.count = -1 - static_cast<int64_t>(in.u32() % 100); break;
        case 2: b.force = nullptr; expected = EPC_ERR_NULL_POINTER; break;
        case 3: b.overlap_stride = -1; break;
        case 4: b.force_stride = 0; break;
        default:
            if (slots == 0) return;
            b.state = nullptr;
            expected = EPC_ERR_NULL_POINTER;
    }
    const int32_t s = CALL(epc_batch_update)(law, &b);
    FUZZ_CHECK(s != EPC_OK, "a malformed batch was accepted");
    check_failure(s);
    // A law with effects may first reject its missing effect inputs; a bare law must name this defect.
    if (!effects) FUZZ_CHECK(s == expected, "a malformed batch failed with another status");
    FUZZ_CHECK(force[0] == -7 && force[1] == -7, "a rejected batch wrote a force");
    for (double x : state) FUZZ_CHECK(x == 0.0, "a rejected batch wrote state");
}

void run(fuzz::Input& in) {
    // --- the law -------------------------------------------------------------------------------------------
    const epc_law_config config = fuzz_config(in);
    context = Context{};
    context.config = &config;
    if (trace) print_config(&config);
    epc_law* law = reinterpret_cast<epc_law*>(0x1);
    fuzz::choose_batch_kernel(config.law);  // harness.hpp: the batch held to the handle's bits
    const int32_t created = CALL(epc_law_create)(&config, &law);
    if (created != EPC_OK) {
        if (!strict && created == EPC_ERR_INTERNAL && std::strstr(CALL(epc_last_error)(), "fits do not cross")) return; // K5
        check_failure(created);
        FUZZ_CHECK(law == nullptr, "a failed epc_law_create left *law set");
        return;
    }
    FUZZ_CHECK(law != nullptr, "epc_law_create returned EPC_OK and no law");
    int64_t slots = -1;
    FUZZ_CHECK(CALL(epc_law_state_size)(law, &slots) == EPC_OK && slots >= 0 && slots <= 64, "state size");
    for (int64_t k = 0; k < slots; ++k) {
        const char* name = nullptr;
        int32_t sign = 0;
        FUZZ_CHECK(CALL(epc_law_state_slot_name)(law, k, &name) == EPC_OK && name, "slot name");
        FUZZ_CHECK(CALL(epc_law_state_slot_swap_sign)(law, k, &sign) == EPC_OK && (sign == 1 || sign == -1), "swap sign");
    }
    const bool effects = config.effects != 0;

    // --- contacts --------------------------------------------------------------------------------------------
    const int64_t n = 1 + in.byte() % 6;
    const bool broadcast_radius = in.chance(48);
    std::vector<double> radius(n), mass(n);
    std::vector<epc_contact*> contacts(n, nullptr);
    for (int64_t i = 0; i < n; ++i) {
        radius[i] = broadcast_radius && i > 0 ? radius[0] : in.positive(1e-6, 1.0);
        mass[i] = in.chance(240) ? in.positive(1e-9, 1e3) : in.special();
        epc_contact* c = reinterpret_cast<epc_contact*>(0x1);
        const int32_t s = CALL(epc_contact_create)(law, radius[i], mass[i], &c);
        if (s != EPC_OK) {
            check_failure(s);
            FUZZ_CHECK(c == nullptr, "a failed epc_contact_create left *contact set");
            radius[i] = broadcast_radius && i > 0 ? radius[0] : 1e-3; // carry on with a valid contact
            mass[i] = 1e-3;
            FUZZ_CHECK(CALL(epc_contact_create)(law, radius[i], mass[i], &c) == EPC_OK, "contact create");
            if (broadcast_radius && i == 0) for (auto& r : radius) r = radius[0];
        }
        contacts[i] = c;
    }
    std::vector<Shape> shapes(n);
    for (int64_t i = 0; i < n; ++i) {
        epc_law_scales sc{};
        sc.struct_size = sizeof sc;
        FUZZ_CHECK(CALL(epc_law_scales_get)(law, radius[i], &sc) == EPC_OK, "scales");
        FUZZ_CHECK(std::isfinite(sc.max_overlap) && sc.max_overlap > 0, "max_overlap");
        shapes[i] = Shape{sc.yield_overlap > 0 ? sc.yield_overlap : 1e-4 * radius[i], sc.max_overlap};
    }
    if (in.chance(32)) probe_bad_batch_shapes(in, law, slots, effects);

    // --- batch arrays ----------------------------------------------------------------------------------------
    const uint8_t layout = in.byte() % 3; // AoS, SoA, padded AoS
    const int64_t slot_stride = layout == 1 ? n : 1;
    const int64_t contact_stride = layout == 0 ? slots : layout == 1 ? 1 : slots + 2;
    const size_t state_len = static_cast<size_t>(slots == 0 ? 1 : (slots - 1) * slot_stride + (n - 1) * contact_stride + 1);
    std::vector<double> state(state_len, 0.0), overlap(n, 0.0), rate(n), normal(3 * n), dxt(3 * n), dth(3 * n);
    std::vector<double> force(n), stiffness(n), cradius(n), tforce(3 * n), torque(3 * n);
    std::vector<int32_t> branch(n);
    const bool in_place = in.chance(24); // force written over the overlap array (allowed by the header)
    epc_batch b;
    CALL(epc_batch_init)(&b);
    b.count = n;
    b.overlap = overlap.data();
    b.effective_radius = radius.data();
    b.effective_radius_stride = broadcast_radius ? 0 : 1;
    b.effective_mass = mass.data();
    b.state = slots > 0 ? state.data() : nullptr;
    b.state_slot_stride = slot_stride;
    b.state_contact_stride = contact_stride;
    b.force = in_place ? overlap.data() : force.data();
    b.stiffness = stiffness.data();
    b.contact_radius = cradius.data();
    b.branch = branch.data();
    b.overlap_rate = rate.data();
    b.normal = normal.data();
    b.tangential_increment = dxt.data();
    b.rotation_increment = dth.data();
    b.tangential_force = tforce.data();
    b.rolling_torque = torque.data();
    auto slot = [&](int64_t i, int64_t k) -> double& { return state[k * slot_stride + i * contact_stride]; };

    // --- the path --------------------------------------------------------------------------------------------
    const int steps = 1 + in.byte() % 48;
    std::vector<double> previous(n, 0.0), saved(std::max<int64_t>(slots, 1));
    std::vector<Outputs> out(n);
    std::vector<int32_t> status(n);
    std::vector<std::vector<double>> before(n, std::vector<double>(std::max<int64_t>(slots, 1)));
    std::vector<char> bad_state(n), k1(n);
    for (int t = 0; t < steps && !in.empty(); ++t) {
        const bool broadcast_overlap = in.chance(8);
        for (int64_t i = 0; i < n; ++i) {
            overlap[i] = broadcast_overlap && i > 0 ? overlap[0] : fuzz_overlap(in, shapes[i], previous[i]);
            rate[i] = in.chance(240) ? (2 * in.unit() - 1) * std::pow(10.0, 4 * in.unit() - 2) : in.special();
            fuzz_normal(in, &normal[3 * i]);
            fuzz_vector(in, &dxt[3 * i], 1e-2 * shapes[i].reference);
            fuzz_vector(in, &dth[3 * i], 1e-3);
        }
        b.overlap_stride = broadcast_overlap ? 0 : 1;
        if (in_place && broadcast_overlap) b.overlap_stride = 1, overlap.assign(n, overlap[0]); // same stride as force
        const std::vector<double> overlap_in = overlap;

        // Now and then a fuzzed state for one contact: the handle's set_state decides; the batch must agree.
        std::fill(bad_state.begin(), bad_state.end(), 0);
        if (slots > 0 && in.chance(40)) {
            const int64_t i = in.byte() % n, k = in.byte() % slots;
            std::vector<double> s(slots);
            FUZZ_CHECK(CALL(epc_contact_get_state)(contacts[i], s.data(), slots) == EPC_OK, "get_state");
            s[k] = in.chance(128) ? in.special() : s[k] * (1 + (2 * in.unit() - 1));
            const int32_t st = CALL(epc_contact_set_state)(contacts[i], s.data(), slots);
            if (st == EPC_OK) {
                for (int64_t q = 0; q < slots; ++q) slot(i, q) = s[q];
            } else {
                check_failure(st);
                FUZZ_CHECK(st == EPC_ERR_INVALID_STATE, "set_state rejected a value with another status");
                std::vector<double> now(slots);
                CALL(epc_contact_get_state)(contacts[i], now.data(), slots);
                for (int64_t q = 0; q < slots; ++q)
                    FUZZ_CHECK(same_bits(&now[q], &slot(i, q), sizeof(double)), "a rejected set_state changed the state");
                for (int64_t q = 0; q < slots; ++q) slot(i, q) = s[q]; // give the batch the same bad state
                bad_state[i] = 1;
            }
        }

        std::fill(k1.begin(), k1.end(), 0);
        // Handles first (their states saved, to roll back if the batch fails).
        for (int64_t i = 0; i < n; ++i) {
            context.step = t, context.contact = i, context.radius = radius[i], context.mass = mass[i];
            context.overlap = overlap_in[i], context.rate = rate[i];
            context.normal = &normal[3 * i], context.tangential = &dxt[3 * i], context.rotation = &dth[3 * i];
            FUZZ_CHECK(CALL(epc_contact_get_state)(contacts[i], before[i].data(), slots) == EPC_OK, "get_state");
            Outputs o;
            for (double* p : {&o.force, &o.stiffness, &o.radius}) *p = -7.0;
            for (int k = 0; k < 3; ++k) o.tangential[k] = o.rolling[k] = 0.0;
            o.branch = -7;
            if (!effects && in.chance(160)) {
                status[i] = CALL(epc_contact_update)(contacts[i], overlap_in[i], &o.force, &o.stiffness, &o.radius);
                if (status[i] == EPC_OK) CALL(epc_contact_branch)(contacts[i], &o.branch);
            } else {
                epc_contact_input ci{};
                ci.struct_size = sizeof ci;
                ci.overlap = overlap_in[i];
                ci.overlap_rate = rate[i];
                std::memcpy(ci.normal, &normal[3 * i], sizeof ci.normal);
                std::memcpy(ci.tangential_increment, &dxt[3 * i], sizeof ci.tangential_increment);
                std::memcpy(ci.rotation_increment, &dth[3 * i], sizeof ci.rotation_increment);
                epc_contact_output co{};
                co.struct_size = sizeof co;
                co.force = -7;
                status[i] = CALL(epc_contact_update_effects)(contacts[i], &ci, &co);
                if (status[i] == EPC_OK) {
                    o.force = co.force, o.stiffness = co.stiffness, o.radius = co.contact_radius, o.branch = co.branch;
                    std::memcpy(o.tangential, co.tangential_force, sizeof o.tangential);
                    std::memcpy(o.rolling, co.rolling_torque, sizeof o.rolling);
                } else {
                    FUZZ_CHECK(co.force == -7, "a failed update wrote an output");
                }
            }
            if (trace)
                std::fprintf(stderr, "  step %d contact %lld: overlap %.17g -> status %d, F %.17g, K %.17g, "
                                     "Ft (%.6g %.6g %.6g), Mr (%.6g %.6g %.6g)\n",
                             t, static_cast<long long>(i), overlap_in[i], status[i], o.force, o.stiffness, o.tangential[0],
                             o.tangential[1], o.tangential[2], o.rolling[0], o.rolling[1], o.rolling[2]);
            if (trace) {
                std::fprintf(stderr, "    rate %.17g, normal (%.17g %.17g %.17g), dxt (%.17g %.17g %.17g), "
                                     "dth (%.17g %.17g %.17g)\n    state before:",
                             rate[i], normal[3 * i], normal[3 * i + 1], normal[3 * i + 2], dxt[3 * i], dxt[3 * i + 1],
                             dxt[3 * i + 2], dth[3 * i], dth[3 * i + 1], dth[3 * i + 2]);
                for (int64_t q = 0; q < slots; ++q) std::fprintf(stderr, " %.17g", before[i][q]);
                std::fprintf(stderr, "\n");
            }
            if (status[i] == EPC_OK) {
                check_ok_outputs(o, config, radius[i]);
                std::vector<double> now(std::max<int64_t>(slots, 1));
                CALL(epc_contact_get_state)(contacts[i], now.data(), slots);
                epc_contact* probe = nullptr;
                FUZZ_CHECK(CALL(epc_contact_create)(law, radius[i], mass[i], &probe) == EPC_OK, "probe contact");
                const int32_t back = CALL(epc_contact_set_state)(probe, now.data(), slots);
                if (back != EPC_OK && !strict && o.force == 0.0 && overlap_in[i] > 0.0) {
                    k1[i] = 1; // K1: reset after the batch has run
                } else {
                    FUZZ_CHECK(back == EPC_OK, "a state produced by an update is rejected by epc_contact_set_state");
                }
                CALL(epc_contact_destroy)(&probe);
            } else {
                check_failure(status[i]);
                FUZZ_CHECK(o.force == -7.0 && o.stiffness == -7.0 && o.radius == -7.0, "a failed update wrote an output");
                std::vector<double> now(std::max<int64_t>(slots, 1));
                CALL(epc_contact_get_state)(contacts[i], now.data(), slots);
                FUZZ_CHECK(same_bits(now.data(), before[i].data(), slots * sizeof(double)),
                           "a failed update changed the handle's state");
            }
            out[i] = o;
        }

        // The batch.
        const std::vector<double> state_before = state, force_before = force, stiff_before = stiffness,
                                  cradius_before = cradius, tforce_before = tforce, torque_before = torque;
        const std::vector<int32_t> branch_before = branch;
        const int32_t bs = CALL(epc_batch_update)(law, &b);
        int32_t expected = EPC_OK;
        for (int64_t i = 0; i < n && expected == EPC_OK; ++i)
            expected = status[i] != EPC_OK ? status[i] : bad_state[i] ? EPC_ERR_INVALID_STATE : EPC_OK;
        if (bs != expected) {
            std::fprintf(stderr, "batch status %d, handles predict %d\n", bs, expected);
            FUZZ_CHECK(false, "batch and handles disagree on the status");
        }
        if (bs == EPC_OK) {
            for (int64_t i = 0; i < n; ++i) {
                const double f = in_place ? overlap[i] : force[i];
                FUZZ_CHECK(same_bits(&f, &out[i].force, sizeof f), "handle and batch forces differ");
                FUZZ_CHECK(same_bits(&stiffness[i], &out[i].stiffness, sizeof(double)), "stiffness differs");
                FUZZ_CHECK(same_bits(&cradius[i], &out[i].radius, sizeof(double)), "contact radius differs");
                FUZZ_CHECK(branch[i] == out[i].branch, "branch differs");
                if (config.effects & EPC_EFFECT_TANGENTIAL)
                    FUZZ_CHECK(same_bits(&tforce[3 * i], out[i].tangential, 3 * sizeof(double)), "F_t differs");
                if (config.effects & EPC_EFFECT_ROLLING)
                    FUZZ_CHECK(same_bits(&torque[3 * i], out[i].rolling, 3 * sizeof(double)), "M_r differs");
                std::vector<double> now(std::max<int64_t>(slots, 1));
                CALL(epc_contact_get_state)(contacts[i], now.data(), slots);
                for (int64_t k = 0; k < slots; ++k)
                    FUZZ_CHECK(same_bits(&now[k], &slot(i, k), sizeof(double)), "handle and batch states differ");
                previous[i] = overlap_in[i];
                if (k1[i]) { // K1 tolerated: both paths back to a fresh contact
                    CALL(epc_contact_reset)(contacts[i]);
                    for (int64_t k = 0; k < slots; ++k) slot(i, k) = 0.0;
                }
            }
        } else {
            check_failure(bs);
            FUZZ_CHECK(state == state_before || same_bits(state.data(), state_before.data(), state.size() * 8),
                       "a failed batch changed the state");
            FUZZ_CHECK(same_bits(overlap.data(), overlap_in.data(), n * sizeof(double)), "a failed batch wrote in place");
            FUZZ_CHECK(same_bits(force.data(), force_before.data(), n * 8) &&
                           same_bits(stiffness.data(), stiff_before.data(), n * 8) &&
                           same_bits(cradius.data(), cradius_before.data(), n * 8) && branch == branch_before &&
                           same_bits(tforce.data(), tforce_before.data(), 3 * n * 8) &&
                           same_bits(torque.data(), torque_before.data(), 3 * n * 8),
                       "a failed batch wrote an output");
            // Back to a common state: handles as before the step, batch arrays from the handles.
            for (int64_t i = 0; i < n; ++i) {
                FUZZ_CHECK(CALL(epc_contact_set_state)(contacts[i], before[i].data(), slots) == EPC_OK, "roll back");
                for (int64_t k = 0; k < slots; ++k) slot(i, k) = before[i][k];
            }
        }
    }

    // --- an impact now and then (bounded: dt >= t_H / 3200) ------------------------------------------------------
    if (in.chance(24)) {
        epc_law_scales sc{};
        sc.struct_size = sizeof sc;
        CALL(epc_law_scales_get)(law, radius[0], &sc);
        // Any velocity, valid or hostile: since the K3 fix an impact that cannot end (a force that underflows, an
        // overdamped creep) stops after 100 contact times, and a step finer than contact time / 1e6 is refused.
        const double v = in.positive(1e-3, 1e2);
        const double m = mass[0] > 0 && std::isfinite(mass[0]) ? mass[0] : 1e-3;
        const double tH = 2.868 * std::pow(m * m / (radius[0] * sc.effective_modulus * sc.effective_modulus * v), 0.2);
        const double dt = in.byte() % 2 ? 0.0 : tH / (50 * std::pow(2.0, in.byte() % 7));
        epc_impact_result r{};
        r.struct_size = sizeof r;
        r.restitution = -7;
        if (trace) std::fprintf(stderr, "  impact: R %.17g m %.17g v %.17g dt %.17g (t_H %.17g)\n", radius[0], m, v, dt, tH);
        const int32_t s = std::isfinite(tH) && tH > 0 ? CALL(epc_normal_impact)(law, radius[0], m, v, dt, &r) : EPC_OK;
        if (s == EPC_OK && std::isfinite(tH) && tH > 0) {
            // e <= 1 only with the library's own time step: an explicit dt (chosen here from the Hertz duration) can
            // be beyond the stability limit of a stiffer law (a linear spring on R* = 1e30 m), and Verlet then
            // gains energy honestly.
            FUZZ_CHECK(std::isfinite(r.restitution) && r.restitution >= 0, "impact restitution not finite >= 0");
            if (dt == 0.0)
                FUZZ_CHECK(r.restitution <= 1.01, "impact restitution > 1 with the automatic time step");
            FUZZ_CHECK(std::isfinite(r.max_force) && std::isfinite(r.max_overlap) && r.steps > 0, "impact result");
        } else if (s != EPC_OK) {
            check_failure(s);
            FUZZ_CHECK(r.restitution == -7, "a failed impact wrote its result");
        }
    }

    for (auto& c : contacts) CALL(epc_contact_destroy)(&c);
    CALL(epc_law_destroy)(&law);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    fuzz::context_printer() = print_context;
    fuzz::report_at_exit("capi");
    ++fuzz::inputs();
    fuzz::Input in(data, size);
    run(in);
    return 0;
}
