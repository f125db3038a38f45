// Scene files through the C ABI: the scene owns one law handle per interaction.
#include <memory>
#include <string>
#include <vector>

#include "boundary.hpp"
#include "epcontact/core/scene.hpp"
#include "epcontact/epcontact.h"
#include "handles.hpp"

using namespace epcontact;
using epcontact::capi::guarded;
using epcontact::capi::require_pointer;

struct epc_scene {
    Scene scene;
    std::vector<std::unique_ptr<epc_law>> laws; // one per interaction, same order
};

namespace {

int32_t load(epc_scene** out, Scene (*parse)(const std::string&), const char* argument, const char* name) {
    if (out) *out = nullptr;
    return guarded([&] {
        require_pointer(out, "scene");
        require_pointer(argument, name);
        auto s = std::make_unique<epc_scene>();
        s->scene = parse(argument);
        for (const auto& i : s->scene.interactions) s->laws.push_back(std::make_unique<epc_law>(epc_law{i.law}));
        *out = s.release();
    });
}

}  // namespace

extern "C" {

int32_t epc_scene_load_file(const char* path, epc_scene** scene) { return load(scene, load_scene_file, path, "path"); }

int32_t epc_scene_load_string(const char* json, epc_scene** scene) { return load(scene, parse_scene, json, "json"); }

void epc_scene_destroy(epc_scene** scene) {
    if (!scene) return;
    delete *scene;
    *scene = nullptr;
}

int32_t epc_scene_material_count(const epc_scene* scene, int32_t* count) {
    return guarded([&] {
        require_pointer(scene, "scene");
        require_pointer(count, "count");
        *count = static_cast<int32_t>(scene->scene.materials.size());
    });
}

int32_t epc_scene_material_get(const epc_scene* scene, int32_t index, const char** name, epc_material* material,
                               double* density, int32_t* rigid_flat) {
    return guarded([&] {
        require_pointer(scene, "scene");
        const auto& all = scene->scene.materials;
        if (index < 0 || index >= static_cast<int32_t>(all.size()))
            fail(Status::invalid_argument, "index = " + std::to_string(index) + ": the scene has " +
                                               std::to_string(all.size()) + " materials");
        const SceneMaterial& m = all[index];
        if (name) *name = m.name.c_str();
        if (material) *material = epc_material{m.material.youngs_modulus, m.material.poisson_ratio, m.material.yield_stress};
        if (density) *density = m.density;
        if (rigid_flat) *rigid_flat = m.rigid_flat ? 1 : 0;
    });
}

int32_t epc_scene_law(const epc_scene* scene, const char* material1, const char* material2, const epc_law** law) {
    if (law) *law = nullptr;
    return guarded([&] {
        require_pointer(scene, "scene");
        require_pointer(material1, "material1");
        require_pointer(material2, "material2");
        require_pointer(law, "law");
        for (const char* name : {material1, material2}) {
            bool known = false;
            for (const auto& m : scene->scene.materials) known = known || m.name == name;
            if (!known) fail(Status::invalid_argument, std::string("material \"") + name + "\" is not in the scene");
        }
        const auto& list = scene->scene.interactions;
        for (size_t k = 0; k < list.size(); ++k) {
            const auto& i = list[k];
            if ((i.body1 == material1 && i.body2 == material2) || (i.body1 == material2 && i.body2 == material1)) {
                *law = scene->laws[k].get();
                return;
            }
        }
    });
}

}  // extern "C"
