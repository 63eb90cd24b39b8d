#pragma once
/// Fast decimal text for log columns: integers (|v| < 1e15, e.g. times) exactly, everything else
/// with 9 significant digits in scientific form ("-1.23456789e-05"). Nine digits keep every logged
/// quantity far below its physical resolution while formatting ~3× faster than std::to_chars'
/// shortest form; the output is a pure function of the value (deterministic, locale-free).
#include <string>

namespace magsim {

void AppendNumber9(std::string& out, double value);

}  // namespace magsim
