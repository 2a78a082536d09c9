#pragma once
// Ipopt's linear solver here is sequential MUMPS, whose Fortran state is global: two solves
// at once on two threads crash it (seen as "DMUMPS_LOAD_INIT" aborts). Compare mode runs two
// lanes on two threads, so their solves take turns through this process-wide turnstile.
#include <atomic>
#include <condition_variable>
#include <mutex>

namespace wmr::gui {

class SolveTurnstile {
 public:
  // One per process: a stopped run still finishing its last solve must not overlap the
  // first solve of the next run either.
  static SolveTurnstile& global();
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
