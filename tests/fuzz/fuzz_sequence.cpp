// Structure-aware libFuzzer target (FuzzedDataProvider): sequences of C ABI calls the way a DEM host makes them.
// One input = one normal law from a fuzzed config and a family of up to four laws around it with different effect
// sets; a few contacts whose state lives in the host's own AoS history array and moves between the laws of the
// family (a host switching its effects: the normal slots are carried over, the effect slots start at zero); then a
// fuzzed sequence of operations: ramps, chattering, jumps, separations and hostile overlaps through batch calls and
// handles, resets, state round trips, an impact now and then. Checked on every call:
//   - a failing call: documented status, a message, nothing written (outputs, state, host history);
//   - after EPC_OK: the header's promises on the outputs (fuzz::check_ok_outputs);
//   - the normal law is composed, not changed, by its effects: a shadow contact of the bare law fed the same
//     overlaps has the same normal slots, stiffness, contact radius and branch bit for bit, and the same force
//     when there is no damping;
//   - every stored state is accepted back by epc_contact_set_state.
// ABI calls are counted (harness.hpp) and reported at exit.
#include <fuzzer/FuzzedDataProvider.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "epcontact/epcontact.h"
#include "harness.hpp"
#include "structured.hpp"

namespace {

using namespace fuzz::structured;

constexpr int max_laws = 4, max_contacts = 8, max_operations = 256;

struct Family {
    epc_law_config config[max_laws];
    epc_law* law[max_laws] = {};
    int64_t slots[max_laws] = {};
    int count = 0;
    epc_law* bare = nullptr; // the normal law alone: the shadow
    int64_t bare_slots = 0;
    ~Family() {
        for (auto& l : law) CALL(epc_law_destroy)(&l);
        CALL(epc_law_destroy)(&bare);
    }
};

struct Contact : Track {
    Contact() : Track{0, 1e-7, 1e-3} {}
    int law = 0;
    double radius = 1e-3, mass = 1e-3;
    epc_contact* handle = nullptr; // the same contact through its own handle, kept in step with the history
    epc_contact* shadow = nullptr; // the bare normal law fed the same overlaps
};

std::vector<double> state_of(epc_contact* h, int64_t slots) {
    std::vector<double> s(static_cast<size_t>(slots) + 1, 0.0);
    FUZZ_REQUIRE(CALL(epc_contact_get_state)(h, s.data(), slots) == EPC_OK, "get_state");
    s.resize(static_cast<size_t>(slots));
    return s;
}

bool same(const double* a, const double* b, size_t n) { return std::memcmp(a, b, n * sizeof(double)) == 0; }

// Handle update of contact c (its own law) and its shadow; returns the status; outputs in *o.
int32_t handle_update(const Family& f, Contact& c, const Step& s, fuzz::Outputs* o) {
    epc_contact_input in{};
    in.struct_size = sizeof in;
    in.overlap = s.overlap;
    in.overlap_rate = s.rate;
    std::memcpy(in.normal, s.normal, sizeof in.normal);
    std::memcpy(in.tangential_increment, s.tangential, sizeof in.tangential_increment);
    std::memcpy(in.rotation_increment, s.rotation, sizeof in.rotation_increment);
    epc_contact_output out{};
    out.struct_size = sizeof out;
    out.force = -7;
    const int64_t slots = f.slots[c.law];
    const std::vector<double> before = state_of(c.handle, slots);
    const int32_t status = CALL(epc_contact_update_effects)(c.handle, &in, &out);
    if (status != EPC_OK) {
        fuzz::require_clear_failure(status);
        FUZZ_REQUIRE(out.force == -7, "a failed update wrote an output");
        FUZZ_REQUIRE(same(state_of(c.handle, slots).data(), before.data(), before.size()), "a failed update changed state");
        return status;
    }
    *o = fuzz::Outputs{out.force, out.stiffness, out.contact_radius, {}, {}, out.branch};
    std::memcpy(o->tangential, out.tangential_force, sizeof o->tangential);
    std::memcpy(o->rolling, out.rolling_torque, sizeof o->rolling);
    fuzz::check_ok_outputs(*o, f.config[c.law], c.radius);
    // The shadow: the bare normal law on the same overlap must accept it too, and agree.
    double force, stiffness, radius;
    FUZZ_REQUIRE(CALL(epc_contact_update)(c.shadow, s.overlap, &force, &stiffness, &radius) == EPC_OK,
                 "the bare law refuses an overlap its effects accepted");
    int32_t branch = -1;
    CALL(epc_contact_branch)(c.shadow, &branch);
    // Adhesion acts on the normal response itself (JKR): only the normal law's state must stay the bare law's.
    const bool adhesive = (f.config[c.law].effects & EPC_EFFECT_ADHESION) != 0;
    FUZZ_REQUIRE(adhesive || (same(&stiffness, &o->stiffness, 1) && same(&radius, &o->radius, 1) && branch == o->branch),
                 "an effect changed the normal law's stiffness, contact radius or branch");
    if (!(f.config[c.law].effects & EPC_EFFECT_DAMPING) && !adhesive)
        FUZZ_REQUIRE(same(&force, &o->force, 1), "an effect other than damping changed the normal force");
    const std::vector<double> mine = state_of(c.handle, slots), bare = state_of(c.shadow, f.bare_slots);
    FUZZ_REQUIRE(same(mine.data(), bare.data(), bare.size()), "an effect changed the normal law's state slots");
    epc_contact* probe = nullptr;
    FUZZ_REQUIRE(CALL(epc_contact_create)(f.law[c.law], c.radius, c.mass, &probe) == EPC_OK, "probe");
    FUZZ_REQUIRE(CALL(epc_contact_set_state)(probe, mine.data(), slots) == EPC_OK, "a stored state is refused back");
    CALL(epc_contact_destroy)(&probe);
    c.previous = s.overlap;
    return status;
}

void run(FuzzedDataProvider& p) {
    Family f;
    const epc_law_config base = normal_config(p);
    fuzz::choose_batch_kernel(base.law);  // harness.hpp: the batch held to the handle's bits
    epc_law_config bare = base;
    bare.effects = 0;
    bare.surface_energy = 0.0; // a surface energy without adhesion is an error
    if (CALL(epc_law_create)(&bare, &f.bare) != EPC_OK) {
        fuzz::require_clear_failure(CALL(epc_law_create)(&bare, &f.bare));
        FUZZ_REQUIRE(f.bare == nullptr, "a failed create left *law set");
        return;
    }
    CALL(epc_law_state_size)(f.bare, &f.bare_slots);
    const int wanted = p.ConsumeIntegralInRange<int>(1, max_laws);
    for (int k = 0; k < wanted; ++k) {
        epc_law_config c = base;
        c.effects = p.ConsumeIntegralInRange<int32_t>(0, 15);
        if (!(c.effects & EPC_EFFECT_ADHESION)) c.surface_energy = 0.0;
        choose_adhesion_model(p, c);
        epc_law* law = nullptr;
        const int32_t s = CALL(epc_law_create)(&c, &law);
        if (s != EPC_OK) { // an effect parameter out of range: a clear error, and the family goes on without it
            fuzz::require_clear_failure(s);
            continue;
        }
        f.config[f.count] = c;
        f.law[f.count] = law;
        CALL(epc_law_state_size)(law, &f.slots[f.count]);
        FUZZ_REQUIRE(f.slots[f.count] >= f.bare_slots, "effects dropped normal slots");
        ++f.count;
    }
    if (f.count == 0) return;

    const int n = p.ConsumeIntegralInRange<int>(1, max_contacts);
    std::vector<Contact> contacts(static_cast<size_t>(n));
    int64_t widest = 0;
    for (int k = 0; k < f.count; ++k) widest = std::max(widest, f.slots[k]);
    std::vector<double> history(static_cast<size_t>(n * std::max<int64_t>(widest, 1)), 0.0); // AoS, stride widest
    for (Contact& c : contacts) {
        c.law = p.ConsumeIntegralInRange<int>(0, f.count - 1);
        c.radius = log_uniform(p, 1e-6, 1.0);
        c.mass = log_uniform(p, 1e-9, 1e3);
        FUZZ_REQUIRE(CALL(epc_contact_create)(f.law[c.law], c.radius, c.mass, &c.handle) == EPC_OK, "contact");
        FUZZ_REQUIRE(CALL(epc_contact_create)(f.bare, c.radius, c.mass, &c.shadow) == EPC_OK, "shadow");
        epc_law_scales sc{};
        sc.struct_size = sizeof sc;
        FUZZ_REQUIRE(CALL(epc_law_scales_get)(f.bare, c.radius, &sc) == EPC_OK, "scales");
        c.reference = sc.yield_overlap > 0 ? sc.yield_overlap : 1e-4 * c.radius;
        c.max = sc.max_overlap;
    }
    auto slot = [&](int i, int64_t k) -> double& { return history[static_cast<size_t>(i * widest + k)]; };

    for (int op = 0; op < max_operations && p.remaining_bytes() > 0; ++op) {
        const int what = p.ConsumeIntegralInRange<int>(0, 9);
        const int i = p.ConsumeIntegralInRange<int>(0, n - 1);
        Contact& c = contacts[static_cast<size_t>(i)];
        if (what <= 5) {
            // A batch call over every contact of one law of the family, the steps repeated `repeat` times
            // (a ramp or chattering at one fuzzed rate), each contact's handle updated alongside.
            const int law = contacts[static_cast<size_t>(i)].law;
            std::vector<int> members;
            for (int q = 0; q < n; ++q)
                if (contacts[static_cast<size_t>(q)].law == law) members.push_back(q);
            const int64_t m = static_cast<int64_t>(members.size()), slots = f.slots[law];
            std::vector<Step> steps;
            for (int q : members) steps.push_back(next_step(p, contacts[static_cast<size_t>(q)]));
            const int repeat = p.ConsumeIntegralInRange<int>(1, 8);
            const double drift = p.ConsumeIntegralInRange<int>(-2, 2) * 1e-3;
            for (int r = 0; r < repeat; ++r) {
                std::vector<double> overlap(m), rate(m), radius(m), mass(m), normal(3 * m), dt(3 * m), dr(3 * m);
                std::vector<double> force(m, -7), stiffness(m), cradius(m), tforce(3 * m), torque(3 * m);
                std::vector<int32_t> branch(m);
                for (int64_t q = 0; q < m; ++q) {
                    const Contact& cq = contacts[static_cast<size_t>(members[q])];
                    Step& s = steps[static_cast<size_t>(q)];
                    if (r > 0) s.overlap += drift * cq.reference;
                    overlap[q] = s.overlap, rate[q] = s.rate, radius[q] = cq.radius, mass[q] = cq.mass;
                    std::memcpy(&normal[3 * q], s.normal, 3 * sizeof(double));
                    std::memcpy(&dt[3 * q], s.tangential, 3 * sizeof(double));
                    std::memcpy(&dr[3 * q], s.rotation, 3 * sizeof(double));
                }
                epc_batch b;
                CALL(epc_batch_init)(&b);
                b.count = m;
                b.overlap = overlap.data(), b.overlap_rate = rate.data();
                b.effective_radius = radius.data(), b.effective_mass = mass.data();
                b.normal = normal.data(), b.tangential_increment = dt.data(), b.rotation_increment = dr.data();
                b.force = force.data(), b.stiffness = stiffness.data(), b.contact_radius = cradius.data();
                b.branch = branch.data(), b.tangential_force = tforce.data(), b.rolling_torque = torque.data();
                // The host's history rows of the members: a gather into an AoS block, as a neighbour list does.
                std::vector<double> block(static_cast<size_t>(std::max<int64_t>(m * slots, 1)));
                for (int64_t q = 0; q < m; ++q)
                    for (int64_t k = 0; k < slots; ++k) block[static_cast<size_t>(q * slots + k)] = slot(members[q], k);
                const std::vector<double> block_before = block;
                b.state = slots > 0 ? block.data() : nullptr;
                b.state_slot_stride = 1;
                b.state_contact_stride = slots;
                const int32_t bs = CALL(epc_batch_update)(f.law[law], &b);
                // The handles, one by one: they must agree with the batch on the status and on every number.
                int32_t expected = EPC_OK;
                std::vector<fuzz::Outputs> outs(static_cast<size_t>(m));
                std::vector<std::vector<double>> saved;
                for (int64_t q = 0; q < m; ++q) {
                    Contact& cq = contacts[static_cast<size_t>(members[q])];
                    saved.push_back(state_of(cq.handle, slots));
                    saved.push_back(state_of(cq.shadow, f.bare_slots));
                    const int32_t hs = handle_update(f, cq, steps[static_cast<size_t>(q)], &outs[static_cast<size_t>(q)]);
                    if (expected == EPC_OK) expected = hs;
                    steps[static_cast<size_t>(q)].overlap = overlap[q];
                }
                FUZZ_REQUIRE(bs == expected, "batch and handles disagree on the status");
                if (bs != EPC_OK) {
                    fuzz::require_clear_failure(bs);
                    FUZZ_REQUIRE(same(block.data(), block_before.data(), block.size()), "a failed batch changed state");
                    FUZZ_REQUIRE(std::all_of(force.begin(), force.end(), [](double x) { return x == -7; }),
                                 "a failed batch wrote a force");
                    for (int64_t q = 0; q < m; ++q) { // the handles back to where the batch left the history
                        Contact& cq = contacts[static_cast<size_t>(members[q])];
                        FUZZ_REQUIRE(CALL(epc_contact_set_state)(cq.handle, saved[2 * q].data(), slots) == EPC_OK, "undo");
                        FUZZ_REQUIRE(CALL(epc_contact_set_state)(cq.shadow, saved[2 * q + 1].data(), f.bare_slots) == EPC_OK,
                                     "undo shadow");
                    }
                    break;
                }
                for (int64_t q = 0; q < m; ++q) {
                    const fuzz::Outputs& o = outs[static_cast<size_t>(q)];
                    FUZZ_REQUIRE(same(&force[q], &o.force, 1) && same(&stiffness[q], &o.stiffness, 1) &&
                                     same(&cradius[q], &o.radius, 1) && branch[q] == o.branch,
                                 "batch and handle outputs differ");
                    if (f.config[law].effects & EPC_EFFECT_TANGENTIAL)
                        FUZZ_REQUIRE(same(&tforce[3 * q], o.tangential, 3), "batch and handle F_t differ");
                    if (f.config[law].effects & EPC_EFFECT_ROLLING)
                        FUZZ_REQUIRE(same(&torque[3 * q], o.rolling, 3), "batch and handle M_r differ");
                    const std::vector<double> h = state_of(contacts[static_cast<size_t>(members[q])].handle, slots);
                    FUZZ_REQUIRE(same(h.data(), &block[static_cast<size_t>(q * slots)], static_cast<size_t>(slots)),
                                 "batch and handle states differ");
                    for (int64_t k = 0; k < slots; ++k) slot(members[q], k) = block[static_cast<size_t>(q * slots + k)];
                }
            }
        } else if (what == 6 && f.count > 1) {
            // Switch contact i to another law of the family: normal slots carried, effect slots from zero.
            const int to = p.ConsumeIntegralInRange<int>(0, f.count - 1);
            std::vector<double> s(static_cast<size_t>(f.slots[to]), 0.0);
            for (int64_t k = 0; k < f.bare_slots; ++k) s[static_cast<size_t>(k)] = slot(i, k);
            epc_contact* h = nullptr;
            FUZZ_REQUIRE(CALL(epc_contact_create)(f.law[to], c.radius, c.mass, &h) == EPC_OK, "contact");
            FUZZ_REQUIRE(CALL(epc_contact_set_state)(h, s.data(), f.slots[to]) == EPC_OK,
                         "a normal state with fresh effect slots is refused by another effect set");
            CALL(epc_contact_destroy)(&c.handle);
            c.handle = h;
            c.law = to;
            for (int64_t k = 0; k < widest; ++k) slot(i, k) = k < f.slots[to] ? s[static_cast<size_t>(k)] : 0.0;
        } else if (what == 7) {
            FUZZ_REQUIRE(CALL(epc_contact_reset)(c.handle) == EPC_OK && CALL(epc_contact_reset)(c.shadow) == EPC_OK, "reset");
            for (int64_t k = 0; k < widest; ++k) slot(i, k) = 0.0;
            c.previous = 0;
        } else if (what == 8) {
            // A forged state: one slot changed; both the handle and the batch must accept it or refuse it alike,
            // here through set_state (refused: nothing changes).
            const int64_t slots = f.slots[c.law];
            if (slots == 0) continue;
            std::vector<double> s = state_of(c.handle, slots);
            const int64_t k = p.ConsumeIntegralInRange<int64_t>(0, slots - 1);
            s[static_cast<size_t>(k)] = p.ConsumeBool() ? s[static_cast<size_t>(k)] * (1 + p.ConsumeProbability<double>()) : value(p, 1e-300, 1e300);
            const std::vector<double> before = state_of(c.handle, slots);
            const int32_t st = CALL(epc_contact_set_state)(c.handle, s.data(), slots);
            if (st != EPC_OK) {
                fuzz::require_clear_failure(st);
                FUZZ_REQUIRE(same(state_of(c.handle, slots).data(), before.data(), before.size()),
                             "a refused set_state changed the state");
            } else if (k < f.bare_slots) {
                // The normal part changed: the shadow takes it too, so the comparison goes on.
                std::vector<double> b(s.begin(), s.begin() + f.bare_slots);
                FUZZ_REQUIRE(CALL(epc_contact_set_state)(c.shadow, b.data(), f.bare_slots) == EPC_OK,
                             "the bare law refuses a normal state its effect set accepted");
                for (int64_t q = 0; q < slots; ++q) slot(i, q) = s[static_cast<size_t>(q)];
            } else {
                for (int64_t q = 0; q < slots; ++q) slot(i, q) = s[static_cast<size_t>(q)];
            }
        } else if (what == 9 && p.ConsumeIntegralInRange<int>(0, 7) == 0) {
            epc_impact_result r{};
            r.struct_size = sizeof r;
            const int32_t s = CALL(epc_normal_impact)(f.law[c.law], c.radius, c.mass, log_uniform(p, 1e-3, 10), 0.0, &r);
            if (s != EPC_OK) fuzz::require_clear_failure(s);
            else FUZZ_REQUIRE(std::isfinite(r.restitution) && r.restitution >= 0 && r.restitution <= 1 + 1e-6,
                              "impact restitution outside [0, 1]");
        }
    }
    for (Contact& c : contacts) {
        CALL(epc_contact_destroy)(&c.handle);
        CALL(epc_contact_destroy)(&c.shadow);
    }
}

}  // namespace

FUZZ_PROVIDER_ENTRY("sequence", run)
