// Per-contact inputs of the effects (damping, tangential spring, rolling resistance) for the effects benchmark:
//  - a random unit normal per contact (fixed: the contact frame does not turn),
//  - tangential and rolling increments of random direction in the tangent plane and random size (up to 0.05 delta_y
//    and 0.02 rad per step), whose sign flips every two steps, so the springs go back and forth: some contacts
//    stick, others reach their Coulomb (or rolling) limit and slide,
//  - the overlap rates of the window steps, stored like the overlaps (damping reads them).
#pragma once

#include <cstdint>
#include <vector>

#include "history.hpp"

namespace epc_bench {

class EffectInputs {
  public:
    EffectInputs(const OverlapHistory& history, bool with_rates);

    const double* normal() const { return normal_.data(); }
    // Increments at absolute step `step`: +u for steps 0, 1 (mod 4), -u for steps 2, 3.
    const double* tangential_increment(std::int64_t step) const { return flipped(step) ? minus_slip_.data() : slip_.data(); }
    const double* rotation_increment(std::int64_t step) const { return flipped(step) ? minus_roll_.data() : roll_.data(); }
    // Stored overlap rates of window step t (empty unless constructed with_rates).
    const double* window_rate(std::int64_t t) const { return rates_.data() + t * contacts_; }
    bool has_rates() const { return !rates_.empty(); }

  private:
    static bool flipped(std::int64_t step) { return (step / 2) % 2 != 0; }

    std::int64_t contacts_;
    std::vector<double> normal_, slip_, minus_slip_, roll_, minus_roll_, rates_;
};

}  // namespace epc_bench
