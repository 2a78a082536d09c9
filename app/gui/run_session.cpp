#include "app/gui/run_session.hpp"

#include <algorithm>
#include <stdexcept>
#include <thread>

namespace wmr::gui {

struct RunSession::Lane {
  int generation = 0;
  int index = 0;
  Scenario scenario;
  std::unique_ptr<Plant> plant;
  std::unique_ptr<ClosedLoopRunner> runner;
  int token = 0;  // the lane's id at the solve turnstile, unique across runs
  LaneGate gate;
  LanePlant* lanePlant = nullptr;  // owned by `plant`
  std::unique_ptr<TurnstileObserver> turn;
  std::unique_ptr<Forwarder> observer;
  std::thread thread;
  std::vector<StepRecord> pending;  // arrived, not yet in the traces
  bool done = false;
  RunOutcome outcome;
};

// Runs on the runner's thread: it only copies the record into a queued call and returns,
// so the loop never waits for the GUI.
class RunSession::Forwarder final : public RunObserver {
 public:
  Forwarder(RunSession* s, int generation, int lane) : s_(s), gen_(generation), lane_(lane) {}
  void onStep(const StepRecord& r) override {
    QMetaObject::invokeMethod(
        s_, [s = s_, g = gen_, i = lane_, r] { s->deliver(g, i, r); }, Qt::QueuedConnection);
  }

 private:
  RunSession* s_;
  int gen_, lane_;
};

RunSession::RunSession(QObject* parent) : QObject(parent) {
  timer_.setInterval(kFrameIntervalMs);
  timer_.setTimerType(Qt::PreciseTimer);
  connect(&timer_, &QTimer::timeout, this, &RunSession::tick);
}

// At exit the threads must end before the plants and runners they use go away.
RunSession::~RunSession() {
  for (auto* v : {&lanes_, &retired_})
    for (auto& l : *v) l->gate.stop(), l->runner->stop();
  for (auto* v : {&lanes_, &retired_})
    for (auto& l : *v)
      if (l->thread.joinable()) l->thread.join();
}

void RunSession::start(const std::vector<Scenario>& scenarios, const RunOptions& options,
                       const PlantSpec& plant, bool paused) {
  if (scenarios.empty()) throw std::invalid_argument("a run needs at least one scenario");
  std::vector<TerminalDesign> designs;
  for (const Scenario& s : scenarios) designs.push_back(s.design);
  reset(designs);
  const int gen = generation_;
  dt_ = scenarios.front().dt;
  speed_ = options.speed;
  lastT_ = 0.0;
  // The runners run unpaced: each LanePlant paces its lane (see lane_plant.hpp).
  RunOptions unpaced = options;
  unpaced.paced = false;
  for (int i = 0; i < int(scenarios.size()); ++i) {
    auto lane = std::make_shared<Lane>();
    lane->generation = gen;
    lane->index = i;
    lane->scenario = scenarios[i];
    // Only MUMPS on Ipopt 3.11 needs the lanes to take turns (solve_turnstile.hpp); on 3.14
    // Ipopt serializes each MUMPS call, fine-grained enough for both lanes to advance.
    lane->token = options.solver.solvesInParallel() ? SolveTurnstile::kFree : gen * 64 + i;
    auto lp = std::make_unique<LanePlant>(makePlant(plant), lane->gate, lane->token,
                                          options.paced ? options.speed : 1e12);
    lane->lanePlant = lp.get();
    lane->plant = std::move(lp);
    lane->runner = std::make_unique<ClosedLoopRunner>(lane->scenario, *lane->plant, unpaced);
    lane->turn = std::make_unique<TurnstileObserver>(lane->token);
    lane->observer = std::make_unique<Forwarder>(this, gen, i);
    lane->runner->addObserver(lane->turn.get());  // first: the solve is over
    lane->runner->addObserver(lane->observer.get());
    if (paused) lane->runner->pause(), lane->gate.pause();
    lanes_.push_back(lane);
  }
  for (auto& lane : lanes_) {
    lane->thread = std::thread([this, lane] {
      // The controller is built inside run(), before the first reset(): that needs the turn.
      lane->gate.waitOpen();
      SolveTurnstile::global().enter(lane->token);
      const RunOutcome out = lane->runner->run();
      SolveTurnstile::global().leave(lane->token);
      QMetaObject::invokeMethod(
          this, [this, g = lane->generation, i = lane->index, out] { laneDone(g, i, out); },
          Qt::QueuedConnection);
    });
  }
  sinceRecord_.start();
  timer_.start();
  setState(paused ? State::Paused : State::Running);
}

void RunSession::pause() {
  if (state_ != State::Running) return;
  for (auto& l : lanes_) l->runner->pause(), l->gate.pause();
  setState(State::Paused);
}

void RunSession::resume() {
  if (state_ != State::Paused) return;
  for (auto& l : lanes_) l->runner->resume(), l->gate.resume();
  sinceRecord_.restart();
  setState(State::Running);
}

void RunSession::stepOnce() {
  if (!active()) return;
  // The runner first: when the lane passes its gate, the runner's grant is already there.
  for (auto& l : lanes_) l->runner->stepOnce(), l->gate.grantStep();
  setState(State::Paused);
}

void RunSession::stop() {
  for (auto& l : lanes_) l->gate.stop(), l->runner->stop();
}

void RunSession::setSpeed(double speed) {
  speed_ = speed;
  for (auto& l : lanes_) l->lanePlant->setSpeed(speed);
}

void RunSession::retire() {
  for (auto& l : lanes_) {
    if (l->done) {
      if (l->thread.joinable()) l->thread.join();  // already returned from run()
    } else {
      l->gate.stop();
      l->runner->stop();
      retired_.push_back(l);
    }
  }
  lanes_.clear();
}

void RunSession::reset(const std::vector<TerminalDesign>& designs) {
  retire();
  ++generation_;
  timer_.stop();
  traces_.reset(designs);
  lastT_ = 0.0;
  setState(State::Idle);
}

const Scenario& RunSession::scenario(int lane) const { return lanes_.at(lane)->scenario; }
const std::vector<StepRecord>& RunSession::records(int lane) const {
  return lanes_.at(lane)->runner->records();
}
const RunOutcome& RunSession::outcome(int lane) const { return lanes_.at(lane)->outcome; }

void RunSession::deliver(int generation, int lane, const StepRecord& rec) {
  if (generation != generation_ || lane >= int(lanes_.size())) return;  // a reset run
  lanes_[lane]->pending.push_back(rec);
}

void RunSession::laneDone(int generation, int lane, const RunOutcome& out) {
  if (generation != generation_) {
    const auto it = std::find_if(retired_.begin(), retired_.end(), [&](const auto& l) {
      return l->generation == generation && l->index == lane;
    });
    if (it != retired_.end()) {
      (*it)->thread.join();
      retired_.erase(it);
    }
    return;
  }
  Lane& l = *lanes_.at(lane);
  // run() has returned: this join only waits for the thread's last instruction.
  if (l.thread.joinable()) l.thread.join();
  l.done = true;
  l.outcome = out;
  tick();  // the steps queued before this call are all in `pending` by now
  traces_.traces[lane].finished = true;
  if (std::all_of(lanes_.begin(), lanes_.end(), [](const auto& x) { return x->done; })) {
    timer_.stop();
    setState(State::Finished);
    emit finished();
  }
}

void RunSession::tick() {
  bool any = false;
  for (auto& l : lanes_) {
    for (const StepRecord& r : l->pending) {
      traces_.traces[l->index].append(r);
      lastT_ = std::max(lastT_, r.t);
      any = true;
    }
    l->pending.clear();
  }
  if (any) sinceRecord_.restart();
  // While running the time axis scrolls even between records.
  if (any || state_ == State::Running) {
    ++frames_;
    emit frame();
  }
}

double RunSession::displayTime() const {
  if (state_ != State::Running) return lastT_;
  const double ahead = std::min(dt_, sinceRecord_.elapsed() / 1000.0 * speed_);
  return lastT_ + ahead;
}

void RunSession::setState(State s) {
  if (s == state_) return;
  state_ = s;
  emit stateChanged();
}

}  // namespace wmr::gui
