// The MPI engine of campaigns (Open MPI through Boost.MPI; docs/campaign.md). Compiled into the
// ttql-certify executable only, when CMake finds both; it registers itself at start-up.
//
// Rank 0 prepares the directory (as a local run does), then hands out the tasks one at a time:
// each rank asks for a task, runs it, and asks again with its result; rank 0 runs tasks on a
// thread of its own too, and is the only rank that makes MPI calls from its main thread
// (MPI_THREAD_FUNNELED). Which rank ran what changes no byte: every file is the task's own.
#include <boost/mpi.hpp>
#include <boost/serialization/string.hpp>

#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>

#include "ttql/campaign/campaign_run.hpp"
#include "ttql/core/errors.hpp"

namespace ttql {
namespace {

namespace mpi = boost::mpi;
constexpr int kTagAsk = 1, kTagTask = 2, kNoTask = -1;

// What a rank sends when it asks: the task it ran (kNoTask on its first ask) and the outcome.
struct Report {
  long index = kNoTask;
  int code = 0;
  std::string message;
  template <class Archive>
  void serialize(Archive& a, unsigned) {
    a& index& code& message;
  }
};

int coordinate(const CampaignSpec& spec, const CampaignRun& run, mpi::communicator& world, std::ostream& out) {
  PreparedCampaign p;
  int status = kExitDecided;
  std::exception_ptr refused;  // rethrown whole: an InputError keeps its place in the spec
  try {
    p = prepare_campaign(spec, run);
  } catch (...) {
    status = kExitBadInput;
    refused = std::current_exception();
  }
  mpi::broadcast(world, status, 0);
  if (refused) std::rethrow_exception(refused);
  say_plan(spec, run, p, std::to_string(world.size()) + " MPI ranks");
  std::mutex lock;
  std::atomic<std::size_t> next{0};
  std::size_t finished = 0;
  std::optional<TaskOutcome> failure;
  auto take = [&]() -> long {
    std::lock_guard<std::mutex> g(lock);
    return failure || next >= p.todo.size() ? kNoTask : static_cast<long>(p.todo[next++]);
  };
  auto record = [&](const Report& r, int rank) {
    std::lock_guard<std::mutex> g(lock);
    if (task_failed(TaskOutcome{r.code, r.message})) {
      if (!failure) failure = TaskOutcome{r.code, r.message};
    } else if (run.progress) {
      *run.progress << "ttql-certify campaign: [" << ++finished << "/" << p.todo.size() << "] " << r.message << " (rank " << rank << ")\n";
    }
  };
  std::thread own([&] {
    for (long i; (i = take()) != kNoTask;) {
      const TaskOutcome o = run_campaign_task(spec, run, static_cast<std::size_t>(i));
      record(Report{i, o.code, o.message}, 0);
    }
  });
  for (int active = world.size() - 1; active > 0;) {
    // Open MPI's blocking receive spins: polled with a 1 ms sleep instead, so that the
    // coordinator leaves its core to the tasks (and still serves 1000 asks a second).
    boost::optional<mpi::status> asked;
    while (!(asked = world.iprobe(mpi::any_source, kTagAsk))) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    Report r;
    const mpi::status st = world.recv(asked->source(), kTagAsk, r);
    if (r.index != kNoTask) record(r, st.source());
    const long i = take();
    world.send(st.source(), kTagTask, i);
    if (i == kNoTask) --active;
  }
  own.join();
  int code = failure ? (failure->code == kExitBadInput ? kExitBadInput : kExitInternal) : kExitDecided;
  if (!failure) code = finish_campaign(spec, run, p);
  mpi::broadcast(world, code, 0);
  if (failure) raise_task_failure(*failure);
  out << "campaign: " << run.out.string() << "\n";
  return code;
}

int serve(const CampaignSpec& spec, const CampaignRun& run, mpi::communicator& world) {
  int status = 0;
  mpi::broadcast(world, status, 0);
  if (status != kExitDecided) return status;  // rank 0 says why
  Report r;
  for (;;) {
    world.send(0, kTagAsk, r);
    long i = kNoTask;
    world.recv(0, kTagTask, i);
    if (i == kNoTask) break;
    const TaskOutcome o = run_campaign_task(spec, run, static_cast<std::size_t>(i));
    r = Report{i, o.code, o.message};
  }
  int code = 0;
  mpi::broadcast(world, code, 0);
  return code;
}

// What fails is rethrown only once MPI is finalized: an exception through boost::mpi's
// environment would abort the job (and lose the message).
int run_under_mpi(const CampaignSpec& spec, const CampaignRun& run, std::ostream& out) {
  std::exception_ptr failure;
  int code = kExitInternal;
  {
    mpi::environment env(mpi::threading::funneled);
    mpi::communicator world;
    CampaignRun quiet = run;
    quiet.progress = nullptr;
    try {
      code = world.rank() == 0 ? coordinate(spec, run, world, out) : serve(spec, quiet, world);
    } catch (...) {
      failure = std::current_exception();
    }
  }
  if (failure) std::rethrow_exception(failure);
  return code;
}

const CampaignEngine kMpiEngine{"MPI", run_under_mpi};
const bool kRegistered = (register_campaign_engine(&kMpiEngine), true);

}  // namespace
}  // namespace ttql
