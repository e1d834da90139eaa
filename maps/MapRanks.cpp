#include "maps/MapRanks.hpp"

#include <mpi.h>

#include <atomic>
#include <chrono>
#include <deque>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>

#include "maps/MapFiles.hpp"
#include "parallel/ParallelFor.hpp"
#include "runtime/StopClock.hpp"

namespace cdpr {

namespace {

constexpr int kRowTag = 1;   // a worker's finished row (empty: its first request)
constexpr int kPoseTag = 2;  // the coordinator's answer: a pose index, or -1 (no more)

std::string receiveText(int source, int tag, MPI_Status& status) {
  MPI_Probe(source, tag, MPI_COMM_WORLD, &status);
  int length = 0;
  MPI_Get_count(&status, MPI_CHAR, &length);
  std::string text(static_cast<std::size_t>(length), '\0');
  MPI_Recv(text.data(), length, MPI_CHAR, status.MPI_SOURCE, tag, MPI_COMM_WORLD,
           MPI_STATUS_IGNORE);
  return text;
}

void worker(const MapRequest& request, const std::vector<PoseStart>& starts) {
  insideParallelJob() = true;  // one pose at a time on this rank's core
  std::string row;             // empty: the first request
  for (;;) {
    MPI_Send(row.data(), static_cast<int>(row.size()), MPI_CHAR, 0, kRowTag, MPI_COMM_WORLD);
    int k = -1;
    MPI_Recv(&k, 1, MPI_INT, 0, kPoseTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (k < 0) return;
    const MapRow r = mapPose(request, k, starts[static_cast<std::size_t>(k)]);
    row = stopRequested() ? std::string() : rowLine(r);
  }
}

}  // namespace

bool ranksBuilt() { return true; }

// Ipopt's sequential MUMPS carries stubs of MPI_Init, MPI_Comm_rank and MPI_Finalize (rank 0,
// nothing done) that the dynamic linker may bind before MPI's own: those three are called by
// their profiling names, which only MPI defines.
RankSession::RankSession() {
  int provided = 0;
  // Only the main thread calls MPI; rank 0's second thread computes poses without it.
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  PMPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

RankSession::~RankSession() { PMPI_Finalize(); }

void runMapOverRanks(const RankSession& session, const MapRequest& request,
                     const std::set<int>& done, const std::function<void(const MapRow&)>& onRow) {
  const std::vector<PoseStart> starts = walkInverseKinematics(request);
  if (session.rank() != 0) return worker(request, starts);

  std::deque<int> todo;
  for (int k = 0; k < request.grid.size(); ++k)
    if (k % request.shards == request.shard && !done.count(k)) todo.push_back(k);
  std::mutex queue;
  std::deque<MapRow> local;  // rows of rank 0's own thread, handed to the main thread
  auto next = [&]() -> int {
    const std::lock_guard<std::mutex> lock(queue);
    if (todo.empty() || stopRequested()) return -1;
    const int k = todo.front();
    todo.pop_front();
    return k;
  };
  std::atomic<bool> ownDone{false};
  std::thread own([&] {
    insideParallelJob() = true;
    for (int k; (k = next()) >= 0;) {
      MapRow r = mapPose(request, k, starts[static_cast<std::size_t>(k)]);
      if (stopRequested()) break;
      const std::lock_guard<std::mutex> lock(queue);
      local.push_back(std::move(r));
    }
    ownDone = true;
  });
  int working = session.size() - 1;
  auto drainLocal = [&] {
    std::deque<MapRow> rows;
    {
      const std::lock_guard<std::mutex> lock(queue);
      rows.swap(local);
    }
    for (const MapRow& r : rows) onRow(r);
  };
  while (working > 0 || !ownDone) {
    drainLocal();
    int waiting = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, kRowTag, MPI_COMM_WORLD, &waiting, &status);
    if (!waiting) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      continue;
    }
    const std::string row = receiveText(status.MPI_SOURCE, kRowTag, status);
    if (!row.empty()) onRow(rowFromLine(row));
    const int k = next();
    MPI_Send(&k, 1, MPI_INT, status.MPI_SOURCE, kPoseTag, MPI_COMM_WORLD);
    if (k < 0) --working;
  }
  own.join();
  drainLocal();
}

}  // namespace cdpr
