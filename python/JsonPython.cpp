#include "python/JsonPython.hpp"

#include <pybind11/numpy.h>

#include <vector>

namespace py = pybind11;

namespace cdpr {

namespace {

// The shape of a list that is a rectangular array of numbers (1 or 2 dimensions), or empty.
std::vector<py::ssize_t> numericShape(const Json& list) {
  if (list.empty()) return {};
  if (std::all_of(list.begin(), list.end(), [](const Json& v) { return v.is_number(); }))
    return {static_cast<py::ssize_t>(list.size())};
  const std::size_t columns = list.front().is_array() ? list.front().size() : 0;
  if (columns == 0) return {};
  for (const Json& row : list)
    if (!row.is_array() || row.size() != columns ||
        !std::all_of(row.begin(), row.end(), [](const Json& v) { return v.is_number(); }))
      return {};
  return {static_cast<py::ssize_t>(list.size()), static_cast<py::ssize_t>(columns)};
}

py::object arrayOf(const Json& list, const std::vector<py::ssize_t>& shape) {
  py::array_t<double> array(shape);
  double* out = array.mutable_data();
  if (shape.size() == 1)
    for (const Json& v : list) *out++ = v.get<double>();
  else
    for (const Json& row : list)
      for (const Json& v : row) *out++ = v.get<double>();
  return std::move(array);
}

}  // namespace

py::object toPython(const Json& value) {
  switch (value.type()) {
    case Json::value_t::null:
      return py::none();
    case Json::value_t::boolean:
      return py::bool_(value.get<bool>());
    case Json::value_t::number_integer:
      return py::int_(value.get<long long>());
    case Json::value_t::number_unsigned:
      return py::int_(value.get<unsigned long long>());
    case Json::value_t::number_float:
      return py::float_(value.get<double>());
    case Json::value_t::string:
      return py::str(value.get<std::string>());
    case Json::value_t::array: {
      const std::vector<py::ssize_t> shape = numericShape(value);
      if (!shape.empty()) return arrayOf(value, shape);
      py::list list;
      for (const Json& v : value) list.append(toPython(v));
      return std::move(list);
    }
    case Json::value_t::object: {
      py::dict dict;
      for (const auto& item : value.items()) dict[py::str(item.key())] = toPython(item.value());
      return std::move(dict);
    }
    default:
      throw std::runtime_error("a JSON value of type " + std::string(value.type_name()) +
                               " has no Python form");
  }
}

Json toJson(const py::handle& value) {
  if (value.is_none()) return nullptr;
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>();
  if (py::isinstance<py::int_>(value)) return value.cast<long long>();
  if (py::isinstance<py::float_>(value)) return value.cast<double>();
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::dict>(value)) {
    Json object = Json::object();
    for (const auto& item : value.cast<py::dict>()) {
      if (!py::isinstance<py::str>(item.first))
        throw py::type_error("a dictionary key must be a string, not " +
                             py::repr(item.first).cast<std::string>());
      object[item.first.cast<std::string>()] = toJson(item.second);
    }
    return object;
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    Json list = Json::array();
    for (const py::handle& v : value) list.push_back(toJson(v));
    return list;
  }
  // Paths (os.PathLike) as their text: options such as bench's out.
  if (py::hasattr(value, "__fspath__"))
    return py::module_::import("os").attr("fspath")(value).cast<std::string>();
  // numpy arrays and numpy scalars: their Python values.
  if (py::hasattr(value, "tolist")) return toJson(value.attr("tolist")());
  throw py::type_error("cannot pass a " +
                       py::str(value.get_type().attr("__name__")).cast<std::string>() +
                       " to cdprbound (numbers, strings, lists, dicts and numpy arrays are taken)");
}

}  // namespace cdpr
