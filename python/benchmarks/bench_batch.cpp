// The C++ side of bench_batch.py: times epc_batch_update on the data file the script wrote, so both sides run
// the very same contacts. Usage: epc_bench_batch DATA REPEATS FORCES_OUT
// DATA (native endianness): int64 count, int64 law id, double E, nu, sigma_y, then count overlaps, count radii and
// the count x state_size initial state (AoS). Prints one line per repeat: the wall time of the call in ns.
// Each repeat starts from the initial state (copied outside the timed region). The forces of the last repeat go
// to FORCES_OUT so the script can check that both sides computed the same bits.
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "epcontact/epcontact.h"

namespace {

template <class T>
void read(std::FILE* f, T* out, size_t n) {
    if (std::fread(out, sizeof(T), n, f) != n) {
        std::fprintf(stderr, "epc_bench_batch: data file too short\n");
        std::exit(2);
    }
}

void check(int32_t status) {
    if (status != EPC_OK) {
        std::fprintf(stderr, "epc_bench_batch: %s\n", epc_last_error());
        std::exit(2);
    }
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 4) {
        std::fprintf(stderr, "usage: epc_bench_batch DATA REPEATS FORCES_OUT\n");
        return 2;
    }
    std::FILE* f = std::fopen(argv[1], "rb");
    if (!f) {
        std::perror(argv[1]);
        return 2;
    }
    int64_t count = 0, law_id = 0;
    double material[3];
    read(f, &count, 1);
    read(f, &law_id, 1);
    read(f, material, 3);

    epc_law_config config;
    check(epc_law_config_init(&config));
    config.law = static_cast<int32_t>(law_id);
    config.second_body = EPC_BODY_RIGID_FLAT;
    config.material1 = epc_material{material[0], material[1], material[2]};
    epc_law* law = nullptr;
    check(epc_law_create(&config, &law));
    int64_t state_size = 0;
    check(epc_law_state_size(law, &state_size));

    std::vector<double> overlap(count), radius(count), state0(count * state_size), state(count * state_size),
        force(count);
    read(f, overlap.data(), count);
    read(f, radius.data(), count);
    read(f, state0.data(), state0.size());
    std::fclose(f);

    epc_batch batch;
    check(epc_batch_init(&batch));
    batch.count = count;
    batch.overlap = overlap.data();
    batch.effective_radius = radius.data();
    batch.state = state.data();
    batch.state_slot_stride = 1;
    batch.state_contact_stride = state_size;
    batch.force = force.data();

    const int repeats = std::atoi(argv[2]);
    for (int r = 0; r < repeats; ++r) {
        std::copy(state0.begin(), state0.end(), state.begin());
        const auto start = std::chrono::steady_clock::now();
        check(epc_batch_update(law, &batch));
        const auto stop = std::chrono::steady_clock::now();
        std::printf("%lld\n", static_cast<long long>(std::chrono::duration_cast<std::chrono::nanoseconds>(stop - start).count()));
    }
    std::FILE* out = std::fopen(argv[3], "wb");
    if (!out || std::fwrite(force.data(), sizeof(double), count, out) != static_cast<size_t>(count)) return 2;
    std::fclose(out);
    epc_law_destroy(&law);
    return 0;
}
