// Turns the fuzzer's bytes into the numbers a C ABI caller passes: mostly plausible values (log-uniform over a
// physical range), now and then the hostile ones (NaN, ±Inf, ±0, denormals, DBL_MAX, raw bit patterns), so that
// both the physics and the validation are explored. Reading past the end yields zeros: every input is valid.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>

namespace fuzz {

class Input {
public:
    Input(const uint8_t* data, size_t size) : p_(data), n_(size) {}
    bool empty() const { return n_ == 0; }
    uint8_t byte() {
        if (n_ == 0) return 0;
        --n_;
        return *p_++;
    }
    uint32_t u32() {
        uint32_t v = 0;
        for (int i = 0; i < 4; ++i) v = v << 8 | byte();
        return v;
    }
    uint64_t u64() { return uint64_t{u32()} << 32 | u32(); }
    int32_t i32() { return static_cast<int32_t>(u32()); }
    double unit() { return (u32() >> 8) * (1.0 / 16777216.0); } // [0, 1)
    double raw_double() {
        const uint64_t bits = u64();
        double d;
        std::memcpy(&d, &bits, sizeof d);
        return d;
    }
    // One of the values a hostile or buggy caller passes.
    double special() {
        using L = std::numeric_limits<double>;
        switch (byte() % 16) {
            case 0: return L::quiet_NaN();
            case 1: return L::infinity();
            case 2: return -L::infinity();
            case 3: return 0.0;
            case 4: return -0.0;
            case 5: return L::denorm_min();
            case 6: return -L::denorm_min();
            case 7: return L::min();
            case 8: return L::max();
            case 9: return -L::max();
            case 10: return 1e-300;
            case 11: return 1e300;
            case 12: return -1.0;
            case 13: return L::epsilon();
            default: return raw_double();
        }
    }
    // log-uniform in [lo, hi], or (1 time in 16) a special value.
    double positive(double lo, double hi) {
        if (byte() < 240) return lo * std::pow(hi / lo, unit());
        return special();
    }
    // true with probability k/256
    bool chance(int k) { return !empty() && byte() < k; }

private:
    const uint8_t* p_;
    size_t n_;
};

}  // namespace fuzz
