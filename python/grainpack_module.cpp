// SPDX-License-Identifier: BSD-3-Clause
// The grainpack Python module (grainpack._core): the C API of libgrainpack with numpy arrays in
// and out. Lookups are one C call per batch; library errors become grainpack.Error with the
// library's own message.
#include <grainpack/grainpack.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <tuple>

namespace py = pybind11;

namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

struct Error : std::runtime_error {
  int status;
  Error(int s, const std::string& m) : std::runtime_error(m), status(s) {}
};

void check(gp_status s, const std::string& what) {
  if (s < 0) throw Error(s, what + ": " + gp_status_string(s));
}

gp_scheme scheme_of(const std::string& s) {
  if (s == "monotone") return GP_SCHEME_MONOTONE;
  if (s == "bilinear") return GP_SCHEME_BILINEAR;
  throw py::value_error("scheme must be 'monotone' or 'bilinear', not '" + s + "'");
}

gp_range_policy range_of(const std::string& s) {
  if (s == "clamp") return GP_RANGE_CLAMP;
  if (s == "error") return GP_RANGE_ERROR;
  throw py::value_error("range must be 'clamp' or 'error', not '" + s + "'");
}

gp_family family_of(const std::string& s) {
  gp_family f = GP_FAMILY_ANY;
  if (gp_family_from_name(s.c_str(), &f) != GP_OK)
    throw py::value_error("family must be 'any', 'dendritic' or 'globular', not '" + s + "'");
  return f;
}

// An input as float64, refusing what is not a real number: strings ("0.6"), booleans (True
// would be chi = 1), complex values (numpy would drop the imaginary part with a warning) and
// other objects, naming the argument.
py::object real_array(const py::object& x, const char* name) {
  auto np = py::module_::import("numpy");
  const py::object a = np.attr("asarray")(x);
  const std::string kind = py::str(a.attr("dtype").attr("kind"));
  if (kind == "f" || kind == "i" || kind == "u") return np.attr("asarray")(a, "float64");
  const std::string what = kind == "b" ? "booleans" : kind == "c" ? "complex values" : kind == "U" || kind == "S" ? "strings" : "objects of dtype " + std::string(py::str(a.attr("dtype")));
  throw py::type_error(std::string(name) + ": expected real numbers, got " + what);
}

class Table {
 public:
  Table(gp_table* t, std::string scheme, std::string range) : t_(t, gp_table_close), scheme_(std::move(scheme)), range_(std::move(range)) {}
  static Table builtin(const std::string& scheme, const std::string& range, const std::string& family) {
    gp_table* t = nullptr;
    check(gp_table_open_builtin_family(family_of(family), scheme_of(scheme), range_of(range), &t), "built-in " + family + " table");
    return Table(t, scheme, range);
  }
  static Table open(const std::string& path, const std::string& scheme, const std::string& range, const std::string& family) {
    gp_table* t = nullptr;
    char msg[1024] = {0};
    const gp_status s = gp_table_open_file_family(path.c_str(), family_of(family), scheme_of(scheme), range_of(range), &t, msg, sizeof msg);
    if (s < 0) throw Error(s, msg[0] ? msg : path + ": " + gp_status_string(s));
    return Table(t, scheme, range);
  }

  // g (and its partials) at chi, St broadcast against each other; the shape of the broadcast.
  py::object packing_fraction(const py::object& chi_in, const py::object& st_in, bool derivatives) const {
    auto np = py::module_::import("numpy");
    py::tuple b = np.attr("broadcast_arrays")(real_array(chi_in, "chi"), real_array(st_in, "st"));
    const Array chi = np.attr("ascontiguousarray")(b[0]), st = np.attr("ascontiguousarray")(b[1]);
    const py::tuple shape = py::tuple(b[0].attr("shape"));
    const std::size_t n = static_cast<std::size_t>(chi.size());
    Array g(static_cast<py::ssize_t>(n)), d1(static_cast<py::ssize_t>(n)), d2(static_cast<py::ssize_t>(n));
    gp_status s;
    {
      py::gil_scoped_release nogil;  // thread-safe on a shared handle
      s = gp_packing_fraction(t_.get(), n, chi.data(), st.data(), g.mutable_data(), derivatives ? d1.mutable_data() : nullptr,
                              derivatives ? d2.mutable_data() : nullptr);
    }
    if (s < 0 || s == GP_WARN_CLAMPED) {
      char why[400];
      gp_describe_inputs(t_.get(), n, chi.data(), st.data(), why, sizeof why);
      const std::string m = std::string(gp_status_string(s)) + ": " + why + " (points counted over the broadcast inputs, flat)";
      if (s < 0) throw Error(s, m);
      py::module_::import("warnings").attr("warn")(m, py::module_::import("grainpack").attr("ClampedWarning"), 2);
    }
    // The broadcast shape back, and a plain float for scalar inputs.
    auto out = [&](Array& a) -> py::object {
      if (shape.size() == 0) return py::float_(a.at(0));
      return a.attr("reshape")(shape);
    };
    if (!derivatives) return out(g);
    return py::make_tuple(out(g), out(d1), out(d2));
  }

  // Replica standard deviation and the smallest replica count at each point.
  py::tuple std_of(const py::object& chi_in, const py::object& st_in) const {
    auto np = py::module_::import("numpy");
    py::tuple b = np.attr("broadcast_arrays")(real_array(chi_in, "chi"), real_array(st_in, "st"));
    const Array chi = np.attr("ascontiguousarray")(b[0]), st = np.attr("ascontiguousarray")(b[1]);
    const py::tuple shape = py::tuple(b[0].attr("shape"));
    Array sd(chi.size());
    py::array_t<int> runs(chi.size());
    for (py::ssize_t k = 0; k < chi.size(); ++k) {
      int r = 0;
      const gp_status status = gp_packing_fraction_std(t_.get(), chi.data()[k], st.data()[k], sd.mutable_data() + k, &r);
      if (status < 0) {
        char why[400];
        gp_describe_inputs(t_.get(), 1, chi.data() + k, st.data() + k, why, sizeof why);
        throw Error(status, std::string("replica standard deviation: ") + gp_status_string(status) + ": " + why + " (flat index " + std::to_string(k) + ")");
      }
      runs.mutable_data()[k] = r;
    }
    // As packing_fraction does: plain numbers for scalar inputs, arrays of the broadcast shape else.
    if (shape.size() == 0) return py::make_tuple(py::float_(sd.at(0)), py::int_(runs.at(0)));
    return py::make_tuple(sd.attr("reshape")(shape), runs.attr("reshape")(shape));
  }

  py::dict range() const {
    double a, b, c, d;
    check(gp_table_range(t_.get(), &a, &b, &c, &d), "table range");
    py::dict r;
    r["chi_min"] = a;
    r["chi_max"] = b;
    r["st_min"] = c;
    r["st_max"] = d;
    return r;
  }
  std::tuple<std::size_t, std::size_t> size() const {
    std::size_t nc = 0, ns = 0;
    check(gp_table_size(t_.get(), &nc, &ns), "table size");
    return {nc, ns};
  }
  std::string provenance() const { return gp_table_provenance(t_.get()); }
  std::string family() const {
    gp_family f = GP_FAMILY_ANY;
    check(gp_table_family(t_.get(), &f), "family");
    return gp_family_name(f);
  }
  std::string repr() const {
    const auto [nc, ns] = size();
    return "<grainpack.Table " + std::to_string(nc) + " chi x " + std::to_string(ns) + " St nodes, scheme=" + scheme_ +
           ", range=" + range_ + ">";
  }

 private:
  std::shared_ptr<gp_table> t_;
  std::string scheme_, range_;
};

template <class F>
py::tuple shape3(F f, double x, const char* what) {
  double psi, chi, eta;
  check(f(x, &psi, &chi, &eta), what);
  return py::make_tuple(psi, chi, eta);
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "libgrainpack: packing fraction g(chi, St) of settled equiaxed grains, shape parameters, Stokes numbers";
  static py::exception<Error> error(m, "Error", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const Error& e) {
      // An instance with the library's status code beside the message.
      py::object cls = py::reinterpret_borrow<py::object>(error.ptr());
      py::object exc = cls(e.what());
      exc.attr("status") = e.status;
      PyErr_SetObject(error.ptr(), exc.ptr());
    }
  });
  m.def("version", [] {
    int a, b, c;
    gp_version(&a, &b, &c);
    return std::to_string(a) + "." + std::to_string(b) + "." + std::to_string(c);
  });
  m.def("dendrite_shape", [](double theta_rad) { return shape3(gp_dendrite_shape, theta_rad, "dendrite_shape"); }, py::arg("theta_rad"),
        "(psi, chi, eta) of the dendrite envelope of apex angle theta_rad, Eqs. (1), (2), (4)");
  m.def("globular_shape", [](double xi) { return shape3(gp_globular_shape, xi, "globular_shape"); }, py::arg("xi"),
        "(psi, chi, eta) of the globular envelope, Eq. (5)");
  m.def("spheroid_shape", [](double aspect) { return shape3(gp_spheroid_shape, aspect, "spheroid_shape"); }, py::arg("aspect"));
  // The inverses: one output from one input.
  auto inverse = [](gp_status (*f)(double, double*), const char* what) {
    return [f, what](double chi) {
      double out;
      check(f(chi, &out), what);
      return out;
    };
  };
  m.def("dendrite_theta_from_chi", inverse(gp_dendrite_theta_from_chi, "dendrite_theta_from_chi"), py::arg("chi"),
        "apex angle (rad) of the dendrite whose chi is given");
  m.def("globular_xi_from_chi", inverse(gp_globular_xi_from_chi, "globular_xi_from_chi"), py::arg("chi"),
        "xi of the globular envelope whose chi is given");
  m.def("stokes_number", [](double rho_s, double d, double v, double mu) {
    double st;
    check(gp_stokes_number(rho_s, d, v, mu, &st), "stokes_number");
    return st;
  }, py::arg("rho_s_kg_m3"), py::arg("d_m"), py::arg("v_sed_m_s"), py::arg("mu_l_pa_s"), "Eq. (9): St = rho_s d v / (9 mu)");
  // The settling calls: five inputs, two outputs.
  auto settling = [](gp_status (*f)(double, double, double, double, double, double*, double*), const char* what) {
    return [f, what](double rho_s, double rho_f, double mu, double d, double g) {
      double a, b;
      check(f(rho_s, rho_f, mu, d, g, &a, &b), what);
      return py::make_tuple(a, b);
    };
  };
  m.def("settling_velocity", settling(gp_settling_velocity, "settling_velocity"), py::arg("rho_s_kg_m3"), py::arg("rho_f_kg_m3"),
        py::arg("mu_f_pa_s"), py::arg("d_m"), py::arg("g_m_s2") = 9.81, "(v_sed, Re) of Eq. (A1)");
  m.def("stokes_number_settling", settling(gp_stokes_number_settling, "stokes_number_settling"), py::arg("rho_s_kg_m3"),
        py::arg("rho_l_kg_m3"), py::arg("mu_l_pa_s"), py::arg("d_m"), py::arg("g_m_s2") = 9.81,
        "(St, v_sed) of a grain settling in a melt: Appendix A, then Eq. (9)");
  m.def("free_fall_velocity", [](double g, double h) {
    double v;
    check(gp_free_fall_velocity(g, h, &v), "free_fall_velocity");
    return v;
  }, py::arg("g_m_s2"), py::arg("h_m"));
  m.def("drag_coefficient", [](double re) {
    double cd;
    check(gp_drag_coefficient(re, &cd), "drag_coefficient");
    return cd;
  }, py::arg("re"));
  m.def("correlation_eq11", [](double chi) {
    double g, dg;
    check(gp_correlation_eq11(chi, &g, &dg), "correlation_eq11");
    return py::make_tuple(g, dg);
  }, py::arg("chi"), "(g, dg/dchi) of the paper's Eq. (11), a named correlation (no St dependence)");
  py::class_<Table>(m, "Table", "A packing-fraction table: the built-in one, or a file (docs/table_format.md)")
      .def(py::init(&Table::open), py::arg("path"), py::arg("scheme") = "monotone", py::arg("range") = "clamp",
           py::arg("family") = "any", "a table file; family='dendritic' or 'globular' refuses a file of the other family")
      .def_static("builtin", &Table::builtin, py::arg("scheme") = "monotone", py::arg("range") = "clamp",
                  py::arg("family") = "any", "the built-in table: the default (family='any') or a family's DEM table")
      .def_property_readonly("family", &Table::family)
      .def("packing_fraction", &Table::packing_fraction, py::arg("chi"), py::arg("st"), py::arg("derivatives") = false,
           "g at (chi, St), numpy-broadcast; with derivatives=True, (g, dg/dchi, dg/dSt)")
      .def("std", &Table::std_of, py::arg("chi"), py::arg("st"), "(replica standard deviation, smallest replica count)")
      .def_property_readonly("range", &Table::range)
      .def_property_readonly("size", &Table::size)
      .def_property_readonly("provenance", &Table::provenance)
      .def("__repr__", &Table::repr);
}
