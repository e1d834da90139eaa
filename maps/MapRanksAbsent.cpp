// The build without MPI: a job of several ranks is refused before it starts (MapCommand).
#include <stdexcept>

#include "maps/MapRanks.hpp"

namespace cdpr {

bool ranksBuilt() { return false; }

RankSession::RankSession() { throw std::logic_error("ranks in a build without MPI"); }
RankSession::~RankSession() = default;

void runMapOverRanks(const RankSession&, const MapRequest&, const std::set<int>&,
                     const std::function<void(const MapRow&)>&) {
  throw std::logic_error("ranks in a build without MPI");
}

}  // namespace cdpr
