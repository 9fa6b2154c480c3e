// The continuum side in Python: solve -> Solution (SteadySolution), the closure registry, the
// built-in closures evaluated on arrays, and closures written in Python (ArrayClosure over Python
// callables).
#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "continuum/array_closure.hpp"
#include "continuum/closure_registry.hpp"
#include "continuum/steady_solution.hpp"
#include "core/error.hpp"
#include "core/output_file.hpp"
#include "core/units.hpp"
#include "python/bindings.hpp"

namespace granflux::python {

namespace {

// A Python callable f(n, T, alpha) as an ArrayFunction: numpy arrays in, one float64 value per
// point out (or a scalar for all); an exception, a wrong shape or (for kappa) a value <= 0 is an
// InputError. A Python object that may be copied and released without the GIL (the solver runs
// without it).
using PyRef = std::shared_ptr<py::object>;
// A Python callable owned from C++ (the closure registry, a closure's functions). Released under
// the GIL while the interpreter lives; after it has finalised (a process-wide registry emptied by
// the C++ exit handlers) the object is left to the process's end, since taking the GIL then waits
// for ever.
PyRef hold(py::object o) {
  return PyRef(new py::object(std::move(o)), [](py::object* p) {
    if (!Py_IsInitialized()) return;
    py::gil_scoped_acquire gil;
    delete p;
  });
}

ArrayFunction array_function(PyRef held, const std::string& closure, const std::string& what,
                             double alpha) {
  return [held, closure, what, alpha](const std::vector<double>& n, const std::vector<double>& T,
                                      std::vector<double>& out) {
    py::gil_scoped_acquire gil;
    py::array_t<double, py::array::c_style | py::array::forcecast> r;
    try {
      r = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(
          (*held)(to_numpy(n), to_numpy(T), alpha));
      if (!r) throw py::error_already_set();
    } catch (py::error_already_set& e) {
      if (e.matches(PyExc_KeyboardInterrupt))
        throw PythonInterrupt(fmt::format("PythonClosure '{}': interrupted", closure));
      throw InputError(
          fmt::format("PythonClosure '{}': {}(n, T, alpha) raised {}", closure, what, e.what()));
    }
    const size_t m = n.size();
    if (r.ndim() == 0 || (r.ndim() == 1 && r.shape(0) == 1 && m == 1)) {
      out.assign(m, *r.data());
    } else if (r.ndim() == 1 && static_cast<size_t>(r.shape(0)) == m) {
      out.assign(r.data(), r.data() + m);
    } else {
      std::vector<py::ssize_t> shape(r.shape(), r.shape() + r.ndim());
      throw InputError(fmt::format(
          "PythonClosure '{}': {} returned shape ({}) for {} points (allowed: the shape "
          "of n, or a scalar)",
          closure, what, fmt::join(shape, ", "), m));
    }
    if (what == "kappa")
      for (size_t i = 0; i < m; ++i)
        if (std::isfinite(out[i]) && !(out[i] > 0.0))
          throw InputError(
              fmt::format("PythonClosure '{}': kappa = {} at n = {}, T = {} (allowed: kappa > 0)",
                          closure, out[i], n[i], T[i]));
  };
}

ClosureParams params_for(const std::string& name, double alpha, const std::string& chi) {
  if (!(alpha > 0.0 && alpha <= 1.0))
    throw InputError(fmt::format("alpha = {} is out of range (allowed: (0, 1])", alpha));
  ClosureParams p;
  p.alpha = alpha;
  p.chi = parse_choice<ChiKind>(chi, "closure.chi");
  p.spec.name = name;
  p.spec.chi = p.chi;
  return p;
}

py::dict fields_dict(const std::vector<LocalFields>& f) {
  const std::pair<const char*, double LocalFields::*> names[] = {
      {"x", &LocalFields::x},
      {"T", &LocalFields::T},
      {"n", &LocalFields::n},
      {"phi", &LocalFields::phi},
      {"q", &LocalFields::q},
      {"pressure", &LocalFields::P},
      {"kappa", &LocalFields::kappa},
      {"kappa_kinetic", &LocalFields::kappa_kinetic},
      {"kappa_collisional", &LocalFields::kappa_collisional},
      {"mu", &LocalFields::mu},
      {"zeta", &LocalFields::zeta},
      {"kappa_eff", &LocalFields::kappa_eff}};
  py::dict d;
  for (const auto& [name, member] : names) {
    std::vector<double> v;
    for (const auto& x : f) v.push_back(x.*member);
    d[name] = to_numpy(v);
  }
  return d;
}

}  // namespace

void bind_continuum(py::module_& m) {
  py::class_<SteadySolution>(m, "Solution")
      .def_property_readonly("converged", &SteadySolution::converged)
      .def_property_readonly("cause", &SteadySolution::cause)
      .def_property_readonly("pressure", &SteadySolution::pressure)
      .def_property_readonly("scene", &SteadySolution::scene)
      .def_property_readonly("_profiles",
                             [](const SteadySolution& s) {
                               const Profiles& p = s.profiles();
                               py::dict d;
                               d["x"] = to_numpy(p.x);
                               d["T"] = to_numpy(p.T);
                               d["n"] = to_numpy(p.n);
                               d["phi"] = to_numpy(p.phi);
                               d["q"] = to_numpy(p.q);
                               d["kappa"] = to_numpy(p.kappa);
                               d["kappa_kinetic"] = to_numpy(p.kappa_kinetic);
                               d["kappa_collisional"] = to_numpy(p.kappa_collisional);
                               d["mu"] = to_numpy(p.mu);
                               d["zeta"] = to_numpy(p.zeta);
                               d["kappa_eff"] = to_numpy(p.kappa_eff);
                               return d;
                             })
      .def_property_readonly("_error_estimate",
                             [](const SteadySolution& s) {
                               const ErrorEstimate& e = s.report().error_estimate;
                               return py::dict(py::arg("T") = e.T, py::arg("n") = e.n,
                                               py::arg("q") = e.q, py::arg("P") = e.P,
                                               py::arg("max") = e.max());
                             })
      .def_property_readonly("solver_seconds",
                             [](const SteadySolution& s) { return s.report().solver_seconds; })
      .def("_summary_json", [](const SteadySolution& s) { return s.summary().json().dump(); })
      .def("_evaluate", [](const SteadySolution& s,
                           const std::vector<double>& x) { return fields_dict(s.at(x)); })
      .def("_integrate",
           [](const SteadySolution& s, double a, double b) {
             const FieldIntegrals i = s.integrate(a, b);
             return py::dict(py::arg("n") = i.n, py::arg("nT") = i.nT, py::arg("q") = i.q,
                             py::arg("zeta") = i.zeta, py::arg("length") = i.length);
           })
      .def("mean_temperature", &SteadySolution::mean_temperature,
           "Density-weighted mean temperature over the whole interval (m v0^2).")
      .def(
          "save",
          [](const SteadySolution& s, const std::string& path) {
            const OutputGuard guard(path, {});
            s.save(path);
          },
          py::arg("path"),
          "Writes the file of `granflux solve -o PATH` (/scene, /program, /continuum).");

  m.def(
      "_solve", [](const Scene& scene) { return SteadySolution::solve(scene); }, py::arg("scene"),
      py::call_guard<py::gil_scoped_release>());

  m.def("_closures", [] {
    py::list out;
    for (const auto& c : registered_closures())
      out.append(py::dict(py::arg("name") = c.name, py::arg("status") = c.status,
                          py::arg("description") = c.description));
    return out;
  });
  m.def(
      "_closure_status",
      [](const std::string& name, double alpha, const std::string& chi) {
        return make_closure(params_for(name, alpha, chi))->status();
      },
      py::arg("name"), py::arg("alpha") = 0.9, py::arg("chi") = "henderson");
  m.def(
      "_closure_evaluate",
      [](const std::string& name, const std::vector<double>& n, const std::vector<double>& T,
         double alpha, const std::string& chi) {
        const auto c = make_closure(params_for(name, alpha, chi));
        std::vector<double> k(n.size()), mu(n.size()), z(n.size()), p(n.size());
        for (size_t i = 0; i < n.size(); ++i) {
          if (!(n[i] > 0.0 && area_fraction(n[i]) < c->eos().phi_max() && T[i] > 0.0))
            throw InputError(
                fmt::format("closure '{}': n = {}, T = {} outside n > 0 (phi < {}), T > 0", name,
                            n[i], T[i], c->eos().phi_max()));
          const auto t = c->transport(n[i], T[i]);
          k[i] = t.kappa(), mu[i] = t.mu, z[i] = t.zeta, p[i] = c->eos().pressure(n[i], T[i]);
        }
        return py::dict(py::arg("kappa") = to_numpy(k), py::arg("mu") = to_numpy(mu),
                        py::arg("zeta") = to_numpy(z), py::arg("pressure") = to_numpy(p));
      },
      py::arg("name"), py::arg("n"), py::arg("T"), py::arg("alpha"), py::arg("chi") = "henderson");

  m.def(
      "_register_python_closure",
      [](const std::string& name, py::object kappa, py::object mu, py::object zeta,
         py::object pressure) {
        if (name.empty()) throw InputError("PythonClosure: name must not be empty");
        ClosureInfo info{name, "user-defined in Python; derivatives by central differences",
                         "a closure defined in Python (granflux.PythonClosure)"};
        const PyRef k = hold(std::move(kappa)), u = hold(std::move(mu)), z = hold(std::move(zeta)),
                    pr = hold(std::move(pressure));
        register_closure(info, [=](const ClosureParams& p) {
          ArrayClosureFunctions f;
          f.name = name;
          f.kappa = array_function(k, name, "kappa", p.alpha);
          f.mu = array_function(u, name, "mu", p.alpha);
          f.zeta = array_function(z, name, "zeta", p.alpha);
          f.pressure = array_function(pr, name, "pressure", p.alpha);
          return std::make_unique<ArrayClosure>(p, std::move(f));
        });
      },
      py::arg("name"), py::arg("kappa"), py::arg("mu"), py::arg("zeta"), py::arg("pressure"));
  m.def("_unregister_python_closure", &unregister_closure, py::arg("name"));
}

}  // namespace granflux::python
