#include "batch_driver.hpp"

#include "catalogue.hpp"

namespace epc_bench {

BatchDriver::BatchDriver(const epc_law* law, const OverlapHistory& history, const EffectInputs* effects,
                         bool pass_unused_effect_arrays)
    : law_(law), inputs_(effects), pass_all_(pass_unused_effect_arrays) {
    const std::int64_t n = history.contacts();
    state_size_ = epc_bench::state_size(law);
    check(epc_law_effects(law, &effects_), "epc_law_effects");
    state_.assign(static_cast<std::size_t>(n * state_size_), 0.0);
    force_.assign(n, 0.0);
    check(epc_batch_init(&batch_), "epc_batch_init");
    batch_.count = n;
    batch_.effective_radius = history.radius();
    batch_.state = state_size_ > 0 ? state_.data() : nullptr;
    batch_.state_slot_stride = n;
    batch_.state_contact_stride = 1;
    batch_.force = force_.data();
    const bool any = effects_ != 0 || pass_all_;
    if (any) {
        tangential_force_.assign(3 * n, 0.0);
        rolling_torque_.assign(3 * n, 0.0);
    }
    if (effects_ & EPC_EFFECT_DAMPING || pass_all_) batch_.effective_mass = history.mass();
    if (effects_ & (EPC_EFFECT_TANGENTIAL | EPC_EFFECT_ROLLING) || pass_all_) batch_.normal = effects->normal();
    if (effects_ & EPC_EFFECT_TANGENTIAL || pass_all_) batch_.tangential_force = tangential_force_.data();
    if (effects_ & EPC_EFFECT_ROLLING || pass_all_) batch_.rolling_torque = rolling_torque_.data();
}

std::int32_t BatchDriver::step(const double* overlap, const double* rate, std::int64_t step, std::int32_t* branch) {
    batch_.overlap = overlap;
    batch_.branch = branch;
    if (effects_ & EPC_EFFECT_DAMPING || pass_all_) batch_.overlap_rate = rate;
    if (effects_ & EPC_EFFECT_TANGENTIAL || pass_all_) batch_.tangential_increment = inputs_->tangential_increment(step);
    if (effects_ & EPC_EFFECT_ROLLING || pass_all_) batch_.rotation_increment = inputs_->rotation_increment(step);
    return epc_batch_update(law_, &batch_);
}

WarmStart warm_up(const epc_law* law, const OverlapHistory& history, const EffectInputs* effects) {
    const std::int64_t n = history.contacts();
    BatchDriver driver(law, history, effects);
    const bool damping = (driver.effects() & EPC_EFFECT_DAMPING) != 0;
    std::vector<double> overlap(n), rate(damping ? n : 0);
    for (std::int64_t step = 0; step < history.warmup_steps(); ++step) {
        history.compute(step, overlap.data());
        if (damping) history.compute_rate(step, rate.data());
        check(driver.step(overlap.data(), rate.data(), step), "warm-up epc_batch_update");
    }
    WarmStart warm;
    warm.state = driver.state();

    // One untimed pass of the window with the branch output, to report what the timed passes go through.
    std::vector<std::int32_t> branch(n);
    std::vector<double> previous(overlap);
    std::int64_t counts[5] = {0, 0, 0, 0, 0}; // separated, elastic, plastic, unloading, reloading
    for (std::int64_t t = 0; t < history.window_steps(); ++t) {
        const double* now = history.window(t);
        const double* now_rate = damping ? effects->window_rate(t) : nullptr;
        check(driver.step(now, now_rate, history.warmup_steps() + t, branch.data()), "window epc_batch_update");
        for (std::int64_t i = 0; i < n; ++i) {
            switch (branch[i]) {
                case EPC_BRANCH_SEPARATED: ++counts[0]; break;
                case EPC_BRANCH_ELASTIC: ++counts[1]; break;
                case EPC_BRANCH_PLASTIC: ++counts[2]; break;
                default: ++counts[now[i] < previous[i] ? 3 : 4]; break;
            }
            previous[i] = now[i];
        }
    }
    const double total = static_cast<double>(n * history.window_steps());
    warm.mix = BranchMix{counts[0] / total, counts[1] / total, counts[2] / total, counts[3] / total, counts[4] / total};
    return warm;
}

}  // namespace epc_bench
