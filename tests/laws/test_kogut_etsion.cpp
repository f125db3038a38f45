// kogut_etsion against the Kogut & Etsion (2002) fits inside each fitted range, the stated junctions (where the
// published pieces cross, or a blend), and the two unloading options.
#include <gtest/gtest.h>

#include <cmath>

#include "law_reference.hpp"

namespace {

using namespace lawref;

struct KogutEtsionCase : ::testing::Test {
    Pair pair = steel_on_flat();
    double R = 5e-3;
    double Es = effective_modulus(pair);
    double py = yield_pressure(pair);
    double wc = yield_overlap(Es, py, R);
    double Fc = hertz_force(Es, R, wc);
    double H = 2.8 * pair.b1.sy;
    LawPtr law = make_law(EPC_LAW_KOGUT_ETSION, pair);
    double normalised(double x) { return virgin(law.get(), R, x * wc).force / Fc; }
};

}  // namespace

TEST_F(KogutEtsionCase, HertzBelowTheCriticalInterference) {
    for (double x : {0.2, 0.7, 1.0}) {
        const Sample v = virgin(law.get(), R, x * wc);
        EXPECT_NEAR(v.force, hertz_force(Es, R, x * wc), 1e-12 * v.force);
        EXPECT_EQ(v.branch, EPC_BRANCH_ELASTIC);
    }
}

TEST_F(KogutEtsionCase, PublishedFitsInsideTheirRanges) {
    for (double x : {2.0, 3.0, 5.5}) EXPECT_NEAR(normalised(x), 1.03 * std::pow(x, 1.425), 1e-12 * normalised(x)) << x;
    for (double x : {8.0, 30.0, 100.0}) EXPECT_NEAR(normalised(x), 1.40 * std::pow(x, 1.263), 1e-12 * normalised(x)) << x;
    // Fully plastic: F = 2π R ω H.
    for (double x : {200.0, 1000.0}) {
        const double expected = 2 * M_PI * R * x * wc * H;
        EXPECT_NEAR(virgin(law.get(), R, x * wc).force, expected, 1e-12 * expected) << x;
        EXPECT_NEAR(virgin(law.get(), R, x * wc).stiffness, 2 * M_PI * R * H, 1e-10 * 2 * M_PI * R * H) << x;
    }
}

TEST_F(KogutEtsionCase, UpwardJumpsSwitchWhereThePiecesCross) {
    // The published pieces switched at x = 1, 6 and 110 would jump upwards there (+3.0 %, +1.7 %, +7.9 % at
    // ν = 0.3); the law instead keeps the lower piece until the pieces cross, so at each published switch it
    // follows the piece below, and the piece above is that jump higher.
    const double h = H / py;
    auto hertz = [](double x) { return std::pow(x, 1.5); };
    auto fit_1_6 = [](double x) { return 1.03 * std::pow(x, 1.425); };
    auto fit_6_110 = [](double x) { return 1.40 * std::pow(x, 1.263); };
    auto plastic = [h](double x) { return 3 * h * x; };
    const struct { double x; double (*below)(double); double (*above)(double); double jump; } switches[] = {
        {1.0, +hertz, +fit_1_6, 0.030}, {6.0, +fit_1_6, +fit_6_110, 0.0168}, {110.0, +fit_6_110, nullptr, 0.079}};
    for (const auto& s : switches) {
        const double x = s.x * (1 + 1e-9);  // just past the published switch
        const double above = s.above ? s.above(x) : plastic(x);
        EXPECT_NEAR(normalised(x), s.below(x), 1e-12 * s.below(x)) << s.x;
        EXPECT_NEAR(above / normalised(x) - 1, s.jump, 1e-3) << s.x;
    }
    // Crossings: x^{1.5} = 1.03 x^{1.425}; 1.03 x^{1.425} = 1.40 x^{1.263}; 1.40 x^{1.263} = 3 h x
    // (x ≈ 1.483, 6.649 and 147.0 at ν = 0.3); the law follows the lower piece on each side of each.
    const double x1 = std::pow(1.03, 1 / 0.075), x2 = std::pow(1.40 / 1.03, 1 / 0.162), x3 = std::pow(3 * h / 1.40, 1 / 0.263);
    EXPECT_NEAR(normalised(0.99 * x1), std::pow(0.99 * x1, 1.5), 1e-12 * normalised(x1));
    EXPECT_NEAR(normalised(1.01 * x1), 1.03 * std::pow(1.01 * x1, 1.425), 1e-12 * normalised(x1));
    EXPECT_NEAR(normalised(0.99 * x2), 1.03 * std::pow(0.99 * x2, 1.425), 1e-12 * normalised(x2));
    EXPECT_NEAR(normalised(1.01 * x2), 1.40 * std::pow(1.01 * x2, 1.263), 1e-12 * normalised(x2));
    EXPECT_NEAR(normalised(0.99 * x3), 1.40 * std::pow(0.99 * x3, 1.263), 1e-12 * normalised(x3));
    EXPECT_NEAR(normalised(1.01 * x3), 3 * h * 1.01 * x3, 1e-12 * normalised(x3));
    for (double x : {x1, x2, x3}) {
        const double below = virgin(law.get(), R, std::nextafter(x * wc, 0.0)).force;
        const double above = virgin(law.get(), R, std::nextafter(x * wc, 1.0)).force;
        EXPECT_LE(relative_jump(below, above), 1e-9) << x;
    }
}

TEST(KogutEtsionJunction, DownwardJumpAt110IsBlended) {
    // ν = 0.45: the fully plastic line starts 4 % below the 6–110 fit; blend over [110, 137.5].
    const Pair pair{{200e9, 0.45, 0.5e9}, true, {0, 0, 0}};
    const double R = 1e-3, Es = effective_modulus(pair), py = yield_pressure(pair);
    const double wc = yield_overlap(Es, py, R), Fc = hertz_force(Es, R, wc), h = 2.8 * pair.b1.sy / py;
    ASSERT_LT(3 * h * 110, 1.40 * std::pow(110.0, 1.263));
    auto law = make_law(EPC_LAW_KOGUT_ETSION, pair);
    auto f = [&](double x) { return virgin(law.get(), R, x * wc).force / Fc; };
    EXPECT_NEAR(f(110), 1.40 * std::pow(110.0, 1.263), 1e-12 * f(110));
    EXPECT_NEAR(f(140), 3 * h * 140, 1e-12 * f(140));
    EXPECT_LT(f(120), 1.40 * std::pow(120.0, 1.263));
    EXPECT_GT(f(120), 3 * h * 120);
}

TEST_F(KogutEtsionCase, EtsionUnloadingByDefault) {
    for (double x : {3.0, 30.0, 110.0}) {
        auto c = make_contact(law.get(), R);
        const double dmax = x * wc, fmax = force_at(c.get(), dmax);
        const double dres = ekk_residual_ratio(x) * dmax, n = ekk_exponent(x);
        const double probe = dres + 0.6 * (dmax - dres);
        EXPECT_NEAR(force_at(c.get(), probe), fmax * std::pow(0.6, n), 1e-10 * fmax) << x;
        EXPECT_GT(force_at(c.get(), dres * (1 + 1e-9)), 0.0);
        EXPECT_EQ(force_at(c.get(), dres * (1 - 1e-9)), 0.0);
    }
}

TEST_F(KogutEtsionCase, EtsionExponentIsHeldBeyondItsFittedRange) {
    const double x = 500;
    auto c = make_contact(law.get(), R);
    const double dmax = x * wc, fmax = force_at(c.get(), dmax);
    const double dres = ekk_residual_ratio(x) * dmax, n = ekk_exponent(110);
    const double probe = dres + 0.5 * (dmax - dres);
    EXPECT_NEAR(force_at(c.get(), probe), fmax * std::pow(0.5, n), 1e-10 * fmax);
}

TEST_F(KogutEtsionCase, ThorntonTypeUnloadingOption) {
    auto thornton_type = make_law(EPC_LAW_KOGUT_ETSION, pair, {1});
    for (double x : {3.0, 50.0}) {
        auto c = make_contact(thornton_type.get(), R);
        const double dmax = x * wc, fmax = force_at(c.get(), dmax);
        // Thornton (1997): R_un = R* k δ_m^{3/2}/F_m, δ_min from force continuity.
        const double k = 4.0 / 3.0 * Es * std::sqrt(R);
        const double r_un = R * k * std::pow(dmax, 1.5) / fmax;
        const double dmin = dmax - std::pow(fmax / (4.0 / 3.0 * Es * std::sqrt(r_un)), 2.0 / 3.0);
        const double probe = 0.5 * (dmin + dmax);
        EXPECT_NEAR(force_at(c.get(), probe), hertz_force(Es, r_un, probe - dmin), 1e-10 * fmax) << x;
        EXPECT_EQ(force_at(c.get(), dmin * (1 - 1e-9)), 0.0);
    }
}

TEST(KogutEtsionParameters, UnloadingModelMustBe0Or1) {
    EXPECT_EQ(create_status(EPC_LAW_KOGUT_ETSION, steel_on_flat(), {3}), EPC_ERR_INVALID_ARGUMENT);
    EXPECT_NE(std::string(epc_last_error()).find("unloading_model"), std::string::npos) << epc_last_error();
}
