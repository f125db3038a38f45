// PYBIND11_MODULE for epcontact._core. Users import the pure-Python package `epcontact`, not this module.
#include "core.hpp"

PYBIND11_MODULE(_core, m) {
    m.doc() = "Private extension of epcontact: the C ABI epcontact.h, bound one call at a time.";
    epcontact::python::bind_status(m);
    epcontact::python::bind_catalogue(m);
    epcontact::python::bind_law(m);
    epcontact::python::bind_contact(m);
    epcontact::python::bind_scene(m);
}
