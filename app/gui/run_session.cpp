#include "app/gui/run_session.hpp"

#include <algorithm>
#include <stdexcept>
#include <thread>

#include "app/gui/record_mailbox.hpp"

namespace wmr::gui {

struct RunSession::Run {
  int generation = 0;
  std::vector<std::unique_ptr<Plant>> plants;  // one per lane
  std::unique_ptr<RecordMailbox> mailbox;  // the runner's records, until tick() takes them
  std::unique_ptr<Forwarder> observer;
  std::unique_ptr<ClosedLoopRunner> runner;    // after the plants: destroyed before them
  std::thread thread;
  std::vector<std::vector<StepRecord>> pending;  // per lane: arrived, not yet in the traces
  std::vector<std::vector<StepRecord>> recorded;  // a loaded run's records (no runner)
  std::vector<RunOutcome> outcomes;
  // Per lane: the settings it started with, whole (the outcome filled in by description()).
  std::vector<RunDescription> described;
  std::vector<bool> laneDone;
  // Per lane: what it was last asked to solve with (the start, or changeControllers()).
  std::vector<RunSettings> solving;
  bool done = false;  // the thread has returned from runAll() and is joined
};

// Runs on the runner's thread: a record goes to the run's bounded mailbox, which the GUI
// empties at every frame; the loop waits only when the GUI is kRecordQueue records behind.
class RunSession::Forwarder final : public RunObserver {
 public:
  Forwarder(RunSession* s, int generation, RecordMailbox* mailbox)
      : s_(s), gen_(generation), mailbox_(mailbox) {}
  void onStep(int lane, const StepRecord& r) override { mailbox_->push(lane, r); }
  void onControllerChanged(int lane, const ControllerChange& c) override {
    QMetaObject::invokeMethod(
        s_, [s = s_, g = gen_, lane, c] { s->changed(g, lane, c); }, Qt::QueuedConnection);
  }
  void onRunFinished(int lane, const RunOutcome& out) override {
    QMetaObject::invokeMethod(
        s_, [s = s_, g = gen_, lane, out] { s->laneDone(g, lane, out); }, Qt::QueuedConnection);
  }

 private:
  RunSession* s_;
  int gen_;
  RecordMailbox* mailbox_;
};

RunSession::RunSession(QObject* parent) : QObject(parent) {
  timer_.setInterval(kFrameIntervalMs);
  timer_.setTimerType(Qt::PreciseTimer);
  connect(&timer_, &QTimer::timeout, this, &RunSession::tick);
}

// At exit the threads must end before the plants and runners they use go away.
RunSession::~RunSession() {
  if (run_) retire();
  for (auto& r : retired_) {
    r->runner->stop();
    r->mailbox->close();  // a runner waiting for room goes on to its end
  }
  for (auto& r : retired_)
    if (r->thread.joinable()) r->thread.join();
}

void RunSession::start(const std::vector<RunSettings>& settings, const RunOptions& options,
                       const PlantSpec& plant, bool paused,
                       std::vector<std::unique_ptr<Controller>> controllers) {
  if (settings.empty()) throw std::invalid_argument("a run needs at least one lane");
  if (!controllers.empty() && controllers.size() != settings.size())
    throw std::invalid_argument("a run's controllers are one per lane");
  std::vector<TerminalDesign> designs;
  for (const RunSettings& s : settings) designs.push_back(s.scenario.design);
  reset(designs);
  const int gen = generation_;
  dt_ = settings.front().scenario.dt;
  speed_ = options.speed;
  lastT_ = 0.0;

  auto run = std::make_unique<Run>();
  run->generation = gen;
  std::vector<RunLane> lanes;
  for (std::size_t i = 0; i < settings.size(); ++i) {
    run->plants.push_back(makePlant(plant));
    lanes.emplace_back(settings[i], *run->plants.back(), controllers.empty() ? nullptr : std::move(controllers[i]));
    RunDescription d;
    d.settings = settings[i];
    d.simulated = !plant.robot;
    d.plant = run->plants.back()->name();
    run->described.push_back(std::move(d));
  }
  const std::size_t n = settings.size();
  run->solving = settings;
  run->pending.resize(n);
  run->outcomes.resize(n);
  run->laneDone.assign(n, false);
  run->runner = std::make_unique<ClosedLoopRunner>(std::move(lanes), options);
  run->mailbox = std::make_unique<RecordMailbox>(n, kRecordQueue);
  run->observer = std::make_unique<Forwarder>(this, gen, run->mailbox.get());
  run->runner->addObserver(run->observer.get());
  if (paused) run->runner->pause();
  run->thread = std::thread([this, gen, runner = run->runner.get()] {
    QString error;
    try {
      runner->runAll();
    } catch (const std::exception& e) {
      // Settings no controller takes (validation refuses them first): the lanes fault.
      error = QString::fromUtf8(e.what());
    }
    QMetaObject::invokeMethod(
        this, [this, gen, error] { runDone(gen, error.toStdString()); }, Qt::QueuedConnection);
  });
  run_ = std::move(run);
  sinceRecord_.start();
  timer_.start();
  setState(paused ? State::Paused : State::Running);
}

void RunSession::pause() {
  if (state_ != State::Running) return;
  run_->runner->pause();
  setState(State::Paused);
}

void RunSession::resume() {
  if (state_ != State::Paused) return;
  run_->runner->resume();
  sinceRecord_.restart();
  setState(State::Running);
}

void RunSession::stepOnce() {
  if (!active()) return;
  run_->runner->stepOnce();  // one step of every lane
  setState(State::Paused);
}

void RunSession::stop() {
  if (run_ && !run_->done) run_->runner->stop();
}

namespace {
bool sameController(const Scenario& a, const Scenario& b) {
  const Weights& p = a.weights;
  const Weights& q = b.weights;
  return a.design == b.design && a.N == b.N && p.q11 == q.q11 && p.q22 == q.q22 && p.q33 == q.q33 &&
         p.r11 == q.r11 && p.r22 == q.r22 && a.gains.alpha == b.gains.alpha && a.gains.beta == b.gains.beta;
}
bool sameSolver(const SolverSettings& a, const SolverSettings& b) {
  return a.solver == b.solver && a.riccati.realTimeIteration == b.riccati.realTimeIteration && a.tolerance == b.tolerance &&
         a.maxIterations == b.maxIterations && a.timeLimit == b.timeLimit && a.ipopt.linearSolver == b.ipopt.linearSolver &&
         a.ipopt.optionsFile == b.ipopt.optionsFile && a.realTime == b.realTime;
}
}  // namespace

QString RunSession::changeControllers(const std::vector<Scenario>& lanes, const SolverSettings& solver) {
  if (!active() || !run_->runner) return tr("no run to change");
  if (lanes.size() != run_->described.size()) return tr("a run keeps its number of lanes");
  for (std::size_t i = 0; i < lanes.size(); ++i) {
    RunSettings& solving = run_->solving[i];
    if (sameController(lanes[i], solving.scenario) && sameSolver(solver, solving.solver)) continue;
    try {
      run_->runner->changeController(int(i), lanes[i], solver);
    } catch (const std::exception& e) {
      return QString::fromUtf8(e.what());
    }
    solving.scenario = lanes[i];
    solving.solver = solver;
  }
  return {};
}

Scenario RunSession::solvingScenario(int lane) const {
  if (!run_ || run_->solving.empty()) return scenario(lane);
  return run_->solving.at(std::size_t(lane)).scenario;
}

SolverSettings RunSession::solvingSolver(int lane) const {
  if (!run_ || run_->solving.empty()) return description(lane).settings.solver;
  return run_->solving.at(std::size_t(lane)).solver;
}

void RunSession::setSpeed(double speed) {
  speed_ = speed;
  if (run_ && run_->runner) run_->runner->setSpeed(speed);
}

void RunSession::retire() {
  if (!run_) return;
  if (!run_->done) {
    run_->runner->stop();
    run_->mailbox->close();  // nobody reads a retired run: its runner must not wait for room
    retired_.push_back(std::move(run_));
  }
  run_.reset();
}

void RunSession::reset(const std::vector<TerminalDesign>& designs) {
  retire();
  ++generation_;
  timer_.stop();
  traces_.reset(designs);
  for (const widgets::RunTrace& o : overlays_) traces_.traces.push_back(o);
  lastT_ = 0.0;
  setState(State::Idle);
}

void RunSession::load(std::vector<RecordedLane> lanes) {
  if (lanes.empty()) throw std::invalid_argument("a run needs at least one lane");
  std::vector<TerminalDesign> designs;
  for (const RecordedLane& l : lanes) designs.push_back(l.description.settings.scenario.design);
  reset(designs);
  auto run = std::make_unique<Run>();
  run->generation = generation_;
  run->done = true;
  for (std::size_t i = 0; i < lanes.size(); ++i) {
    RecordedLane& l = lanes[i];
    for (const StepRecord& r : l.records) {
      traces_.traces[i].append(r);
      lastT_ = std::max(lastT_, r.t);
    }
    traces_.traces[i].finished = true;
    run->outcomes.push_back(l.description.outcome);
    run->described.push_back(std::move(l.description));
    run->recorded.push_back(std::move(l.records));
  }
  run->laneDone.assign(lanes.size(), true);
  run->pending.resize(lanes.size());
  dt_ = run->described.front().settings.scenario.dt;
  run_ = std::move(run);
  setState(State::Finished);
}

void RunSession::setOverlays(std::vector<widgets::RunTrace> overlays) {
  overlays_ = std::move(overlays);
  auto& t = traces_.traces;
  t.erase(std::remove_if(t.begin(), t.end(), [](const widgets::RunTrace& r) { return r.overlay; }), t.end());
  for (const widgets::RunTrace& o : overlays_) t.push_back(o);
  ++traces_.generation;  // the views redraw every trace
}

int RunSession::laneCount() const { return run_ ? int(run_->described.size()) : 0; }

namespace {
template <class T>
const T& laneAt(const std::vector<T>& v, int lane) {
  return v.at(std::size_t(lane));
}
}  // namespace

const Scenario& RunSession::scenario(int lane) const {
  if (!run_) throw std::out_of_range("no run");
  return laneAt(run_->described, lane).settings.scenario;
}
const std::vector<StepRecord>& RunSession::records(int lane) const {
  if (!run_) throw std::out_of_range("no run");
  if (!run_->runner) return laneAt(run_->recorded, lane);
  return run_->runner->records(lane);
}
const RunOutcome& RunSession::outcome(int lane) const {
  if (!run_) throw std::out_of_range("no run");
  return laneAt(run_->outcomes, lane);
}

RunDescription RunSession::description(int lane) const {
  if (!run_) throw std::out_of_range("no run");
  RunDescription d = laneAt(run_->described, lane);
  d.outcome = laneAt(run_->outcomes, lane);
  return d;
}

std::size_t RunSession::queuedPeak() const {
  return run_ && run_->mailbox ? run_->mailbox->peak() : 0;
}

void RunSession::changed(int generation, int lane, const ControllerChange& c) {
  if (generation != generation_ || !run_) return;
  run_->described.at(std::size_t(lane)).changes.push_back(c);
}

void RunSession::laneDone(int generation, int lane, const RunOutcome& out) {
  if (generation != generation_ || !run_) return;
  run_->outcomes.at(std::size_t(lane)) = out;
  run_->laneDone.at(std::size_t(lane)) = true;
  tick();  // the lane's steps, pushed before this call was queued, are all in the mailbox
  traces_.traces[std::size_t(lane)].finished = true;
}

void RunSession::runDone(int generation, const std::string& error) {
  if (generation != generation_ || !run_) {
    const auto it = std::find_if(retired_.begin(), retired_.end(),
                                 [&](const auto& r) { return r->generation == generation; });
    if (it != retired_.end()) {
      (*it)->thread.join();  // runAll() has returned: this waits for the last instruction only
      retired_.erase(it);
    }
    return;
  }
  Run& r = *run_;
  r.thread.join();
  r.done = true;
  for (std::size_t i = 0; i < r.laneDone.size(); ++i) {
    if (r.laneDone[i]) continue;  // every lane, unless runAll() threw before its first step
    r.outcomes[i].end = RunEnd::Faulted;
    r.outcomes[i].message = error.empty() ? "the run ended without an outcome" : error;
    r.laneDone[i] = true;
    traces_.traces[i].finished = true;
  }
  tick();
  timer_.stop();
  setState(State::Finished);
  emit finished();
}

void RunSession::tick() {
  bool any = false;
  if (run_) {
    if (run_->mailbox) run_->mailbox->drainInto(run_->pending);
    for (std::size_t i = 0; i < run_->pending.size(); ++i) {
      for (const StepRecord& rec : run_->pending[i]) {
        traces_.traces[i].append(rec);
        lastT_ = std::max(lastT_, rec.t);
        any = true;
      }
      run_->pending[i].clear();
    }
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
