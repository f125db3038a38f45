// The private extension module epcontact._core: a thin pybind11 layer over the C ABI (epcontact.h).
// No physics here: every number comes from an epc_* call. Each .cpp binds one part of the header.
#pragma once

#include <cstdint>

#include <pybind11/pybind11.h>

#include "epcontact/epcontact.h"

namespace epcontact::python {

namespace py = pybind11;

// Raises the epcontact.errors exception that matches `status`, carrying epc_last_error() of this thread.
// Must be called right after the failing epc_* call, before any other call could overwrite the message.
[[noreturn]] void raise_status(int32_t status);

inline void check(int32_t status) {
    if (status != EPC_OK) raise_status(status);
}

// A law handle (immutable once created, so it may be shared by threads and by many contacts). Either owned
// (made by epc_law_create, destroyed here) or borrowed from a scene, which owns it; the Python object of a
// borrowed law keeps its scene alive (py::keep_alive in scene.cpp).
class LawHandle {
public:
    explicit LawHandle(const epc_law_config& config);
    explicit LawHandle(const epc_law* borrowed);
    ~LawHandle() { epc_law_destroy(&owned_); }
    LawHandle(const LawHandle&) = delete;
    LawHandle& operator=(const LawHandle&) = delete;

    const epc_law* get() const { return law_; }
    int64_t state_size() const { return state_size_; }
    int32_t effects() const { return effects_; }
    bool owned() const { return owned_ != nullptr; }

private:
    void query();  // state size and effects, asked once
    epc_law* owned_ = nullptr;
    const epc_law* law_ = nullptr;
    int64_t state_size_ = 0;
    int32_t effects_ = 0;
};

void bind_status(py::module_& m);     // versions, status strings, constants
void bind_catalogue(py::module_& m);  // law catalogue, effective radius and mass
void bind_law(py::module_& m);        // Law: create, state slots, scales, normal impact, batch_update
void bind_contact(py::module_& m);    // Contact: the per-contact handle
void bind_scene(py::module_& m);      // Scene: scene files and the laws they hold
void bind_batch(py::class_<LawHandle>& law);  // Law.batch_update on numpy arrays

}  // namespace epcontact::python
