// The memory-bandwidth bound of a contact kernel, measured: a STREAM-like pass that moves exactly the bytes one
// step of the kernel must move per contact and does (almost) no arithmetic. If a law's kernel takes as long as
// this pass, it is limited by memory, not by its formulas; the report gives bound time / kernel time.
//
// Per contact a kernel must read the overlap (from the same stored history as the kernel, so caches behave the
// same), R*, and the inputs of its effects; read and write its state in place; write the force and the outputs of
// its effects. The pass does the same traffic as simple vectorisable loops, each array touched once per step.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace epc_bench {

struct Traffic {
    int reads = 2;  // doubles read per contact, overlap and R* included
    int state = 0;  // state doubles read and written in place per contact
    int writes = 1; // doubles written per contact, the force included

    double bytes_per_contact() const { return 8.0 * (reads + 2 * state + writes); }
    std::string label() const; // "r2_s2_w1"
};

// The traffic of one step of a law with `state_size` doubles of state and the effects `effects` (EPC_EFFECT_*).
Traffic traffic_of(std::int64_t state_size, std::int32_t effects);

class BandwidthPass {
  public:
    BandwidthPass(Traffic traffic, std::int64_t contacts, const double* radius);
    // One step; `overlap` is the step's stored overlap array.
    void step(const double* overlap);

  private:
    Traffic traffic_;
    std::int64_t contacts_;
    const double* radius_;
    std::vector<double> extra_reads_, state_, force_, extra_writes_;
    double sink_ = 0.0;
};

}  // namespace epc_bench
