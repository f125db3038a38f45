#include "dem_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace dem {

// ---- FEM data ---------------------------------------------------------------------------------------------------
FemCase read_fem_case(const std::string& folder, const std::string& file) {
    FemCase c;
    c.file = file;
    const epc_test::FemCase raw = epc_test::read_fem_case(folder, file);
    c.header = raw.header;
    c.points = raw.points;
    auto number = [&](const std::string& key) { return std::stod(c.header.at(key)); };
    c.pair = c.header.count("kind") && c.header.at("kind") == "pair";
    if (c.pair) {
        auto body = [&](const std::string& k) {
            const double E = number("E" + k + "_Pa");
            const std::string sy = c.header.at("sigma_y" + k + "_Pa");
            return epc_material{E, number("nu" + k), sy == "elastic" ? E : std::stod(sy)};
        };
        c.material1 = body("1");
        c.material2 = body("2");
        c.R1 = number("R1_m");
        c.R2 = number("R2_m");
        c.E = c.material1.youngs_modulus;
        c.nu = c.material1.poisson_ratio;
        c.sigma_y = c.material1.yield_stress;
        c.R = number("R_star_m");
    } else {
        c.E = number("E_Pa");
        c.nu = number("nu");
        c.sigma_y = number("sigma_y_Pa");
        c.R = number("R_m");
    }
    c.delta_y = number("delta_y_m");
    c.F_y = number("F_y_N");
    {  // "[5, 20, 50, 100]"
        std::string list = c.header.count("maxima_delta_over_delta_y") ? c.header.at("maxima_delta_over_delta_y") : "";
        for (char& ch : list)
            if (ch == '[' || ch == ']' || ch == ',') ch = ' ';
        std::istringstream in(list);
        for (double x; in >> x;) c.nominal_maxima.push_back(x);
    }

    // Split the path. Each cycle starts with an unloading from the last virgin point; a cycle whose force reaches
    // zero is a full unloading (cycle 2 of both grid paths is a partial one at 20 δ_y, to half the force, re-loaded
    // back to its maximum and dropped here).
    c.virgin.push_back({0.0, 0.0});
    std::map<int, FemUnloading> cycles;
    std::map<int, bool> reached_zero;
    for (const FemPoint& p : c.points) {
        const double force = std::max(p.force, 0.0);  // the FEM prints ±1e-12 N noise once the contact is open
        if (p.phase == "loading") {
            if (p.overlap > c.virgin.back().overlap) c.virgin.push_back({p.overlap, force});
            continue;
        }
        FemUnloading& u = cycles[p.cycle];
        if (u.branch.empty()) {
            u.cycle = p.cycle;
            u.max_overlap = c.virgin.back().overlap;
            u.max_force = c.virgin.back().force;
            u.branch.push_back({u.max_overlap, u.max_force});
        }
        if (p.phase == "unloading") {
            if (reached_zero[p.cycle]) continue;
            // Zero force: up to the FEM's noise (|F| ≤ 2e-12 F_max), far below its smallest loaded value.
            const bool zero = force <= 1e-9 * u.max_force;
            u.branch.push_back({p.overlap, zero ? 0.0 : force});
            reached_zero[p.cycle] = zero;
        } else if (p.phase == "reloading") {
            if (force <= 1e-9 * u.max_force) u.reloading.clear();  // keep only the last zero-force point
            u.reloading.push_back({p.overlap, force <= 1e-9 * u.max_force ? 0.0 : force});
        }
    }
    for (auto& [cycle, u] : cycles) {
        if (!reached_zero[cycle]) continue;
        if (!u.reloading.empty()) u.reloading.push_back({u.max_overlap, u.max_force});
        // Zero crossing as in tests/laws/test_rathbone.cpp: the last two loaded points extrapolated to F = 0.
        const size_t k = u.branch.size() - 1;
        const Point& a = u.branch[k - 2];
        const Point& b = u.branch[k - 1];
        u.residual = std::max(b.overlap - b.force * (a.overlap - b.overlap) / (a.force - b.force), u.branch[k].overlap);
        c.unloadings.push_back(u);
    }
    return c;
}

double FemCase::load_work(double overlap) const {
    EXPECT_LE(overlap, virgin.back().overlap * (1 + 1e-12)) << file << ": beyond the FEM virgin curve";
    double work = 0;
    for (size_t k = 1; k < virgin.size(); ++k) {
        const Point& a = virgin[k - 1];
        const Point& b = virgin[k];
        if (overlap <= a.overlap) break;
        const double end = std::min(overlap, b.overlap);
        const double f_end = a.force + (b.force - a.force) * (end - a.overlap) / (b.overlap - a.overlap);
        work += 0.5 * (a.force + f_end) * (end - a.overlap);
    }
    return work;
}

static double trapezoid(const std::vector<Point>& curve) {
    double work = 0;
    for (size_t k = 1; k < curve.size(); ++k)
        work += 0.5 * (curve[k - 1].force + curve[k].force) * (curve[k].overlap - curve[k - 1].overlap);
    return work;
}

double FemCase::unload_work(const FemUnloading& u) { return -trapezoid(u.branch); }
double FemCase::reload_work(const FemUnloading& u) { return trapezoid(u.reloading); }

std::vector<Expected> fem_expectations(const FemCase& fem, int first, int last, double scale) {
    std::vector<Expected> out;
    for (int k = first; k <= last; ++k) {
        const FemUnloading& u = fem.unloadings.at(k);
        double kinetic = fem.load_work(u.max_overlap);  // first impact: the virgin curve from 0
        if (k > first) {
            // Re-loading retraces the previous unloading branch (returns its work), then follows the virgin curve.
            const FemUnloading& previous = fem.unloadings.at(k - 1);
            kinetic = FemCase::unload_work(previous) + fem.load_work(previous.max_overlap, u.max_overlap);
        }
        out.push_back({scale * kinetic, scale * u.max_overlap, std::sqrt(FemCase::unload_work(u) / kinetic)});
    }
    return out;
}

// ---- laws and handles -------------------------------------------------------------------------------------------
LawPtr make_law(int32_t law, const FemCase& fem, bool pair, double calibration) {
    epc_law_config cfg;
    EXPECT_EQ(epc_law_config_init(&cfg), EPC_OK);
    cfg.law = law;
    cfg.second_body = pair ? EPC_BODY_SPHERE : EPC_BODY_RIGID_FLAT;
    cfg.material1 = epc_material{fem.E, fem.nu, fem.sigma_y};
    cfg.material2 = cfg.material1;
    // Each FEM reference is compared with the calibration fitted to it (the caller's choice).
    if (law == EPC_LAW_RATHBONE || law == EPC_LAW_FEM_TABLE)
        EXPECT_EQ(epc_law_config_set_parameter(&cfg, "calibration", calibration), EPC_OK) << epc_last_error();
    epc_law* handle = nullptr;
    EXPECT_EQ(epc_law_create(&cfg, &handle), EPC_OK) << epc_last_error();
    return LawPtr(handle);
}

LawPtr make_pair_law(int32_t law, const FemCase& pair) {
    EXPECT_TRUE(pair.pair) << pair.file << ": not a pair case";
    epc_law_config cfg;
    EXPECT_EQ(epc_law_config_init(&cfg), EPC_OK);
    cfg.law = law;
    cfg.second_body = EPC_BODY_SPHERE;
    cfg.material1 = pair.material1;
    cfg.material2 = pair.material2;
    // rathbone's pair rule needs the pair's radius ratio R1/R2 (docs/physics.md "Pairs")
    if (law == EPC_LAW_RATHBONE)
        EXPECT_EQ(epc_law_config_set_parameter(&cfg, "radius_ratio", pair.R1 / pair.R2), EPC_OK) << epc_last_error();
    epc_law* handle = nullptr;
    EXPECT_EQ(epc_law_create(&cfg, &handle), EPC_OK) << epc_last_error();
    return LawPtr(handle);
}

ContactPtr make_contact(const epc_law* law, double effective_radius) {
    epc_contact* c = nullptr;
    EXPECT_EQ(epc_contact_create(law, effective_radius, 0.0, &c), EPC_OK) << epc_last_error();
    return ContactPtr(c);
}

epc_law_scales law_scales(const epc_law* law, double effective_radius) {
    epc_law_scales s{};
    s.struct_size = sizeof s;
    EXPECT_EQ(epc_law_scales_get(law, effective_radius, &s), EPC_OK) << epc_last_error();
    return s;
}

double update(epc_contact* c, double overlap) {
    double force = 0;
    const int32_t status = epc_contact_update(c, overlap, &force, nullptr, nullptr);
    EXPECT_EQ(status, EPC_OK) << epc_last_error();
    return force;
}

double path_work(epc_contact* contact, double from, double to, int n) {
    double previous = update(contact, from), work = 0;
    for (int k = 1; k <= n; ++k) {
        const double a = from + (to - from) * (k - 1) / n, b = k == n ? to : from + (to - from) * k / n;
        const double f = update(contact, b);
        work += 0.5 * (previous + f) * (b - a);
        previous = f;
    }
    return work;
}

// ---- the DEM ----------------------------------------------------------------------------------------------------
Dem::Dem(epc_contact* contact, Body b1, Body b2, double time_step)
    : contact_(contact), b1_(b1), b2_(b2), dt_(time_step) {
    force_ = update(contact_, overlap());
}

double Dem::relative_kinetic() const {
    const double v = b1_.v - b2_.v;
    return 0.5 * effective_mass() * v * v;
}

double Dem::momentum() const {
    double p = 0;
    if (b1_.inverse_mass > 0) p += b1_.v / b1_.inverse_mass;
    if (b2_.inverse_mass > 0) p += b2_.v / b2_.inverse_mass;
    return p;
}

void Dem::set_approach(double speed) {
    const double w = b1_.inverse_mass + b2_.inverse_mass;
    b1_.v = speed * b1_.inverse_mass / w;
    b2_.v = -speed * b2_.inverse_mass / w;
}

void Dem::step() {  // velocity Verlet (kick, drift, force, kick)
    b1_.v -= 0.5 * dt_ * force_ * b1_.inverse_mass;
    b2_.v += 0.5 * dt_ * force_ * b2_.inverse_mass;
    b1_.x += dt_ * b1_.v;
    b2_.x += dt_ * b2_.v;
    force_ = update(contact_, overlap());
    b1_.v -= 0.5 * dt_ * force_ * b1_.inverse_mass;
    b2_.v += 0.5 * dt_ * force_ * b2_.inverse_mass;
}

ImpactRecord Dem::impact(int64_t max_steps) {
    ImpactRecord r;
    EXPECT_EQ(force_, 0.0) << "an impact must start out of contact";
    EXPECT_GT(approach_velocity(), 0.0);
    r.kinetic_in = relative_kinetic();
    const double speed_in = approach_velocity();
    bool touched = false;
    for (int64_t n = 0; n < max_steps; ++n) {
        const double before = overlap();
        step();
        if (force_ > 0.0) {
            touched = true;
            ++r.steps;
            (overlap() > before ? r.approach : r.recession).push_back({overlap(), force_});
            r.max_overlap = std::max(r.max_overlap, overlap());
            r.max_force = std::max(r.max_force, force_);
        } else if (touched && approach_velocity() < 0.0) {
            r.kinetic_out = relative_kinetic();
            r.restitution = -approach_velocity() / speed_in;
            r.contact_time = r.steps * dt_;
            return r;
        }
    }
    ADD_FAILURE() << "impact not finished after " << max_steps << " steps";
    return r;
}

void Dem::fly_apart(double gap, int64_t max_steps) {
    for (int64_t n = 0; n < max_steps && overlap() > -gap; ++n) {
        step();
        ASSERT_EQ(force_, 0.0) << "the bodies touched again while flying apart";
    }
    ASSERT_LE(overlap(), -gap);
}

double hertz_contact_time(double effective_mass, double effective_radius, double effective_modulus, double speed) {
    return 2.868 * std::pow(effective_mass * effective_mass /
                                (effective_radius * effective_modulus * effective_modulus * speed),
                            0.2);
}

// ---- Thornton closed form ---------------------------------------------------------------------------------------
double ThorntonClosedForm::load_force(double overlap) const {
    if (overlap <= delta_y) return 4.0 / 3.0 * E_star * std::sqrt(R_star) * std::pow(overlap, 1.5);
    return F_y + M_PI * p_y * R_star * (overlap - delta_y);
}

std::vector<Expected> ThorntonClosedForm::impacts(const std::vector<double>& kinetic) const {
    const double k = 4.0 / 3.0 * E_star * std::sqrt(R_star), c = M_PI * p_y * R_star;
    std::vector<Expected> out;
    double previous_max = 0, previous_force = 0, previous_unload = 0;
    for (double ke : kinetic) {
        double dmax = 0;
        if (previous_max == 0) {
            const double elastic = 0.4 * F_y * delta_y;  // ∫_0^δy k δ^{3/2} dδ
            EXPECT_GT(ke, elastic) << "the closed form here is for impacts that yield";
            dmax = delta_y + (-F_y + std::sqrt(F_y * F_y + 2 * c * (ke - elastic))) / c;
        } else {
            EXPECT_GT(ke, previous_unload) << "the closed form here is for impacts past the previous maximum";
            // Re-loading along the unloading branch takes back its work, then the plastic line from (δp, Fp).
            const double rest = ke - previous_unload;
            dmax = previous_max + (-previous_force + std::sqrt(previous_force * previous_force + 2 * c * rest)) / c;
        }
        const double fmax = load_force(dmax);
        const double r_un = R_star * k * std::pow(dmax, 1.5) / fmax;           // Eq. 3
        const double k_un = 4.0 / 3.0 * E_star * std::sqrt(r_un);
        const double recovery = std::pow(fmax / k_un, 2.0 / 3.0);              // δ_max − δ_min
        const double unload = 0.4 * fmax * recovery;                           // ∫ k_un u^{3/2} du
        out.push_back({ke, dmax, std::sqrt(unload / ke)});
        previous_max = dmax;
        previous_force = fmax;
        previous_unload = unload;
    }
    return out;
}

}  // namespace dem
