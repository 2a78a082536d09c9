// PioneerClient and PioneerPlant against the in-process pioneer-emu over a real loopback
// TCP socket (and once over a pseudo-terminal): the connection sequence, driving open
// loop and in closed loop, quantisation inside (21), sequential clients, the keep-alive.
// Faults are in test_robot_faults.cpp.
#include <QtTest>
#include <boost/asio/ip/tcp.hpp>
#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <thread>

#include "core/model/angle.hpp"
#include "core/robot/emulator.hpp"
#include "core/robot/frame.hpp"
#include "core/robot/pioneer_plant.hpp"
#include "tests/robot_test_support.hpp"

using namespace wmr;
using namespace wmr::pioneer;
using namespace std::chrono_literals;

namespace {

using namespace wmr::pioneer::testing;

}  // namespace

class TestRobotLink : public QObject {
  Q_OBJECT
 private slots:
  void driveOpenLoopThroughPlant() {
    PioneerEmulator emu(emulatorOptions());
    emu.start();
    PioneerClient client(clientOptions());
    const auto tc = Clock::now();
    client.connect(parseRobotEndpoint(emu.address()));
    const double connectTime = since(tc);
    QVERIFY(client.connected());
    QCOMPARE(QString::fromStdString(client.identity()->subclass), QString("p3at"));
    QCOMPARE(QString::fromStdString(client.identity()->name), QString("pioneer-emu"));
    QVERIFY(client.config());
    QCOMPARE(client.config()->watchdogMs, std::uint16_t(2000));
    QCOMPARE(client.factors().distConv, 0.465);

    PioneerPlant plant(client, InputBounds{});
    QVERIFY(plant.realTime());
    const Pose start{1.0, 2.0, 0.5};
    const Measurement m0 = plant.reset(start);
    QVERIFY2(m0.ok, m0.error.c_str());
    QVERIFY2((m0.x - start.vector()).norm() < 1e-3, qPrintable(describe(m0.x)));
    const State origin = emu.statistics().truePose;

    // 2 s of (0.3 m/s, 0.2 rad/s): the robot gets 300 mm/s and 11 deg/s.
    const auto t0 = Clock::now();
    Measurement m;
    for (int k = 0; k < 10; ++k) {
      m = plant.step(Control(0.3, 0.2), 0.2);
      QVERIFY2(m.ok, m.error.c_str());
    }
    const double driveTime = since(t0);
    QVERIFY2(driveTime > 1.97 && driveTime < 2.2, qPrintable(QString::number(driveTime)));
    QVERIFY2(std::abs(m.velocity(0) - 0.3) < 1e-3 && std::abs(m.velocity(1) - degToRad(11)) < 2e-3,
             qPrintable(QString("%1 %2").arg(m.velocity(0)).arg(m.velocity(1))));
    QCOMPARE(plant.lastCommand(), Control(0.3, degToRad(11.0)));
    for (int k = 0; k < 3; ++k) m = plant.step(Control::Zero(), 0.2);
    QVERIFY2(m.ok, m.error.c_str());
    auto es = emu.statistics();
    QString why;
    QVERIFY2(matchesTruth(m, start, origin, es, 0.002, 0.003, &why), qPrintable(why));
    qInfo("open loop: connect %.0f ms, 10 steps of 0.2 s took %.3f s; %s", connectTime * 1000,
          driveTime, qPrintable(why));
    // The path is an arc of 300 mm/s at 11 deg/s: its chord follows from the turn angle.
    const State rel = relativePose(origin, es.truePose);
    const double w = degToRad(11.0), chord = 2 * (0.3 / w) * std::sin(rel(2) / 2);
    QVERIFY2(std::abs(rel.head<2>().norm() - chord) < 0.002,
             qPrintable(QString("chord %1, arc says %2").arg(rel.head<2>().norm()).arg(chord)));
    QVERIFY2(rel(2) > w * 1.85 && rel(2) < w * 2.15, qPrintable(QString::number(rel(2))));
    QCOMPARE(es.maxAbsMmPerSecond, 300);
    QCOMPARE(es.maxAbsDegPerSecond, 11);

    // Out of the bounds (21), and not finite: clamped and rounded inside them.
    m = plant.step(Control(5.0, -3.0), 0.1);
    QVERIFY2(m.ok, m.error.c_str());
    QCOMPARE(plant.lastCommand(), Control(0.6, degToRad(-40.0)));
    QVERIFY((emu.statistics().command == VelocityCommand{600, -40}));
    m = plant.step(Control(std::nan(""), INFINITY), 0.1);
    QVERIFY2(m.ok, m.error.c_str());
    QCOMPARE(plant.lastCommand(), Control(0.0, 0.0));

    plant.stop();
    m = plant.step(Control(0.3, 0.0), 0.1);
    QVERIFY(!m.ok);
    QVERIFY(QString::fromStdString(m.error).contains("stopped"));
    std::this_thread::sleep_for(200ms);
    es = emu.statistics();
    QVERIFY(es.command.isZero());
    QVERIFY(!es.motorsEnabled);
    QVERIFY(es.maxAbsMmPerSecond <= 600 && es.maxAbsDegPerSecond <= 40);

    const ClientStatistics cs = client.statistics();
    QCOMPARE(cs.checksumErrors, std::uint64_t(0));
    QCOMPARE(cs.droppedBytes, std::uint64_t(0));
    QCOMPARE(cs.implausibleSips, std::uint64_t(0));
    QVERIFY2(cs.sipsPerSecond > 9.0 && cs.sipsPerSecond < 11.0, qPrintable(QString::number(cs.sipsPerSecond)));
    qInfo("link: %.1f SIPs/s, %llu packets in, %llu out", cs.sipsPerSecond,
          (unsigned long long)cs.packetsReceived, (unsigned long long)cs.packetsSent);
    // A plant that borrows the client leaves the link to its owner when it goes away, and
    // a second plant on the same client drives again.
    {
      PioneerPlant borrowing(client, InputBounds{});
      QVERIFY2(borrowing.reset(Pose{}).ok, borrowing.fault().c_str());
    }
    QVERIFY(client.connected());
    QTRY_VERIFY(!emu.statistics().motorsEnabled);  // but the robot was stopped
    {
      PioneerPlant again(client, InputBounds{});
      QVERIFY(again.reset(Pose{}).ok);
      QVERIFY(again.step(Control(0.1, 0.0), 0.1).ok);
    }
    QVERIFY(client.connected());
    std::this_thread::sleep_for(200ms);
    QVERIFY(emu.statistics().command.isZero());

    const auto tclose = Clock::now();
    client.close();
    qInfo("close: %.0f ms", since(tclose) * 1000);
    QVERIFY(!client.connected());
    // The emulator counts the CLOSE when it reads it and drops the session a moment later
    // on its own thread, so the snapshot may see the one without the other.
    QTRY_VERIFY_WITH_TIMEOUT(!emu.statistics().clientConnected, 3000);
    es = emu.statistics();
    QCOMPARE(es.closedByClient, std::uint64_t(1));
    QCOMPARE(es.badChecksums, std::uint64_t(0));
  }

  // A proportional heading controller over a link with noise, acceleration limits,
  // AMRISim-like rounding and 30 ms latency; then a second client on the same emulator.
  void proportionalControlAndSequentialClients() {
    EmulatorOptions eo = emulatorOptions();
    eo.robot.simulator.noise = true;
    eo.robot.simulator.accelerationLimits = true;
    eo.robot.reportQuantized = true;
    eo.latency = 30ms;
    PioneerEmulator emu(eo);
    emu.start();
    const Pose start{0.0, 0.0, 0.0};
    {
      auto plant = makePioneerPlant(emu.address(), InputBounds{}, {}, clientOptions());
      Measurement m = plant->reset(start);
      QVERIFY2(m.ok, m.error.c_str());
      const State origin = emu.statistics().truePose;
      const double goal = 1.0;
      for (int k = 0; k < 20; ++k) {
        m = plant->step(Control(0.2, 2.0 * (goal - m.x(2))), 0.1);
        QVERIFY2(m.ok, m.error.c_str());
      }
      for (int k = 0; k < 8; ++k) m = plant->step(Control::Zero(), 0.1);
      QVERIFY2(m.ok, m.error.c_str());
      const auto es = emu.statistics();
      QString why;
      QVERIFY2(matchesTruth(m, start, origin, es, 0.025, 0.03, &why), qPrintable(why));
      const double heading = relativePose(origin, es.truePose)(2);
      QVERIFY2(std::abs(heading - goal) < 0.12, qPrintable(QString::number(heading)));
      qInfo("P control with noise/accel/quantise/30 ms: heading %.3f rad (goal 1.0); %s",
            heading, qPrintable(why));
    }  // the plant closes its client
    QCOMPARE(emu.statistics().closedByClient, std::uint64_t(1));
    QVERIFY(!emu.statistics().motorsEnabled);

    PioneerClient second(clientOptions());
    second.connect(parseRobotEndpoint(emu.address()));
    PioneerPlant plant(second, InputBounds{});
    const Measurement m = plant.reset(Pose{5.0, -1.0, 3.0});
    QVERIFY2(m.ok, m.error.c_str());
    QVERIFY2((m.x - State(5.0, -1.0, 3.0)).norm() < 0.03, qPrintable(describe(m.x)));
    QVERIFY(plant.step(Control(0.1, 0.0), 0.2).ok);
    second.close();
    const auto es = emu.statistics();
    QCOMPARE(es.connections, std::uint64_t(2));
    QCOMPARE(es.closedByClient, std::uint64_t(2));
    QCOMPARE(es.takeovers, std::uint64_t(0));
  }

  // A second client takes the emulator over: the first is told its link ended, with the
  // hint that another client may have taken the robot.
  void takeoverIsExplained() {
    PioneerEmulator emu(emulatorOptions());
    emu.start();
    PioneerClient first(clientOptions());
    first.connect(parseRobotEndpoint(emu.address()));
    PioneerClient second(clientOptions());
    second.connect(parseRobotEndpoint(emu.address()));
    QTRY_VERIFY_WITH_TIMEOUT(!first.connected(), 2000);
    QVERIFY2(QString::fromStdString(first.lastError()).contains("another client"), first.lastError().c_str());
    QVERIFY(second.connected());
    QCOMPARE(emu.statistics().takeovers, std::uint64_t(1));
    second.close();
  }

  // §2.6: PULSE while idle, VEL/RVEL re-sent every 500 ms so that a 600 ms watchdog does
  // not trip; and a command nobody renews expires to zero after 1 s.
  void keepAliveAndCommandExpiry() {
    EmulatorOptions eo = emulatorOptions();
    eo.robot.watchdog = 600ms;
    PioneerEmulator emu(eo);
    emu.start();
    PioneerClient client(clientOptions());
    client.connect(parseRobotEndpoint(emu.address()));
    const auto before = emu.statistics().commands;
    std::this_thread::sleep_for(1100ms);
    QVERIFY2(emu.statistics().commands >= before + 2,  // two PULSEs at least
             qPrintable(QString("%1 -> %2").arg(before).arg(emu.statistics().commands)));
    const auto t0 = Clock::now();
    QVERIFY(client.commandVelocity(0.1, 0.0));
    std::this_thread::sleep_for(800ms);
    auto es = emu.statistics();
    QCOMPARE(es.command.mmPerSecond, 100);  // past the 600 ms watchdog, kept alive
    QCOMPARE(es.watchdogStops, std::uint64_t(0));
    std::this_thread::sleep_for(600ms);
    es = emu.statistics();
    QVERIFY2(es.command.isZero(), qPrintable(QString::number(since(t0))));
    QCOMPARE(client.statistics().commandsExpired, std::uint64_t(1));
    QCOMPARE(es.watchdogStops, std::uint64_t(0));  // the client stopped it, not the robot
    QCOMPARE(client.lastCommandSent(), VelocityCommand{});
    // The client clamps into (21) on its own, also for callers other than the plant.
    QVERIFY(client.commandVelocity(2.0, -5.0));
    std::this_thread::sleep_for(50ms);
    QCOMPARE(client.lastCommandSent(), (VelocityCommand{600, -40}));
    InputBounds slow;
    slow.v_max = 0.1;
    client.setCommandBounds(slow);
    QVERIFY(client.commandVelocity(VelocityCommand{300, 5}));
    std::this_thread::sleep_for(50ms);
    QCOMPARE(client.lastCommandSent(), (VelocityCommand{100, 5}));
    client.close();
    QVERIFY(!client.commandVelocity(0.1, 0.0));  // not connected: nothing is sent
  }

  // The serial path (§5): a pseudo-terminal whose other end is bridged to the emulator,
  // so the client opens a real tty device, sets 38400 8N1 and sends WMS2 first.
  void serialPortThroughPty() {
    PioneerEmulator emu(emulatorOptions());
    emu.start();
    const int master = posix_openpt(O_RDWR | O_NOCTTY);
    QVERIFY(master >= 0 && grantpt(master) == 0 && unlockpt(master) == 0);
    const std::string slave = ptsname(master);
    boost::asio::io_context io;
    boost::asio::ip::tcp::socket sock(io);
    sock.connect({boost::asio::ip::make_address("127.0.0.1"), emu.port()});
    std::atomic<bool> done{false};
    std::thread bridge([&] {
      const int fds[2] = {master, sock.native_handle()};
      std::array<char, 512> buf{};
      while (!done) {
        pollfd p[2] = {{fds[0], POLLIN, 0}, {fds[1], POLLIN, 0}};
        if (::poll(p, 2, 20) <= 0) continue;
        for (int i = 0; i < 2; ++i) {
          if (!(p[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
          const ssize_t n = ::read(fds[i], buf.data(), buf.size());
          if (n <= 0) {
            if (i == 0) std::this_thread::sleep_for(5ms);  // no slave open (yet / any more)
            else return;
            continue;
          }
          if (::write(fds[1 - i], buf.data(), static_cast<std::size_t>(n)) != n) return;
        }
      }
    });
    // A failed check returns from here: the bridge is stopped and joined on the way out, so
    // that the failure is reported instead of std::terminate aborting the whole suite.
    struct StopBridge {
      std::atomic<bool>& done;
      std::thread& bridge;
      ~StopBridge() {
        done = true;
        if (bridge.joinable()) bridge.join();
      }
    } stopBridge{done, bridge};
    {
      auto plant = makePioneerPlant("serial:" + slave + ":38400", InputBounds{}, {}, clientOptions());
      const Pose start{0.0, 0.0, 0.0};
      Measurement m = plant->reset(start);
      QVERIFY2(m.ok, m.error.c_str());
      const State origin = emu.statistics().truePose;
      for (int k = 0; k < 5; ++k) m = plant->step(Control(0.2, 0.0), 0.1);
      for (int k = 0; k < 3; ++k) m = plant->step(Control::Zero(), 0.1);
      QVERIFY2(m.ok, m.error.c_str());
      QString why;
      QVERIFY2(matchesTruth(m, start, origin, emu.statistics(), 0.002, 0.003, &why), qPrintable(why));
      // 0.5 s at 0.2 m/s is 0.1 m; a loaded machine delays the first commands by a few
      // cycles, and the check above already holds the measurement to the emulator's truth.
      QVERIFY2(m.x(0) > 0.04, qPrintable(QString::number(m.x(0))));
      QVERIFY(QString::fromStdString(plant->name()).contains("serial:" + QString::fromStdString(slave) + ":38400"));
    }
    done = true;
    bridge.join();
    ::close(master);
    const auto es = emu.statistics();
    QCOMPARE(es.droppedBytes, std::uint64_t(5));  // "WMS2\r" for the radio modem (§2.1)
    QCOMPARE(es.closedByClient, std::uint64_t(1));
  }
};

QTEST_GUILESS_MAIN(TestRobotLink)
#include "test_robot_link.moc"
