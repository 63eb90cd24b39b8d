#include "campaign.hpp"

#include <algorithm>
#include <atomic>
#include <charconv>
#include <exception>
#include <filesystem>
#include <thread>

#include "core/input_error.hpp"
#include "sim/io/atomic_file.hpp"
#include "sim/io/interrupt.hpp"
#include "sim/io/output_directory.hpp"
#include "sim/montecarlo/campaign_outputs.hpp"
#include "sim/montecarlo/run_row.hpp"

namespace magsim::mc {
namespace {

namespace fs = std::filesystem;

fs::path PrepareDirectory(const std::string& dir) {
  if (dir.empty()) throw InputError("--output: required (the campaign directory)");
  CreateOutputDirectory(dir);
  // The journal stays in place across kills (that is what --resume reads), so the directory is not
  // swapped as a whole; what killed writers left here is swept instead.
  RemoveStaleTemporaries(dir);
  RemoveStaleTemporaries(fs::path(dir) / "logs");
  return dir;
}

}  // namespace

Shard ParseShard(const std::string& text) {
  Shard s;
  const auto slash = text.find('/');
  const auto parse = [&](std::string_view part, long long& value) {
    const auto [ptr, ec] = std::from_chars(part.data(), part.data() + part.size(), value);
    return ec == std::errc() && ptr == part.data() + part.size();
  };
  const std::string_view view(text);
  if (slash == std::string::npos || !parse(view.substr(0, slash), s.k) || !parse(view.substr(slash + 1), s.count) ||
      s.count < 1 || s.count > kMaxCampaignRuns || s.k < 0 || s.k >= s.count) {
    throw InputError("--shard " + QuoteForMessage(text) + ": expected K/N with 0 ≤ K < N ≤ " +
                     std::to_string(kMaxCampaignRuns) + " (shard K of N; runs with index mod N = K)");
  }
  return s;
}

CampaignSession::CampaignSession(const CampaignSpec& spec, const CampaignOptions& options)
    : spec_(spec), options_(options), header_(RunsCsvHeader(spec)),
      progress_("mc", "runs", 0, false) {
  for (const long long index : options.log_runs) {
    if (index < 0 || index >= spec.runs) {
      throw InputError("--log-runs " + std::to_string(index) + ": not a run of this campaign (runs 0 to " +
                       std::to_string(spec.runs - 1) + ")");
    }
  }
  const fs::path dir = PrepareDirectory(options.output_dir);
  journal_ = std::make_unique<Journal>((dir / "journal.txt").string(), spec.fingerprint, header_, options.resume);
  for (long long i = options.shard.k; i < spec.runs; i += options.shard.count) {
    ++shard_runs_;
    if (!journal_->rows().contains(i)) pending_.push_back(i);
  }
  for (const auto& [index, row] : journal_->rows()) {
    if (index >= spec.runs || index % options.shard.count != options.shard.k) {
      throw InputError(ClipForMessage(options.output_dir) + "/journal.txt: holds run " + std::to_string(index) +
                       ", which is not in this shard; resume with the original --shard");
    }
  }
  progress_ = Progress("mc", "runs", static_cast<long long>(pending_.size()), options.progress);
  if (options.progress && options.resume && already_done() > 0) {
    std::fprintf(stderr, "mc: resuming %s: %lld of %lld runs already done%s\n", options.output_dir.c_str(),
                 already_done(), shard_runs_, journal_->discarded_lines() ? " (one torn journal line discarded)" : "");
  }
}

std::string ExecuteCampaignRun(const CampaignSpec& spec, const CampaignOptions& options, long long index) {
  std::string log_dir;
  if (options.log_runs.contains(index)) {
    log_dir = (fs::path(options.output_dir) / "logs" / ("run_" + std::to_string(index))).string();
  }
  return ExecuteRun(spec, index, log_dir);
}

void CampaignSession::Record(long long index, const std::string& row) {
  const std::lock_guard<std::mutex> lock(mutex_);
  journal_->Append(index, row);
  progress_.Tick();
}

void CampaignSession::ThrowIfInterrupted() const {
  magsim::ThrowIfInterrupted(std::to_string(journal_->rows().size()) + " of " + std::to_string(shard_runs_) +
                             " runs of the shard are in the journal; continue with --resume");
}

void CampaignSession::Finish() {
  progress_.Finish();
  if (static_cast<long long>(journal_->rows().size()) != shard_runs_) {
    throw InputError(ClipForMessage(options_.output_dir) + ": " + std::to_string(shard_runs_ - journal_->rows().size()) +
                     " runs of the shard are missing; run again with --resume");
  }
  WriteCampaignOutputs(InfoOf(spec_), header_, journal_->rows(), options_.output_dir);
}

void RunOnThreads(CampaignSession& session, int threads, const std::function<void()>& after_run) {
  const auto& pending = session.pending();
  const int n = std::max(1, threads > 0 ? threads : static_cast<int>(std::thread::hardware_concurrency()));
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;  // journal write errors: stop and report (a run's own failure is a row)
  std::mutex failure_mutex;
  const auto work = [&] {
    // After Ctrl-C no new run starts; the ones under way finish and are journalled.
    for (std::size_t i = next++; i < pending.size() && !InterruptRequested(); i = next++) {
      try {
        session.Record(pending[i], session.Execute(pending[i]));
        if (after_run) after_run();
      } catch (const Interrupted&) {
        return;  // the run stopped at a safe point; it is not journalled and flies again on --resume
      } catch (...) {
        const std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        next = pending.size();
      }
    }
  };
  {
    // A signal stops the runs under way at their next safe point (milliseconds) and starts no new
    // one; outside this phase it kills at once (sim/io/interrupt.hpp).
    const SafePointPhase runs;
    std::vector<std::jthread> pool;
    for (int t = 1; t < n; ++t) pool.emplace_back(work);
    work();
  }
  session.ThrowIfInterrupted();
  if (failure) std::rethrow_exception(failure);
}

void RunCampaign(const CampaignSpec& spec, const CampaignOptions& options) {
  CampaignSession session(spec, options);
  RunOnThreads(session, options.threads);
  session.Finish();
}

}  // namespace magsim::mc
