// A scene description (JSON): materials, which pairs of them interact, and per pair the normal law and its effects.
// Everything is validated at load time; every message starts with the key path of the offending value
// ("interactions[1].effects.tangential.friction_coefficient = -1: ..."). Format: README "Scene files".
#pragma once

#include <string>
#include <vector>

#include "epcontact/core/laws.hpp"

namespace epcontact {

struct SceneMaterial {
    std::string name;
    Material material;
    double density = 0.0;   // kg/m³, 0 if not given
    bool rigid_flat = false; // a rigid wall: interacts as EPC_BODY_RIGID_FLAT
};

struct SceneInteraction {
    std::string body1, body2; // material names; body2 may be a rigid flat
    LawSetup setup;
    AnyLaw law;
};

struct Scene {
    std::vector<SceneMaterial> materials;
    std::vector<SceneInteraction> interactions;
    // The interaction of two materials in either order, or nullptr if they do not interact.
    const SceneInteraction* find(const std::string& a, const std::string& b) const;
};

// Parses and validates; throws Error (invalid_argument / unknown_law / unsupported) naming the key path.
Scene parse_scene(const std::string& json_text);
Scene load_scene_file(const std::string& path);

}  // namespace epcontact
