// A map over the ranks of an MPI job (`mpirun -np N cdprbound map ...`, OpenMPI): every rank walks
// the grid's IK (the same numbers everywhere), rank 0 hands out the poses one at a time to
// whichever rank asks (poses near the workspace's border cost many times more), computes poses
// itself on a second thread, and receives every row; only rank 0 writes the files, which are
// those of a run in one process. Built when CMake finds MPI; without it, a job of several ranks
// is refused.
#pragma once

#include <cstdlib>
#include <functional>
#include <set>

#include "maps/MapRun.hpp"

namespace cdpr {

// Whether this process was started as one of several ranks (read from the launcher's
// environment, before any MPI call).
inline bool startedAsRanks() {
  const char* size = std::getenv("OMPI_COMM_WORLD_SIZE");
  return size && std::atoi(size) > 1;
}
// Whether this build can run as ranks.
bool ranksBuilt();

// The ranks of the job, while it lives: MPI initialised on construction, finalised after.
class RankSession {
 public:
  RankSession();
  ~RankSession();
  RankSession(const RankSession&) = delete;
  RankSession& operator=(const RankSession&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }

 private:
  int rank_ = 0, size_ = 1;
};

// The poses of the request not in `done` (read on rank 0 only) over every rank; onRow is called
// on rank 0 alone, one call at a time, once per row.
void runMapOverRanks(const RankSession& session, const MapRequest& request,
                     const std::set<int>& done, const std::function<void(const MapRow&)>& onRow);

}  // namespace cdpr
