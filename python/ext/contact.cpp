// Per-contact handles: epc_contact_create / destroy / update / branch / reset / get_state / set_state.
#include <array>
#include <cstring>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "core.hpp"

namespace epcontact::python {

namespace {

// Owns an epc_contact. The Python object also keeps its law alive (py::keep_alive below), because the C ABI
// requires contacts to be destroyed before their law.
class ContactHandle {
public:
    ContactHandle(const LawHandle& law, double effective_radius, double effective_mass)
        : state_size_(law.state_size()) {
        check(epc_contact_create(law.get(), effective_radius, effective_mass, &handle_));
    }
    ~ContactHandle() { epc_contact_destroy(&handle_); }
    ContactHandle(const ContactHandle&) = delete;
    ContactHandle& operator=(const ContactHandle&) = delete;

    epc_contact* get() const { return handle_; }
    int64_t state_size() const { return state_size_; }

private:
    epc_contact* handle_ = nullptr;
    int64_t state_size_ = 0;
};

int32_t branch_of(const ContactHandle& c) {
    int32_t branch = 0;
    check(epc_contact_branch(c.get(), &branch));
    return branch;
}

}  // namespace

void bind_contact(py::module_& m) {
    py::class_<ContactHandle> contact(m, "Contact", "epc_contact: one contact's state (one thread at a time)");
    contact.def(py::init<const LawHandle&, double, double>(), py::arg("law"), py::arg("effective_radius"),
                py::arg("effective_mass"), py::keep_alive<1, 2>(), "epc_contact_create");
    contact.def(
        "update",
        [](ContactHandle& self, double overlap) {
            double force = 0, stiffness = 0, contact_radius = 0;
            check(epc_contact_update(self.get(), overlap, &force, &stiffness, &contact_radius));
            return py::make_tuple(force, stiffness, contact_radius, branch_of(self));
        },
        py::arg("overlap"), "epc_contact_update, then epc_contact_branch: (force, stiffness, contact_radius, branch)");
    contact.def(
        "update_effects",
        [](ContactHandle& self, double overlap, double overlap_rate, const std::array<double, 3>& normal,
           const std::array<double, 3>& tangential_increment, const std::array<double, 3>& rotation_increment) {
            epc_contact_input in{};
            in.struct_size = sizeof in;
            in.overlap = overlap;
            in.overlap_rate = overlap_rate;
            std::memcpy(in.normal, normal.data(), sizeof in.normal);
            std::memcpy(in.tangential_increment, tangential_increment.data(), sizeof in.tangential_increment);
            std::memcpy(in.rotation_increment, rotation_increment.data(), sizeof in.rotation_increment);
            epc_contact_output out{};
            out.struct_size = sizeof out;
            check(epc_contact_update_effects(self.get(), &in, &out));
            const auto& t = out.tangential_force;
            const auto& r = out.rolling_torque;
            return py::make_tuple(out.force, out.stiffness, out.contact_radius, out.branch, py::make_tuple(t[0], t[1], t[2]),
                                  py::make_tuple(r[0], r[1], r[2]));
        },
        py::arg("overlap"), py::arg("overlap_rate"), py::arg("normal"), py::arg("tangential_increment"),
        py::arg("rotation_increment"),
        "epc_contact_update_effects: (force, stiffness, contact_radius, branch, tangential_force, rolling_torque)");
    contact.def_property_readonly("branch", &branch_of, "epc_contact_branch");
    contact.def("reset", [](ContactHandle& self) { check(epc_contact_reset(self.get())); }, "epc_contact_reset");
    contact.def(
        "get_state",
        [](const ContactHandle& self) {
            py::array_t<double> state(self.state_size());
            check(epc_contact_get_state(self.get(), state.mutable_data(), self.state_size()));
            return state;
        },
        "epc_contact_get_state: a copy of the state");
    contact.def(
        "set_state",
        [](ContactHandle& self, py::array_t<double, py::array::c_style | py::array::forcecast> state) {
            // An input: converting or copying it is harmless. Its length goes to the C library unchanged,
            // so a wrong size fails there (EPC_ERR_CAPACITY) with the library's own message.
            if (state.ndim() != 1)
                throw py::value_error("state must be one-dimensional, got " + std::to_string(state.ndim()) +
                                      " dimensions");
            check(epc_contact_set_state(self.get(), state.data(), state.shape(0)));
        },
        py::arg("state"), "epc_contact_set_state (validated by the library)");
}

}  // namespace epcontact::python
