// Scene files: epc_scene_load_file / load_string / destroy / material_count / material_get / law.
#include <string>

#include "core.hpp"

namespace epcontact::python {

namespace {

class SceneHandle {
public:
    explicit SceneHandle(epc_scene* scene) : scene_(scene) {}
    ~SceneHandle() { epc_scene_destroy(&scene_); }
    SceneHandle(const SceneHandle&) = delete;
    SceneHandle& operator=(const SceneHandle&) = delete;
    const epc_scene* get() const { return scene_; }

private:
    epc_scene* scene_ = nullptr;
};

SceneHandle* load(int32_t (*loader)(const char*, epc_scene**), const std::string& argument) {
    epc_scene* scene = nullptr;
    check(loader(argument.c_str(), &scene));
    return new SceneHandle(scene);
}

}  // namespace

void bind_scene(py::module_& m) {
    py::class_<SceneHandle> scene(m, "Scene", "epc_scene: materials and per-pair laws from a scene file (immutable)");
    scene.def_static("load_file", [](const std::string& path) { return load(epc_scene_load_file, path); },
                     py::arg("path"), "epc_scene_load_file");
    scene.def_static("load_string", [](const std::string& json) { return load(epc_scene_load_string, json); },
                     py::arg("json"), "epc_scene_load_string");
    scene.def("material_count", [](const SceneHandle& self) {
        int32_t count = 0;
        check(epc_scene_material_count(self.get(), &count));
        return count;
    });
    scene.def(
        "material",
        [](const SceneHandle& self, int32_t index) {
            const char* name = nullptr;
            epc_material material{};
            double density = 0;
            int32_t rigid_flat = 0;
            check(epc_scene_material_get(self.get(), index, &name, &material, &density, &rigid_flat));
            return py::make_tuple(std::string(name),
                                  py::make_tuple(material.youngs_modulus, material.poisson_ratio, material.yield_stress),
                                  density, rigid_flat != 0);
        },
        py::arg("index"), "epc_scene_material_get as (name, (E, nu, yield_stress), density, rigid_flat)");
    scene.def(
        "law",
        [](const SceneHandle& self, const std::string& material1, const std::string& material2) -> py::object {
            const epc_law* law = nullptr;
            check(epc_scene_law(self.get(), material1.c_str(), material2.c_str(), &law));
            if (!law) return py::none();  // the scene says these two do not interact
            return py::cast(new LawHandle(law), py::return_value_policy::take_ownership);
        },
        // The scene owns its laws: a law handed out keeps the scene alive.
        py::arg("material1"), py::arg("material2"), py::keep_alive<0, 1>(),
        "epc_scene_law: the law between two materials (either order), or None if they do not interact");
}

}  // namespace epcontact::python
