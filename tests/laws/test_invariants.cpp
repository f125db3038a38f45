// What every law of the comparison set owes its host, checked for each law (and unloading option) on materials
// from stiff steel to E/σ_y = 10 and ν from 0 to 0.499, through the public C header only:
//   - an all-zero state is a fresh contact; bad states are rejected and leave the contact untouched;
//   - virgin loading is monotone, and the stiffness output is dF/dδ;
//   - every unloading curve lies below the virgin curve (so no unload–reload loop can create energy);
//   - the force is continuous at every branch switch (located to adjacent doubles by bisection);
//   - random closed cycles, walked in fine substeps, dissipate (work ≥ 0), also cycles closed at any mid point;
//   - the batch kernel gives bit-identical forces and states to the per-contact handle (the vector kernel on
//     jackson_green and kogut_etsion: forces within 1e-14 relative on the contact's scale, stiffnesses within the
//     looser bound of tests/support/vector_bound.hpp; their states, the largest overlap, stay bit for bit).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <ostream>
#include <random>
#include <string>
#include <vector>

#include "../support/vector_bound.hpp"
#include "law_reference.hpp"

namespace {

using namespace lawref;

struct LawCase {
    std::string name;
    int32_t law;
    std::vector<double> parameters;
    Pair pair;
    double radius; // R*
    bool cohesive = false;
};

// For test names and failure messages (GoogleTest would otherwise print the struct's bytes).
void PrintTo(const LawCase& c, std::ostream* os) { *os << c.name; }

std::vector<LawCase> cases() {
    const Pair steel = steel_on_flat();
    const Body soft_stiff{100e9, 0.499, 10e9}; // E/σ_y = 10, ν → 0.5
    const Body low_nu{100e9, 0.0, 1e9};
    const Body weak{100e9, 0.25, 1e6};         // E/σ_y = 10^5
    const Pair soft_flat{soft_stiff, true, {0, 0, 0}};
    const Pair low_nu_pair = identical(low_nu);
    const Pair dissimilar{weak, false, {100e12, 0.3, 1e9}};
    std::vector<LawCase> all;
    struct Variant {
        std::string name;
        int32_t law;
        std::vector<double> parameters;
    };
    const std::vector<Variant> variants = {
        {"jackson_green", EPC_LAW_JACKSON_GREEN, {}},
        {"jackson_green_ekk", EPC_LAW_JACKSON_GREEN, {1}},
        {"kogut_etsion", EPC_LAW_KOGUT_ETSION, {}},
        {"kogut_etsion_thornton", EPC_LAW_KOGUT_ETSION, {1}},
        {"brake", EPC_LAW_BRAKE, {}},
        {"walton_braun", EPC_LAW_WALTON_BRAUN, {0.0, 0.5}},
        {"luding", EPC_LAW_LUDING, {0.0, 3.0, 0.0, 0.002}},
        {"rathbone", EPC_LAW_RATHBONE, {}},
        {"fem_table", EPC_LAW_FEM_TABLE, {}},
        {"thornton", EPC_LAW_THORNTON, {}},
    };
    for (const Variant& v : variants) {
        all.push_back({v.name + "_steel_flat", v.law, v.parameters, steel, 5e-3});
        all.push_back({v.name + "_soft_nu0499_flat", v.law, v.parameters, soft_flat, 1e-3});
        all.push_back({v.name + "_nu0_identical", v.law, v.parameters, low_nu_pair, 2.5e-3});
        all.push_back({v.name + "_weak_dissimilar", v.law, v.parameters, dissimilar, 1e-4});
    }
    all.push_back({"luding_cohesive_steel_flat", EPC_LAW_LUDING, {0.0, 3.0, 0.4, 0.002}, steel, 5e-3, true});
    return all;
}

struct Invariants : ::testing::TestWithParam<LawCase> {
    LawPtr law;
    double R = 0, dref = 0, dtop = 0;
    int64_t state_size = 0;
    void SetUp() override {
        const LawCase& c = GetParam();
        law = make_law(c.law, c.pair, c.parameters);
        ASSERT_NE(law, nullptr);
        R = c.radius;
        // δ_y of the law; the linear laws have none (they report 0), so use the pair's δ_y for them too.
        dref = scales(law.get(), R).yield_overlap;
        if (dref == 0.0) dref = yield_overlap(effective_modulus(c.pair), yield_pressure(c.pair), R);
        ASSERT_GT(dref, 0.0);
        dtop = std::min(0.9 * R, 2000 * dref); // the largest overlap the walks reach
        ASSERT_EQ(epc_law_state_size(law.get(), &state_size), EPC_OK);
    }
    // Work ∫F dδ along a straight leg from `from` to `to`, in `n` trapezoid substeps (updates the contact).
    double leg(epc_contact* c, double from, double to, int n, double& f_prev, double* loading_work = nullptr) {
        double w = 0;
        for (int k = 1; k <= n; ++k) {
            const double d0 = from + (to - from) * (k - 1) / n, d1 = from + (to - from) * k / n;
            const double f = force_at(c, d1);
            const double dw = 0.5 * (f + f_prev) * (d1 - d0);
            w += dw;
            if (loading_work && dw > 0) *loading_work += dw;
            f_prev = f;
        }
        return w;
    }
};

}  // namespace

TEST_P(Invariants, ZeroStateIsAFreshContactAndBadStatesAreRejected) {
    auto c = make_contact(law.get(), R);
    const std::vector<double> fresh = get_state(law.get(), c.get());
    for (double v : fresh) EXPECT_EQ(v, 0.0);
    const Sample first = update(c.get(), 0.5 * dref);
    EXPECT_GT(first.force, 0.0);
    EXPECT_TRUE(first.branch == EPC_BRANCH_ELASTIC || first.branch == EPC_BRANCH_PLASTIC) << first.branch;
    EXPECT_EQ(get_state(law.get(), c.get())[0], 0.5 * dref); // the maximum overlap
    const std::vector<double> before = get_state(law.get(), c.get());
    for (double bad : {-1e-9, std::nan(""), HUGE_VAL}) {
        std::vector<double> s(static_cast<size_t>(state_size), bad);
        EXPECT_EQ(epc_contact_set_state(c.get(), s.data(), state_size), EPC_ERR_INVALID_STATE) << bad;
        EXPECT_NE(std::string(epc_last_error()).find("max_overlap_m"), std::string::npos) << epc_last_error();
        EXPECT_EQ(get_state(law.get(), c.get()), before);
    }
    // Reset is a fresh contact again.
    ASSERT_EQ(epc_contact_reset(c.get()), EPC_OK);
    EXPECT_EQ(update(c.get(), 0.25 * dref).force, virgin(law.get(), R, 0.25 * dref).force);
}

TEST_P(Invariants, VirginLoadingIsMonotoneAndStiffnessIsTheDerivative) {
    double previous = 0;
    const int n = 400;
    for (int i = 0; i <= n; ++i) {
        const double d = 1e-3 * dref * std::pow(dtop / (1e-3 * dref), double(i) / n);
        const Sample s = virgin(law.get(), R, d);
        ASSERT_TRUE(std::isfinite(s.force) && std::isfinite(s.stiffness) && std::isfinite(s.radius)) << d;
        EXPECT_GT(s.force, previous) << "δ/δ_y = " << d / dref;
        EXPECT_GT(s.stiffness, 0.0);
        EXPECT_GT(s.radius, 0.0);
        previous = s.force;
        // One-sided difference quotients (a crossing junction has a kink; the stiffness is one of its sides).
        const double h = 1e-6 * d;
        const double right = (virgin(law.get(), R, d + h).force - s.force) / h;
        const double left = (s.force - virgin(law.get(), R, d - h).force) / h;
        const double err = std::min(std::fabs(s.stiffness - right), std::fabs(s.stiffness - left));
        EXPECT_LE(err, 1e-4 * s.stiffness) << "δ/δ_y = " << d / dref << " S = " << s.stiffness << " right " << right;
    }
}

TEST_P(Invariants, UnloadingCurvesLieBelowTheVirginCurve) {
    // A geometric sweep, plus maxima where the fits switch or the Etsion exponent is corrected (1 < x < 1.205).
    std::vector<double> maxima = {1.05 * dref, 1.1 * dref, 1.2 * dref, 1.95 * dref, 2.2 * dref, 6.6 * dref,
                                  120 * dref, 150 * dref};
    for (int i = 0; i <= 12; ++i) maxima.push_back(0.3 * dref * std::pow(dtop / (0.3 * dref), i / 12.0));
    for (double dmax : maxima) {
        if (dmax > dtop) continue;
        auto c = make_contact(law.get(), R);
        const double fmax = force_at(c.get(), dmax);
        double previous = fmax;
        for (int k = 199; k >= 1; --k) {
            const double d = dmax * k / 200;
            const Sample u = update(c.get(), d);
            const double l = virgin(law.get(), R, d).force;
            EXPECT_LE(u.force, l + 1e-12 * fmax) << "δ_max/δ_y = " << dmax / dref << ", δ/δ_max = " << d / dmax;
            if (!GetParam().cohesive) {
                EXPECT_GE(u.force, 0.0);
                EXPECT_LE(u.force, previous + 1e-12 * fmax) << "unloading must not raise the force";
            }
            previous = u.force;
        }
    }
}

TEST_P(Invariants, ReloadingRetracesTheUnloadingCurveThenRejoinsTheVirginCurve) {
    if (GetParam().cohesive) GTEST_SKIP() << "the cohesive branch resets δ_max (LIGGGHTS): re-loading starts a new line";
    for (double frac : {0.01, 0.2, 0.7}) {
        const double dmax = frac * dtop;
        auto c = make_contact(law.get(), R);
        const double fmax = force_at(c.get(), dmax);
        std::vector<double> down;
        for (int k = 1; k <= 20; ++k) down.push_back(force_at(c.get(), dmax * (1 - 0.04 * k)));
        // Separation and back (to 0.1 δ_max), then up again through the same overlaps.
        force_at(c.get(), -0.01 * dmax);
        force_at(c.get(), 0.1 * dmax);
        for (int k = 20; k >= 1; --k) {
            const Sample s = update(c.get(), dmax * (1 - 0.04 * k));
            EXPECT_EQ(s.force, down[k - 1]) << "δ/δ_max = " << 1 - 0.04 * k;
        }
        EXPECT_LE(relative_jump(force_at(c.get(), std::nextafter(dmax, 0.0)), fmax), 1e-9);
        const Sample beyond = update(c.get(), 1.2 * dmax);
        EXPECT_EQ(beyond.force, virgin(law.get(), R, 1.2 * dmax).force);
        EXPECT_TRUE(beyond.branch == EPC_BRANCH_PLASTIC || beyond.branch == EPC_BRANCH_ELASTIC);
    }
}

TEST_P(Invariants, ForceIsContinuousAtEveryBranchSwitch) {
    // Turning points in units of δ_ref: through yield, the junctions of the fits, unloading to separation and back.
    const std::vector<double> path = {0, 1.7, 0.2, 2.5, 0, 8, 3, 12, 0.5, 150, 20, 400, 0, 600};
    auto c = make_contact(law.get(), R);
    auto scratch = make_contact(law.get(), R);
    double d_prev = 0;
    Sample s_prev;
    s_prev.branch = EPC_BRANCH_SEPARATED;
    int switches = 0;
    double path_force = 0;
    for (size_t p = 1; p < path.size(); ++p) {
        const double from = std::min(path[p - 1] * dref, dtop), to = std::min(path[p] * dref, dtop);
        for (int k = 1; k <= 100; ++k) {
            const double d = from + (to - from) * k / 100;
            const std::vector<double> state_before = get_state(law.get(), c.get());
            const Sample s = update(c.get(), d);
            path_force = std::max(path_force, std::fabs(s.force));
            if (s.branch != s_prev.branch && d != d_prev) {
                // Bisect between d_prev and d, each probe from the state before the step.
                double a = d_prev, b = d;
                int32_t branch_a = s_prev.branch;
                for (int it = 0; it < 200; ++it) {
                    const double mid = 0.5 * (a + b);
                    if (mid == a || mid == b) break;
                    set_state(scratch.get(), state_before);
                    if (update(scratch.get(), mid).branch == branch_a) a = mid; else b = mid;
                }
                set_state(scratch.get(), state_before);
                const double fa = update(scratch.get(), a).force;
                set_state(scratch.get(), state_before);
                const double fb = update(scratch.get(), b).force;
                // Floor: 10^-6 of the path's largest force, so that "0 versus 1e-12 N" at separation is no jump.
                const double scale = std::max({std::fabs(fa), std::fabs(fb), 1e-6 * path_force});
                EXPECT_LE(std::fabs(fa - fb) / scale, 1e-9)
                    << "branch " << branch_a << " -> " << s.branch << " at δ/δ_ref = " << a / dref;
                ++switches;
            }
            d_prev = d;
            s_prev = s;
        }
    }
    EXPECT_GE(switches, 4);
}

TEST_P(Invariants, RandomCyclesNeverCreateEnergy) {
    std::mt19937_64 rng(20240607);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int trial = 0; trial < 8; ++trial) {
        auto c = make_contact(law.get(), R);
        double d = 0, f = 0, loading = 0, total = 0;
        for (int l = 0; l < 16; ++l) {
            const double target = dtop * std::pow(u(rng), 3);
            total += leg(c.get(), d, target, 200, f, &loading);
            d = target;
        }
        total += leg(c.get(), d, 0.0, 400, f, &loading);
        EXPECT_GE(total, -1e-6 * loading) << "trial " << trial;
    }
}

TEST_P(Invariants, LoopsClosedAtAMidPointDissipate) {
    std::mt19937_64 rng(77);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int trial = 0; trial < 10; ++trial) {
        auto c = make_contact(law.get(), R);
        double f = 0, loading = 0;
        // Reach a random state: up, part way down.
        const double top = dtop * std::pow(u(rng), 2);
        leg(c.get(), 0, top, 200, f, &loading);
        const double mark = top * u(rng);
        leg(c.get(), top, mark, 200, f, &loading);
        // The loop: from the mark up past the old maximum (or not), and back to the mark.
        const double peak = mark + (dtop - mark) * u(rng);
        double cycle_loading = 0;
        double w = leg(c.get(), mark, peak, 300, f, &cycle_loading);
        w += leg(c.get(), peak, mark, 300, f, &cycle_loading);
        EXPECT_GE(w, -1e-6 * cycle_loading) << "trial " << trial << " mark/top " << mark / top << " peak/top " << peak / top;
    }
}

TEST_P(Invariants, BatchMatchesHandlesBitForBit) {
    const int n = 32;
    std::vector<double> radius(n), overlap(n), state(static_cast<size_t>(n * state_size), 0.0), force(n), stiffness(n);
    std::vector<int32_t> branch(n);
    std::vector<ContactPtr> handles;
    for (int i = 0; i < n; ++i) {
        radius[i] = R * (0.5 + i / double(n));
        handles.push_back(make_contact(law.get(), radius[i]));
    }
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    epc_batch b;
    ASSERT_EQ(epc_batch_init(&b), EPC_OK);
    b.count = n;
    b.overlap = overlap.data();
    b.effective_radius = radius.data();
    b.state = state.data();
    b.state_slot_stride = n;
    b.state_contact_stride = 1;
    b.force = force.data();
    b.stiffness = stiffness.data();
    b.branch = branch.data();
    // The default kernel is the vector one where the CPU has it: a bound for the laws whose fits it computes with
    // vector exp, log and pow, on each contact's largest |F| and |k| so far.
    const bool bounded = vector_bound::takes_vector_math(GetParam().law);
    std::vector<double> force_scale(n, 0.0), stiffness_scale(n, 0.0);
    for (int step = 0; step < 60; ++step) {
        for (int i = 0; i < n; ++i) overlap[i] = (u(rng) - 0.1) * 0.5 * dtop;
        ASSERT_EQ(epc_batch_update(law.get(), &b), EPC_OK) << epc_last_error();
        for (int i = 0; i < n; ++i) {
            const Sample s = update(handles[i].get(), overlap[i]);
            force_scale[i] = std::max(force_scale[i], std::fabs(s.force));
            stiffness_scale[i] = std::max(stiffness_scale[i], std::fabs(s.stiffness));
            if (bounded) {
                ASSERT_LE(vector_bound::difference(force[i], s.force, force_scale[i]), vector_bound::relative)
                    << "step " << step << ", contact " << i << ": force " << force[i] << " vs " << s.force;
                ASSERT_LE(vector_bound::difference(stiffness[i], s.stiffness, stiffness_scale[i]), vector_bound::stiffness_bound)
                    << "step " << step << ", contact " << i << ": stiffness " << stiffness[i] << " vs " << s.stiffness;
            } else {
                ASSERT_EQ(s.force, force[i]);
                ASSERT_EQ(s.stiffness, stiffness[i]);
            }
            ASSERT_EQ(s.branch, branch[i]);
            const std::vector<double> hs = get_state(law.get(), handles[i].get());
            for (int k = 0; k < state_size; ++k) ASSERT_EQ(hs[k], state[k * n + i]);
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Laws, Invariants, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<LawCase>& info) { return info.param.name; });
