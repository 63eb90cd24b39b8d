// libFuzzer target: reopening a Monte Carlo journal for --resume (sim/montecarlo/journal.hpp).
// The input is the journal file; the campaign it must belong to is fixed below (the seeds carry it,
// so mutations reach the row checks). Checked: only InputError is thrown; an accepted journal holds
// valid run indices, at most one torn line was discarded, and after an Append the reopened journal
// holds exactly the same rows.
#include <map>

#include "sim/montecarlo/journal.hpp"
#include "tests/fuzz/fuzz_support.hpp"

namespace {
constexpr const char* kFingerprint = "2d3f1c0a9b8e7d6c";
constexpr const char* kHeader = "index,seed,orbit.raan_deg,inclination_deg,dipole_status,igrf_status,status,message";
constexpr long long kAppended = 1000000;
constexpr const char* kAppendedRow = "1000000,1,0,60,ok,ok,ok,";
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = magsim_fuzz::WriteScratch("journal.txt", magsim_fuzz::Text(data, size));
  std::map<long long, std::string> rows;
  try {
    magsim::mc::Journal journal(path, kFingerprint, kHeader, /*resume=*/true);
    MAGSIM_FUZZ_CHECK(journal.discarded_lines() <= 1);
    for (const auto& [index, row] : journal.rows()) MAGSIM_FUZZ_CHECK(index >= 0);
    journal.Append(kAppended, kAppendedRow);
    rows = journal.rows();
  } catch (const magsim::InputError&) {
    return 0;
  }
  // What was accepted and appended must read back exactly: the torn tail was cut cleanly.
  const magsim::mc::Journal reopened(path, kFingerprint, kHeader, /*resume=*/true);
  MAGSIM_FUZZ_CHECK(reopened.discarded_lines() == 0);
  MAGSIM_FUZZ_CHECK(reopened.rows() == rows);
  return 0;
}
