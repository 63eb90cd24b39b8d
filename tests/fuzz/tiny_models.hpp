#pragma once
/// Small valid coefficient files for the targets that need a model but fuzz something else: the
/// degree-2 part of WMM2015 (main field and secular variation as published by NOAA/BGS), so no
/// target reads a file from outside the repository.
namespace magsim_fuzz {

inline constexpr const char* kWmm2015Degree2Cof =
    "    2015.0            WMM-2015        12/15/2014\n"
    "  1  0  -29438.5       0.0       10.7        0.0\n"
    "  1  1   -1501.1    4796.2       17.9      -26.8\n"
    "  2  0   -2445.3       0.0       -8.6        0.0\n"
    "  2  1    3012.5   -2845.6       -3.3      -27.1\n"
    "  2  2    1676.6    -642.0        2.4      -13.3\n"
    "999999999999999999999999999999999999999999999999\n"
    "999999999999999999999999999999999999999999999999\n";

}  // namespace magsim_fuzz
