// The Python module cdprbound: the library's Case and calls (api/Case.hpp), keyword arguments for
// the options and JSON documents as dicts with numpy arrays. The computations release the GIL.
#include <pybind11/pybind11.h>

#include "api/Case.hpp"
#include "python/JsonPython.hpp"

namespace py = pybind11;
using namespace pybind11::literals;

namespace {

// A path as Python gives it (str or os.PathLike).
std::string pathText(const py::object& path) {
  return py::module_::import("os").attr("fspath")(path).cast<std::string>();
}

// Runs a computation without the GIL, and hands back its document as Python values.
template <class Computation>
py::object answered(const Computation& compute) {
  cdpr::Json answer;
  {
    py::gil_scoped_release release;
    answer = compute();
  }
  return cdpr::toPython(answer);
}

// A method of a case taking its options as keyword arguments (converted while the GIL is held).
template <cdpr::Json (cdpr::Case::*Method)(const cdpr::Json&) const>
py::object withKeywords(const cdpr::Case& c, const py::kwargs& keywords) {
  const cdpr::Json options = cdpr::toJson(keywords);
  return answered([&] { return (c.*Method)(options); });
}

}  // namespace

PYBIND11_MODULE(cdprbound, m) {
  m.doc() =
      "Worst-case positioning errors and cable tensions of cable-driven parallel robots with "
      "sagging (Irvine) cables, certified by interval analysis. Every call returns the JSON "
      "document of the command line as dicts, lists and numpy arrays; bad input raises "
      "ValueError, a computation that failed RuntimeError.";

  py::class_<cdpr::Case>(m, "Case", "One robot, its pose and the uncertainty box (a case file).")
      .def_static(
          "load",
          [](const py::object& file) {
            const std::string path = pathText(file);
            py::gil_scoped_release release;
            return cdpr::Case::load(path);
          },
          "file"_a, "Reads a case file and finds its nominal solution.")
      .def_static(
          "from_dict",
          [](const py::dict& document, const py::object& directory) {
            const cdpr::Json json = cdpr::toJson(document);
            const std::string base = pathText(directory);
            py::gil_scoped_release release;
            return cdpr::Case::fromJson(json, base);
          },
          "document"_a, "directory"_a = ".",
          "A case written as a dict (a case file's form); its robot path is relative to "
          "directory.")
      .def_property_readonly("name", &cdpr::Case::name)
      .def(
          "ik", [](const cdpr::Case& c) { return answered([&] { return c.ik(); }); },
          "The nominal pose, rest lengths L0 [m], forces [N] and tensions [N].")
      .def("dk", &withKeywords<&cdpr::Case::dk>,
           "The pose on the robot's branch at other parameters, one keyword per kind: E, L0, "
           "platform_mass, external_wrench, winches, attachments, center_of_mass, "
           "linear_density, ik_closure.")
      .def("extrema", &withKeywords<&cdpr::Case::extrema>,
           "Min and max of every pose coordinate's error. Keywords: backend, alpha, start, opt, "
           "max_iterations, time_limit.")
      .def("certify", &withKeywords<&cdpr::Case::certify>,
           "Interval-certified extrema. Keywords: alpha, tension_alpha, quantities, max_boxes, "
           "cover_boxes, cover_time_limit, time_limit.")
      .def("compare", &withKeywords<&cdpr::Case::compare>,
           "Every backend against the certified answer. Keywords: backends, quantities and the "
           "run options of extrema.")
      .def("__repr__", [](const cdpr::Case& c) { return "<cdprbound.Case " + c.name() + ">"; });

  m.def(
      "bench",
      [](const py::object& suite, const py::kwargs& options) {
        const std::string path = pathText(suite);
        const cdpr::Json json = cdpr::toJson(options);
        return answered([&] { return cdpr::bench(path, json); });
      },
      "suite"_a,
      "A suite through the backends against the certified answer; writes the files of bench in "
      "out (default bench-out) and returns the results. Keywords: backends, out, resume and the "
      "run options of extrema.");
  m.def(
      "backends", [] { return cdpr::toPython(cdpr::backends()); },
      "Every backend: name, description, what it is, and whether this build has it.");
}
