#include "bandwidth_bound.hpp"

#include <benchmark/benchmark.h>

#include "epcontact/epcontact.h"

namespace epc_bench {

std::string Traffic::label() const {
    return "r" + std::to_string(reads) + "_s" + std::to_string(state) + "_w" + std::to_string(writes);
}

Traffic traffic_of(std::int64_t state_size, std::int32_t effects) {
    Traffic t;
    t.state = static_cast<int>(state_size);
    if (effects & EPC_EFFECT_DAMPING) t.reads += 2;                            // overlap_rate, effective_mass
    if (effects & (EPC_EFFECT_TANGENTIAL | EPC_EFFECT_ROLLING)) t.reads += 3; // normal
    if (effects & EPC_EFFECT_TANGENTIAL) {
        t.reads += 3; // tangential_increment
        t.writes += 3; // tangential_force
    }
    if (effects & EPC_EFFECT_ROLLING) {
        t.reads += 3; // rotation_increment
        t.writes += 3; // rolling_torque
    }
    return t;
}

BandwidthPass::BandwidthPass(Traffic traffic, std::int64_t contacts, const double* radius)
    : traffic_(traffic), contacts_(contacts), radius_(radius),
      extra_reads_(static_cast<std::size_t>((traffic.reads - 2) * contacts), 1.0),
      state_(static_cast<std::size_t>(traffic.state * contacts), 0.0), force_(contacts, 0.0),
      extra_writes_(static_cast<std::size_t>((traffic.writes - 1) * contacts), 0.0) {}

void BandwidthPass::step(const double* overlap) {
    const std::int64_t n = contacts_;
    double* force = force_.data();
    for (std::int64_t i = 0; i < n; ++i) force[i] = overlap[i] * radius_[i];

    // Four partial sums so the reduction vectorises without reassociation flags.
    const double* in = extra_reads_.data();
    const std::int64_t reads = static_cast<std::int64_t>(extra_reads_.size());
    double s0 = 0, s1 = 0, s2 = 0, s3 = 0;
    std::int64_t i = 0;
    for (; i + 4 <= reads; i += 4) {
        s0 += in[i];
        s1 += in[i + 1];
        s2 += in[i + 2];
        s3 += in[i + 3];
    }
    for (; i < reads; ++i) s0 += in[i];
    sink_ += (s0 + s1) + (s2 + s3);

    double* state = state_.data();
    const std::int64_t slots = static_cast<std::int64_t>(state_.size());
    for (std::int64_t k = 0; k < slots; ++k) state[k] = 0.5 * state[k] + 1.0;

    double* out = extra_writes_.data();
    const std::int64_t writes = static_cast<std::int64_t>(extra_writes_.size());
    const double value = sink_;
    for (std::int64_t k = 0; k < writes; ++k) out[k] = value;

    benchmark::DoNotOptimize(sink_);
    benchmark::ClobberMemory();
}

}  // namespace epc_bench
