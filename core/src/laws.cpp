#include "epcontact/core/laws.hpp"

namespace epcontact {

AnyLaw make_law(const LawSetup& setup) {
    AnyLaw law;
    law.id = setup.law;
    with_law(setup.law, [&](auto tag) {
        using Law = decltype(tag);
        if (setup.parameter_count > static_cast<int>(Law::parameter_names.size()))
            fail(Status::invalid_argument, std::string("parameter_count = ") + std::to_string(setup.parameter_count) +
                                               ": law " + Law::name + " takes at most " +
                                               std::to_string(Law::parameter_names.size()) + " parameters");
        law.parameters = Law::make(setup);
    });
    return law;
}

}  // namespace epcontact
