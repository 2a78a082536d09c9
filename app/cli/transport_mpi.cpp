// The points of a study over the ranks of an MPI job. Rank 0 hands out point indices one at
// a time to whichever rank asks (dynamic scheduling: loops differ a hundredfold in cost),
// runs points itself on one thread beside its dispatch loop, receives every result and
// writes; the others run the points they are given. Each rank keeps two requests out, so
// that its next point is already there when one ends (the round trip hidden behind a loop).
//
// Messages: a worker's request is the text "<index> <payload>" of the point it finished
// ("" to start, "<index>" for a point that a stop ended), rank 0's answer an int, the next
// index or -1 for none. Only the main thread of a rank calls MPI (MPI_THREAD_FUNNELED).
#include <mpi.h>

#include <atomic>
#include <optional>
#include <chrono>
#include <cstdlib>
#include <deque>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include "app/cli/transport.hpp"

namespace wmr::cli {

namespace {

constexpr int kRequest = 1, kTask = 2;
constexpr int kPipeline = 2;  // requests each worker keeps out

// MPI for the process's life: initialised once, finalised at exit.
struct MpiSession {
  MpiSession() {
    int ready = 0;
    MPI_Initialized(&ready);  // Debian 13's MUMPS may have done it when it loaded
    if (!ready) {
      int provided = 0;
      MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
      std::atexit([] {
        int finished = 0;
        MPI_Finalized(&finished);
        if (!finished) MPI_Finalize();
      });
    }
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
  }
  int rank = 0, size = 1;
};

MpiSession& session() {
  static MpiSession s;
  return s;
}

void sendText(const std::string& text, int to) {
  MPI_Send(text.data(), int(text.size()), MPI_CHAR, to, kRequest, MPI_COMM_WORLD);
}

class MpiTransport : public study::PointTransport {
 public:
  MpiTransport() : rank_(session().rank), size_(session().size) {}
  bool writer() const override { return rank_ == 0; }
  int workers() const override { return size_; }
  std::string describe() const override { return std::to_string(size_) + " MPI ranks"; }

  void run(const std::vector<int>& todo, const study::PointWork& work, const study::PointDone& done,
           std::stop_token stop) override {
    if (rank_ == 0) master(todo, work, done, stop);
    else serve(work, stop);
  }

 private:
  void serve(const study::PointWork& work, std::stop_token stop) {
    for (int k = 0; k < kPipeline; ++k) sendText("", 0);
    int stopsLeft = kPipeline;
    std::deque<int> tasks;
    const auto receive = [&] {
      int index = -1;
      MPI_Recv(&index, 1, MPI_INT, 0, kTask, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (index < 0) --stopsLeft;
      else tasks.push_back(index);
    };
    while (stopsLeft > 0 || !tasks.empty()) {
      if (tasks.empty()) {
        receive();
        continue;
      }
      const int i = tasks.front();
      tasks.pop_front();
      std::string reply = std::to_string(i);
      if (!stop.stop_requested())
        if (const std::optional<std::string> payload = work(i, stop)) reply += " " + *payload;
      sendText(reply, 0);
    }
  }

  void master(const std::vector<int>& todo, const study::PointWork& work, const study::PointDone& done,
              std::stop_token stop) {
    std::size_t next = 0;
    std::mutex mutex;  // next, finished: shared with the local thread
    std::deque<std::pair<int, std::string>> finished;
    std::atomic<bool> localDone{false};
    std::exception_ptr failure;  // under mutex; `failed` says whether there is one
    std::atomic<bool> failed{false};
    const auto fail = [&] {
      std::lock_guard lock(mutex);
      if (!failure) failure = std::current_exception();
      failed = true;
    };
    const auto take = [&]() -> int {
      std::lock_guard lock(mutex);
      if (stop.stop_requested() || failed || next >= todo.size()) return -1;
      return todo[next++];
    };
    std::jthread local([&] {
      try {
        for (int i; (i = take()) >= 0;)
          if (std::optional<std::string> payload = work(i, stop)) {
            std::lock_guard lock(mutex);
            finished.emplace_back(i, std::move(*payload));
          }
      } catch (...) {
        fail();
      }
      localDone = true;
    });
    std::vector<int> stopsSent(std::size_t(size_), 0);
    int workersLeft = size_ - 1;
    std::string buffer;
    std::chrono::steady_clock::time_point stoppedAt{};
    for (;;) {
      bool busy = false;
      int flag = 0;
      MPI_Status status;
      MPI_Iprobe(MPI_ANY_SOURCE, kRequest, MPI_COMM_WORLD, &flag, &status);
      if (flag) {
        busy = true;
        int count = 0;
        MPI_Get_count(&status, MPI_CHAR, &count);
        buffer.resize(std::size_t(count));
        MPI_Recv(buffer.data(), count, MPI_CHAR, status.MPI_SOURCE, kRequest, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        const std::size_t space = buffer.find(' ');
        if (!buffer.empty() && space != std::string::npos && !failed) {
          try {
            done(std::atoi(buffer.c_str()), buffer.substr(space + 1));
          } catch (...) {
            fail();
          }
        }
        const int index = take();
        MPI_Send(&index, 1, MPI_INT, status.MPI_SOURCE, kTask, MPI_COMM_WORLD);
        if (index < 0 && ++stopsSent[std::size_t(status.MPI_SOURCE)] == kPipeline) --workersLeft;
      }
      std::deque<std::pair<int, std::string>> mine;
      {
        std::lock_guard lock(mutex);
        mine.swap(finished);
      }
      for (auto& [i, payload] : mine) {
        busy = true;
        if (!failed) {
          try {
            done(i, payload);
          } catch (...) {
            fail();
          }
        }
      }
      if (workersLeft == 0 && localDone && mine.empty()) {
        std::lock_guard lock(mutex);
        if (finished.empty()) break;
      }
      // After a stop the ranks get a few seconds to hand in their points (a rank that the
      // signal ended never will): then the finished ones are written without them.
      if (stop.stop_requested() || failed) {
        const auto now = std::chrono::steady_clock::now();
        if (stoppedAt == std::chrono::steady_clock::time_point{}) stoppedAt = now;
        if (now - stoppedAt > std::chrono::seconds(5) && localDone) break;
      }
      // Idle: the requests wait at most a millisecond, while the ranks run the point each
      // already holds (kPipeline), so that the poll costs rank 0 next to nothing.
      if (!busy) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    local.join();
    if (failure) std::rethrow_exception(failure);
  }

  int rank_, size_;
};

}  // namespace

std::string mpiUnavailable() { return ""; }

std::unique_ptr<study::PointTransport> makeTransport(int threads) {
  if (mpiJobSize() == 0) return std::make_unique<study::LocalTransport>(threads);
  return std::make_unique<MpiTransport>();
}

}  // namespace wmr::cli
