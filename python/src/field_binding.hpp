#pragma once
/// magsim.field and magsim.field_frames: the main field at points (arrays of decimal year, latitude,
/// longitude, height or radius), through the evaluation core `magsim field` uses
/// (fieldmodels/point_fields.hpp FieldAtPoints), so both give the same bits. The arguments are
/// checked by the CLI's rules (sim/cli/field_request.hpp), the messages naming the Python argument.
#include <pybind11/pybind11.h>

namespace magsim::python {

void BindField(pybind11::module_& m);

}  // namespace magsim::python
