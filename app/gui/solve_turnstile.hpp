#pragma once
// Sequential MUMPS keeps its Fortran state global: two solves at once on two threads crash it
// (seen as "DMUMPS_LOAD_INIT" aborts). Core serialises MUMPS solves with a lock, but a lock is
// not fair: compare mode runs two lanes on two threads, so with MUMPS their solves take turns
// through this process-wide turnstile and both lanes advance together. With the default
// linear solver (ldl, reentrant), and with MUMPS on Ipopt 3.14 (which locks around each MUMPS
// call itself, SolverOptions::solvesInParallel()), lanes use kFree and run in parallel.
#include <atomic>
#include <condition_variable>
#include <mutex>

namespace wmr::gui {

class SolveTurnstile {
 public:
  // One per process: a stopped run still finishing its last solve must not overlap the
  // first solve of the next run either.
  static SolveTurnstile& global();
  // The token of a lane that needs no turn: enter() and leave() do nothing for it.
  static constexpr int kFree = -2;
  // `lane` is any id unique among the lanes alive at the same time.
  void enter(int lane);  // blocks while another lane holds the turn; no-op for the holder
  void leave(int lane);  // no-op unless `lane` holds the turn

 private:
  std::mutex m_;
  std::condition_variable cv_;
  int holder_ = -1;
};

// The lane's own copy of the runner's pause/step gate, given the same commands. A lane
// must not hold the turn while its runner waits in a pause, or the other lane starves, so
// it passes this gate first and takes the turn only when its runner will solve at once.
class LaneGate {
 public:
  void pause();
  void resume();
  void grantStep();
  void stop();
  // Blocks until running, a step is granted (and consumes it) or stopped; true if it waited.
  bool pass();
  // As pass(), without consuming a granted step.
  void waitOpen();

 private:
  std::mutex m_;
  std::condition_variable cv_;
  bool paused_ = false;
  int grants_ = 0;
  bool stopped_ = false;
};

}  // namespace wmr::gui
