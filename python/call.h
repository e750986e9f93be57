// What every laboratory binding does around its library call (docs/python.md): read a scene
// argument (a Scene or a path) as the command line reads SCENE and --set, and run the C++ work
// with the GIL released.
#pragma once
#include <string>
#include <vector>

#include <pybind11/pybind11.h>

#include "dem/scene/scene_file.h"

namespace granlab::python {

namespace py = pybind11;
using Sets = std::vector<std::string>;

// The C++ work runs without the GIL so that other Python threads go on meanwhile; it touches
// no Python object, and the GIL is back (also when it throws) before the result is built.
template <typename F>
auto without_gil(F&& work) {
  py::gil_scoped_release release;
  return work();
}

// A scene argument as a path and the overrides to load it with: a Scene's path, its own
// overrides and then `overrides` (a later one wins), or a str / os.PathLike and `overrides`.
// TypeError for anything else.
struct SceneArg {
  std::string path;
  Sets sets;
};
SceneArg scene_arg(const py::object& scene_or_path, const Sets& overrides);

// The scene itself: a Scene without further overrides as it is, else loaded from scene_arg.
dem::Scene resolve_scene(const py::object& scene_or_path, const Sets& overrides);

}  // namespace granlab::python
