// One law over one contact set through epc_batch_update: owns the per-contact state (SoA: slot k of contact i at
// state[k * N + i]) and the outputs, and points the epc_batch at one step's inputs. The warm-up, the branch count
// and the timed loops all step through this one driver, so what is timed is exactly what was warmed up.
#pragma once

#include <cstdint>
#include <vector>

#include "effect_inputs.hpp"
#include "epcontact/epcontact.h"
#include "history.hpp"

namespace epc_bench {

class BatchDriver {
  public:
    // `effects` must be given if the law has effects (or if pass_unused_effect_arrays): with that flag every effect
    // array is passed even for effects the law was not created with (the library must ignore them).
    BatchDriver(const epc_law* law, const OverlapHistory& history, const EffectInputs* effects = nullptr,
                bool pass_unused_effect_arrays = false);

    // Advances every contact to the overlaps of absolute step `step`; `rate` is read only with damping.
    std::int32_t step(const double* overlap, const double* rate, std::int64_t step, std::int32_t* branch = nullptr);

    std::vector<double>& state() { return state_; }
    std::int64_t state_size() const { return state_size_; }
    std::int32_t effects() const { return effects_; }

  private:
    const epc_law* law_;
    std::int64_t state_size_ = 0;
    std::int32_t effects_ = 0;
    const EffectInputs* inputs_;
    bool pass_all_;
    std::vector<double> state_, force_, tangential_force_, rolling_torque_;
    epc_batch batch_{};
};

// The fraction of contact-steps on each branch over one pass of the window (unloading split by the direction of
// the overlap: falling = unloading, rising = re-loading).
struct BranchMix {
    double separated = 0, elastic = 0, plastic = 0, unloading = 0, reloading = 0;
};

// The state every timed pass starts from (the state after the warm-up steps), and the branch mix of the window.
struct WarmStart {
    std::vector<double> state;
    BranchMix mix;
};

WarmStart warm_up(const epc_law* law, const OverlapHistory& history, const EffectInputs* effects = nullptr);

}  // namespace epc_bench
