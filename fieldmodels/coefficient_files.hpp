#pragma once
/// Readers for the official coefficient file formats (see data/README.md).
/// Every malformed input is an InputError naming `path:line` and the rule broken; a reader never
/// skips a row it cannot read.
#include <istream>
#include <string>

#include "coefficients.hpp"

namespace magsim {

/// IGRF SHC file: `#` comments; `nmin nmax ntimes spline_order nsteps tstart tend`; a line of epochs;
/// rows `n m v1 … vntimes`, the h row (m > 0) right after the g row of the same (n, m), its m written
/// either as m or as −m. CRLF line ends and tab or space separators are accepted.
CoefficientModel ReadShc(std::istream& in, const std::string& path, const std::string& model_name);

/// WMM COF file: `epoch name release-date`; rows `n m g h gdot hdot`; ends with a line of 9s.
CoefficientModel ReadCof(std::istream& in, const std::string& path, const std::string& model_name);

/// Reads a file by extension (.SHC / .COF, case-insensitive). The model name is the file stem.
CoefficientModel ReadCoefficientFile(const std::string& path);

}  // namespace magsim
