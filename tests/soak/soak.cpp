// Soak run (not a CI test; tests/soak/soak.sh runs it): every law of the catalogue for STEPS contact updates through
// the batch call, a block of contacts at a time, each contact at its own scale of one random schedule of
//   - closed cycles below the stored maximum: down to a random overlap (into separation too) and back up through the
//     very same overlaps in reverse. Below the maximum a law is elastic, so the force must be a function of the
//     overlap: the work around the cycle, ∮ F dδ (trapezoids), must vanish (reported relative to the work of the
//     way down), and a second run of the same cycle must leave the state bit for bit as the first did (drift);
//   - chattering: ±ε about a random overlap, ε from one ulp to 1e-6 δ_y;
//   - now and then a new maximum (plastic loading), and a step just past the old maximum, where the law switches from
//     its unloading curve back to loading.
// Continuity: every small step's (1e-10 δ_y <= |Δδ| <= 1e-6 δ_y: chattering, the step past the maximum) force change |ΔF| against
// max(K) |Δδ| (the stiffnesses the law reported at both ends): the worst ratio is printed (about 1 for a continuous
// law; a jump in the force would show as a ratio far above 1).
//   soak STEPS_PER_LAW [SEED]
// Prints one line per law and "soak: PASS" if no cycle's work exceeds 1e-9 relative and no state drifted.
#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <vector>

#include "epcontact/epcontact.h"

namespace {

constexpr int64_t contacts = 256;

struct Result {
    int64_t steps = 0, cycles = 0, drifted = 0, failed = 0;
    double worst_work = 0, worst_continuity = 0;
};

struct Block {
    const epc_law* law;
    int64_t slots;
    std::vector<double> scale, overlap, radius, state, force, stiffness;
    std::vector<double> last_overlap, last_force, last_stiffness;
    Result* r;
    bool started = false;

    Block(const epc_law* l, int64_t s, double reference, Result* result)
        : law(l), slots(s), scale(contacts), overlap(contacts), radius(contacts, 2.5e-3),
          state(static_cast<size_t>(contacts * std::max<int64_t>(s, 1)), 0.0), force(contacts), stiffness(contacts),
          last_overlap(contacts), last_force(contacts), last_stiffness(contacts), r(result) {
        for (int64_t i = 0; i < contacts; ++i) scale[i] = reference * (0.5 + 1.5 * i / contacts);
    }
    // One batch step: every contact to x (in units of its scale).
    void step(double x) {
        for (int64_t i = 0; i < contacts; ++i) overlap[i] = x * scale[i];
        epc_batch b;
        epc_batch_init(&b);
        b.count = contacts;
        b.overlap = overlap.data();
        b.effective_radius = radius.data();
        b.state = slots > 0 ? state.data() : nullptr;
        b.state_slot_stride = contacts;
        b.state_contact_stride = 1;
        b.force = force.data();
        b.stiffness = stiffness.data();
        if (epc_batch_update(law, &b) != EPC_OK) {
            if (r->failed++ == 0) std::fprintf(stderr, "soak: batch failed: %s\n", epc_last_error());
            return;
        }
        r->steps += contacts;
        for (int64_t i = 0; started && i < contacts; ++i) {
            const double dd = std::fabs(overlap[i] - last_overlap[i]), df = std::fabs(force[i] - last_force[i]);
            const double k = std::max(stiffness[i], last_stiffness[i]);
            // Only small steps (chattering, the step past the maximum): over a large one the secant of a curve may
            // rightly exceed both end slopes where the law changes branch; below 1e-10 δ_y the rounding of F (an ulp
            // or two) is larger than K |Δδ| itself.
            if (dd >= 1e-10 * scale[i] && dd <= 1e-6 * scale[i] && k > 0) r->worst_continuity = std::max(r->worst_continuity, df / (k * dd));
        }
        started = true;
        last_overlap = overlap, last_force = force, last_stiffness = stiffness;
    }
};

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: soak STEPS_PER_LAW [SEED]\n");
        return 2;
    }
    const double budget = std::atof(argv[1]);
    const unsigned seed = argc > 2 ? static_cast<unsigned>(std::atoi(argv[2])) : 1u;
    bool pass = true;
    std::printf("%-14s %14s %10s %8s %12s %12s\n", "law", "steps", "cycles", "drifted", "worst_work", "worst_jump");
    for (int32_t index = 0; index < epc_law_count(); ++index) {
        epc_law_info info{};
        info.struct_size = sizeof info;
        epc_law_info_get(index, &info);
        epc_law_config c;
        epc_law_config_init(&c);
        c.law = info.law;
        c.second_body = EPC_BODY_SPHERE;
        c.material1 = epc_material{210e9, 0.3, 1e9};
        c.material2 = epc_material{70e9, 0.33, 0.3e9};
        epc_law* law = nullptr;
        if (epc_law_create(&c, &law) != EPC_OK) {
            std::fprintf(stderr, "soak: %s: %s\n", info.name, epc_last_error());
            return 1;
        }
        int64_t slots = 0;
        epc_law_state_size(law, &slots);
        epc_law_scales s{};
        s.struct_size = sizeof s;
        epc_law_scales_get(law, 2.5e-3, &s);
        const double reference = s.yield_overlap > 0 ? s.yield_overlap : 1e-4 * 2.5e-3;
        const double top = 0.9 * s.max_overlap / (2 * reference); // the largest x any contact may reach
        Result r;
        Block b(law, slots, reference, &r);
        std::mt19937_64 rng(seed + 7919u * index);
        std::uniform_real_distribution<double> u(0, 1);
        double max = 0;
        while (r.steps < budget && r.failed == 0) {
            if (max == 0 || u(rng) < 0.02) { // a new maximum, approached in a few steps
                const double to = std::min(top, max + (1 + 10 * u(rng)) * (max == 0 ? 1 : u(rng)));
                for (int k = 1; k <= 8; ++k) b.step(max + (to - max) * k / 8);
                max = to;
            }
            // A closed cycle below the maximum, through the same overlaps down and up.
            const int points = 4 + static_cast<int>(60 * u(rng));
            const double low = max * (1.1 * u(rng) - 0.1);
            std::vector<double> xs(static_cast<size_t>(points));
            for (double& x : xs) x = low + (max - low) * u(rng);
            std::sort(xs.begin(), xs.end(), [](double a, double c) { return a > c; });
            xs.insert(xs.begin(), max);
            // The cycle twice: the state after the second must be the state after the first, bit for bit (the
            // first may change how a law stores its maximum, e.g. rathbone's switch to its unloading coefficients).
            std::vector<double> after_first;
            for (int round = 0; round < 2; ++round) {
                std::vector<std::vector<double>> down, up;
                for (double x : xs) b.step(x), down.push_back(b.force);
                for (auto it = xs.rbegin(); it != xs.rend(); ++it) b.step(*it), up.push_back(b.force);
                std::reverse(up.begin(), up.end());
                for (int64_t i = 0; i < contacts; ++i) {
                    double work = 0, scale = 0;
                    for (size_t k = 0; k + 1 < xs.size(); ++k) {
                        const double dd = (xs[k + 1] - xs[k]) * b.scale[i];
                        work += 0.5 * (down[k][i] + down[k + 1][i] - up[k][i] - up[k + 1][i]) * dd;
                        scale += 0.5 * std::fabs(down[k][i] + down[k + 1][i]) * std::fabs(dd);
                    }
                    if (scale > 0) r.worst_work = std::max(r.worst_work, std::fabs(work) / scale);
                }
                if (round == 0) after_first = b.state;
            }
            if (std::memcmp(after_first.data(), b.state.data(), after_first.size() * sizeof(double)) != 0) ++r.drifted;
            ++r.cycles;
            // Chattering about a random overlap below the maximum, then a step just past the maximum and back.
            const double at = max * u(rng), eps = reference * std::pow(10.0, -6 - 10 * u(rng)) / b.scale[0];
            for (int k = 0; k < 32; ++k) b.step(k % 2 ? at + eps : std::nextafter(at, 0.0));
            b.step(max);
            b.step(std::min(top, max * (1 + 1e-9)));
            max = std::min(top, max * (1 + 1e-9));
        }
        const bool ok = r.failed == 0 && r.drifted == 0 && r.worst_work <= 1e-9;
        pass = pass && ok;
        std::printf("%-14s %14" PRId64 " %10" PRId64 " %8" PRId64 " %12.3e %12.3e%s\n", info.name, r.steps, r.cycles,
                    r.drifted, r.worst_work, r.worst_continuity, ok ? "" : "  FAIL");
        std::fflush(stdout);
        epc_law_destroy(&law);
    }
    std::printf("soak: %s\n", pass ? "PASS" : "FAIL");
    return pass ? 0 : 1;
}
