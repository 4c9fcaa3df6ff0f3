#pragma once
// Jobs spread over the processes of one program run (the ranks of `mpirun -np N
// fleetplay-mpi ...`): rank 0 hands out job indices as ranks ask for them (episodes differ a
// lot in cost), runs jobs itself on a thread of its own, and receives every result. The
// plain `fleetplay` binary has no farm: it never links MPI (src/app/mpi_farm.cc does).
#include <functional>
#include <string>
#include <vector>

namespace fleetplay {

class JobFarm {
 public:
  virtual ~JobFarm() = default;
  virtual int rank() const = 0;
  virtual int ranks() const = 0;
  // Every rank calls it with the same `work`; only rank 0's `todo` and `collect` are used.
  // `work` runs one job and returns its result as bytes; rank 0's `collect` gets each result
  // as it arrives, always on the calling thread. Returns when every job is done (or, after
  // an interrupt, when the jobs running have ended).
  virtual void run(const std::vector<long>& todo, const std::function<std::string(long)>& work,
                   const std::function<void(long, const std::string&)>& collect) = 0;
};

// The farm of this process; nullptr when it runs alone.
JobFarm* job_farm();
void set_job_farm(JobFarm* farm);

}  // namespace fleetplay
