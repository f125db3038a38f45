#include "reference.hpp"

#include <gtest/gtest.h>

namespace ref {

epc_law_config config(int32_t law, const Pair& pair) {
    epc_law_config c;
    EXPECT_EQ(epc_law_config_init(&c), EPC_OK);
    c.law = law;
    c.second_body = pair.flat ? EPC_BODY_RIGID_FLAT : EPC_BODY_SPHERE;
    c.material1 = epc_material{pair.E1, pair.nu1, pair.sy1};
    c.material2 = epc_material{pair.E2, pair.nu2, pair.sy2};
    return c;
}

LawPtr make_law(int32_t law, const Pair& pair) { return make_law(config(law, pair)); }

LawPtr make_law(const epc_law_config& c) {
    epc_law* handle = nullptr;
    EXPECT_EQ(epc_law_create(&c, &handle), EPC_OK) << epc_last_error();
    return LawPtr(handle);
}

ContactPtr make_contact(const epc_law* law, double effective_radius, double effective_mass) {
    epc_contact* c = nullptr;
    EXPECT_EQ(epc_contact_create(law, effective_radius, effective_mass, &c), EPC_OK) << epc_last_error();
    return ContactPtr(c);
}

double force_at(epc_contact* contact, double overlap) {
    double f = -1;
    EXPECT_EQ(epc_contact_update(contact, overlap, &f, nullptr, nullptr), EPC_OK) << epc_last_error();
    return f;
}

}  // namespace ref
