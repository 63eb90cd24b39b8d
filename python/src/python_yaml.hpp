#pragma once
/// A Python configuration (nested dicts, lists and scalars, as a YAML file would read) as the YAML
/// document the scenario loader takes (sim/config/scenario_config.hpp LoadScenarioConfigFromNode).
/// The nodes are built directly, not through YAML text, so they carry no line and column: the
/// loader's messages then name the document and the dotted key ("<dict>: orbit.altitude_km = -5:
/// …"), which is where the value is in the dict.
///
/// Scalars become the text a YAML file would hold: bool → true/false, int → decimal, float → the
/// shortest text that reads back to the same double (Python's repr; ±inf and nan as YAML's .inf,
/// -.inf and .nan, which the loader rejects with its usual rule), str as is, None → null.
/// NumPy scalars are numbers like the built-in ones.
#include <string>

#include <pybind11/pybind11.h>
#include <yaml-cpp/yaml.h>

namespace magsim::python {

/// `value` as a YAML node; `document` names the dict in messages. Throws InputError for a key that
/// is not a string or a value of another type (naming its dotted key).
YAML::Node YamlFromPython(pybind11::handle value, const std::string& document);

}  // namespace magsim::python
