#pragma once
// One run of the closed loop from the GUI: one lane per design (two in compare mode), each
// with its own plant, all driven in lock step by one core ClosedLoopRunner on one thread:
// pausing, stepping, pacing and stopping are the runner's. An observer puts every
// StepRecord into a bounded mailbox (record_mailbox.hpp); a ~30 fps timer moves them into
// the traces and emits frame(), so the views redraw at a bounded rate however fast the loop
// goes, and a GUI that falls behind holds the loop back instead of queueing without limit.
// Nothing here blocks the GUI thread: a stopped run is joined when it reports back.
// Threads: every member function on the GUI thread; the run's own thread reaches the
// session only through the mailbox and queued calls.
#include <QElapsedTimer>
#include <QObject>
#include <QTimer>
#include <cstddef>
#include <memory>
#include <vector>

#include "app/gui/plant_factory.hpp"
#include "core/experiment/run_metadata.hpp"
#include "core/experiment/runner.hpp"
#include "widgets/model/run_trace.hpp"

namespace wmr::gui {

class RunSession : public QObject {
  Q_OBJECT
 public:
  enum class State { Idle, Running, Paused, Finished };
  static constexpr int kFrameIntervalMs = 33;
  // Records in flight from the runner to the GUI at most (about 14 MB of StepRecords).
  static constexpr std::size_t kRecordQueue = 4096;

  explicit RunSession(QObject* parent = nullptr);
  ~RunSession() override;

  // Starts one lane per scenario. `paused`: the lanes wait for stepOnce() or resume().
  // `controllers`: empty, or one per lane, each driving its lane in place of the NMPC that
  // the scenario would build (the hand-driving mode's ManualController).
  void start(const std::vector<RunSettings>& lanes, const RunOptions& options, const PlantSpec& plant,
             bool paused = false, std::vector<std::unique_ptr<Controller>> controllers = {});
  void pause();
  void resume();
  void stepOnce();
  void stop();
  void setSpeed(double speed);
  // While paused, the panels' edits: from the next step every lane solves with its scenario's
  // design, N, Q, R, alpha and beta and with `solver` (a new controller, built now). Empty
  // when taken; otherwise core's reason, and the run goes on as it was. Lanes whose settings
  // equal what they solve with are left alone.
  QString changeControllers(const std::vector<Scenario>& lanes, const SolverSettings& solver);
  // The settings the lane solves with now (its start's, or its last change's).
  Scenario solvingScenario(int lane) const;
  SolverSettings solvingSolver(int lane) const;
  // Stops whatever runs and forgets it; the traces become empty ones for `designs`.
  void reset(const std::vector<TerminalDesign>& designs);

  // A recorded run (File > Open run) in place of a live one: one lane per log, finished at
  // once, so that the views, the metrics, scrubbing and the exports treat it as a run
  // that just ended. Emits stateChanged() only: the window draws it as it draws a run's end.
  struct RecordedLane {
    RunDescription description;  // its scenario, settings, plant and outcome
    std::vector<StepRecord> records;
  };
  void load(std::vector<RecordedLane> lanes);
  // Runs drawn beside the session's lanes for comparison, after them in traces(); they stay
  // across runs and resets until replaced (an empty list removes them).
  void setOverlays(std::vector<widgets::RunTrace> overlays);
  const std::vector<widgets::RunTrace>& overlays() const { return overlays_; }

  State state() const { return state_; }
  bool active() const { return state_ == State::Running || state_ == State::Paused; }
  const widgets::TraceSet& traces() const { return traces_; }
  int laneCount() const;
  const Scenario& scenario(int lane) const;
  // Final once finished() was emitted.
  const std::vector<StepRecord>& records(int lane) const;
  const RunOutcome& outcome(int lane) const;
  // What ran in the lane (scenario, solver and simulator settings, plant, outcome so far),
  // for the metadata of its log; `app` and `version` are left to the caller.
  RunDescription description(int lane) const;
  // Simulated time for the views: between two records it advances with the wall clock, so
  // that the time axis scrolls smoothly instead of jumping by dt.
  double displayTime() const;
  int frames() const { return frames_; }
  // The most records that the current run ever had in flight to the GUI (<= kRecordQueue).
  std::size_t queuedPeak() const;

 signals:
  void frame();
  void finished();
  void stateChanged();

 private:
  struct Run;
  class Forwarder;
  void laneDone(int generation, int lane, const RunOutcome& out);
  void changed(int generation, int lane, const ControllerChange& c);
  void runDone(int generation, const std::string& error);
  void tick();
  void setState(State s);
  void retire();

  std::unique_ptr<Run> run_;                  // the current run, null before the first
  std::vector<std::unique_ptr<Run>> retired_;  // stopped, not yet reported back
  widgets::TraceSet traces_;
  std::vector<widgets::RunTrace> overlays_;
  QTimer timer_;
  QElapsedTimer sinceRecord_;
  State state_ = State::Idle;
  int generation_ = 0;
  int frames_ = 0;
  double lastT_ = 0.0;
  double dt_ = 0.1;
  double speed_ = 1.0;
};

}  // namespace wmr::gui
