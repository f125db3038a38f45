// The adhesion effect's inlined cube root against the libm it replaced: the same bits for every positive finite
// double (random bit patterns over the whole range, subnormals, the arguments JKR gives it), so that an adhesive
// contact stored by a library that called libm continues bit for bit (docs/state.md).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>

#include "epcontact/core/effects/adhesion.hpp"

namespace {

::testing::AssertionResult same_bits_as_libm(double x) {
    const double libm = std::cbrt(x), ours = epcontact::cube_root(x);
    if (std::memcmp(&libm, &ours, sizeof libm) == 0) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << std::hexfloat << "x = " << x << ": libm " << libm << ", ours " << ours;
}

}  // namespace

TEST(AdhesionCbrt, SameBitsAsLibmOverTheWholeRange) {
    std::mt19937_64 random(20261225);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    int checked = 0;
    for (int i = 0; i < 2000000; ++i) {
        const std::uint64_t bits = random() & 0x7fefffffffffffffULL; // positive, below Inf
        double x;
        std::memcpy(&x, &bits, sizeof x);
        if (!(x > 0.0)) continue;
        ASSERT_TRUE(same_bits_as_libm(x));
        ++checked;
    }
    for (int i = 0; i < 200000; ++i) {
        ASSERT_TRUE(same_bits_as_libm(std::ldexp(0.5 + 0.5 * unit(random), -1074 + static_cast<int>(random() % 60))));
        ASSERT_TRUE(same_bits_as_libm(1.0 / 16.0 + 10.0 * unit(random))); // Cardano's argument, y in [y_f, 1e30]
        ASSERT_TRUE(same_bits_as_libm(std::ldexp(unit(random) + 1e-300, -int(random() % 200))));
    }
    for (double x : {1.0, 8.0, 27.0, 0.25, 1.0 / 16.0, 5e-324, 2.2250738585072014e-308, 1.7976931348623157e308})
        ASSERT_TRUE(same_bits_as_libm(x));
    EXPECT_GT(checked, 1900000);
}
