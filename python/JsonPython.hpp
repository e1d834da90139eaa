// The JSON documents of cdprbound as Python values and back: objects as dicts, number lists (and
// rectangular lists of number lists) as numpy arrays, other lists as lists.
#pragma once

#include <pybind11/pybind11.h>

#include "api/Case.hpp"

namespace cdpr {

pybind11::object toPython(const Json& value);
// dicts, lists, tuples, numpy arrays and scalars, str, paths, bool, None; anything else is a
// TypeError.
Json toJson(const pybind11::handle& value);

}  // namespace cdpr
