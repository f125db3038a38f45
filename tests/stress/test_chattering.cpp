// Chattering: a contact held at one overlap while the host's integrator dithers it by ±ε, step after step
// (resting contacts in DEM do exactly this). ~10⁷ updates per law through the batch call, and the same kinds
// through the per-contact handle. What must hold:
//   - no drift: after the first full cycle the stored state repeats to round-off (we count bit-identical ones),
//     and so do the forces at both ends of the dither;
//   - no energy created: the trapezoid work over all cycles is not negative beyond round-off of the loading work;
//   - force finite and >= 0 throughout; handle and batch agree bit for bit (the vector kernel on jackson_green and
//     kogut_etsion: within 1e-14 relative of the largest force the contact had, tests/support/vector_bound.hpp).
// The dithered points straddle every switch a law has: separation, elastic, δ_y, the maximum, the unloading
// curve and the residual overlap where an unloaded contact opens.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "../support/vector_bound.hpp"
#include "law_test.hpp"

namespace {

struct Chattering : stress::LawTest {};

struct Dither {
    double base, epsilon;
    std::vector<double> preload; // overlaps visited before dithering
    const char* what;
};

// The overlap where a contact, unloaded from `state`, opens: the largest overlap with zero force (bisection).
double opening_overlap(const epc_law* law, double R, const std::vector<double>& state, double hi) {
    auto probe = stress::create_contact(law, R);
    auto force_at = [&](double d) {
        epc_contact_set_state(probe.get(), state.data(), static_cast<int64_t>(state.size()));
        double f = -1;
        epc_contact_update(probe.get(), d, &f, nullptr, nullptr);
        return f;
    };
    double lo = 0;
    if (force_at(hi) == 0) return hi;
    for (int i = 0; i < 2000; ++i) {
        const double mid = lo + 0.5 * (hi - lo);
        if (mid == lo || mid == hi) break;
        (force_at(mid) > 0 ? hi : lo) = mid;
    }
    return lo;
}

std::vector<Dither> dithers(const epc_law* law, double R, int64_t slots) {
    const epc_law_scales s = stress::scales_of(law, R);
    const double dr = stress::reference_overlap(s, R);
    const double top = std::min(10 * dr, 0.5 * s.max_overlap);
    // The residual overlap after unloading from `top`.
    auto contact = stress::create_contact(law, R);
    double f;
    epc_contact_update(contact.get(), top, &f, nullptr, nullptr);
    const double opening = opening_overlap(law, R, stress::get_state(contact.get(), slots), top);
    std::vector<Dither> out;
    for (double eps_ref : {0.0, 1e-12, 1e-6, 1e-3}) {
        auto eps = [&](double base) {
            return eps_ref == 0 ? std::nextafter(base, 1.0) - base : eps_ref * dr; // one ulp, or a fraction of δ_ref
        };
        const double at_zero = eps_ref == 0 ? std::numeric_limits<double>::denorm_min() : eps_ref * dr;
        out.push_back({0.0, at_zero, {}, "between separation and first touch"});
        out.push_back({0.5 * dr, eps(0.5 * dr), {}, "on the elastic curve"});
        out.push_back({dr - 0.5 * eps(dr), eps(dr), {}, "straddling delta_y"});
        out.push_back({top, eps(top), {top}, "at the maximum and above it"});
        out.push_back({top - eps(top), eps(top), {top}, "just below the maximum and at it"});
        out.push_back({0.5 * (top + opening), eps(top), {top}, "on the unloading curve"});
        out.push_back({opening - 0.5 * eps(opening), eps(opening), {top, 0.0}, "straddling the residual overlap"});
    }
    return out;
}

}  // namespace

TEST_P(Chattering, TenMillionDitheredUpdatesNeitherDriftNorCreateEnergy) {
    const auto pair = stress::steel_on_flat();
    auto law = stress::create_law(law_case(), pair);
    ASSERT_NE(law, nullptr);
    const int64_t slots = law_case().state_size;
    const int radii = 36;
    // One row per (dither kind, radius): radii spread over two decades, so δ_ref differs per contact.
    std::vector<double> R, base, top, state, force_scale;  // force_scale: the largest |F| of the row's preload
    std::vector<const char*> what;
    for (int r = 0; r < radii; ++r) {
        const double radius = 1e-4 * std::pow(100.0, r / double(radii - 1));
        for (const auto& d : dithers(law.get(), radius, slots)) {
            auto c = stress::create_contact(law.get(), radius);
            double f, largest = 0.0;
            for (double p : d.preload) {
                ASSERT_EQ(epc_contact_update(c.get(), p, &f, nullptr, nullptr), EPC_OK);
                largest = std::max(largest, std::fabs(f));
            }
            force_scale.push_back(largest);
            const auto st = stress::get_state(c.get(), slots);
            state.insert(state.end(), st.begin(), st.end());
            R.push_back(radius);
            base.push_back(d.base);
            top.push_back(d.base + d.epsilon);
            what.push_back(d.what);
        }
    }
    const int64_t n = static_cast<int64_t>(R.size());
    const int64_t steps = std::max<int64_t>(2 * static_cast<int64_t>(5e3 * stress::stress_scale()), 4);
    // The first `handles` rows also run through per-contact handles, compared bit for bit.
    const int64_t handles = n / radii;
    std::vector<stress::ContactPtr> contacts;
    for (int64_t i = 0; i < handles; ++i) {
        contacts.push_back(stress::create_contact(law.get(), R[i]));
        ASSERT_EQ(epc_contact_set_state(contacts.back().get(), state.data() + i * slots, slots), EPC_OK);
    }
    std::vector<double> overlap(n), force(n), previous_force(n, 0.0), previous_overlap(n, 0.0);
    std::vector<double> work(n, 0.0), loading(n, 0.0), force_low(n), force_high(n), state_after_cycle;
    for (int64_t i = 0; i < n; ++i) previous_overlap[i] = base[i];
    epc_batch b;
    epc_batch_init(&b);
    b.count = n;
    b.overlap = overlap.data();
    b.effective_radius = R.data();
    b.state = slots > 0 ? state.data() : nullptr;
    b.state_slot_stride = 1; // AoS, like LAMMPS history
    b.state_contact_stride = slots;
    b.force = force.data();
    int64_t drifted_forces = 0;
    const bool bounded = vector_bound::takes_vector_math(law_case().name);
    for (int64_t t = 0; t < steps; ++t) {
        const bool high = t % 2 == 1;
        for (int64_t i = 0; i < n; ++i) overlap[i] = high ? top[i] : base[i];
        ASSERT_EQ(epc_batch_update(law.get(), &b), EPC_OK) << epc_last_error();
        for (int64_t i = 0; i < n; ++i) {
            ASSERT_TRUE(std::isfinite(force[i]) && force[i] >= 0) << what[i] << ": force " << force[i];
            if (t > 0) {
                const double dw = 0.5 * (force[i] + previous_force[i]) * (overlap[i] - previous_overlap[i]);
                work[i] += dw;
                if (dw > 0) loading[i] += dw;
            }
            previous_force[i] = force[i];
            previous_overlap[i] = overlap[i];
        }
        for (int64_t i = 0; i < handles; ++i) {
            double f = -1;
            ASSERT_EQ(epc_contact_update(contacts[i].get(), overlap[i], &f, nullptr, nullptr), EPC_OK);
            if (bounded) {
                force_scale[i] = std::max(force_scale[i], std::fabs(f));
                ASSERT_LE(vector_bound::difference(force[i], f, force_scale[i]), vector_bound::relative)
                    << what[i] << ": handle " << f << " N, batch " << force[i] << " N at step " << t;
                continue;
            }
            ASSERT_EQ(std::memcmp(&f, &force[i], sizeof f), 0) << what[i] << ": handle " << f << " N, batch "
                                                                 << force[i] << " N at step " << t;
        }
        if (t == 2) { // after the first full cycle (base → top → base)
            force_low = force;
        } else if (t == 3) { // the last step (t = steps - 1) is a "top" step too: compare its state with this one
            force_high = force;
            state_after_cycle = state;
        } else if (t > 3) {
            const auto& expected = high ? force_high : force_low;
            for (int64_t i = 0; i < n; ++i)
                if (std::fabs(force[i] - expected[i]) > 1e-14 * expected[i]) {
                    if (drifted_forces++ < 5)
                        ADD_FAILURE() << what[i] << " (R* = " << R[i] << " m): force drifts from " << expected[i]
                                      << " N to " << force[i] << " N at step " << t;
                }
        }
    }
    EXPECT_EQ(drifted_forces, 0);
    int64_t identical = 0, drifted = 0;
    for (size_t k = 0; k < state.size(); ++k) {
        if (std::memcmp(&state[k], &state_after_cycle[k], sizeof(double)) == 0) {
            ++identical;
        } else if (std::fabs(state[k] - state_after_cycle[k]) > 4 * std::numeric_limits<double>::epsilon() *
                                                                       std::fabs(state_after_cycle[k])) {
            if (drifted++ < 5)
                ADD_FAILURE() << what[k / slots] << ": state slot " << k % slots << " drifts from "
                              << state_after_cycle[k] << " to " << state[k];
        }
    }
    for (int64_t i = 0; i < n; ++i)
        EXPECT_GE(work[i], -1e-12 * loading[i]) << what[i] << " (R* = " << R[i] << " m): " << steps / 2
                                                << " dither cycles returned " << -work[i] << " J more than they took";
    std::printf("[ chatter  ] %s: %lld contacts x %lld steps = %.3g batch updates (+%lld handle updates); "
                "state doubles bit-identical after the first cycle: %lld of %zu\n",
                law_case().name.c_str(), static_cast<long long>(n), static_cast<long long>(steps),
                double(n) * double(steps), static_cast<long long>(handles * steps), static_cast<long long>(identical),
                state.size());
}

STRESS_FOR_EVERY_LAW(Chattering);
