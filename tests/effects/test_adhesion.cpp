// Adhesion (EPC_EFFECT_ADHESION) against independent references written here from the published forms, not from
// core/: JKR (Johnson, Kendall & Roberts 1971) in its parametric form F(a), δ(a) (inverted by bisection in the test),
// its pull-off force (3/2) π w R with w = 2Γ; the elastic sticking velocity and restitution from the energy JKR's
// hysteresis dissipates (Thornton & Ning 1998: e² = 1 − (V_s/V)²); for `thornton`, the pull-off force on the
// unloading radius R_p of Thornton's Eq. 3 and the quasi-static energy balance of an impact.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "effects_reference.hpp"

namespace {

constexpr double gamma_default = 0.5; // J/m², each surface: w = 1 J/m²

// A soft, sticky pair on a flat (a polymer-like powder): adhesion matters at these scales.
ref::Pair soft_pair() { return ref::Pair{1e8, 0.3, 3e6, true, 0, 0, 0}; }

// The 0.1.0 fields from ref::config, then the whole struct with the surface energy and the model (0: JKR).
epc_law_config adhesive_config(int32_t law, const ref::Pair& pair, double surface_energy, int32_t extra = 0,
                               int32_t model = 0) {
    epc_law_config c = ref::config(law, pair);
    c.struct_size = sizeof c;
    c.effects = EPC_EFFECT_ADHESION | extra;
    c.surface_energy = surface_energy;
    c.adhesion_model = model; // past the 0.1.0 struct that ref::config's epc_law_config_init wrote
    return c;
}

ref::LawPtr adhesive_law(int32_t law, const ref::Pair& pair, double surface_energy = gamma_default,
                         int32_t model = 0) {
    const epc_law_config c = adhesive_config(law, pair, surface_energy, 0, model);
    epc_law* handle = nullptr;
    EXPECT_EQ(epc_law_create(&c, &handle), EPC_OK) << epc_last_error();
    return ref::LawPtr(handle);
}

// JKR 1971 parametric form (Johnson 1985, Sect. 5.5) on curvature radius R, work of adhesion w.
struct Jkr {
    double E, w, R;
    double force(double a) const { return 4 * E * a * a * a / (3 * R) - std::sqrt(8 * M_PI * w * E * a * a * a); }
    double overlap(double a) const { return a * a / R - std::sqrt(2 * M_PI * w * a / E); }
    // Where dδ/da = 0: the end of the curve under overlap control, a³ = π w R²/(8E).
    double end_radius() const { return std::cbrt(M_PI * w * R * R / (8 * E)); }
    // The radius of the stable branch at overlap δ (δ ≥ δ(end)), by bisection: δ(a) increases beyond end_radius.
    double radius_at(double d) const {
        double lo = end_radius(), hi = std::max(2 * lo, std::sqrt(std::fabs(d) * R) * 4 + lo);
        while (overlap(hi) < d) hi *= 2;
        for (int k = 0; k < 200; ++k) {
            const double mid = 0.5 * (lo + hi);
            (overlap(mid) < d ? lo : hi) = mid;
        }
        return 0.5 * (lo + hi);
    }
    double force_at(double d) const { return force(radius_at(d)); }
    double pull_off() const { return 1.5 * M_PI * w * R; }
};

double update_force(epc_contact* c, double overlap) {
    double f = 0;
    EXPECT_EQ(epc_contact_update(c, overlap, &f, nullptr, nullptr), EPC_OK) << epc_last_error();
    return f;
}

}  // namespace

TEST(Adhesion, ElasticForceOverlapIsJkrToOneInTenBillion) {
    const ref::Pair pair = soft_pair();
    const double R = 20e-6;
    const Jkr jkr{pair.effective_modulus(), 2 * gamma_default, R};
    auto law = adhesive_law(EPC_LAW_HERTZ, pair);
    auto contact = ref::make_contact(law.get(), R);
    // Load to a positive overlap, then walk the stable branch down towards its end, by contact radius. Near the end
    // dδ/da → 0, so an overlap fixes a only to √ε there (the problem's conditioning): the walk stops at 1.001 a_end,
    // and the end itself is checked by the next test.
    const double a_end = jkr.end_radius(), a_top = 0.2 * R; // δ ≈ 0.04 R at the top
    for (int k = 0; k <= 200; ++k) {
        const double a = a_top - (a_top - a_end * (1 + 1e-3)) * k / 200.0;
        const double d = jkr.overlap(a);
        double f = 0, stiffness = 0, radius = 0;
        ASSERT_EQ(epc_contact_update(contact.get(), d, &f, &stiffness, &radius), EPC_OK) << epc_last_error();
        EXPECT_NEAR(f, jkr.force(a), 1e-10 * std::max(std::fabs(jkr.force(a)), jkr.pull_off())) << "a = " << a;
        EXPECT_NEAR(radius, a, 1e-10 * a) << "a = " << a;
        if (k < 150) {
            // The tangent against a centred difference of the parametric form.
            const double h = 1e-6 * a;
            const double slope = (jkr.force(a + h) - jkr.force(a - h)) / (jkr.overlap(a + h) - jkr.overlap(a - h));
            EXPECT_NEAR(stiffness, slope, 1e-5 * std::fabs(slope) + 1e-6 * jkr.pull_off() / R) << "a = " << a;
        }
    }
}

TEST(Adhesion, PullOffIsThreeHalvesPiWRAndTheContactEndsAtTheClosedFormOverlap) {
    const ref::Pair pair = soft_pair();
    for (double R : {1e-6, 50e-6, 2e-3}) {
        for (double gamma : {0.02, 0.5, 3.0}) {
            const double E = pair.effective_modulus(), w = 2 * gamma;
            auto law = adhesive_law(EPC_LAW_HERTZ, pair, gamma);
            auto contact = ref::make_contact(law.get(), R);
            // The largest pull, under load control: a³ = 9π w R²/(8E*) (JKR 1971).
            const Jkr jkr{E, w, R};
            const double a_c = std::cbrt(9 * M_PI * w * R * R / (8 * E));
            update_force(contact.get(), 0.01 * R);
            EXPECT_NEAR(update_force(contact.get(), jkr.overlap(a_c)), -1.5 * M_PI * w * R, 1e-10 * 1.5 * M_PI * w * R)
                << "R = " << R << ", gamma = " << gamma;
            // The end of the curve: δ_f = −(3/4)(π² w² R/E*²)^{1/3}, where F = −(5/6) π w R.
            const double d_f = -0.75 * std::cbrt(M_PI * M_PI * w * w * R / (E * E));
            EXPECT_NEAR(update_force(contact.get(), d_f * (1 - 1e-9)), -5.0 / 6.0 * M_PI * w * R,
                        1e-4 * M_PI * w * R);
            int32_t branch = -1;
            ASSERT_EQ(epc_contact_branch(contact.get(), &branch), EPC_OK);
            EXPECT_EQ(branch, EPC_BRANCH_ELASTIC);
            EXPECT_EQ(update_force(contact.get(), d_f * (1 + 1e-6)), 0.0);
            ASSERT_EQ(epc_contact_branch(contact.get(), &branch), EPC_OK);
            EXPECT_EQ(branch, EPC_BRANCH_SEPARATED);
            // Approaching again: no force at a distance; contact forms at δ = 0 with F = −(4/3) π w R (a³ = 9πwR²/(2E)).
            EXPECT_EQ(update_force(contact.get(), 0.5 * d_f), 0.0);
            EXPECT_NEAR(update_force(contact.get(), 0.0), -4.0 / 3.0 * M_PI * w * R, 1e-10 * M_PI * w * R);
        }
    }
}

TEST(Adhesion, DissimilarSpheresUseTheEffectiveModulusAndRadius) {
    const ref::Pair pair{1e8, 0.3, 3e6, false, 3e8, 0.25, 5e6};
    const double R = 1.0 / (1.0 / 10e-6 + 1.0 / 30e-6);
    const Jkr jkr{pair.effective_modulus(), 2 * 0.1, R};
    epc_law_config c = adhesive_config(EPC_LAW_HERTZ, pair, 0.1);
    epc_law* raw = nullptr;
    ASSERT_EQ(epc_law_create(&c, &raw), EPC_OK) << epc_last_error();
    ref::LawPtr law(raw);
    auto contact = ref::make_contact(law.get(), R);
    for (double d : {2e-7, 5e-8, 0.0, -1e-8}) {
        const double expected = jkr.force_at(d);
        EXPECT_NEAR(update_force(contact.get(), d), expected, 1e-9 * jkr.pull_off()) << d;
    }
}

// Elastic JKR impact: approach from δ = 0 and separation at δ_f dissipate W = −∫_{δ_f}^{0} F dδ (the loading and
// unloading curves coincide for δ > 0). Sticking velocity ½ m* V_s² = W, restitution e² = 1 − (V_s/V)².
// The energy an elastic JKR contact keeps on the way out, W = −∫ F dδ from δ = 0 down to the end of the curve: the
// impact's sticking velocity is V_s = √(2W/m*) (Thornton & Ning 1998). Simpson's rule over the contact radius.
namespace {
double jkr_cycle_work(const Jkr& jkr) {
    const double a0 = jkr.radius_at(0.0), a_f = jkr.end_radius();
    const int n = 20000;
    double work = 0;
    for (int k = 0; k <= n; ++k) {
        const double a = a_f + (a0 - a_f) * k / n, h = 1e-7 * a;
        const double dd_da = (jkr.overlap(a + h) - jkr.overlap(a - h)) / (2 * h);
        work -= (k == 0 || k == n ? 1 : (k % 2 ? 4 : 2)) * jkr.force(a) * dd_da;
    }
    return work * (a0 - a_f) / n / 3;
}
}  // namespace

TEST(Adhesion, ElasticStickingVelocityAndRestitutionMatchTheEnergyOfTheJkrCycle) {
    const ref::Pair pair = soft_pair();
    const double R = 10e-6, mass = 1000 * 4.0 / 3.0 * M_PI * R * R * R;
    const Jkr jkr{pair.effective_modulus(), 2 * gamma_default, R};
    const double v_stick = std::sqrt(2 * jkr_cycle_work(jkr) / mass);
    auto law = adhesive_law(EPC_LAW_HERTZ, pair);
    for (double ratio : {1.1, 1.5, 3.0, 10.0}) {
        epc_impact_result r{};
        r.struct_size = sizeof r;
        ASSERT_EQ(epc_normal_impact(law.get(), R, mass, ratio * v_stick, 0.0, &r), EPC_OK) << epc_last_error();
        EXPECT_NEAR(r.restitution, std::sqrt(1 - 1 / (ratio * ratio)), 2e-3) << "V/V_s = " << ratio;
    }
    for (double ratio : {0.3, 0.9}) {
        epc_impact_result r{};
        r.struct_size = sizeof r;
        ASSERT_EQ(epc_normal_impact(law.get(), R, mass, ratio * v_stick, 0.0, &r), EPC_OK) << epc_last_error();
        EXPECT_EQ(r.restitution, 0.0) << "V/V_s = " << ratio << ": stuck";
    }
}

// Far below the sticking velocity the bodies fall into the adhesive well with a speed many times their impact speed,
// and the force jumps where the contact forms (by −(4/3) π w R* for JKR, −2π w R* for DMT): an impact at
// V/V_s = 10⁻³ must stick like one at 0.9, and one just above V_s must keep e² = 1 − (V_s/V)².
TEST(Adhesion, ImpactsFarBelowTheStickingVelocityStickAndJustAboveItKeepTheJkrRestitution) {
    const ref::Pair pair = soft_pair();
    const double R = 10e-6, mass = 1000 * 4.0 / 3.0 * M_PI * R * R * R;
    const double v_stick = std::sqrt(2 * jkr_cycle_work(Jkr{pair.effective_modulus(), 2 * gamma_default, R}) / mass);
    auto law = adhesive_law(EPC_LAW_HERTZ, pair);
    for (double ratio : {1e-3, 1e-2, 0.1, 0.5}) {
        epc_impact_result r{};
        r.struct_size = sizeof r;
        ASSERT_EQ(epc_normal_impact(law.get(), R, mass, ratio * v_stick, 0.0, &r), EPC_OK) << epc_last_error();
        EXPECT_EQ(r.restitution, 0.0) << "V/V_s = " << ratio << ": stuck";
    }
    for (double ratio : {1.02, 1.05}) {
        epc_impact_result r{};
        r.struct_size = sizeof r;
        ASSERT_EQ(epc_normal_impact(law.get(), R, mass, ratio * v_stick, 0.0, &r), EPC_OK) << epc_last_error();
        EXPECT_NEAR(r.restitution, std::sqrt(1 - 1 / (ratio * ratio)), 2e-3) << "V/V_s = " << ratio;
    }
}

// The case a fuzzed sequence found: a light sphere (m* = 1.36e-9 kg, R* = 4.6 cm, E = 5.2 MPa) at 2.7 cm/s on a rigid
// flat with Γ = 0.126 J/m², a hundredth of its JKR sticking velocity. With DMT it rebounded with e = 1.52; an elastic
// DMT contact is conservative (Hertz plus a constant pull while the bodies touch: the pull's work on the way in is
// returned on the way out), so e = 1. With JKR it sticks.
TEST(Adhesion, ALightSlowSphereReboundsWithEOneUnderDmtAndSticksUnderJkr) {
    const ref::Pair found{5164210.6713943304, 0.42567811591755389, 6210.7353929557685, true, 0, 0, 0};
    const double gamma = 0.12643036137424715, R = 0.046111206479886709, mass = 1.3595864642374376e-09;
    const double v = 0.026849735950212894;
    ASSERT_LT(v, 1e-2 * std::sqrt(2 * jkr_cycle_work(Jkr{found.effective_modulus(), 2 * gamma, R}) / mass));
    epc_impact_result r{};
    r.struct_size = sizeof r;
    auto dmt = adhesive_law(EPC_LAW_HERTZ, found, gamma, EPC_ADHESION_DMT);
    ASSERT_EQ(epc_normal_impact(dmt.get(), R, mass, v, 0.0, &r), EPC_OK) << epc_last_error();
    EXPECT_NEAR(r.restitution, 1.0, 1e-3);
    auto jkr = adhesive_law(EPC_LAW_HERTZ, found, gamma, EPC_ADHESION_JKR);
    ASSERT_EQ(epc_normal_impact(jkr.get(), R, mass, v, 0.0, &r), EPC_OK) << epc_last_error();
    EXPECT_EQ(r.restitution, 0.0);
}

// Thornton with adhesion: after a plastic maximum the contact unloads along JKR on Thornton's R_p (Eq. 3:
// R_p = R* F_Hertz(δ_m)/F_m), so its largest pull is (3/2) π w R_p, growing with the maximum load.
TEST(Adhesion, ThorntonPullOffGrowsWithTheMaximumLoadAsThreeHalvesPiWRp) {
    const ref::Pair pair = soft_pair();
    const double R = 20e-6, E = pair.effective_modulus(), py = pair.yield_pressure(), w = 2 * gamma_default;
    const double dy = ref::yield_overlap(E, py, R);
    auto law = adhesive_law(EPC_LAW_THORNTON, pair);
    double previous = 0;
    for (double x : {3.0, 10.0, 40.0}) {
        auto contact = ref::make_contact(law.get(), R);
        const double dmax = x * dy;
        const double fmax = ref::thornton_loading(E, py, R, dmax);
        const double rp = R * ref::hertz_force(E, R, dmax) / fmax;
        update_force(contact.get(), dmax);
        // Scan the unloading branch by its own parametric form on R_p from the residual overlap.
        const Jkr jkr{E, w, rp};
        const double residual = ref::thornton_residual_overlap(E, R, dmax, fmax);
        const double a_c = std::cbrt(9 * M_PI * w * rp * rp / (8 * E));
        const double pull = update_force(contact.get(), residual + jkr.overlap(a_c));
        EXPECT_NEAR(pull, -1.5 * M_PI * w * rp, 1e-9 * 1.5 * M_PI * w * rp) << "x = " << x;
        EXPECT_GT(-pull, previous);
        previous = -pull;
        // And the whole branch below the maximum (a_m = √(R* δ_m)), down to its end.
        const double a_m = std::sqrt(R * dmax);
        for (double a : {0.95 * a_m, 0.6 * a_m, 0.3 * a_m, 0.1 * a_m, 0.7 * a_c, jkr.end_radius() * 1.0001})
            if (a > jkr.end_radius())
                EXPECT_NEAR(update_force(contact.get(), residual + jkr.overlap(a)), jkr.force(a),
                            1e-9 * std::max(std::fabs(jkr.force(a)), jkr.pull_off()))
                    << "x = " << x << ", a/a_m = " << a / a_m;
        EXPECT_EQ(update_force(contact.get(), residual + jkr.overlap(jkr.end_radius()) - 1e-6 * dy), 0.0);
    }
}

// A thornton impact beyond yield: quasi-static energy balance along the adhesive curves (docs/physics.md), computed
// here from the parametric JKR: e² = W_returned / W_in. The work in is the law's own loading work plus the energy of
// the JKR correction of the curve through the maximum, Φ(u_m; R_p) − Φ(0; R*), with u_m = a_m²/R_p and
// Φ(u; R) = ∫_{δ_f}^{u} (F_JKR − F_Hertz) du (Simpson on the parametric curve minus Hertz's (8/15) E* √R u^{5/2});
// the work returned is the JKR curve on R_p from the maximum to its end.
TEST(Adhesion, ThorntonImpactRestitutionMatchesTheEnergyBalanceOfItsCurves) {
    const ref::Pair pair = soft_pair();
    const double R = 20e-6, mass = 1000 * 4.0 / 3.0 * M_PI * R * R * R, gamma = 0.02;
    const double E = pair.effective_modulus(), py = pair.yield_pressure(), w = 2 * gamma;
    const double dy = ref::yield_overlap(E, py, R);
    const int n = 4000;
    // ∫ F_JKR dδ along the curve on radius `rp` from its end a_f to a (Simpson in a, dδ/da of the parametric form).
    auto jkr_work = [&](const Jkr& j, double a) {
        const double a_f = j.end_radius();
        double sum = 0;
        for (int k = 0; k <= n; ++k) {
            const double x = a_f + (a - a_f) * k / n;
            const double dd_da = 2 * x / j.R - 0.5 * std::sqrt(2 * M_PI * j.w / (j.E * x));
            sum += (k == 0 || k == n ? 1 : (k % 2 ? 4 : 2)) * j.force(x) * dd_da;
        }
        return sum * (a - a_f) / n / 3;
    };
    auto energy = [&](double rp, double u) {
        const Jkr j{E, w, rp};
        return jkr_work(j, j.radius_at(u)) - (u > 0 ? 8.0 / 15.0 * E * std::sqrt(rp) * std::pow(u, 2.5) : 0.0);
    };
    auto law = adhesive_law(EPC_LAW_THORNTON, pair, gamma);
    for (double x : {5.0, 20.0}) {
        const double dmax = x * dy;
        double law_work = 0;  // Thornton's own loading work, Simpson
        for (int k = 0; k <= n; ++k)
            law_work += (k == 0 || k == n ? 1 : (k % 2 ? 4 : 2)) * ref::thornton_loading(E, py, R, dmax * k / n);
        law_work *= dmax / n / 3;
        const double fmax = ref::thornton_loading(E, py, R, dmax), rp = R * ref::hertz_force(E, R, dmax) / fmax;
        // The JKR contact at the maximum sits at the Hertz overlap u_m = a_m²/R_p = R* δ_m/R_p of that curve.
        const double u_m = R * dmax / rp;
        const double w_in = law_work + energy(rp, u_m) - energy(R, 0.0);
        const Jkr unload{E, w, rp};
        const double w_out = jkr_work(unload, unload.radius_at(u_m));
        const double v = std::sqrt(2 * w_in / mass);
        epc_impact_result r{};
        r.struct_size = sizeof r;
        ASSERT_EQ(epc_normal_impact(law.get(), R, mass, v, 0.0, &r), EPC_OK) << epc_last_error();
        EXPECT_NEAR(r.max_overlap, dmax, 2e-3 * dmax) << "x = " << x;
        EXPECT_NEAR(r.restitution, std::sqrt(w_out / w_in), 3e-3) << "x = " << x;
    }
}

// Every law: closed load–unload–separation–reload cycles never create energy (∮ F dδ ≥ 0), with adhesion on.
TEST(Adhesion, ClosedCyclesDissipateForEveryLaw) {
    const ref::Pair pair = soft_pair();
    const double R = 20e-6;
    for (int32_t id = 1; id <= 9; ++id) {
        auto law = adhesive_law(id, pair);
        epc_law_scales s{};
        s.struct_size = sizeof s;
        ASSERT_EQ(epc_law_scales_get(law.get(), R, &s), EPC_OK);
        const double dy = s.yield_overlap > 0 ? s.yield_overlap : 1e-3 * R;
        auto contact = ref::make_contact(law.get(), R);
        // Turning points (multiples of δ_y): each cycle goes down to a clear separation and back.
        const std::vector<double> turns{0, 4, -3, 12, -5, 12, 30, -8, 30, 0.5, 30, -10};
        double previous = 0, f_previous = update_force(contact.get(), 0.0), loop_work = 0;
        for (size_t k = 1; k < turns.size(); ++k) {
            const int n = 3000;
            for (int i = 1; i <= n; ++i) {
                const double d = (turns[k - 1] + (turns[k] - turns[k - 1]) * i / n) * dy;
                const double f = update_force(contact.get(), d);
                loop_work += 0.5 * (f + f_previous) * (d - previous);  // work done on the contact
                previous = d;
                f_previous = f;
            }
        }
        // The path ends separated (F = 0), so closing it back to δ = 0 adds no work: the net work is what the
        // cycles dissipated.
        EXPECT_EQ(f_previous, 0.0) << "law " << id;
        EXPECT_GE(loop_work, -1e-9 * std::fabs(s.yield_force) * dy) << "law " << id;
    }
}

// Materials from very soft to stiff, each with its particle radius and density (energy tests below). The first is the
// very soft sphere on which walton_braun's impact used to gain energy (E = 1e5 Pa, R* = 1 mm).
struct EnergyCase {
    const char* name;
    ref::Pair pair;
    double radius, density;
};
std::vector<EnergyCase> energy_cases() {
    return {{"very soft", ref::Pair{1e5, 0.3, 143, true, 0, 0, 0}, 1e-3, 1000},
            {"polymer", ref::Pair{1e8, 0.3, 3e6, true, 0, 0, 0}, 20e-6, 1000},
            {"aluminium", ref::Pair{70e9, 0.33, 1e8, true, 0, 0, 0}, 1e-3, 2700},
            {"steel", ref::Pair{210e9, 0.3, 1e9, true, 0, 0, 0}, 1e-3, 7800}};
}
// Γ from barely adhesive to sticking (the first is the walton_braun finding's 1.5e-5 J/m²).
const std::vector<double> energy_gammas{1.5e-5, 1e-2, 0.5, 3.0};

// δ_s = (2π w/E*)^{2/3} R^{1/3}, the overlap scale of JKR (Johnson 1985, Sect. 5.5, in the units a_s³ = 2πwR²/E*).
double jkr_scale(double E, double w, double R) { return std::cbrt(std::pow(2 * M_PI * w / E, 2) * R); }
// The energy an elastic JKR contact dissipates between forming at δ = 0 and snapping off at δ_f,
// W = −∫_{δ_f}^{0} F dδ = π w R δ_s (3/5 + (2/5) 4^{−4/3}): written here from the parametric form,
// ∫F dδ = π w R δ_s ∫((8/3)t⁶ − 4t³)(4t³ − 1) dt from t = 4^{−1/3} to 1.
double jkr_formation_energy(double E, double w, double R) {
    return M_PI * w * R * jkr_scale(E, w, R) * (0.6 + 0.4 * std::pow(4.0, -4.0 / 3.0));
}

// A load to dmax, then an unload and pull-off until the contact has separated, with the adhesive law and the bare
// law on the same overlaps: the work done on each contact (trapezoid rule). The step keeps the change of the
// adhesive part of the force (adhesive minus bare) within 1e-3 π w R* a step by its tangent (which grows without
// bound at the snap-off), never below ds/2000 nor above dmax/20000, starts at 1e-9 ds at the first touch and after
// the turn, and grows by at most 2 % a step.
struct CycleWork {
    double adhesive = 0, bare = 0;
    bool separated = false;
};
CycleWork cycle_work(const epc_law* sticky, const epc_law* bare, double R, double dmax, double ds, double w) {
    auto a = ref::make_contact(sticky, R), b = ref::make_contact(bare, R);
    CycleWork out;
    double d = -1e-6 * ds, fa = 0, fb = 0, ka = 0, kb = 0, h = 1e-9 * ds;
    auto at = [&](double overlap, double& f, double& k, epc_contact* c) {
        EXPECT_EQ(epc_contact_update(c, overlap, &f, &k, nullptr), EPC_OK) << epc_last_error();
    };
    at(d, fa, ka, a.get());
    at(d, fb, kb, b.get());
    const double coarse = dmax / 20000, fine = ds / 2000, change = 1e-3 * M_PI * w * R;
    auto advance = [&](double next) {
        double ga, gb;
        at(next, ga, ka, a.get());
        at(next, gb, kb, b.get());
        out.adhesive += 0.5 * (fa + ga) * (next - d);
        out.bare += 0.5 * (fb + gb) * (next - d);
        d = next, fa = ga, fb = gb;
        const double rate = std::fabs(ka - kb);
        const double wanted = rate > 0 ? change / rate : coarse;
        h = std::fmin(1.02 * h, std::fmin(std::fmax(wanted, fine), std::fmax(fine, coarse)));
    };
    while (d < dmax) advance(std::fmin(dmax, d + h));
    h = 1e-9 * ds;
    for (int k = 0; k < 10000000 && d > -R; ++k) {
        advance(d - h);
        int32_t branch = -1;
        EXPECT_EQ(epc_contact_branch(a.get(), &branch), EPC_OK);
        if (branch == EPC_BRANCH_SEPARATED && fa == 0.0 && fb == 0.0) {
            out.separated = true;
            break;
        }
    }
    return out;
}

// Energy, every law: on a closed load–unload–pull-off cycle the adhesion adds exactly the JKR formation energy to
// the law's own dissipation for every law that first loads elastically (Hertz below yield), and nothing for the
// linear laws (walton_braun, luding: their curve at first touch has a vanishing radius, R_p = R* F_Hertz/F_law → 0),
// for soft to stiff materials and Γ from barely adhesive to sticking (quadrature to 1 % of the formation energy). The cycle loads to 30 max(δ_y, δ_s) (at most R*/20).
TEST(Adhesion, ClosedCycleAddsTheJkrFormationEnergyToTheLawsDissipationForEveryLaw) {
    int checked = 0;
    for (const EnergyCase& m : energy_cases())
        for (double gamma : energy_gammas) {
            const double E = m.pair.effective_modulus(), w = 2 * gamma, R = m.radius;
            const double ds = jkr_scale(E, w, R);
            if (ds > 1e-3 * R) continue; // a contact as wide as the sphere: beyond what JKR describes
            const double formation = jkr_formation_energy(E, w, R);
            for (int32_t id = 1; id <= 9; ++id) {
                auto sticky = adhesive_law(id, m.pair, gamma);
                auto bare = ref::make_law(id, m.pair);
                epc_law_scales s{};
                s.struct_size = sizeof s;
                ASSERT_EQ(epc_law_scales_get(sticky.get(), R, &s), EPC_OK);
                const double dmax = std::fmin(30 * std::fmax(s.yield_overlap, ds), 0.05 * R);
                const CycleWork c = cycle_work(sticky.get(), bare.get(), R, dmax, ds, w);
                const std::string where = std::string(m.name) + ", gamma " + std::to_string(gamma) + ", law " +
                                          std::to_string(id);
                ASSERT_TRUE(c.separated) << where;
                const double added = c.adhesive - c.bare;
                const bool linear = id == EPC_LAW_WALTON_BRAUN || id == EPC_LAW_LUDING;
                EXPECT_NEAR(added, linear ? 0.0 : formation, 1e-2 * formation + 1e-9 * std::fabs(c.bare)) << where;
                EXPECT_GE(c.adhesive, 0.0) << where;
                ++checked;
            }
        }
    EXPECT_EQ(checked, 9 * 10); // 16 pairs, 6 with δ_s > 1e-3 R* left out
}

// Energy in impacts, every law: e ≤ 1 (to the 1e-3 of the velocity Verlet integration at its automatic step) for
// soft to stiff materials, Γ from barely adhesive to sticking and impacts to about 3 and 30 max(δ_y, δ_s); the
// linear laws rebound at their bare restitution without adhesion at any speed (Walton & Braun 1986; Luding 2008),
// and adhesion only takes energy: e ≤ e_bare (+1e-3).
TEST(Adhesion, ImpactsNeverGainEnergyForEveryLaw) {
    int checked = 0;
    for (const EnergyCase& m : energy_cases())
        for (double gamma : energy_gammas) {
            const double E = m.pair.effective_modulus(), w = 2 * gamma, R = m.radius;
            const double ds = jkr_scale(E, w, R);
            if (ds > 1e-3 * R) continue;
            const double mass = m.density * 4.0 / 3.0 * M_PI * R * R * R;
            for (int32_t id = 1; id <= 9; ++id) {
                auto sticky = adhesive_law(id, m.pair, gamma);
                auto bare = ref::make_law(id, m.pair);
                epc_law_scales s{};
                s.struct_size = sizeof s;
                ASSERT_EQ(epc_law_scales_get(sticky.get(), R, &s), EPC_OK);
                for (double depth : {3.0, 30.0}) {
                    // The speed whose Hertz energy (8/15) E* √R* δ^{5/2} reaches δ = depth max(δ_y, δ_s).
                    const double target = std::fmin(depth * std::fmax(s.yield_overlap, ds), 0.05 * R);
                    const double v = std::sqrt(2 * (8.0 / 15.0) * E * std::sqrt(R) * std::pow(target, 2.5) / mass);
                    epc_impact_result r{}, r0{};
                    r.struct_size = r0.struct_size = sizeof r;
                    const std::string where = std::string(m.name) + ", gamma " + std::to_string(gamma) + ", law " +
                                              std::to_string(id) + ", v " + std::to_string(v);
                    ASSERT_EQ(epc_normal_impact(sticky.get(), R, mass, v, 0.0, &r), EPC_OK) << where << epc_last_error();
                    ASSERT_EQ(epc_normal_impact(bare.get(), R, mass, v, 0.0, &r0), EPC_OK) << where << epc_last_error();
                    EXPECT_GE(r.restitution, 0.0) << where;
                    EXPECT_LE(r.restitution, 1.0 + 1e-3) << where;
                    if (id == EPC_LAW_WALTON_BRAUN || id == EPC_LAW_LUDING)
                        EXPECT_LE(r.restitution, r0.restitution + 1e-3) << where;
                    ++checked;
                }
            }
        }
    EXPECT_EQ(checked, 9 * 10 * 2);
}

// The finding itself: walton_braun on the very soft sphere (E = 1e5 Pa, σ_y = 143 Pa, R* = 1 mm, m* = 1 g,
// Γ = 1.5e-5 J/m², 1 mm/s) rebounded with e = 1.56; its bare restitution is the law's e = √(2/3) at any speed.
TEST(Adhesion, WaltonBraunOnAVerySoftSphereReboundsBelowItsBareRestitution) {
    const ref::Pair pair{1e5, 0.3, 143, true, 0, 0, 0};
    auto law = adhesive_law(EPC_LAW_WALTON_BRAUN, pair, 1.5e-5);
    epc_impact_result r{};
    r.struct_size = sizeof r;
    ASSERT_EQ(epc_normal_impact(law.get(), 1e-3, 1e-3, 1e-3, 0.0, &r), EPC_OK) << epc_last_error();
    EXPECT_GT(r.restitution, 0.5); // it rebounds: the adhesive work is a small part of the impact energy
    EXPECT_LE(r.restitution, std::sqrt(2.0 / 3.0) + 1e-3);
}

// The elastic limit is JKR for every law whose elastic branch is Hertz: loaded below yield (0.3 δ_y), every law's contact pulls at
// most −(3/2) π w R* = −3πΓR* at JKR's a³ = 9π w R*²/(8E*) (JKR 1971), and ends at δ_f with −(5/6) π w R*.
TEST(Adhesion, BelowYieldEveryLawIsJkr) {
    const ref::Pair pair = ref::steel_on_flat();  // δ_y ≫ δ_s: the JKR curve lies below yield
    const double R = 1e-3, E = pair.effective_modulus();
    for (double gamma : {1e-3, 0.05}) {
        const double w = 2 * gamma;
        const Jkr jkr{E, w, R};
        const double a_c = std::cbrt(9 * M_PI * w * R * R / (8 * E));
        const double d_f = -0.75 * std::cbrt(M_PI * M_PI * w * w * R / (E * E));
        for (int32_t id : {EPC_LAW_HERTZ, EPC_LAW_THORNTON, EPC_LAW_RATHBONE, EPC_LAW_JACKSON_GREEN, EPC_LAW_BRAKE,
                           EPC_LAW_KOGUT_ETSION, EPC_LAW_FEM_TABLE}) {
            // rathbone and fem_table with calibration 1, whose elastic branch is Hertz: their newest calibrations
            // follow the FEM's finite sphere below yield, stiffer than Hertz by a term in a/R (docs/physics.md).
            epc_law_config c = adhesive_config(id, pair, gamma);
            if (id == EPC_LAW_RATHBONE || id == EPC_LAW_FEM_TABLE)
                ASSERT_EQ(epc_law_config_set_parameter(&c, "calibration", 1.0), EPC_OK) << epc_last_error();
            epc_law* handle = nullptr;
            ASSERT_EQ(epc_law_create(&c, &handle), EPC_OK) << epc_last_error();
            const ref::LawPtr law(handle);
            epc_law_scales s{};
            s.struct_size = sizeof s;
            ASSERT_EQ(epc_law_scales_get(law.get(), R, &s), EPC_OK);
            const double dy = id == EPC_LAW_HERTZ ? 1e3 * jkr_scale(E, w, R) : s.yield_overlap; // hertz: no yield
            ASSERT_GT(dy, 10 * jkr_scale(E, w, R)) << id; // the JKR curve lies below yield
            auto contact = ref::make_contact(law.get(), R);
            for (double d = 0; d <= 0.3 * dy; d += 0.01 * dy)
                EXPECT_NEAR(update_force(contact.get(), d), jkr.force_at(d), 1e-9 * jkr.pull_off() + 1e-9 * std::fabs(jkr.force_at(d)))
                    << "law " << id << ", d = " << d;
            EXPECT_NEAR(update_force(contact.get(), jkr.overlap(a_c)), -1.5 * M_PI * w * R, 1e-9 * M_PI * w * R)
                << "law " << id;
            EXPECT_NEAR(update_force(contact.get(), d_f * (1 - 1e-9)), -5.0 / 6.0 * M_PI * w * R, 1e-4 * M_PI * w * R)
                << "law " << id;
            EXPECT_EQ(update_force(contact.get(), d_f * (1 + 1e-6)), 0.0) << "law " << id;
        }
    }
}

TEST(Adhesion, BadSurfaceEnergyIsRefusedWithItsValue) {
    for (double bad : {-1.0, 0.0, double(NAN), double(INFINITY), 1e4}) {
        epc_law_config c = adhesive_config(EPC_LAW_THORNTON, soft_pair(), bad);
        epc_law* raw = reinterpret_cast<epc_law*>(&c);
        EXPECT_EQ(epc_law_create(&c, &raw), EPC_ERR_INVALID_ARGUMENT) << bad;
        EXPECT_EQ(raw, nullptr);
        EXPECT_NE(std::string(epc_last_error()).find("surface_energy = "), std::string::npos) << epc_last_error();
    }
    // A 0.1.0-sized config has no surface_energy: asking for adhesion with it is a clear error.
    epc_law_config old;
    ASSERT_EQ(epc_law_config_init(&old), EPC_OK);
    EXPECT_LT(old.struct_size, static_cast<int64_t>(sizeof old));
    old.material1 = epc_material{1e8, 0.3, 3e6};
    old.effects = EPC_EFFECT_ADHESION;
    epc_law* raw = nullptr;
    EXPECT_EQ(epc_law_create(&old, &raw), EPC_ERR_STRUCT_SIZE);
    EXPECT_NE(std::string(epc_last_error()).find("epc_law_config_init_v2"), std::string::npos);
    old.effects = 0;
    ASSERT_EQ(epc_law_create(&old, &raw), EPC_OK) << epc_last_error();
    epc_law_destroy(&raw);
}

TEST(Adhesion, StateSlotsAreNamedAndCheckedAndTheBareStateIsUnchanged) {
    const ref::Pair pair = soft_pair();
    auto bare = ref::make_law(EPC_LAW_THORNTON, pair);
    auto sticky = adhesive_law(EPC_LAW_THORNTON, pair);
    int64_t n_bare = 0, n_sticky = 0;
    ASSERT_EQ(epc_law_state_size(bare.get(), &n_bare), EPC_OK);
    ASSERT_EQ(epc_law_state_size(sticky.get(), &n_sticky), EPC_OK);
    EXPECT_EQ(n_bare, 2);
    ASSERT_EQ(n_sticky, 5);
    const char* names[3] = {};
    for (int k = 0; k < 3; ++k) {
        ASSERT_EQ(epc_law_state_slot_name(sticky.get(), 2 + k, &names[k]), EPC_OK);
        int32_t sign = 0;
        ASSERT_EQ(epc_law_state_slot_swap_sign(sticky.get(), 2 + k, &sign), EPC_OK);
        EXPECT_EQ(sign, 1);
    }
    EXPECT_STREQ(names[0], "adhesion_attached");
    EXPECT_STREQ(names[1], "adhesion_unloading_radius_m");
    EXPECT_STREQ(names[2], "adhesion_unloading_origin_m");
    // The normal law's slots hold exactly what the bare law holds along the same path.
    const double R = 20e-6;
    auto c_bare = ref::make_contact(bare.get(), R);
    auto c_sticky = ref::make_contact(sticky.get(), R);
    for (double d : {1e-7, 4e-7, 2e-7, -1e-8}) {
        update_force(c_bare.get(), d);
        update_force(c_sticky.get(), d);
        double sb[2], ss[5];
        ASSERT_EQ(epc_contact_get_state(c_bare.get(), sb, 2), EPC_OK);
        ASSERT_EQ(epc_contact_get_state(c_sticky.get(), ss, 5), EPC_OK);
        EXPECT_EQ(sb[0], ss[0]);
        EXPECT_EQ(sb[1], ss[1]);
        if (d == -1e-8) EXPECT_EQ(ss[2], 1.0) << "still attached at a small negative overlap";
    }
    // A forged flag is refused, and the contact keeps its state.
    double st[5];
    ASSERT_EQ(epc_contact_get_state(c_sticky.get(), st, 5), EPC_OK);
    double forged[5] = {st[0], st[1], 0.5, st[3], st[4]};
    EXPECT_EQ(epc_contact_set_state(c_sticky.get(), forged, 5), EPC_ERR_INVALID_STATE);
    EXPECT_NE(std::string(epc_last_error()).find("adhesion_attached = 0.5"), std::string::npos) << epc_last_error();
    double after[5];
    ASSERT_EQ(epc_contact_get_state(c_sticky.get(), after, 5), EPC_OK);
    for (int k = 0; k < 5; ++k) EXPECT_EQ(after[k], st[k]);
    // An unloading radius far below R* (here the smallest subnormal, on which the JKR scales would be 0/0) is
    // refused with its value; one at the lower bound, 1e-6 R*, is taken and the next update stays finite.
    double tiny[5] = {st[0], st[1], st[2], 4.9406564584124654e-324, st[4]};
    EXPECT_EQ(epc_contact_set_state(c_sticky.get(), tiny, 5), EPC_ERR_INVALID_STATE);
    EXPECT_NE(std::string(epc_last_error()).find("adhesion_unloading_radius_m = 4.94"), std::string::npos)
        << epc_last_error();
    double edge[5] = {st[0], st[1], 1.0, 1e-6 * R, st[4]};
    ASSERT_EQ(epc_contact_set_state(c_sticky.get(), edge, 5), EPC_OK) << epc_last_error();
    double f = 0, k = 0;
    ASSERT_EQ(epc_contact_update(c_sticky.get(), st[0] * 0.99, &f, &k, nullptr), EPC_OK) << epc_last_error();
    EXPECT_TRUE(std::isfinite(f) && std::isfinite(k)) << f << " " << k;
}

TEST(Adhesion, BatchAndHandleAgreeBitForBit) {
    const ref::Pair pair = soft_pair();
    auto law = adhesive_law(EPC_LAW_RATHBONE, pair);
    const double R = 20e-6;
    const std::vector<double> path{1e-7, 8e-7, 3e-7, -2e-8, 5e-7, 9e-7, -5e-8};
    auto contact = ref::make_contact(law.get(), R);
    double state[6] = {0, 0, 0, 0, 0, 0};
    for (double d : path) {
        double f_handle = update_force(contact.get(), d), f_batch = 0;
        epc_batch b;
        ASSERT_EQ(epc_batch_init(&b), EPC_OK);
        b.count = 1;
        b.overlap = &d;
        b.effective_radius = &R;
        b.state = state;
        b.state_slot_stride = 1;
        b.state_contact_stride = 6;
        b.force = &f_batch;
        ASSERT_EQ(epc_batch_update(law.get(), &b), EPC_OK) << epc_last_error();
        EXPECT_EQ(f_batch, f_handle) << d;
    }
}

TEST(Adhesion, ThroughASceneFile) {
    const char* scene_text = R"({"units": "SI",
      "materials": {"toner": {"youngs_modulus": 1e8, "poisson_ratio": 0.3, "yield_stress": 3e6},
                    "drum": {"rigid_flat": true}},
      "interactions": [{"between": ["toner", "drum"], "law": "hertz",
                        "effects": {"adhesion": {"surface_energy": 0.05}}}]})";
    epc_scene* scene = nullptr;
    ASSERT_EQ(epc_scene_load_string(scene_text, &scene), EPC_OK) << epc_last_error();
    const epc_law* law = nullptr;
    ASSERT_EQ(epc_scene_law(scene, "toner", "drum", &law), EPC_OK);
    int32_t effects = 0;
    ASSERT_EQ(epc_law_effects(law, &effects), EPC_OK);
    EXPECT_EQ(effects, EPC_EFFECT_ADHESION);
    const double R = 5e-6, E = soft_pair().effective_modulus(), w = 0.1;
    const Jkr jkr{E, w, R};
    auto contact = ref::make_contact(law, R);
    update_force(contact.get(), 1e-7);
    const double a_c = std::cbrt(9 * M_PI * w * R * R / (8 * E));
    EXPECT_NEAR(update_force(contact.get(), jkr.overlap(a_c)), -1.5 * M_PI * w * R, 1e-10 * 1.5 * M_PI * w * R);
    contact.reset();
    epc_scene_destroy(&scene);
    for (const char* bad : {R"("surface_energy": -1)", R"("surface_energy": "high")", R"("energy": 1)"}) {
        const std::string text = std::string(R"({"materials": {"a": {"youngs_modulus": 1e8, "poisson_ratio": 0.3,
            "yield_stress": 3e6}}, "interactions": [{"between": ["a", "a"], "law": "hertz", "effects": {"adhesion": {)") +
                                 bad + "}}}]}";
        EXPECT_NE(epc_scene_load_string(text.c_str(), &scene), EPC_OK) << bad;
        EXPECT_EQ(scene, nullptr);
        EXPECT_NE(std::string(epc_last_error()).find("adhesion"), std::string::npos) << epc_last_error();
    }
}

// A damped adhesive impact: the dashpot alone would return e = 0.05 (a quarter of a percent of the energy), less
// than the adhesive work at V = 2 V_s (a quarter of the energy), so the bodies stay together: e = 0, and the
// impact ends (at rest in contact) instead of running to the step cap.
TEST(Adhesion, DampedImpactBelowTheAdhesiveWorkSticks) {
    const ref::Pair pair = soft_pair();
    const double R = 10e-6, mass = 1000 * 4.0 / 3.0 * M_PI * R * R * R;
    const double E = pair.effective_modulus(), w = 2 * gamma_default;
    const double scale = std::cbrt(std::pow(2 * M_PI * w / E, 2) * R);
    const double work = M_PI * w * R * scale * (0.6 + 0.4 * std::pow(4.0, -4.0 / 3.0)); // derived, docs/physics.md
    epc_law_config c = adhesive_config(EPC_LAW_HERTZ, pair, gamma_default, EPC_EFFECT_DAMPING);
    c.restitution = 0.05;
    epc_law* raw = nullptr;
    ASSERT_EQ(epc_law_create(&c, &raw), EPC_OK) << epc_last_error();
    ref::LawPtr law(raw);
    epc_impact_result r{};
    r.struct_size = sizeof r;
    ASSERT_EQ(epc_normal_impact(law.get(), R, mass, 2 * std::sqrt(2 * work / mass), 0.0, &r), EPC_OK) << epc_last_error();
    EXPECT_EQ(r.restitution, 0.0);
}
