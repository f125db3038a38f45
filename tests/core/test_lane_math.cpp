// kernels/lane_math.hpp's exp, expm1, log and pow — the polynomials the vector batch kernel runs, called here on
// double (the same operations in the same order, so the same bits as on every vector lane) — against long double's,
// over the arguments the laws give them; and the dispatch: one contact (lane_exp, … with T = double) takes glibc's.
// Through the laws, tests/stress/test_vector_batch.cpp measures what these differences make of the forces.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "epcontact/core/kernels/lane_math.hpp"

using namespace epcontact;

namespace {

double relative(double got, long double exact) { return static_cast<double>(std::fabs((got - exact) / exact)); }

// Log-uniform arguments in [lo, hi].
template <class F>
void for_log_uniform(double lo, double hi, int n, F f) {
    std::mt19937_64 rng(20261225);
    std::uniform_real_distribution<double> u(std::log(lo), std::log(hi));
    for (int i = 0; i < n; ++i) f(std::exp(u(rng)));
}

constexpr double ulp = 1.1102230246251565e-16; // 2^-53, half an ulp of 1: a relative error of 1 ulp is ≤ 2 ulp here

}  // namespace

TEST(LaneMath, LogarithmWithinTwoUlpsOfLongDouble) {
    // From tiny fitted powers (u^-0.7 of a small contact) to huge ratios; ln x near 0 is measured in absolute terms.
    double worst = 0.0;
    for_log_uniform(1e-300, 1e300, 400000, [&](double x) {
        const long double exact = std::log(static_cast<long double>(x));
        const double error = std::fabs(exact) > 0.5L ? relative(logarithm(x), exact)
                                                     : static_cast<double>(std::fabs(logarithm(x) - exact));
        worst = std::max(worst, error);
    });
    EXPECT_LE(worst, 4.0 * ulp) << worst;
    EXPECT_EQ(logarithm(1.0), 0.0);
    EXPECT_NEAR(logarithm(2.0), 0.69314718055994530942, 2e-16);
}

TEST(LaneMath, ExponentialWithinTwoUlpsOfLongDouble) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-700.0, 700.0);
    double worst = 0.0;
    for (int i = 0; i < 400000; ++i) {
        const double x = u(rng);
        worst = std::max(worst, relative(exponential(x), std::exp(static_cast<long double>(x))));
    }
    EXPECT_LE(worst, 4.0 * ulp) << worst;
    EXPECT_EQ(exponential(0.0), 1.0);
    EXPECT_EQ(exponential(-1001.0), 0.0);
    EXPECT_TRUE(std::isinf(exponential(710.0)));
    EXPECT_TRUE(std::isnan(exponential(std::nan(""))));
    // The subnormal range is reached through the two-factor scale.
    EXPECT_NEAR(exponential(-740.0) / std::exp(-740.0), 1.0, 1e-3);
}

TEST(LaneMath, ExponentialMinusOneWithinFourUlpsOfLongDouble) {
    // JG's 1 − exp(−x^{5/9}/25): arguments from −1e-3 to −40, and small ones of both signs.
    double worst = 0.0;
    for_log_uniform(1e-12, 40.0, 200000, [&](double t) {
        for (double x : {-t, t < 1.0 ? t : -t}) worst = std::max(worst, relative(exponential_minus_one(x), std::expm1(static_cast<long double>(x))));
    });
    EXPECT_LE(worst, 8.0 * ulp) << worst;
    EXPECT_EQ(exponential_minus_one(-1001.0), -1.0);
}

TEST(LaneMath, PowerOverTheLawsRanges) {
    // The laws' powers (jackson_green, kogut_etsion, the Etsion unloading and the general unloading exponent):
    // bases 1 to 1e6 with their exponents, and the unloading ratio s in (1e-12, 1] with n in [1, 1.5]. e^{y ln x}
    // carries ln x's absolute error y ln x times: the bound grows with |y ln x|, measured here against long double.
    struct Case {
        double lo, hi, y;
    };
    const Case cases[] = {{1.0, 1e6, 5.0 / 12.0}, {1.0, 1e6, 5.0 / 9.0}, {1.0, 1e6, 1.425}, {1.0, 1e6, 1.263},
                          {1.0, 1e6, -0.28},      {1.0, 1e6, -0.69},     {1.0, 110.0, -0.0331}, {1e-6, 1.0, -0.7},
                          {1.0, 150.0, -0.54},    {1e-12, 1.0, 1.284},   {1e-12, 1.0, 1.499}};
    for (const Case& c : cases) {
        double worst = 0.0, worst_scaled = 0.0;
        for_log_uniform(c.lo, c.hi, 100000, [&](double x) {
            const long double exact = std::pow(static_cast<long double>(x), static_cast<long double>(c.y));
            const double e = relative(power(x, c.y), exact);
            worst = std::max(worst, e);
            worst_scaled = std::max(worst_scaled, e / (1.0 + std::fabs(c.y * std::log(x))));
        });
        // 2 ulp for the exp, and ln x's error (≤ 2 ulp of |ln x|) times |y|.
        EXPECT_LE(worst_scaled, 4.0 * ulp) << "y = " << c.y << ", x in [" << c.lo << ", " << c.hi << "]";
        // Within 1e-14 relative on every one of these ranges.
        EXPECT_LE(worst, 1e-14) << "y = " << c.y;
    }
}

TEST(LaneMath, OneContactTakesGlibc) {
    // The handle and the scalar batch keep glibc's bits (stored states continue exactly, tests/checkpoint): for
    // T = double the dispatch must not reach the polynomials, which differ from glibc's results on some of these.
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(-30.0, 30.0), y(-2.0, 2.0);
    int differs = 0;
    for (int i = 0; i < 20000; ++i) {
        const double a = u(rng), x = std::exp(a), e = y(rng);
        EXPECT_EQ(lane_exp(a), std::exp(a));
        EXPECT_EQ(lane_expm1(a / 30.0), std::expm1(a / 30.0));
        EXPECT_EQ(lane_log(x), std::log(x));
        EXPECT_EQ(lane_pow(x, e), std::pow(x, e));
        EXPECT_EQ(power_of(power_base(x), e), std::pow(x, e));
        EXPECT_EQ(power_of(divided(power_base(x), 1.9, std::log(1.9)), e), std::pow(x / 1.9, e));
        differs += power(x, e) != std::pow(x, e);
    }
    // The polynomials are not glibc's: were they equal everywhere, the check above would prove nothing.
    EXPECT_GT(differs, 0);
}
