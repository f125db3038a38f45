// State that survives versions: checkpoint.txt was written by an earlier library (write_checkpoint.cpp says how);
// this library must load every stored state through the public ABI and continue it to the very same numbers, bit
// for bit: through the contact handle, through epc_contact_update for the bare laws, and through the batch call
// with SoA and AoS state, on the scalar batch kernel and on the one the library chooses (the vector kernel: bit for
// bit too, except the laws whose fits it computes with vector exp, log and pow, within 1e-14; Continue::batch).
// Slot names must match too: a state layout may only change with a new record format.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "../support/vector_bound.hpp"
#include "checkpoint_io.hpp"

namespace {

struct File {
    std::string written_by, error;
    std::vector<checkpoint::Record> records;
    bool ok = false;
};

const File& file() {
    static const File f = [] {
        File x;
        x.ok = checkpoint::read(EPC_CHECKPOINT_FILE, &x.written_by, &x.records, &x.error);
        return x;
    }();
    return f;
}

std::string hex(double x) {
    char s[40];
    std::snprintf(s, sizeof s, "%a", x);
    return s;
}

// Bit-identical (so -0 differs from +0 and NaN payloads count), reported in hex.
#define EXPECT_BITS(got, want, what) \
    EXPECT_TRUE(std::memcmp(&(got), &(want), sizeof(double)) == 0) << (what) << ": " << hex(got) << " != " << hex(want)

struct LawDeleter {
    void operator()(epc_law* law) const { epc_law_destroy(&law); }
};
struct ContactDeleter {
    void operator()(epc_contact* c) const { epc_contact_destroy(&c); }
};

TEST(Checkpoint, FileIsComplete) {
    ASSERT_TRUE(file().ok) << file().error;
    // 9 laws x 9 effect variants when it was written; a later library may add records, never drop them.
    EXPECT_GE(file().records.size(), 81u);
    int with_state = 0;
    for (const auto& r : file().records) with_state += r.state.empty() ? 0 : 1;
    EXPECT_GE(with_state, 72) << "every law but hertz keeps state";
}

struct Continue : testing::TestWithParam<size_t> {
    const checkpoint::Record& record() const { return file().records[GetParam()]; }
    void SetUp() override {
        ASSERT_TRUE(file().ok) << file().error;
        const checkpoint::Record& r = record();
        int32_t id = 0;
        ASSERT_EQ(epc_law_from_name(r.law_name.c_str(), &id), EPC_OK) << epc_last_error();
        ASSERT_EQ(id, r.config.law) << r.law_name << " changed its id";
        // A law whose constants were refitted since keeps those of 0.1.0 as `calibration` 1 (docs/state.md): the
        // records were written with them, so they continue under them. (Parameter 0 = the default then meant them.)
        epc_law_config config = r.config;
        int32_t k = -1;
        if (file().written_by == "0.1.0" && epc_law_parameter_index(config.law, "calibration", &k) == EPC_OK &&
            (k >= config.parameter_count || config.parameters[k] == 0.0))
            ASSERT_EQ(epc_law_config_set_parameter(&config, "calibration", 1.0), EPC_OK) << epc_last_error();
        epc_law* l = nullptr;
        ASSERT_EQ(epc_law_create(&config, &l), EPC_OK) << epc_last_error();
        law.reset(l);
        int64_t slots = -1;
        ASSERT_EQ(epc_law_state_size(law.get(), &slots), EPC_OK);
        ASSERT_EQ(slots, static_cast<int64_t>(r.slot_names.size())) << "the state layout changed";
        for (int64_t k = 0; k < slots; ++k) {
            const char* name = nullptr;
            ASSERT_EQ(epc_law_state_slot_name(law.get(), k, &name), EPC_OK);
            EXPECT_EQ(std::string(name), r.slot_names[static_cast<size_t>(k)]) << "slot " << k;
        }
        // The records of 0.1.0 are layout version 1 (docs/state.md): a later layout needs a converting reader.
        int32_t layout = 0;
        ASSERT_EQ(epc_law_state_layout_version(law.get(), &layout), EPC_OK) << epc_last_error();
        if (file().written_by == "0.1.0") ASSERT_EQ(layout, 1) << r.law_name << ": the 0.1.0 layout changed";
    }
    std::unique_ptr<epc_contact, ContactDeleter> contact_at_stored_state() {
        const checkpoint::Record& r = record();
        epc_contact* c = nullptr;
        EXPECT_EQ(epc_contact_create(law.get(), r.effective_radius, r.effective_mass, &c), EPC_OK) << epc_last_error();
        EXPECT_EQ(epc_contact_set_state(c, r.state.data(), static_cast<int64_t>(r.state.size())), EPC_OK)
            << "the stored state is refused: " << epc_last_error();
        return std::unique_ptr<epc_contact, ContactDeleter>(c);
    }
    void batch(bool aos, bool scalar_kernel);
    std::unique_ptr<epc_law, LawDeleter> law;
};

TEST_P(Continue, ThroughTheHandle) {
    const checkpoint::Record& r = record();
    auto contact = contact_at_stored_state();
    ASSERT_NE(contact, nullptr);
    for (size_t s = 0; s < r.continuation.size(); ++s) {
        const checkpoint::Step& step = r.continuation[s];
        epc_contact_output out{};
        out.struct_size = sizeof out;
        ASSERT_EQ(epc_contact_update_effects(contact.get(), &step.input, &out), EPC_OK) << epc_last_error();
        const epc_contact_output& want = step.output;
        const std::string at = "step " + std::to_string(s) + " ";
        EXPECT_BITS(out.force, want.force, at + "force");
        EXPECT_BITS(out.stiffness, want.stiffness, at + "stiffness");
        EXPECT_BITS(out.contact_radius, want.contact_radius, at + "contact radius");
        EXPECT_EQ(out.branch, want.branch) << at << "branch";
        for (int d = 0; d < 3; ++d) {
            EXPECT_BITS(out.tangential_force[d], want.tangential_force[d], at + "tangential force " + std::to_string(d));
            EXPECT_BITS(out.rolling_torque[d], want.rolling_torque[d], at + "rolling torque " + std::to_string(d));
        }
    }
    std::vector<double> state(r.final_state.size());
    ASSERT_EQ(epc_contact_get_state(contact.get(), state.data(), static_cast<int64_t>(state.size())), EPC_OK);
    for (size_t k = 0; k < state.size(); ++k) EXPECT_BITS(state[k], r.final_state[k], r.slot_names[k]);
}

// epc_contact_update has no effect inputs: the records of bare laws only (instantiated below).
struct ContinueBare : Continue {};

TEST_P(ContinueBare, ThroughThePlainUpdate) {
    const checkpoint::Record& r = record();
    auto contact = contact_at_stored_state();
    ASSERT_NE(contact, nullptr);
    for (size_t s = 0; s < r.continuation.size(); ++s) {
        const checkpoint::Step& step = r.continuation[s];
        double f = -1, k = -1, a = -1;
        ASSERT_EQ(epc_contact_update(contact.get(), step.input.overlap, &f, &k, &a), EPC_OK) << epc_last_error();
        const std::string at = "step " + std::to_string(s) + " ";
        EXPECT_BITS(f, step.output.force, at + "force");
        EXPECT_BITS(k, step.output.stiffness, at + "stiffness");
        EXPECT_BITS(a, step.output.contact_radius, at + "contact radius");
    }
}

// Two copies of the stored contact in one batch, state SoA (slot-major) or AoS (contact-major, as LAMMPS history).
// The batch kernel the library chooses (the vector kernel where the CPU has one) or the scalar one
// (EPCONTACT_BATCH_KERNEL=scalar). Bit for bit, except the vector kernel on the laws whose fits it computes with
// kernels/lane_math.hpp's exp, log and pow instead of glibc's: within 1e-14 relative of the stored value on the
// record's scale, the largest magnitude stored for that quantity over the continuation (tests/support/
// vector_bound.hpp: near the opening point the force tends to zero, its error does not); their scalar batch, as the
// handle, stays bit for bit.
struct BatchKernel {
    explicit BatchKernel(bool scalar) {
        if (scalar) setenv("EPCONTACT_BATCH_KERNEL", "scalar", 1);
    }
    ~BatchKernel() { unsetenv("EPCONTACT_BATCH_KERNEL"); }
};

void Continue::batch(bool aos, bool scalar_kernel) {
    const checkpoint::Record& r = record();
    const BatchKernel kernel(scalar_kernel);
    const bool bounded = !scalar_kernel && vector_bound::takes_vector_math(r.law_name);
    double force_scale = 0, stiffness_scale = 0, radius_scale = 0, tangential_scale = 0;
    for (const checkpoint::Step& step : r.continuation) {
        force_scale = std::max(force_scale, std::fabs(step.output.force));
        stiffness_scale = std::max(stiffness_scale, std::fabs(step.output.stiffness));
        radius_scale = std::max(radius_scale, std::fabs(step.output.contact_radius));
        for (int d = 0; d < 3; ++d) tangential_scale = std::max(tangential_scale, std::fabs(step.output.tangential_force[d]));
    }
    // EXPECT_BITS, or for a bounded law's vector kernel the bound (and the largest difference, reported below).
    double worst = 0;
    auto expect = [&](double got, double want, double scale, const std::string& what) {
        if (!bounded) {
            EXPECT_BITS(got, want, what);
            return;
        }
        const double d = vector_bound::difference(got, want, scale);
        worst = std::max(worst, d);
        EXPECT_LE(d, vector_bound::relative) << what << ": " << hex(got) << " vs " << hex(want) << " (scale " << scale << ")";
    };
    constexpr int64_t n = 2;
    const int64_t slots = static_cast<int64_t>(r.state.size());
    std::vector<double> state(static_cast<size_t>(n * slots));
    auto slot = [&](int64_t i, int64_t k) -> double& { return state[aos ? i * slots + k : k * n + i]; };
    for (int64_t i = 0; i < n; ++i)
        for (int64_t k = 0; k < slots; ++k) slot(i, k) = r.state[static_cast<size_t>(k)];
    double force[n], stiffness[n], contact_radius[n], tangential_force[3 * n], rolling_torque[3 * n];
    int32_t branch[n];
    for (size_t s = 0; s < r.continuation.size(); ++s) {
        const epc_contact_input& in = r.continuation[s].input;
        epc_batch b;
        epc_batch_init(&b);
        b.count = n;
        b.overlap = &in.overlap; // stride 0 broadcasts the one input to both contacts
        b.overlap_stride = 0;
        b.effective_radius = &r.effective_radius;
        b.effective_radius_stride = 0;
        b.effective_mass = &r.effective_mass;
        b.effective_mass_stride = 0;
        b.overlap_rate = &in.overlap_rate;
        b.overlap_rate_stride = 0;
        b.normal = in.normal;
        b.normal_stride = 0;
        b.tangential_increment = in.tangential_increment;
        b.tangential_increment_stride = 0;
        b.rotation_increment = in.rotation_increment;
        b.rotation_increment_stride = 0;
        b.state = slots > 0 ? state.data() : nullptr;
        b.state_slot_stride = aos ? 1 : n;
        b.state_contact_stride = aos ? slots : 1;
        b.force = force;
        b.stiffness = stiffness;
        b.contact_radius = contact_radius;
        b.branch = branch;
        b.tangential_force = tangential_force;
        b.rolling_torque = rolling_torque;
        ASSERT_EQ(epc_batch_update(law.get(), &b), EPC_OK) << "step " << s << ": " << epc_last_error();
        const epc_contact_output& want = r.continuation[s].output;
        for (int64_t i = 0; i < n; ++i) {
            const std::string at = "step " + std::to_string(s) + " contact " + std::to_string(i) + " ";
            expect(force[i], want.force, force_scale, at + "force");
            expect(stiffness[i], want.stiffness, stiffness_scale, at + "stiffness");
            expect(contact_radius[i], want.contact_radius, radius_scale, at + "contact radius");
            EXPECT_EQ(branch[i], want.branch) << at << "branch";
            for (int d = 0; d < 3; ++d) {
                if (r.config.effects & EPC_EFFECT_TANGENTIAL) {
                    expect(tangential_force[3 * i + d], want.tangential_force[d], tangential_scale, at + "tangential force");
                }
                if (r.config.effects & EPC_EFFECT_ROLLING) {
                    EXPECT_BITS(rolling_torque[3 * i + d], want.rolling_torque[d], at + "rolling torque");
                }
            }
        }
    }
    for (int64_t i = 0; i < n; ++i)
        for (int64_t k = 0; k < slots; ++k)
            expect(slot(i, k), r.final_state[static_cast<size_t>(k)], std::fabs(r.final_state[static_cast<size_t>(k)]),
                   r.slot_names[static_cast<size_t>(k)]);
    if (bounded) std::cout << "[vector bound] " << r.law_name << ": largest relative difference " << worst << "\n";
}

TEST_P(Continue, ThroughTheBatchSoA) { batch(false, false); }
TEST_P(Continue, ThroughTheBatchAoS) { batch(true, false); }
TEST_P(Continue, ThroughTheScalarBatchSoA) { batch(false, true); }
TEST_P(Continue, ThroughTheScalarBatchAoS) { batch(true, true); }

std::vector<size_t> indices(bool bare_only) {
    std::vector<size_t> all;
    for (size_t i = 0; i < file().records.size(); ++i)
        if (!bare_only || file().records[i].config.effects == 0) all.push_back(i);
    return all;
}

std::string record_name(const testing::TestParamInfo<size_t>& info) {
    const checkpoint::Record& r = file().records[info.param];
    return std::to_string(info.param) + "_" + r.law_name + "_effects" + std::to_string(r.config.effects) +
           (r.config.second_body == EPC_BODY_RIGID_FLAT ? "_flat" : "_spheres");
}

INSTANTIATE_TEST_SUITE_P(Stored, Continue, testing::ValuesIn(indices(false)), record_name);
INSTANTIATE_TEST_SUITE_P(Stored, ContinueBare, testing::ValuesIn(indices(true)), record_name);

}  // namespace
