// Law.batch_update: epc_batch_update over numpy arrays, in place, without copies of anything the call writes.
//
// numpy strides map onto the C ABI's element strides, so any layout the C ABI accepts works as it is:
//   - inputs (overlap, effective_radius, effective_mass): anything numpy can turn into float64, length `count`
//     or a scalar / length 1 (broadcast with stride 0). Converting an input is harmless, so it may be copied.
//   - outputs and state: must already be float64 (branch: int32), writeable and aligned, with non-negative
//     strides that are whole elements. They are never converted: a copy would silently swallow the results.
//     state has shape (count, state_size): C order is the AoS layout of LAMMPS-style history, Fortran order
//     (or the transpose of a (state_size, count) array) the SoA layout; both are passed as they are.
//   - vectors (normal, tangential_increment, rotation_increment; outputs tangential_force, rolling_torque) have
//     shape (count, 3) with the three components adjacent (the C ABI's layout); an input may also be one (3,)
//     vector for all contacts.
#include <string>

#include <pybind11/numpy.h>

#include "core.hpp"

namespace epcontact::python {

namespace {

using npy = py::detail::npy_api;

struct Input {
    py::array_t<double> array;  // keeps a converted copy alive during the call
    const double* data = nullptr;
    int64_t stride = 0;
};

Input input(const py::handle& object, const char* name, int64_t count) {
    Input in;
    in.array = py::array_t<double, py::array::forcecast>::ensure(object);
    if (!in.array) {
        PyErr_Clear();
        throw py::type_error(std::string(name) + ": cannot be read as float64 numbers");
    }
    if (in.array.ndim() > 1)
        throw py::value_error(std::string(name) + ": must be a scalar or one-dimensional, got " +
                              std::to_string(in.array.ndim()) + " dimensions");
    const int64_t size = in.array.ndim() == 0 ? 1 : in.array.shape(0);
    if (size != count && size != 1)
        throw py::value_error(std::string(name) + ": has " + std::to_string(size) + " elements, expected count = " +
                              std::to_string(count) + " (or 1 to broadcast)");
    const int64_t bytes = in.array.ndim() == 0 ? 0 : in.array.strides(0);
    if (bytes < 0 || bytes % static_cast<int64_t>(sizeof(double)) != 0 || !(in.array.flags() & npy::NPY_ARRAY_ALIGNED_))
        in.array = py::array_t<double, py::array::forcecast | py::array::c_style>::ensure(in.array);
    in.data = in.array.data();
    in.stride = (size == 1) ? 0 : (in.array.ndim() == 0 ? 0 : in.array.strides(0) / int64_t{sizeof(double)});
    return in;
}

// A (count, 3) or (3,) input: components adjacent, contacts `stride` apart (0 = one vector for all).
Input vector_input(const py::handle& object, const char* name, int64_t count) {
    Input in;
    in.array = py::array_t<double, py::array::forcecast>::ensure(object);
    if (!in.array) {
        PyErr_Clear();
        throw py::type_error(std::string(name) + ": cannot be read as float64 numbers");
    }
    const bool single = in.array.ndim() == 1 && in.array.shape(0) == 3;
    if (!single && !(in.array.ndim() == 2 && in.array.shape(1) == 3 && (in.array.shape(0) == count || in.array.shape(0) == 1)))
        throw py::value_error(std::string(name) + ": must have shape (count, 3) = (" + std::to_string(count) +
                              ", 3) or (3,)");
    const int64_t item = sizeof(double);
    const bool adjacent = in.array.strides(in.array.ndim() - 1) == item;
    const bool rows_ok = single || (in.array.strides(0) >= 0 && in.array.strides(0) % item == 0);
    if (!adjacent || !rows_ok || !(in.array.flags() & npy::NPY_ARRAY_ALIGNED_))
        in.array = py::array_t<double, py::array::forcecast | py::array::c_style>::ensure(in.array);
    in.data = in.array.data();
    in.stride = (single || in.array.shape(0) == 1) ? 0 : in.array.strides(0) / item;
    return in;
}

// An array the call writes into: checked, never converted. Returns its element strides.
template <class T>
T* output(const py::handle& object, const char* name, const char* dtype, py::ssize_t ndim,
          const py::ssize_t* shape, int64_t* strides) {
    if (!py::isinstance<py::array>(object))
        throw py::type_error(std::string(name) + ": must be a numpy.ndarray of " + dtype + " (it is written in place), got " +
                             std::string(py::str(py::type::of(object).attr("__name__"))));
    auto array = py::reinterpret_borrow<py::array>(object);
    if (!py::isinstance<py::array_t<T>>(array))
        throw py::type_error(std::string(name) + ": dtype " + std::string(py::str(array.dtype())) + ", expected " +
                             dtype + " (outputs are written in place and never converted)");
    if (!array.writeable()) throw py::value_error(std::string(name) + ": array is read-only");
    if (!(array.flags() & npy::NPY_ARRAY_ALIGNED_)) throw py::value_error(std::string(name) + ": array is not aligned");
    if (array.ndim() != ndim)
        throw py::value_error(std::string(name) + ": must have " + std::to_string(ndim) + " dimension(s), got " +
                              std::to_string(array.ndim()));
    for (py::ssize_t d = 0; d < ndim; ++d) {
        if (array.shape(d) != shape[d]) {
            std::string want = "(", got = "(";
            for (py::ssize_t e = 0; e < ndim; ++e) {
                want += (e ? ", " : "") + std::to_string(shape[e]);
                got += (e ? ", " : "") + std::to_string(array.shape(e));
            }
            throw py::value_error(std::string(name) + ": shape " + got + (ndim == 1 ? ",)" : ")") + ", expected " +
                                  want + (ndim == 1 ? ",)" : ")"));
        }
        const int64_t bytes = array.strides(d);
        if (bytes < 0 || bytes % static_cast<int64_t>(sizeof(T)) != 0)
            throw py::value_error(std::string(name) + ": stride of " + std::to_string(bytes) +
                                  " bytes is not a non-negative whole number of elements");
        strides[d] = bytes / static_cast<int64_t>(sizeof(T));
    }
    return static_cast<T*>(array.mutable_data());
}

// A (count, 3) output with adjacent components; returns it and sets the stride between contacts.
double* vector_output(const py::handle& object, const char* name, py::ssize_t count, int64_t* stride) {
    const py::ssize_t shape[2] = {count, 3};
    int64_t strides[2] = {0, 0};
    double* data = output<double>(object, name, "float64", 2, shape, strides);
    if (strides[1] != 1)
        throw py::value_error(std::string(name) + ": the 3 components of each vector must be adjacent in memory");
    *stride = strides[0];
    return data;
}

struct Arrays {
    py::object overlap, effective_radius, state, force, stiffness, contact_radius, branch, effective_mass,
        overlap_rate, normal, tangential_increment, rotation_increment, tangential_force, rolling_torque;
};

void batch_update(const LawHandle& law, const Arrays& a) {
    const py::object& overlap = a.overlap;
    const py::object& effective_radius = a.effective_radius;
    const py::object& state = a.state;
    const py::object& force = a.force;
    const py::object& stiffness = a.stiffness;
    const py::object& contact_radius = a.contact_radius;
    const py::object& branch = a.branch;
    const py::object& effective_mass = a.effective_mass;
    epc_batch b;
    check(epc_batch_init(&b));

    // `force` is required and fixes the count; everything else must agree with it.
    if (!py::isinstance<py::array>(force) || py::reinterpret_borrow<py::array>(force).ndim() != 1)
        throw py::type_error("force: must be a one-dimensional numpy.ndarray of float64 (it is written in place)");
    const py::ssize_t count = py::reinterpret_borrow<py::array>(force).shape(0);
    b.count = count;
    b.force = output<double>(force, "force", "float64", 1, &count, &b.force_stride);
    if (!stiffness.is_none()) b.stiffness = output<double>(stiffness, "stiffness", "float64", 1, &count, &b.stiffness_stride);
    if (!contact_radius.is_none())
        b.contact_radius = output<double>(contact_radius, "contact_radius", "float64", 1, &count, &b.contact_radius_stride);
    if (!branch.is_none()) b.branch = output<int32_t>(branch, "branch", "int32", 1, &count, &b.branch_stride);

    const py::ssize_t state_shape[2] = {count, static_cast<py::ssize_t>(law.state_size())};
    if (!state.is_none()) {
        int64_t strides[2] = {0, 0};
        double* data = output<double>(state, "state", "float64", 2, state_shape, strides);
        if (law.state_size() > 0) {
            b.state = data;
            b.state_contact_stride = strides[0];
            b.state_slot_stride = strides[1];
        }
    } else if (law.state_size() > 0) {
        throw py::value_error("state: the law keeps " + std::to_string(law.state_size()) +
                              " doubles per contact; pass an array of shape (count, " +
                              std::to_string(law.state_size()) + ")");
    }

    const Input in_overlap = input(overlap, "overlap", count);
    const Input in_radius = input(effective_radius, "effective_radius", count);
    b.overlap = in_overlap.data;
    b.overlap_stride = in_overlap.stride;
    b.effective_radius = in_radius.data;
    b.effective_radius_stride = in_radius.stride;
    Input in_mass;
    if (!effective_mass.is_none()) {
        in_mass = input(effective_mass, "effective_mass", count);
        b.effective_mass = in_mass.data;
        b.effective_mass_stride = in_mass.stride;
    }

    // Effects: inputs and outputs the law may need; absent ones stay NULL and the library says if they are required.
    Input in_rate, in_normal, in_tangential, in_rotation;
    if (!a.overlap_rate.is_none()) {
        in_rate = input(a.overlap_rate, "overlap_rate", count);
        b.overlap_rate = in_rate.data;
        b.overlap_rate_stride = in_rate.stride;
    }
    if (!a.normal.is_none()) {
        in_normal = vector_input(a.normal, "normal", count);
        b.normal = in_normal.data;
        b.normal_stride = in_normal.stride;
    }
    if (!a.tangential_increment.is_none()) {
        in_tangential = vector_input(a.tangential_increment, "tangential_increment", count);
        b.tangential_increment = in_tangential.data;
        b.tangential_increment_stride = in_tangential.stride;
    }
    if (!a.rotation_increment.is_none()) {
        in_rotation = vector_input(a.rotation_increment, "rotation_increment", count);
        b.rotation_increment = in_rotation.data;
        b.rotation_increment_stride = in_rotation.stride;
    }
    if (!a.tangential_force.is_none())
        b.tangential_force = vector_output(a.tangential_force, "tangential_force", count, &b.tangential_force_stride);
    if (!a.rolling_torque.is_none())
        b.rolling_torque = vector_output(a.rolling_torque, "rolling_torque", count, &b.rolling_torque_stride);

    int32_t status;
    {
        // The arrays stay referenced by the caller's frame and by the Input copies, so they outlive the call.
        py::gil_scoped_release release;
        status = epc_batch_update(law.get(), &b);
    }
    check(status);
}

}  // namespace

void bind_batch(py::class_<LawHandle>& law) {
    law.def(
        "batch_update",
        [](const LawHandle& self, py::object overlap, py::object effective_radius, py::object state, py::object force,
           py::object stiffness, py::object contact_radius, py::object branch, py::object effective_mass,
           py::object overlap_rate, py::object normal, py::object tangential_increment, py::object rotation_increment,
           py::object tangential_force, py::object rolling_torque) {
            batch_update(self, Arrays{overlap, effective_radius, state, force, stiffness, contact_radius, branch,
                                      effective_mass, overlap_rate, normal, tangential_increment, rotation_increment,
                                      tangential_force, rolling_torque});
        },
        py::arg("overlap"), py::arg("effective_radius"), py::arg("state").none(true), py::arg("force"),
        py::arg("stiffness").none(true) = py::none(), py::arg("contact_radius").none(true) = py::none(),
        py::arg("branch").none(true) = py::none(), py::arg("effective_mass").none(true) = py::none(),
        py::arg("overlap_rate").none(true) = py::none(), py::arg("normal").none(true) = py::none(),
        py::arg("tangential_increment").none(true) = py::none(),
        py::arg("rotation_increment").none(true) = py::none(), py::arg("tangential_force").none(true) = py::none(),
        py::arg("rolling_torque").none(true) = py::none(),
        "epc_batch_update in place on caller-owned numpy arrays (see epcontact.Law.batch_update)");
}

}  // namespace epcontact::python
