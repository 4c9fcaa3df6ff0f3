// fleetplay-mpi: the program under `mpirun`, its ranks sharing an evaluation's episodes or
// gen-data's states through a JobFarm over MPI. The only file that includes <mpi.h>.
#include <mpi.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <deque>
#include <mutex>
#include <thread>

#include "app/job_farm.h"
#include "util/interrupt.h"

int fleetplay_main(int argc, char** argv);

namespace fleetplay {
namespace {

enum Tag : int { kReady = 1, kJob = 2, kResult = 3 };

class MpiFarm : public JobFarm {
 public:
  MpiFarm() {
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &ranks_);
  }
  int rank() const override { return rank_; }
  int ranks() const override { return ranks_; }

  void run(const std::vector<long>& todo, const std::function<std::string(long)>& work,
           const std::function<void(long, const std::string&)>& collect) override {
    if (rank_ == 0)
      lead(todo, work, collect);
    else
      follow(work);
  }

 private:
  // Rank 0: a thread of its own works through the list too; the calling thread answers the
  // other ranks, polling (a blocking receive would spin a core in Open MPI).
  void lead(const std::vector<long>& todo, const std::function<std::string(long)>& work,
            const std::function<void(long, const std::string&)>& collect) {
    std::mutex mutex;
    size_t next = 0;
    std::deque<std::pair<long, std::string>> finished;
    auto take = [&]() -> long {
      std::lock_guard<std::mutex> lock(mutex);
      return next < todo.size() && !interrupted() ? todo[next++] : -1;
    };
    bool local_done = false;
    std::string local_error;
    std::thread local([&] {
      try {
        for (long job; (job = take()) >= 0;) {
          std::string result = work(job);
          std::lock_guard<std::mutex> lock(mutex);
          finished.emplace_back(job, std::move(result));
        }
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(mutex);
        local_error = e.what();
      }
      std::lock_guard<std::mutex> lock(mutex);
      local_done = true;
    });
    int active = ranks_ - 1;
    for (;;) {
      std::deque<std::pair<long, std::string>> ready;
      bool done;
      {
        std::lock_guard<std::mutex> lock(mutex);
        ready.swap(finished);
        done = local_done;
      }
      for (const auto& [job, result] : ready) collect(job, result);
      if (done && active == 0 && ready.empty()) break;
      // Every other rank has its "no more" for this run: what it sends next belongs to the
      // next run (a sweep's next point). Answering it here would end that run on the rank
      // before it began and leave this one waiting forever.
      if (active == 0) {
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
        continue;
      }
      int flag = 0;
      MPI_Status status;
      MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
      if (!flag) {
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
        continue;
      }
      int bytes = 0;
      MPI_Get_count(&status, MPI_CHAR, &bytes);
      std::string message(static_cast<size_t>(bytes), '\0');
      MPI_Recv(message.data(), bytes, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (status.MPI_TAG == kResult && message.size() >= sizeof(int64_t)) {
        int64_t job = 0;
        std::memcpy(&job, message.data(), sizeof job);
        collect(static_cast<long>(job), message.substr(sizeof job));
      }
      const int64_t job = take();
      MPI_Send(&job, 1, MPI_INT64_T, status.MPI_SOURCE, kJob, MPI_COMM_WORLD);
      if (job < 0) --active;
    }
    local.join();
    if (!local_error.empty()) throw std::runtime_error(local_error);
  }

  void follow(const std::function<std::string(long)>& work) {
    MPI_Send(nullptr, 0, MPI_CHAR, 0, kReady, MPI_COMM_WORLD);
    for (;;) {
      int64_t job = -1;
      // Polled like rank 0: the rank waiting for work must not spin a core.
      for (int flag = 0; !flag;) {
        MPI_Iprobe(0, kJob, MPI_COMM_WORLD, &flag, MPI_STATUS_IGNORE);
        if (!flag) std::this_thread::sleep_for(std::chrono::milliseconds(1));
      }
      MPI_Recv(&job, 1, MPI_INT64_T, 0, kJob, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (job < 0) return;
      std::string message(sizeof job, '\0');
      std::memcpy(message.data(), &job, sizeof job);
      message += work(static_cast<long>(job));
      MPI_Send(message.data(), static_cast<int>(message.size()), MPI_CHAR, 0, kResult, MPI_COMM_WORLD);
    }
  }

  int rank_ = 0, ranks_ = 1;
};

}  // namespace
}  // namespace fleetplay

int main(int argc, char** argv) {
  int provided = 0;
  // Only the calling thread talks MPI; rank 0's own worker thread does not.
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  fleetplay::MpiFarm farm;
  if (farm.ranks() > 1) fleetplay::set_job_farm(&farm);
  const int code = fleetplay_main(argc, argv);
  if (code != 0 && farm.ranks() > 1) {
    // One rank stopping on bad input (every rank sees the same) or an interrupt: end them all.
    std::fflush(nullptr);
    MPI_Abort(MPI_COMM_WORLD, code);
  }
  MPI_Finalize();
  return code;
}
