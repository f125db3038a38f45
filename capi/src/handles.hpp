// What the opaque handles of the C ABI hold: the core's objects, nothing more.
#pragma once

#include "epcontact/core/kernels/contact.hpp"
#include "epcontact/core/laws.hpp"

struct epc_law {
    epcontact::AnyLaw law;
};

struct epc_contact {
    epcontact::Contact contact;
};
