// granflux.Scene: load, from_toml, typed edits (with_overrides), to_toml and read access to every
// key the parser read.
#include <fmt/format.h>

#include "core/error.hpp"
#include "core/scene_edit.hpp"
#include "core/scene_reference.hpp"
#include "python/bindings.hpp"

namespace granflux::python {

namespace {

std::vector<std::string> assignments(const Scene& s) {
  std::vector<std::string> out;
  for (const auto& [k, v] : s.overrides) out.push_back(k + "=" + v);
  return out;
}

std::vector<SceneEdit> typed(const std::vector<std::pair<std::string, KeyValue>>& edits) {
  std::vector<SceneEdit> out;
  for (const auto& [k, v] : edits) out.push_back({k, v, ""});
  return out;
}

py::object key_value(const KeyValue& v) {
  return std::visit([](const auto& x) -> py::object { return py::cast(x); }, v);
}

}  // namespace

void bind_scene(py::module_& m) {
  py::class_<Scene>(m, "Scene")
      .def_static(
          "_load",
          [](const std::string& path, const std::vector<std::pair<std::string, KeyValue>>& edits) {
            return load_scene_with(path, typed(edits));
          })
      .def_static(
          "_from_toml",
          [](const std::string& text, const std::vector<std::pair<std::string, KeyValue>>& edits) {
            return parse_scene_with(text, "<string>", typed(edits));
          })
      .def("_edited",
           [](const Scene& s, const std::vector<std::pair<std::string, KeyValue>>& edits) {
             return edited(s, typed(edits));
           })
      .def(
          "to_toml", [](const Scene& s) { return to_toml(s); },
          "The scene as one TOML document with every override applied.")
      .def("echo", &Scene::echo, "The scene file verbatim, followed by its overrides as comments.")
      .def(
          "__getitem__",
          [](const Scene& s, const std::string& key) {
            if (const KeyRecord* r = s.key(key)) return key_value(r->value);
            throw py::key_error(
                fmt::format("scene: '{}' is not a scene key (see Scene.keys())", key));
          },
          py::arg("key"))
      .def("__contains__",
           [](const Scene& s, const std::string& key) { return s.key(key) != nullptr; })
      .def("keys",
           [](const Scene& s) {
             std::vector<std::string> k;
             for (const auto& r : s.keys) k.push_back(r.key);
             return k;
           })
      .def_property_readonly("path", [](const Scene& s) { return s.path; })
      .def_property_readonly("overrides", [](const Scene& s) { return assignments(s); })
      .def_property_readonly("phi0", &Scene::phi0)
      .def_property_readonly("epsilon", &Scene::epsilon)
      .def("__repr__", [](const Scene& s) {
        return fmt::format("<granflux.Scene {} N={} Lx={:g} Ly={:g} alpha={:g}>", s.path, s.N, s.Lx,
                           s.Ly, s.alpha);
      });
  m.def("_scene_key_reference", [] {
    py::list out;
    for (const auto& r : scene_key_reference())
      out.append(py::dict(py::arg("key") = r.key, py::arg("type") = r.type,
                          py::arg("default") = key_value(r.fallback),
                          py::arg("allowed") = r.allowed));
    return out;
  });
}

}  // namespace granflux::python
