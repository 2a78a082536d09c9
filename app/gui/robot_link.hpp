#pragma once
// The window's robot connection: connect (off the GUI thread: PioneerClient::connect blocks
// for up to seconds), disconnect (the close sequence off the GUI thread too), and a status
// snapshot for the status line. Results come back to the GUI thread as queued calls.
#include <QObject>
#include <QString>
#include <QThreadPool>
#include <functional>
#include <memory>

#include "app/gui/robot_connection.hpp"

namespace wmr::gui {

class RobotConnection;

// What the status line shows, read from the client's statistics(), latest(), identity().
struct RobotStatus {
  enum class Link { Disconnected, Connecting, Connected, Lost };
  Link link = Link::Disconnected;
  QString address;            // canonical, e.g. tcp:127.0.0.1:8101
  QString name, subclass;     // the SYNC2 reply
  bool sip = false;           // a SIP has arrived since connect
  double battery = 0.0;       // V
  bool motorsEnabled = false;
  double packetsPerSecond = 0.0;
  // The link's timing (docs/robot.md): the SIP period and jitter as the client estimates
  // them, how old the newest pose is, s; the grid and the delay runs use.
  double period = 0.0, jitter = 0.0, poseAge = 0.0;
  bool packetGrid = true;
  QString delay;  // "183 ms (measured)", "the peer's (0 ms)", "200 ms"
  QString lastError;
};

class RobotLink : public QObject {
  Q_OBJECT
 public:
  explicit RobotLink(QObject* parent = nullptr);
  // Stops the robot, closes the link and waits for the link's threads.
  ~RobotLink() override;

  // Parses `address` with parseRobotEndpoint(); a malformed one returns the parser's
  // message and changes nothing. Otherwise the old connection (if any) is closed and the
  // new one is made off the GUI thread; stateChanged() tells when it is up, and
  // connectFailed() why it did not come up.
  QString connectTo(const QString& address, const RobotTiming& timing = {});
  // Zero velocities now, then the close sequence off the GUI thread.
  void disconnectRobot();
  // Zero velocities now; the link stays.
  void stopRobot();
  // Why the last run on the robot faulted (the plant's reason, e.g. no SIP for 500 ms):
  // the status line shows it when the link itself recorded none.
  void noteRunFault(const QString& reason);

  bool connecting() const { return state_ == State::Connecting; }
  bool connected() const { return state_ == State::Connected; }
  bool active() const { return state_ != State::Disconnected; }
  // The connection runs are made on; null unless connected.
  std::shared_ptr<RobotConnection> connection() const;
  RobotStatus status() const;

 signals:
  void stateChanged();
  void connectFailed(const QString& message);

 private:
  enum class State { Disconnected, Connecting, Connected };
  void launch(std::function<void()> job);
  void onConnectResult(int generation, const QString& error);

  State state_ = State::Disconnected;
  std::shared_ptr<RobotConnection> conn_;
  QString address_, lastError_, runFault_;
  int generation_ = 0;  // a result for an older attempt is ignored
  // Connects and close sequences block for up to seconds each; a pool of the link's own
  // keeps them off the GUI thread and off the application's global pool.
  QThreadPool pool_;
};

}  // namespace wmr::gui
