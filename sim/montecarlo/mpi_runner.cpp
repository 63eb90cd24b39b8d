#include "mpi_runner.hpp"

#include <mpi.h>

#include <chrono>
#include <cstdlib>
#include <cstdio>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>

#include "core/input_error.hpp"
#include "sim/io/interrupt.hpp"
#include "sim/montecarlo/campaign_spec.hpp"

namespace magsim::mc {
namespace {

enum Tag : int { kRequest = 1, kWork = 2, kStop = 3 };

// MPI_Init once per process, MPI_Finalize at exit of RunCampaignMpi (also on exceptions).
struct MpiSession {
  MpiSession() {
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
  }
  ~MpiSession() { MPI_Finalize(); }
  int rank{0}, size{1};
};

// Every rank agrees whether all ranks succeeded (so nobody waits for a rank that gave up).
bool AllOk(bool ok) {
  int mine = ok ? 1 : 0, all = 0;
  MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  return all == 1;
}

void Worker(const CampaignSpec& spec, const CampaignOptions& options) {
  std::string result;  // "<index>\n<row>" of the previous run; empty on the first request
  while (true) {
    MPI_Send(result.data(), static_cast<int>(result.size()), MPI_CHAR, 0, kRequest, MPI_COMM_WORLD);
    long long index = -1;
    MPI_Status status;
    MPI_Recv(&index, 1, MPI_LONG_LONG, 0, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
    if (status.MPI_TAG == kStop) return;
    try {
      result = std::to_string(index) + "\n" + ExecuteCampaignRun(spec, options, index);
    } catch (const Interrupted&) {
      result.clear();  // stopped mid-run: not journalled; rank 0 stops handing out runs once signalled too
    }
  }
}

void Master(CampaignSession& session, int ranks, int local_threads) {
  std::deque<long long> queue(session.pending().begin(), session.pending().end());
  std::mutex queue_mutex;
  const auto next = [&]() -> long long {
    const std::lock_guard<std::mutex> lock(queue_mutex);
    if (queue.empty() || InterruptRequested()) return -1;  // after Ctrl-C: stop every rank
    const long long i = queue.front();
    queue.pop_front();
    return i;
  };
  std::exception_ptr failure;
  std::mutex failure_mutex;
  std::vector<std::jthread> locals;
  for (int t = 0; t < local_threads; ++t) {
    locals.emplace_back([&] {
      try {
        for (long long i = next(); i >= 0; i = next()) session.Record(i, session.Execute(i));
      } catch (const Interrupted&) {  // a run stopped by the signal: ThrowIfInterrupted reports it
      } catch (...) {
        const std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
      }
    });
  }
  int active = ranks - 1;
  std::string buffer;
  while (active > 0) {
    int arrived = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, kRequest, MPI_COMM_WORLD, &arrived, &status);
    if (!arrived) {
      // Polling with a short sleep instead of a blocking receive: OpenMPI's blocking calls spin,
      // which would take a core from rank 0's own compute threads.
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      continue;
    }
    int bytes = 0;
    MPI_Get_count(&status, MPI_CHAR, &bytes);
    buffer.resize(static_cast<std::size_t>(bytes));
    MPI_Recv(buffer.data(), bytes, MPI_CHAR, status.MPI_SOURCE, kRequest, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (!buffer.empty()) {
      const std::size_t nl = buffer.find('\n');
      session.Record(std::stoll(buffer.substr(0, nl)), buffer.substr(nl + 1));
    }
    long long index = next();
    if (index >= 0) {
      MPI_Send(&index, 1, MPI_LONG_LONG, status.MPI_SOURCE, kWork, MPI_COMM_WORLD);
    } else {
      MPI_Send(&index, 1, MPI_LONG_LONG, status.MPI_SOURCE, kStop, MPI_COMM_WORLD);
      --active;
    }
  }
  locals.clear();  // join
  if (failure) std::rethrow_exception(failure);
  session.ThrowIfInterrupted();
}

}  // namespace

bool LaunchedUnderMpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"}) {
    if (std::getenv(v) != nullptr) return true;
  }
  return false;
}

void RunCampaignMpi(const std::string& config_path, const std::vector<std::string>& cli_overrides,
                    std::optional<long long> runs, const CampaignOptions& options) {
  MpiSession mpi;
  std::exception_ptr error;
  std::optional<CampaignSpec> spec;
  try {
    spec = LoadCampaignSpec(config_path, cli_overrides, runs);
  } catch (...) {
    error = std::current_exception();
  }
  if (!AllOk(!error)) {
    if (mpi.rank == 0 && error) std::rethrow_exception(error);
    if (mpi.rank == 0) throw InputError("mc: another MPI rank could not load " + ClipForMessage(config_path));
    return;
  }
  std::optional<CampaignSession> session;
  if (mpi.rank == 0) {
    try {
      session.emplace(*spec, options);
    } catch (...) {
      error = std::current_exception();
    }
  }
  if (!AllOk(!error)) {
    if (mpi.rank == 0) std::rethrow_exception(error);
    return;
  }
  if (mpi.rank == 0) {
    {
      const SafePointPhase runs;  // a signal stops new runs; the journal keeps the finished ones
      Master(*session, mpi.size, options.threads > 0 ? options.threads : 1);
    }
    session->ThrowIfInterrupted();
    session->Finish();
    if (options.progress) std::fprintf(stderr, "mc: wrote %s/runs.csv, summary.json, histogram.csv (%d ranks)\n",
                                       options.output_dir.c_str(), mpi.size);
  } else {
    const SafePointPhase runs;
    Worker(*spec, options);
  }
}

}  // namespace magsim::mc
