// Differential libFuzzer target (FuzzedDataProvider): one law of a fuzzed config and effect set, a few contacts,
// and every step evaluated six ways that the header says are the same computation:
//   - batch, state SoA (slot-major), every input in its own array;
//   - batch, state AoS (contact-major), inputs interleaved in one record per contact (strides > 1);
//   - batch, state AoS with padding between contacts (the padding must never be written), radius and mass
//     broadcast (stride 0) when the contacts share them, the force written in place over the overlap array;
//   - two batch calls on the two halves of a SoA copy (pointers offset, the same strides);
//   - one handle per contact, its state carried through a get_state / set_state round trip into a fresh handle
//     now and then (the continuation must not notice);
//   - for a bare law, epc_contact_update (the plain entry point) on a second set of handles.
// Any difference in status, output bits or state bits aborts; a failing step must leave all six untouched.
// ABI calls are counted (harness.hpp) and reported at exit.
#include <fuzzer/FuzzedDataProvider.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "epcontact/epcontact.h"
#include "harness.hpp"
#include "structured.hpp"

namespace {

using namespace fuzz::structured;

constexpr int64_t max_contacts = 12, max_steps = 64, pad = 2;
constexpr double sentinel = -12345.678;

bool same(const double* a, const double* b, size_t n) { return std::memcmp(a, b, n * sizeof(double)) == 0; }

// Inputs of one contact in a record of the interleaved layout.
enum { R_OVERLAP, R_RATE, R_RADIUS, R_MASS, R_NORMAL, R_TANGENTIAL = 7, R_ROTATION = 10, R_FIELDS = 13 };
// Outputs of one contact in a record.
enum { O_FORCE, O_STIFFNESS, O_RADIUS, O_TANGENTIAL, O_ROLLING = 6, O_FIELDS = 9 };

struct Outputs { // SoA outputs of n contacts
    explicit Outputs(int64_t n) : force(n, sentinel), stiffness(n, sentinel), radius(n, sentinel),
                                  tangential(3 * n, sentinel), rolling(3 * n, sentinel), branch(n, -7) {}
    std::vector<double> force, stiffness, radius, tangential, rolling;
    std::vector<int32_t> branch;
};

void soa_batch(epc_batch* b, const std::vector<Step>& s, int64_t begin, int64_t n, std::vector<double>& in,
               const std::vector<double>& radius, const std::vector<double>& mass, Outputs& o) {
    // in: SoA input arrays of all contacts, field-major like the record enum (3 per contact for vectors).
    const int64_t all = static_cast<int64_t>(s.size());
    auto field = [&](int f) { return in.data() + f * all + (f >= R_NORMAL ? 3 * begin : begin); };
    b->count = n;
    b->overlap = field(R_OVERLAP), b->overlap_rate = field(R_RATE);
    b->effective_radius = radius.data() + begin, b->effective_mass = mass.data() + begin;
    b->normal = field(R_NORMAL), b->tangential_increment = field(R_TANGENTIAL), b->rotation_increment = field(R_ROTATION);
    b->force = o.force.data() + begin, b->stiffness = o.stiffness.data() + begin, b->contact_radius = o.radius.data() + begin;
    b->tangential_force = o.tangential.data() + 3 * begin, b->rolling_torque = o.rolling.data() + 3 * begin;
    b->branch = o.branch.data() + begin;
}

void run(FuzzedDataProvider& p) {
    epc_law_config config = normal_config(p);
    config.effects = p.ConsumeIntegralInRange<int32_t>(0, 15);
    if (!(config.effects & EPC_EFFECT_ADHESION)) config.surface_energy = 0.0; // else an error: adhesion not chosen
    choose_adhesion_model(p, config);
    epc_law* law = nullptr;
    fuzz::choose_batch_kernel(config.law);  // harness.hpp: the batch held to the handle's bits
    const int32_t created = CALL(epc_law_create)(&config, &law);
    if (created != EPC_OK) {
        fuzz::require_clear_failure(created);
        return;
    }
    int64_t slots = 0;
    CALL(epc_law_state_size)(law, &slots);
    const int64_t n = p.ConsumeIntegralInRange<int64_t>(1, max_contacts);
    const bool shared = p.ConsumeBool(); // every contact the same R*, m*: broadcast in the padded layout
    std::vector<double> radius(n), mass(n);
    std::vector<Track> track(n);
    std::vector<epc_contact*> handle(n, nullptr), plain(n, nullptr);
    for (int64_t i = 0; i < n; ++i) {
        radius[i] = shared && i > 0 ? radius[0] : log_uniform(p, 1e-6, 1.0);
        mass[i] = shared && i > 0 ? mass[0] : log_uniform(p, 1e-9, 1e3);
        FUZZ_REQUIRE(CALL(epc_contact_create)(law, radius[i], mass[i], &handle[i]) == EPC_OK, "contact");
        if (config.effects == 0) FUZZ_REQUIRE(CALL(epc_contact_create)(law, radius[i], mass[i], &plain[i]) == EPC_OK, "contact");
        epc_law_scales sc{};
        sc.struct_size = sizeof sc;
        CALL(epc_law_scales_get)(law, radius[i], &sc);
        track[i] = Track{0, sc.yield_overlap > 0 ? sc.yield_overlap : 1e-4 * radius[i], sc.max_overlap};
    }
    const size_t state_size = static_cast<size_t>(std::max<int64_t>(n * slots, 1));
    std::vector<double> soa(state_size, 0.0), aos(state_size, 0.0), halves(state_size, 0.0);
    const int64_t padded_stride = slots + pad;
    std::vector<double> padded(static_cast<size_t>(n * padded_stride + 1), sentinel); // padding: sentinel forever
    for (int64_t i = 0; i < n; ++i)
        for (int64_t k = 0; k < slots; ++k) padded[i * padded_stride + k] = 0.0;

    const int64_t split = n > 1 ? p.ConsumeIntegralInRange<int64_t>(1, n - 1) : 1;
    for (int64_t step = 0; step < max_steps && p.remaining_bytes() > 0; ++step) {
        std::vector<Step> s(n);
        for (int64_t i = 0; i < n; ++i) s[i] = next_step(p, track[i]);
        if (p.ConsumeIntegralInRange<int>(0, 15) == 0) // all contacts at one overlap: the broadcast path below
            for (int64_t i = 1; i < n; ++i) s[i].overlap = s[0].overlap;

        // Inputs in the three shapes.
        std::vector<double> fields(R_FIELDS * n), records(R_FIELDS * n);
        for (int64_t i = 0; i < n; ++i) {
            const double v[R_FIELDS] = {s[i].overlap, s[i].rate, radius[i], mass[i], s[i].normal[0], s[i].normal[1],
                                        s[i].normal[2], s[i].tangential[0], s[i].tangential[1], s[i].tangential[2],
                                        s[i].rotation[0], s[i].rotation[1], s[i].rotation[2]};
            std::memcpy(&records[R_FIELDS * i], v, sizeof v);
            for (int f = 0; f < R_FIELDS; ++f) {
                const int base = f >= R_ROTATION ? R_ROTATION : f >= R_TANGENTIAL ? R_TANGENTIAL : f >= R_NORMAL ? R_NORMAL : f;
                fields[base * n + (f >= R_NORMAL ? 3 * i + (f - base) : i)] = v[f];
            }
        }
        std::vector<double> in_place(n); // the padded layout's overlaps, overwritten by its forces
        for (int64_t i = 0; i < n; ++i) in_place[i] = s[i].overlap;

        const std::vector<double> soa0 = soa, aos0 = aos, halves0 = halves, padded0 = padded;
        Outputs o_soa(n), o_halves(n), o_pad(n);
        std::vector<double> o_rec(O_FIELDS * n, sentinel);
        std::vector<int32_t> b_rec(n, -7);

        epc_batch b;
        CALL(epc_batch_init)(&b);
        soa_batch(&b, s, 0, n, fields, radius, mass, o_soa);
        if (slots > 0) b.state = soa.data(), b.state_slot_stride = n, b.state_contact_stride = 1;
        const int32_t st_soa = CALL(epc_batch_update)(law, &b);

        epc_batch a;
        CALL(epc_batch_init)(&a);
        a.count = n;
        a.overlap = &records[R_OVERLAP], a.overlap_rate = &records[R_RATE];
        a.effective_radius = &records[R_RADIUS], a.effective_mass = &records[R_MASS];
        a.overlap_stride = a.overlap_rate_stride = a.effective_radius_stride = a.effective_mass_stride = R_FIELDS;
        a.normal = &records[R_NORMAL], a.tangential_increment = &records[R_TANGENTIAL], a.rotation_increment = &records[R_ROTATION];
        a.normal_stride = a.tangential_increment_stride = a.rotation_increment_stride = R_FIELDS;
        a.force = &o_rec[O_FORCE], a.stiffness = &o_rec[O_STIFFNESS], a.contact_radius = &o_rec[O_RADIUS];
        a.force_stride = a.stiffness_stride = a.contact_radius_stride = O_FIELDS;
        a.tangential_force = &o_rec[O_TANGENTIAL], a.rolling_torque = &o_rec[O_ROLLING];
        a.tangential_force_stride = a.rolling_torque_stride = O_FIELDS;
        a.branch = b_rec.data();
        if (slots > 0) a.state = aos.data(), a.state_slot_stride = 1, a.state_contact_stride = slots;
        const int32_t st_aos = CALL(epc_batch_update)(law, &a);

        epc_batch q;
        CALL(epc_batch_init)(&q);
        soa_batch(&q, s, 0, n, fields, radius, mass, o_pad);
        q.overlap = in_place.data();
        q.force = in_place.data(); // evaluation in place: the same pointer and stride as the overlap
        if (shared) q.effective_radius_stride = q.effective_mass_stride = 0;
        if (slots > 0) q.state = padded.data(), q.state_slot_stride = 1, q.state_contact_stride = padded_stride;
        const int32_t st_pad = CALL(epc_batch_update)(law, &q);

        int32_t st_halves = EPC_OK;
        for (int64_t h = 0; h < 2 && st_halves == EPC_OK; ++h) {
            epc_batch c;
            CALL(epc_batch_init)(&c);
            const int64_t begin = h == 0 ? 0 : split, count = h == 0 ? split : n - split;
            if (count == 0) continue;
            soa_batch(&c, s, begin, count, fields, radius, mass, o_halves);
            if (slots > 0) c.state = halves.data() + begin, c.state_slot_stride = n, c.state_contact_stride = 1;
            st_halves = CALL(epc_batch_update)(law, &c);
        }

        // The handles.
        int32_t st_handle = EPC_OK;
        std::vector<fuzz::Outputs> o_handle(n);
        std::vector<std::vector<double>> before(n, std::vector<double>(slots + 1));
        for (int64_t i = 0; i < n; ++i) CALL(epc_contact_get_state)(handle[i], before[i].data(), slots + 1);
        for (int64_t i = 0; i < n && st_handle == EPC_OK; ++i) {
            epc_contact_input ci{};
            ci.struct_size = sizeof ci;
            ci.overlap = s[i].overlap, ci.overlap_rate = s[i].rate;
            std::memcpy(ci.normal, s[i].normal, sizeof ci.normal);
            std::memcpy(ci.tangential_increment, s[i].tangential, sizeof ci.tangential_increment);
            std::memcpy(ci.rotation_increment, s[i].rotation, sizeof ci.rotation_increment);
            epc_contact_output co{};
            co.struct_size = sizeof co;
            st_handle = CALL(epc_contact_update_effects)(handle[i], &ci, &co);
            o_handle[i] = fuzz::Outputs{co.force, co.stiffness, co.contact_radius, {}, {}, co.branch};
            std::memcpy(o_handle[i].tangential, co.tangential_force, sizeof co.tangential_force);
            std::memcpy(o_handle[i].rolling, co.rolling_torque, sizeof co.rolling_torque);
            if (st_handle == EPC_OK) fuzz::check_ok_outputs(o_handle[i], config, radius[i]);
            if (st_handle == EPC_OK && config.effects == 0) {
                double f, k, r;
                FUZZ_REQUIRE(CALL(epc_contact_update)(plain[i], s[i].overlap, &f, &k, &r) == EPC_OK,
                             "epc_contact_update refuses what epc_contact_update_effects accepted");
                FUZZ_REQUIRE(same(&f, &co.force, 1) && same(&k, &co.stiffness, 1) && same(&r, &co.contact_radius, 1),
                             "epc_contact_update and epc_contact_update_effects differ");
            }
        }

        const int32_t statuses[] = {st_aos, st_pad, st_halves};
        for (int32_t st : statuses) FUZZ_REQUIRE(st == st_soa, "batch layouts disagree on the status");
        FUZZ_REQUIRE(st_handle == st_soa, "handles and batch disagree on the status");
        if (st_soa != EPC_OK) {
            fuzz::require_clear_failure(st_soa);
            FUZZ_REQUIRE(same(soa.data(), soa0.data(), soa.size()) && same(aos.data(), aos0.data(), aos.size()) &&
                             same(padded.data(), padded0.data(), padded.size()),
                         "a failed batch changed its state");
            FUZZ_REQUIRE(std::all_of(o_soa.force.begin(), o_soa.force.end(), [](double x) { return x == sentinel; }) &&
                             std::all_of(o_rec.begin(), o_rec.end(), [](double x) { return x == sentinel; }),
                         "a failed batch wrote an output");
            for (int64_t i = 0; i < n; ++i)
                FUZZ_REQUIRE(same(&in_place[i], &s[i].overlap, 1), "a failed in-place batch wrote its overlap array");
            // A failed half leaves the other half updated: all copies back to the step's start.
            halves = halves0;
            for (int64_t i = 0; i < n; ++i) {
                FUZZ_REQUIRE(CALL(epc_contact_set_state)(handle[i], before[i].data(), slots) == EPC_OK, "undo");
                if (plain[i]) FUZZ_REQUIRE(CALL(epc_contact_set_state)(plain[i], before[i].data(), slots) == EPC_OK, "undo");
            }
            continue;
        }
        for (int64_t i = 0; i < n; ++i) {
            const fuzz::Outputs& h = o_handle[i];
            const double* rec = &o_rec[O_FIELDS * i];
            FUZZ_REQUIRE(same(&o_soa.force[i], &h.force, 1) && same(&rec[O_FORCE], &h.force, 1) &&
                             same(&in_place[i], &h.force, 1) && same(&o_halves.force[i], &h.force, 1),
                         "forces differ between layouts or handle");
            FUZZ_REQUIRE(same(&o_soa.stiffness[i], &h.stiffness, 1) && same(&rec[O_STIFFNESS], &h.stiffness, 1) &&
                             same(&o_pad.stiffness[i], &h.stiffness, 1) && same(&o_halves.stiffness[i], &h.stiffness, 1),
                         "stiffness differs");
            FUZZ_REQUIRE(same(&o_soa.radius[i], &h.radius, 1) && same(&rec[O_RADIUS], &h.radius, 1) &&
                             same(&o_pad.radius[i], &h.radius, 1) && same(&o_halves.radius[i], &h.radius, 1),
                         "contact radius differs");
            FUZZ_REQUIRE(o_soa.branch[i] == h.branch && b_rec[i] == h.branch && o_pad.branch[i] == h.branch &&
                             o_halves.branch[i] == h.branch,
                         "branch differs");
            if (config.effects & EPC_EFFECT_TANGENTIAL)
                FUZZ_REQUIRE(same(&o_soa.tangential[3 * i], h.tangential, 3) && same(&rec[O_TANGENTIAL], h.tangential, 3) &&
                                 same(&o_pad.tangential[3 * i], h.tangential, 3) &&
                                 same(&o_halves.tangential[3 * i], h.tangential, 3),
                             "tangential force differs");
            if (config.effects & EPC_EFFECT_ROLLING)
                FUZZ_REQUIRE(same(&o_soa.rolling[3 * i], h.rolling, 3) && same(&rec[O_ROLLING], h.rolling, 3) &&
                                 same(&o_pad.rolling[3 * i], h.rolling, 3) && same(&o_halves.rolling[3 * i], h.rolling, 3),
                             "rolling torque differs");
            std::vector<double> hs(slots + 1);
            CALL(epc_contact_get_state)(handle[i], hs.data(), slots + 1);
            for (int64_t k = 0; k < slots; ++k) {
                const double x = hs[k];
                FUZZ_REQUIRE(same(&soa[k * n + i], &x, 1) && same(&aos[i * slots + k], &x, 1) &&
                                 same(&padded[i * padded_stride + k], &x, 1) && same(&halves[k * n + i], &x, 1),
                             "states differ between layouts or handle");
            }
            for (int64_t k = slots; k < padded_stride; ++k)
                FUZZ_REQUIRE(padded[i * padded_stride + k] == sentinel, "a batch wrote the padding between contacts");
            track[i].previous = s[i].overlap;
        }
        // A round trip: one contact's state into a fresh handle, which carries on in its place.
        if (p.ConsumeIntegralInRange<int>(0, 3) == 0) {
            const int64_t i = p.ConsumeIntegralInRange<int64_t>(0, n - 1);
            std::vector<double> st(slots + 1);
            FUZZ_REQUIRE(CALL(epc_contact_get_state)(handle[i], st.data(), slots + 1) == EPC_OK, "get_state");
            epc_contact* fresh = nullptr;
            FUZZ_REQUIRE(CALL(epc_contact_create)(law, radius[i], mass[i], &fresh) == EPC_OK, "contact");
            FUZZ_REQUIRE(CALL(epc_contact_set_state)(fresh, st.data(), slots) == EPC_OK, "a stored state is refused back");
            CALL(epc_contact_destroy)(&handle[i]);
            handle[i] = fresh;
        }
    }
    for (int64_t i = 0; i < n; ++i) {
        CALL(epc_contact_destroy)(&handle[i]);
        CALL(epc_contact_destroy)(&plain[i]);
    }
    CALL(epc_law_destroy)(&law);
}

}  // namespace

FUZZ_PROVIDER_ENTRY("differential", run)
