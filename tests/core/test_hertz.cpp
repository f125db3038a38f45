// Hertz against its closed form, for a flat and for dissimilar spheres.
#include <gtest/gtest.h>

#include <cmath>

#include "reference.hpp"

TEST(Hertz, ForceStiffnessAndRadiusMatchClosedForm) {
    const ref::Pair pairs[] = {ref::steel_on_flat(), ref::Pair{70e9, 0.33, 0, false, 3e9, 0.4, 0}};
    for (const auto& pair : pairs) {
        auto law = ref::make_law(EPC_LAW_HERTZ, pair);
        const double R = 2.5e-3, Es = pair.effective_modulus();
        auto contact = ref::make_contact(law.get(), R);
        for (double d : {1e-12, 1e-9, 3.7e-7, 1e-5, 2e-4}) {
            double f, k, a;
            ASSERT_EQ(epc_contact_update(contact.get(), d, &f, &k, &a), EPC_OK);
            EXPECT_NEAR(f, ref::hertz_force(Es, R, d), 1e-14 * ref::hertz_force(Es, R, d));
            EXPECT_NEAR(k, 2 * Es * std::sqrt(R * d), 1e-14 * k);  // dF/dδ = 2 E* a
            EXPECT_NEAR(a, std::sqrt(R * d), 1e-15 * a);
        }
    }
}

TEST(Hertz, SeparationGivesZeroForceAndIsNotAnError) {
    auto law = ref::make_law(EPC_LAW_HERTZ, ref::steel_on_flat());
    auto contact = ref::make_contact(law.get(), 1e-3);
    for (double d : {0.0, -1e-9, -1.0}) {
        EXPECT_EQ(ref::force_at(contact.get(), d), 0.0);
        int32_t branch = -1;
        ASSERT_EQ(epc_contact_branch(contact.get(), &branch), EPC_OK);
        EXPECT_EQ(branch, EPC_BRANCH_SEPARATED);
    }
}

TEST(Hertz, IdenticalSpheresEqualSphereOnFlatAtHalfOverlap) {
    // Spec, Conventions: two identical spheres with total overlap δ give the same force as one sphere on a rigid
    // flat (E* = E/(1−ν²), R* = R) at overlap δ/2.
    const double E = 8e9, nu = 0.3, R = 1e-3;
    auto pair_law = ref::make_law(EPC_LAW_HERTZ, ref::Pair{E, nu, 0, false, E, nu, 0});
    auto flat_law = ref::make_law(EPC_LAW_HERTZ, ref::Pair{E, nu, 0, true, 0, 0, 0});
    double Rs = 0;
    ASSERT_EQ(epc_effective_radius(R, R, &Rs), EPC_OK);
    auto pair_contact = ref::make_contact(pair_law.get(), Rs);
    auto flat_contact = ref::make_contact(flat_law.get(), R);
    const double d = 4e-6;
    EXPECT_NEAR(ref::force_at(pair_contact.get(), d), ref::force_at(flat_contact.get(), d / 2),
                1e-13 * ref::force_at(flat_contact.get(), d / 2));
}
