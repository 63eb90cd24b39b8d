#pragma once
/// Synthetic TLE catalogues for the tests and benchmarks (bench/tle_catalog_bench.cpp includes this
/// too): N entries derived from CBERS 2 of the official SGP4 verification set (Vallado et al., AIAA
/// 2006-6753, SGP4-VER.TLE; near-Earth, perigee ~770 km, epoch 2006-06-26), each with its own name
/// ("SAT 000042"), catalogue number and node, and with the columns and the modulo-10 checksum of
/// Spacetrack Report No. 3 (orbits/tle.hpp), so that every entry parses and flies under SGP4.
#include <cstdio>
#include <string>

namespace magsim_test {

/// `line` (69 characters) with its column-69 checksum recomputed: digits count their value, '-' 1.
inline std::string WithChecksum(std::string line) {
  int sum = 0;
  for (int i = 0; i < 68; ++i) {
    const char c = line[static_cast<std::size_t>(i)];
    if (c >= '0' && c <= '9') sum += c - '0';
    if (c == '-') sum += 1;
  }
  line[68] = static_cast<char>('0' + sum % 10);
  return line;
}

/// Entry `i` of the catalogue: a name line and the two element lines, each ending in '\n'.
/// `bstar` replaces the B* field (columns 54–61, e.g. "91600-0" for 0.916 /Earth radii).
inline std::string SyntheticTleEntry(int i, const std::string& bstar = " 35940-4") {
  char name[32], number[32], node[32];  // roomy: the formats below write 10, 5 and 8 characters
  std::snprintf(name, sizeof name, "SAT %06d", i);
  std::snprintf(number, sizeof number, "%05d", i % 99999 + 1);
  std::snprintf(node, sizeof node, "%8.4f", static_cast<double>(i % 36000) * 0.01);
  std::string line1 = "1 28057U 03049A   06177.78615833  .00000060  00000-0  35940-4 0  1836";
  std::string line2 = "2 28057  98.4283 247.6961 0000884  88.1964 271.9322 14.35478080140550";
  line1.replace(2, 5, number);
  line2.replace(2, 5, number);
  line1.replace(53, 8, bstar);
  line2.replace(17, 8, node);
  return std::string(name) + "\n" + WithChecksum(line1) + "\n" + WithChecksum(line2) + "\n";
}

/// A catalogue of `entries` entries.
inline std::string SyntheticTleCatalog(int entries) {
  std::string text;
  text.reserve(static_cast<std::size_t>(entries) * 152);
  for (int i = 0; i < entries; ++i) text += SyntheticTleEntry(i);
  return text;
}

}  // namespace magsim_test
