#include "python_yaml.hpp"

#include <cmath>

#include "core/input_error.hpp"

namespace magsim::python {
namespace py = pybind11;
namespace {

std::string FloatText(double v) {
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  return py::repr(py::float_(v)).cast<std::string>();  // shortest round trip, e.g. 0.1, 1e-05
}

// The strict reader (sim/io/yaml_document.hpp) types scalars by their tag as a file's parser sets it:
// "?" for a plain scalar (a number or a boolean), "!" for a quoted one (text). Nodes built here get
// the tag of how their Python value would be written, so a str is text and a number a number.
YAML::Node Plain(const std::string& text) {
  YAML::Node n(text);
  n.SetTag("?");
  return n;
}
YAML::Node Quoted(const std::string& text) {
  YAML::Node n(text);
  n.SetTag("!");
  return n;
}

YAML::Node Convert(py::handle value, const std::string& key, const std::string& document) {
  const auto fail = [&](const std::string& rule) {
    throw InputError(document + ": " + (key.empty() ? "document" : ClipForMessage(key)) + ": " + rule);
  };
  if (value.is_none()) return YAML::Node(YAML::NodeType::Null);
  if (py::isinstance<py::bool_>(value)) return Plain(value.cast<bool>() ? "true" : "false");
  // Before the generic number test: NumPy's bool_ has __index__ neither, but has __float__.
  if (py::isinstance(value, py::module_::import("numpy").attr("bool_"))) {
    return Plain(value.cast<bool>() ? "true" : "false");
  }
  if (py::isinstance<py::str>(value)) return Quoted(value.cast<std::string>());
  if (PyIndex_Check(value.ptr())) return Plain(py::str(py::int_(py::reinterpret_borrow<py::object>(value))).cast<std::string>());
  if (py::isinstance<py::float_>(value)) return Plain(FloatText(value.cast<double>()));
  if (py::isinstance<py::dict>(value)) {
    YAML::Node map(YAML::NodeType::Map);
    for (const auto& [k, v] : py::reinterpret_borrow<py::dict>(value)) {
      if (!py::isinstance<py::str>(k)) fail("key " + ClipForMessage(py::repr(k).cast<std::string>()) + " is not a string");
      const std::string name = k.cast<std::string>();
      map[name] = Convert(v, key.empty() ? name : key + "." + name, document);
    }
    return map;
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    YAML::Node seq(YAML::NodeType::Sequence);
    std::size_t i = 0;
    for (const auto& item : value) {
      seq.push_back(Convert(item, key + "[" + std::to_string(i) + "]", document));
      ++i;
    }
    return seq;
  }
  // Other numbers (NumPy floating scalars that are not Python floats, Fractions, …).
  if (PyNumber_Check(value.ptr()) && py::hasattr(value, "__float__")) return Plain(FloatText(value.cast<double>()));
  fail(std::string("a value of type ") + Py_TYPE(value.ptr())->tp_name +
       " is not a configuration value (use dict, list, str, int, float, bool or None)");
  return {};
}

}  // namespace

YAML::Node YamlFromPython(py::handle value, const std::string& document) { return Convert(value, "", document); }

}  // namespace magsim::python
