#include "python/call.h"

namespace granlab::python {

SceneArg scene_arg(const py::object& scene_or_path, const Sets& overrides) {
  if (py::isinstance<dem::Scene>(scene_or_path)) {
    const auto& sc = scene_or_path.cast<const dem::Scene&>();
    Sets sets = sc.overrides;
    sets.insert(sets.end(), overrides.begin(), overrides.end());
    return {sc.path, sets};
  }
  if (!py::isinstance<py::str>(scene_or_path) && !py::hasattr(scene_or_path, "__fspath__"))
    throw py::type_error("expected a granlab.Scene or a path to a scene file, got " +
                         py::repr(scene_or_path).cast<std::string>());
  return {py::module_::import("os").attr("fspath")(scene_or_path).cast<std::string>(), overrides};
}

dem::Scene resolve_scene(const py::object& scene_or_path, const Sets& overrides) {
  if (py::isinstance<dem::Scene>(scene_or_path) && overrides.empty()) return scene_or_path.cast<dem::Scene>();
  const SceneArg a = scene_arg(scene_or_path, overrides);
  return dem::load_scene(a.path, a.sets);
}

}  // namespace granlab::python
