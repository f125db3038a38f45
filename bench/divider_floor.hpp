// The divider floor of a closed-form law, measured: a pass that does, per contact, only the square roots and
// divisions the law's formulas cannot do without, on the law's own memory traffic (bandwidth_bound.hpp), with no
// branch, no validation and no logic. On x86 cores (and most others) square root and division share one divider
// unit that is not fully pipelined, so a scalar kernel needing k of them per contact cannot be faster than this
// pass: the ratio of two laws' floors is a lower bound on the ratio of their scalar kernels (the library's kernels
// are scalar; so is this pass, by construction). The cost target for rathbone's batch was 1.3 × Hertz; the report
// puts that target next to the measured ratio of the floors.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "bandwidth_bound.hpp"

namespace epc_bench {

struct DividerWork {
    int square_roots = 0;
    int divisions = 0;
};

// The irreducible divider work of one step of a law, for the laws whose count is argued in divider_floor.cpp;
// empty for the others (no floor is measured for them).
std::optional<DividerWork> divider_work_of(const std::string& law);

class DividerFloor {
  public:
    DividerFloor(DividerWork work, Traffic traffic, std::int64_t contacts, const double* radius);
    // One step; `overlap` is the step's stored overlap array.
    void step(const double* overlap);

  private:
    DividerWork work_;
    Traffic traffic_;
    std::int64_t contacts_;
    const double* radius_;
    std::vector<double> state_, force_;
};

}  // namespace epc_bench
