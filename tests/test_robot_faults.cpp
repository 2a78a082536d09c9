// Faults between PioneerClient/PioneerPlant and the in-process pioneer-emu over loopback
// TCP: a hang-up and a silent link are detected within the timeout and end with the
// robot commanded to zero; corrupted and dropped packets are counted and never move the
// pose; the emulator itself follows §6 (bad checksums, ENABLE, watchdog, CLOSE); a server
// that never answers the sync exchange, and one that refuses, fail with clear messages.
#include <QtTest>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/write.hpp>
#include <algorithm>
#include <cmath>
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

// Drives a connected plant with u, 0.1 s a step, until a step fails or 4 s after t0; returns
// the last measurement, the failed one if the fault was detected.
Measurement driveUntilFault(PioneerPlant& plant, const Control& u, Clock::time_point t0) {
  Measurement m;
  while (since(t0) < 4.0) {
    m = plant.step(u, 0.1);
    if (!m.ok) break;
  }
  return m;
}

// A raw protocol peer for checking the emulator itself.
class RawPeer {
 public:
  explicit RawPeer(std::uint16_t port) : socket_(io_) {
    socket_.connect({boost::asio::ip::make_address("127.0.0.1"), port});
  }
  void write(const Bytes& b) { boost::asio::write(socket_, boost::asio::buffer(b)); }
  // The next packet other than a SIP, waiting at most ~1 s.
  std::optional<Packet> next(bool skipSips = true) {
    socket_.non_blocking(true);
    const auto until = Clock::now() + 1s;
    while (Clock::now() < until) {
      while (auto p = decoder_.next())
        if (!(skipSips && isSip(p->id))) return p;
      std::array<std::uint8_t, 256> buf{};
      boost::system::error_code ec;
      const std::size_t n = socket_.read_some(boost::asio::buffer(buf), ec);
      if (ec == boost::asio::error::would_block) {
        std::this_thread::sleep_for(5ms);
        continue;
      }
      if (ec) return std::nullopt;
      decoder_.feed(std::span<const std::uint8_t>(buf.data(), n));
    }
    return std::nullopt;
  }
  // True when the peer hangs up within ~1 s.
  bool closedByPeer() {
    const auto until = Clock::now() + 1s;
    while (Clock::now() < until) {
      std::array<std::uint8_t, 256> buf{};
      boost::system::error_code ec;
      socket_.read_some(boost::asio::buffer(buf), ec);
      if (ec == boost::asio::error::would_block) {
        std::this_thread::sleep_for(5ms);
        continue;
      }
      if (ec) return true;
    }
    return false;
  }

 private:
  boost::asio::io_context io_;
  boost::asio::ip::tcp::socket socket_;
  PacketDecoder decoder_;
};

}  // namespace

class TestRobotFaults : public QObject {
  Q_OBJECT
 private slots:
  void hangUpIsDetected() {
    EmulatorOptions eo = emulatorOptions();
    eo.disconnectAfter = 1500ms;
    PioneerEmulator emu(eo);
    emu.start();
    PioneerClient client(clientOptions());
    const auto t0 = Clock::now();
    client.connect(parseRobotEndpoint(emu.address()));
    PioneerPlant plant(client, InputBounds{});
    QVERIFY(plant.reset(Pose{}).ok);
    Measurement m = driveUntilFault(plant, Control(0.2, 0.0), t0);
    const double detected = since(t0) - 1.5;
    QVERIFY(!m.ok);
    QVERIFY2(QString::fromStdString(m.error).contains("lost connection"), m.error.c_str());
    // The reason fits the peer that the handshake named: pioneer-emu, not "a simulator".
    QVERIFY2(QString::fromStdString(m.error).contains("pioneer-emu closed the connection (another client "
                                                      "connected and took the robot over, or the emulator"),
             m.error.c_str());
    QVERIFY2(detected > -0.05 && detected < 0.5, qPrintable(QString::number(detected)));
    qInfo("hang-up: step() returned ok = false %.0f ms after the emulator hung up: %s",
          detected * 1000, m.error.c_str());
    QCOMPARE(plant.lastCommand(), Control(0.0, 0.0));
    QVERIFY(m.velocity.isZero());
    QVERIFY(!client.connected());
    QVERIFY(!QString::fromStdString(plant.fault()).isEmpty());
    QVERIFY(!plant.step(Control(0.2, 0.0), 0.1).ok);  // stays failed until reset()
    auto es = emu.statistics();
    QCOMPARE(es.disconnectsInjected, std::uint64_t(1));
    // The emulator stops its robot on its own thread once it has closed the socket.
    QTRY_VERIFY_WITH_TIMEOUT(emu.statistics().command.isZero(), 1000);
    // reset() connects again to the same address and the run can start over.
    m = plant.reset(Pose{});
    QVERIFY2(m.ok, m.error.c_str());
    QVERIFY(plant.fault().empty());
    QVERIFY(plant.step(Control(0.1, 0.0), 0.1).ok);
    es = emu.statistics();
    QCOMPARE(es.connections, std::uint64_t(2));
    QCOMPARE(es.command.mmPerSecond, 100);
  }

  // The link dies without a reset: no more SIPs, socket open. Detected by the 500 ms
  // SIP timeout; the zero command, ENABLE 0 and CLOSE still reach the robot.
  void silenceIsDetectedAndTheRobotStopped() {
    EmulatorOptions eo = emulatorOptions();
    eo.muteAfter = 1500ms;
    PioneerEmulator emu(eo);
    emu.start();
    PioneerClient client(clientOptions());
    const auto t0 = Clock::now();
    client.connect(parseRobotEndpoint(emu.address()));
    PioneerPlant plant(client, InputBounds{});
    QVERIFY(plant.reset(Pose{}).ok);
    Measurement m = driveUntilFault(plant, Control(0.2, 0.1), t0);
    const auto returned = Clock::now();
    const double detected = since(t0) - 1.5;
    QVERIFY(!m.ok);
    QVERIFY2(QString::fromStdString(m.error).contains("no SIP"), m.error.c_str());
    // The reaction time: from the last SIP that arrived to step() returning the fault, with
    // the zero command, ENABLE 0 and CLOSE already sent. 500 ms of silence is the limit; the
    // plant wakes when it expires and does not wait for a silent robot to hang up.
    const double sinceLastSip = std::chrono::duration<double>(returned - client.latest().received).count();
    // 500 ms of silence, then the zero and ENABLE 0, and CLOSE 100 ms after them.
    QVERIFY2(sinceLastSip >= 0.5 && sinceLastSip < 0.75, qPrintable(QString::number(sinceLastSip)));
    QVERIFY2(detected > 0.35 && detected < 0.85, qPrintable(QString::number(detected)));
    qInfo("silence: step() returned the fault %.0f ms after the last SIP (%.0f ms after the emulator went quiet): %s",
          sinceLastSip * 1000, detected * 1000, m.error.c_str());
    QCOMPARE(plant.lastCommand(), Control(0.0, 0.0));
    // The emulator handles the client's last packets on its own thread.
    QTRY_COMPARE_WITH_TIMEOUT(emu.statistics().closedByClient, std::uint64_t(1), 1000);
    const auto es = emu.statistics();
    QVERIFY(es.command.isZero());
    QVERIFY(!es.motorsEnabled);
    QCOMPARE(es.closedByClient, std::uint64_t(1));
    QVERIFY(es.trueVelocity.norm() < 1e-9 || es.command.isZero());
  }

  // Every way a run ends stops the robot in the documented order on the wire: VEL 0, RVEL 0,
  // ENABLE 0, CLOSE 100 ms later, and nothing after CLOSE, also to a peer that keeps the
  // socket open after CLOSE as AMRISim does (which once saw keep-alives for a second).
  void everyStopReachesTheWireInOrder_data() {
    QTest::addColumn<QString>("how");
    QTest::newRow("normal end") << "end";
    QTest::newRow("the user's stop") << "stop";
    QTest::newRow("lost link (no SIP)") << "mute";
    QTest::newRow("lost link, AMRISim's open socket") << "mute-open";
  }
  void everyStopReachesTheWireInOrder() {
    QFETCH(QString, how);
    EmulatorOptions eo = emulatorOptions();
    eo.hangUpOnClose = false;
    if (how.startsWith("mute")) eo.muteAfter = 800ms;
    eo.hangUpOnClose = how != "mute";
    PioneerEmulator emu(eo);
    emu.start();
    const auto t0 = Clock::now();
    {
      PioneerPlant plant(parseRobotEndpoint(emu.address()), InputBounds{}, {}, clientOptions());
      QVERIFY(plant.reset(Pose{}).ok);
      if (how.startsWith("mute")) {
        QVERIFY(!driveUntilFault(plant, Control(0.3, 0.2), t0).ok);
      } else {
        for (int k = 0; k < 5; ++k) QVERIFY(plant.step(Control(0.3, 0.2), 0.1).ok);
        if (how == "stop") plant.stop();
      }
    }  // the plant owns its client: its end closes the link
    QTRY_COMPARE_WITH_TIMEOUT(emu.statistics().closedByClient, std::uint64_t(1), 2000);
    QTest::qWait(300);  // a keep-alive after CLOSE would arrive within this
    const QString order = stopOrder(emu.statistics());
    QVERIFY2(order.isEmpty(), qPrintable(order));
    QVERIFY(!emu.statistics().motorsEnabled);
  }

  // Corrupted and dropped packets are counted and skipped; none moves the pose.
  void corruptionIsCountedAndHarmless() {
    EmulatorOptions eo = emulatorOptions();
    eo.corruptRate = 0.35;
    eo.dropRate = 0.05;
    eo.faultSeed = 7;
    eo.handshakePackets = 100;  // lost replies cost retries; AMRISim would allow only 10
    PioneerEmulator emu(eo);
    emu.start();
    PioneerClientOptions co = clientOptions();
    co.syncTimeout = 300ms;  // lost sync replies are retried sooner
    co.maxSilentTries = 20;
    PioneerClient client(co);
    client.connect(parseRobotEndpoint(emu.address()));
    PioneerPlant plant(client, InputBounds{});
    const Pose start{0.5, 0.5, 1.0};
    Measurement m = plant.reset(start);
    QVERIFY2(m.ok, m.error.c_str());
    const State origin = emu.statistics().truePose;
    for (int k = 0; k < 10; ++k) {  // standing still: the pose must not move at all
      m = plant.step(Control::Zero(), 0.1);
      QVERIFY2(m.ok, m.error.c_str());
      QVERIFY2((m.x - start.vector()).norm() < 1e-9, qPrintable(describe(m.x)));
    }
    QVERIFY((emu.statistics().truePose - origin).norm() < 1e-12);
    for (int k = 0; k < 15; ++k) {
      m = plant.step(Control(0.25, 0.3), 0.1);
      QVERIFY2(m.ok, m.error.c_str());
    }
    for (int k = 0; k < 4; ++k) m = plant.step(Control::Zero(), 0.1);
    QVERIFY2(m.ok, m.error.c_str());
    const auto es = emu.statistics();
    const ClientStatistics cs = client.statistics();
    QString why;
    QVERIFY2(matchesTruth(m, start, origin, es, 0.002, 0.003, &why), qPrintable(why));
    QVERIFY(es.packetsCorrupted >= 5 && es.packetsDropped > 0);
    QVERIFY(cs.checksumErrors > 0 && cs.droppedBytes > 0);
    QCOMPARE(cs.implausibleSips, std::uint64_t(0));
    QCOMPARE(cs.malformedSips, std::uint64_t(0));
    // Every corrupted packet was lost and no good one with it (one may be in flight).
    const std::uint64_t intact = es.packetsSent - es.packetsCorrupted;
    QVERIFY2(cs.packetsReceived <= intact && cs.packetsReceived + 2 >= intact,
             qPrintable(QString("received %1, intact sent %2").arg(cs.packetsReceived).arg(intact)));
    QCOMPARE(es.maxAbsMmPerSecond, 250);
    QCOMPARE(es.maxAbsDegPerSecond, 17);  // 0.3 rad/s = 17.19 deg/s
    qInfo("faults: %llu sent, %llu corrupted, %llu dropped; client: %llu checksum errors, %llu "
          "short, %llu oversized, %llu bytes dropped, %llu sync tries; %s",
          (unsigned long long)es.packetsSent, (unsigned long long)es.packetsCorrupted,
          (unsigned long long)es.packetsDropped, (unsigned long long)cs.checksumErrors,
          (unsigned long long)cs.shortPackets, (unsigned long long)cs.oversizedPackets,
          (unsigned long long)cs.droppedBytes, (unsigned long long)cs.syncTries, qPrintable(why));
    client.close();
  }

  // The emulator follows §6 and a real robot's watchdog: a bad checksum has no effect,
  // VEL needs ENABLE 1, silence stops the robot, CLOSE ends the connection.
  void emulatorFollowsTheProtocol() {
    EmulatorOptions eo = emulatorOptions();
    eo.robot.watchdog = 600ms;
    PioneerEmulator emu(eo);
    emu.start();
    RawPeer peer(emu.port());
    peer.write(sync0());
    QCOMPARE(peer.next()->id, std::uint8_t(0));
    peer.write(sync1());
    QCOMPARE(peer.next()->id, std::uint8_t(1));
    peer.write(sync2());
    const auto id = decodeIdentity(*peer.next());
    QVERIFY(id && id->subclass == "p3at");
    peer.write(openCommand());
    const auto sip = peer.next(false);
    QVERIFY(sip && isSip(sip->id));
    peer.write(velCommand(200));  // motors still disabled: dropped, not queued
    std::this_thread::sleep_for(150ms);
    QCOMPARE(emu.statistics().droppedWhileDisabled, std::uint64_t(1));
    peer.write(enableCommand(true));
    Bytes bad = velCommand(200);
    bad.back() ^= 0x01;
    peer.write(bad);
    std::this_thread::sleep_for(250ms);
    auto es = emu.statistics();
    QCOMPARE(es.badChecksums, std::uint64_t(1));
    QVERIFY(es.command.isZero());
    QVERIFY(es.trueVelocity.isZero());
    peer.write(velCommand(200));
    std::this_thread::sleep_for(250ms);
    es = emu.statistics();
    QCOMPARE(es.command.mmPerSecond, 200);
    QVERIFY(std::abs(es.trueVelocity(0) - 0.2) < 1e-12);
    std::this_thread::sleep_for(700ms);  // no command for longer than the watchdog
    es = emu.statistics();
    QCOMPARE(es.watchdogStops, std::uint64_t(1));
    QVERIFY(es.command.isZero());
    QVERIFY(es.trueVelocity.isZero());
    peer.write(configRequest());
    const auto config = peer.next();
    QVERIFY(config && decodeConfig(*config));
    QCOMPARE(decodeConfig(*config)->watchdogMs, std::uint16_t(600));
    peer.write(frame(Packet{200, {}}));  // unknown command: ignored (§6)
    peer.write(closeCommand());
    QVERIFY(peer.closedByPeer());
    es = emu.statistics();
    QCOMPARE(es.unknownCommands, std::uint64_t(1));
    QCOMPARE(es.closedByClient, std::uint64_t(1));
    QVERIFY(!es.motorsEnabled);
  }

  void silentServerTimesOut() {
    EmulatorOptions eo = emulatorOptions();
    eo.answerSync = false;
    PioneerEmulator emu(eo);
    emu.start();
    PioneerClientOptions co = clientOptions();
    co.syncTimeout = 200ms;
    PioneerClient client(co);
    const auto t0 = Clock::now();
    try {
      client.connect(parseRobotEndpoint(emu.address()));
      QFAIL("connected to a server that never answers");
    } catch (const PioneerError& e) {
      const double took = since(t0);
      const QString msg = e.what();
      QVERIFY2(msg.contains("no robot responding") && msg.contains("6 sync tries") &&
                   msg.contains("fresh AMRISim"),
               qPrintable(msg));
      QVERIFY2(took > 1.15 && took < 2.0, qPrintable(QString::number(took)));
      qInfo("silent server: gave up after %.2f s: %s", took, e.what());
    }
    QVERIFY(!client.connected());
    QVERIFY(QString::fromStdString(client.lastError()).contains("no robot responding"));
    auto plant = makePioneerPlant(emu.address(), InputBounds{}, {}, co);
    const Measurement m = plant->reset(Pose{});
    QVERIFY(!m.ok);
    QVERIFY2(QString::fromStdString(m.error).contains("no robot responding"), m.error.c_str());
    QCOMPARE(plant->lastCommand(), Control(0.0, 0.0));
  }

  void refusedConnectionAndBadAddress() {
    std::uint16_t port = 0;
    {
      boost::asio::io_context io;
      boost::asio::ip::tcp::acceptor a(io, {boost::asio::ip::make_address("127.0.0.1"), 0});
      port = a.local_endpoint().port();
    }  // closed again: nothing listens there now
    PioneerClient client(clientOptions());
    try {
      client.connect(RobotEndpoint::tcp("127.0.0.1", port));
      QFAIL("connected to a closed port");
    } catch (const PioneerError& e) {
      QVERIFY2(QString(e.what()).contains("could not connect") &&
                   QString(e.what()).contains("nothing listens there"),
               e.what());
    }
    QVERIFY_THROWS_EXCEPTION(EndpointError, makePioneerPlant("tcp:host:99999", InputBounds{}));
    InputBounds inverted;
    inverted.v_min = 0.1;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, PioneerPlant(client, inverted));
  }
};

QTEST_GUILESS_MAIN(TestRobotFaults)
#include "test_robot_faults.moc"
