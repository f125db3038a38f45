#include "scenario.hpp"

#include <cmath>

namespace scenario {

namespace {

// The overlap path in units of the reference overlap: loading into the plastic range, partial unloading, re-loading
// past the old maximum, separation, chattering about first touch, and deep re-loads. Linear between waypoints.
constexpr double waypoints[] = {0,    2.0,  1.0, 4.0, 3.5,  6.0, 0.5,  -0.3, 0.02, 0.004,
                                0.03, 0.0,  9.0, 2.0, 14.0, 13.0, 14.5, 0.1,  25.0, -1.0};
constexpr int64_t waypoint_count = sizeof waypoints / sizeof waypoints[0];
constexpr int64_t steps_per_leg = 6;
constexpr double time_step = 1e-6; // s, for the overlap rate

double path(double reference, int64_t contact, int64_t step) {
    const double amplitude = 0.6 + 0.1 * static_cast<double>(contact % 13);
    const int64_t s = step + contact % 17;
    const int64_t leg = (s / steps_per_leg) % (waypoint_count - 1);
    const double t = static_cast<double>(s % steps_per_leg) / steps_per_leg;
    return reference * amplitude * (waypoints[leg] + t * (waypoints[leg + 1] - waypoints[leg]));
}

}  // namespace

std::vector<LawEntry> catalogue() {
    std::vector<LawEntry> laws;
    for (int32_t i = 0; i < epc_law_count(); ++i) {
        epc_law_info info{};
        info.struct_size = sizeof info;
        if (epc_law_info_get(i, &info) == EPC_OK) laws.push_back(LawEntry{info.law, info.name});
    }
    return laws;
}

epc_law_config config(int32_t law, int32_t effects, bool rigid_flat, int32_t rolling_model) {
    epc_law_config c;
    epc_law_config_init(&c);
    c.law = law;
    c.second_body = rigid_flat ? EPC_BODY_RIGID_FLAT : EPC_BODY_SPHERE;
    c.material1 = epc_material{210e9, 0.3, 1.0e9};
    c.material2 = epc_material{70e9, 0.33, 0.3e9};
    c.effects = effects;
    c.restitution = 0.6;
    c.friction_coefficient = 0.3;
    c.rolling_friction = 0.02;
    c.rolling_model = rolling_model;
    return c;
}

epc_law* create(const epc_law_config& c, std::string* message) {
    epc_law* law = nullptr;
    if (epc_law_create(&c, &law) != EPC_OK && message) *message = epc_last_error();
    return law;
}

double reference_overlap(const epc_law* law) {
    epc_law_scales s{};
    s.struct_size = sizeof s;
    if (epc_law_scales_get(law, radius, &s) != EPC_OK) return 0;
    return s.yield_overlap > 0 ? s.yield_overlap : 1e-4 * radius;
}

Step step(double reference, int64_t contact, int64_t k) {
    Step s{};
    s.overlap = path(reference, contact, k);
    s.overlap_rate = (path(reference, contact, k + 1) - path(reference, contact, k - 1)) / (2 * time_step);
    const double c = static_cast<double>(contact), x = static_cast<double>(k);
    const double theta = 0.4 + 0.002 * x, phi = 0.7 * c + 0.003 * x;
    s.normal[0] = std::sin(theta) * std::cos(phi);
    s.normal[1] = std::sin(theta) * std::sin(phi);
    s.normal[2] = std::cos(theta);
    const double t = 0.05 * reference;
    s.tangential_increment[0] = t * std::cos(0.31 * x + c);
    s.tangential_increment[1] = t * std::sin(0.17 * x);
    s.tangential_increment[2] = 0.2 * t * std::cos(0.05 * x);
    s.rotation_increment[0] = 1e-4 * std::sin(0.23 * x + c);
    s.rotation_increment[1] = 1e-4 * std::cos(0.11 * x);
    s.rotation_increment[2] = 0.5e-4;
    return s;
}

epc_contact_input input(const Step& s) {
    epc_contact_input in{};
    in.struct_size = sizeof in;
    in.overlap = s.overlap;
    in.overlap_rate = s.overlap_rate;
    for (int d = 0; d < 3; ++d) {
        in.normal[d] = s.normal[d];
        in.tangential_increment[d] = s.tangential_increment[d];
        in.rotation_increment[d] = s.rotation_increment[d];
    }
    return in;
}

Batch::Batch(const epc_law* law, int64_t n, bool aos_layout) : count(n), slots(0), aos(aos_layout) {
    epc_law_state_size(law, &slots);
    inputs.assign(static_cast<size_t>(n * IN_FIELDS), 0.0);
    outputs.assign(static_cast<size_t>(n * OUT_FIELDS), 0.0);
    state.assign(static_cast<size_t>(n * slots), 0.0);
    branch.assign(static_cast<size_t>(n), -1);
    for (int64_t i = 0; i < n; ++i) {
        in(i, RADIUS) = radius;
        in(i, MASS) = mass;
    }
}

void Batch::fill(double reference, int64_t k, int64_t begin, int64_t end) {
    for (int64_t i = begin; i < end; ++i) {
        const Step s = step(reference, i, k);
        in(i, OVERLAP) = s.overlap;
        in(i, RATE) = s.overlap_rate;
        for (int d = 0; d < 3; ++d) {
            in(i, NORMAL, d) = s.normal[d];
            in(i, TANGENTIAL, d) = s.tangential_increment[d];
            in(i, ROTATION, d) = s.rotation_increment[d];
        }
    }
}

epc_batch Batch::view(int64_t begin, int64_t end) {
    epc_batch b;
    epc_batch_init(&b);
    b.count = end - begin;
    const int64_t in_stride = aos ? IN_FIELDS : 1, out_stride = aos ? OUT_FIELDS : 1;
    const int64_t vin = aos ? IN_FIELDS : 3, vout = aos ? OUT_FIELDS : 3;
    b.overlap = &in(begin, OVERLAP);
    b.overlap_rate = &in(begin, RATE);
    b.effective_radius = &in(begin, RADIUS);
    b.effective_mass = &in(begin, MASS);
    b.overlap_stride = b.overlap_rate_stride = b.effective_radius_stride = b.effective_mass_stride = in_stride;
    b.normal = &in(begin, NORMAL);
    b.tangential_increment = &in(begin, TANGENTIAL);
    b.rotation_increment = &in(begin, ROTATION);
    b.normal_stride = b.tangential_increment_stride = b.rotation_increment_stride = vin;
    b.force = &out(begin, FORCE);
    b.stiffness = &out(begin, STIFFNESS);
    b.contact_radius = &out(begin, CONTACT_RADIUS);
    b.force_stride = b.stiffness_stride = b.contact_radius_stride = out_stride;
    b.tangential_force = &out(begin, TANGENTIAL_FORCE);
    b.rolling_torque = &out(begin, ROLLING_TORQUE);
    b.tangential_force_stride = b.rolling_torque_stride = vout;
    b.branch = branch.data() + begin;
    b.branch_stride = 1;
    if (slots > 0) {
        b.state = state.data() + (aos ? begin * slots : begin);
        b.state_slot_stride = aos ? 1 : count;
        b.state_contact_stride = aos ? slots : 1;
    }
    return b;
}

}  // namespace scenario
