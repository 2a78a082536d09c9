#pragma once
// The points of a study (any list of independent closed loops, indexed 0..total-1) and where
// they run. A point's result crosses as one line of text, the same text whether it came from
// a thread of this process, another process (MPI, app/cli/mpi_transport.*) or the journal of
// an earlier run (journal.hpp): a study's outputs are made from those lines alone, so they do
// not depend on where or in which order the points ran.
//
// Points are handed out one at a time to whichever worker is free (dynamic scheduling): the
// loops of a study differ a hundredfold in cost, so static blocks would leave workers idle.
#include <functional>
#include <optional>
#include <stop_token>
#include <string>
#include <vector>

namespace wmr::study {

// Runs point `index`; nothing when `stop` ended it in its middle (the point is dropped and
// runs again on a resume). The text is one line (no '\n').
using PointWork = std::function<std::optional<std::string>(int index, std::stop_token stop)>;
// A finished point, on the writing process, one call at a time.
using PointDone = std::function<void(int index, const std::string& payload)>;

class PointTransport {
 public:
  virtual ~PointTransport() = default;
  // Runs the points of `todo` (the writer's list; other processes ignore it and serve the
  // writer until it has none left) and returns when all are done or `stop` was requested;
  // after a stop no new point starts and the running ones see the stop.
  virtual void run(const std::vector<int>& todo, const PointWork& work, const PointDone& done,
                   std::stop_token stop) = 0;
  // This process writes the outputs (the only one, or MPI's rank 0).
  virtual bool writer() const { return true; }
  // Points in flight at once, over every process.
  virtual int workers() const = 0;
  // "2 threads", "3 MPI ranks": for the verbs' first line.
  virtual std::string describe() const = 0;
};

// The points on this process's threads.
class LocalTransport : public PointTransport {
 public:
  explicit LocalTransport(int threads) : threads_(threads < 1 ? 1 : threads) {}
  void run(const std::vector<int>& todo, const PointWork& work, const PointDone& done,
           std::stop_token stop) override;
  int workers() const override { return threads_; }
  std::string describe() const override;

 private:
  int threads_;
};

}  // namespace wmr::study
