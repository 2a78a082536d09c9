// Robot → client packets (docs/protocol.md §2, §4, §8): the observed SIP and SYNC2
// reply byte for byte, SIP optional tails, odometry accumulation across the 15-bit
// wrap-around, the CONFIG layout, conversion factors by subclass, robot addresses.
#include <QtTest>
#include <cmath>

#include "core/model/angle.hpp"
#include "core/robot/endpoint.hpp"
#include "core/robot/odometry.hpp"
#include "core/robot/robot_info.hpp"
#include "core/robot/sip.hpp"

using namespace wmr;
using namespace wmr::pioneer;

namespace {

Bytes hex(std::initializer_list<int> v) {
  Bytes b;
  for (int x : v) b.push_back(static_cast<std::uint8_t>(x));
  return b;
}

// §8 packet 3, the SIP AMRISim sent while driving. The document elides sonar readings 2
// to 14; they follow the pattern of the others (number, 0x1388), and the checksum 0x5B8D
// it quotes holds only with them.
Bytes observedSip() {
  Bytes b = hex({0xFA, 0xFB, 0x56, 0x32, 0x1D, 0x02, 0x4F, 0x00, 0x9F, 0x00, 0xF3, 0x00, 0x64,
                 0x01, 0x82, 0x00, 0x00, 0x00, 0x00, 0x1F, 0x00, 0x00, 0x10});
  for (int i = 0; i < 16; ++i) b.insert(b.end(), {static_cast<std::uint8_t>(i), 0x88, 0x13});
  b.insert(b.end(), {0x00, 0x00, 0x00, 0xFF, 0xFF, 0x82, 0x00, 0x00, 0x6E, 0x00, 0x00, 0x00,
                     0x00, 0x00, 0x81, 0x00, 0x5B, 0x8D});
  return b;
}

Packet unframe(const Bytes& b) {
  return Packet{b[3], Bytes(b.begin() + 4, b.end() - 2)};
}

Sip sipAt(std::uint16_t x, std::uint16_t y, std::int16_t th) {
  Sip s;
  s.xpos = x;
  s.ypos = y;
  s.thpos = th;
  return s;
}

}  // namespace

class TestRobotSip : public QObject {
  Q_OBJECT
 private slots:
  void observedSipDecodes() {
    const Bytes wire = observedSip();
    QCOMPARE(wire.size(), std::size_t(0x56 + 3));
    QCOMPARE(checksum(std::span<const std::uint8_t>(wire).subspan(3, wire.size() - 5)),
             std::uint16_t(0x5B8D));
    const auto sip = decodeSip(unframe(wire));
    QVERIFY(sip);
    QCOMPARE(sip->type, std::uint8_t(0x32));
    QCOMPARE(sip->xpos, std::uint16_t(541));
    QCOMPARE(sip->ypos, std::uint16_t(79));
    QCOMPARE(sip->thpos, std::int16_t(159));
    QCOMPARE(sip->leftVel, std::int16_t(243));
    QCOMPARE(sip->rightVel, std::int16_t(356));
    QCOMPARE(sip->battery, std::uint8_t(130));
    QCOMPARE(sip->flags, std::uint16_t(0x1F));
    QCOMPARE(sip->sonar.size(), std::size_t(16));
    QCOMPARE(sip->sonar[15], (SonarReading{15, 5000}));
    QCOMPARE(sip->tailLength, std::size_t(16));
    QCOMPARE(sip->digin, std::uint8_t(0xFF));
    QCOMPARE(sip->batteryX10, std::uint16_t(130));
    QCOMPARE(sip->rotVel, std::int16_t(110));
    QCOMPARE(sip->temperature, std::int8_t(-127));

    const ConversionFactors p3at = *ConversionFactors::forSubclass("p3at");
    QCOMPARE(541 * p3at.distConv, 251.565);  // §8: 251.6 mm
    QVERIFY(std::abs(radToDeg(159 * p3at.angleConv) - 13.97) < 0.01);
    const SipReading r = readSip(*sip, p3at);
    QVERIFY(std::abs(r.v - 0.2995) < 1e-12);               // (243 + 356) / 2 mm/s
    QVERIFY(std::abs(radToDeg(r.omega) - 11.0) < 1e-9);    // rotvel 110 x 0.1 deg/s
    QVERIFY(std::abs(r.battery - 13.0) < 1e-12);
    QVERIFY(r.motorsEnabled);
    QVERIFY(!r.eStop && !r.leftStall && !r.rightStall);
    // Encoding it again gives the observed bytes exactly.
    QCOMPARE(frame(encodeSip(*sip)), wire);
  }

  // Without the rotvel field, omega comes from the wheels: (356 - 243)/2 x 0.0034.
  void omegaFromWheelsWhenTailIsShort() {
    Packet p = unframe(observedSip());
    p.data.resize(p.data.size() - 16 + 7);  // tail up to the battery only
    const auto sip = decodeSip(p);
    QVERIFY(sip);
    QCOMPARE(sip->tailLength, std::size_t(7));
    QVERIFY(!sip->hasRotVel());
    const SipReading r = readSip(*sip, ConversionFactors{});
    QVERIFY(std::abs(r.omega - 56.5 * 0.0034) < 1e-12);
    QVERIFY(std::abs(radToDeg(r.omega) - 11.0) < 0.01);
    // A tail that stops inside a field is cut back to the last whole field.
    p.data.resize(p.data.size() - 1);
    QCOMPARE(decodeSip(p)->tailLength, std::size_t(5));
  }

  void shortSipsAreRefused() {
    Packet p = unframe(observedSip());
    Packet fixedOnly = p;
    fixedOnly.data.resize(19);
    fixedOnly.data[18] = 0;  // no sonar
    QVERIFY(decodeSip(fixedOnly));
    QCOMPARE(decodeSip(fixedOnly)->tailLength, std::size_t(0));
    Packet cut = p;
    cut.data.resize(18);  // no sonar count
    QVERIFY(!decodeSip(cut));
    Packet fewSonars = p;
    fewSonars.data.resize(19 + 3 * 10);  // says 16 readings, holds 10
    QVERIFY(!decodeSip(fewSonars));
    QVERIFY(!decodeSip(Packet{0x20, p.data}));  // not a SIP type
    QVERIFY(decodeSip(Packet{0x33, p.data}));   // "moving" is a SIP too
  }

  void observedSync2ReplyDecodes() {
    const Bytes wire = hex({0xFA, 0xFB, 0x18, 0x02, 0x41, 0x4D, 0x52, 0x49, 0x53, 0x69, 0x6D, 0x00,
                            0x50, 0x69, 0x6F, 0x6E, 0x65, 0x65, 0x72, 0x00, 0x70, 0x33, 0x61,
                            0x74, 0x00, 0xE7, 0xBA});
    const auto id = decodeIdentity(unframe(wire));
    QVERIFY(id);
    QCOMPARE(QString::fromStdString(id->name), QString("AMRISim"));
    QCOMPARE(QString::fromStdString(id->robotClass), QString("Pioneer"));
    QCOMPARE(QString::fromStdString(id->subclass), QString("p3at"));
    QCOMPARE(frame(encodeIdentity(*id)), wire);
    QVERIFY(!decodeIdentity(Packet{0x02, hex({0x41, 0x00, 0x42, 0x00})}));  // two strings
    QVERIFY(!decodeIdentity(Packet{0x00, {}}));  // the SYNC0 echo
  }

  void configRoundTripAndOptionalTail() {
    RobotConfig c;
    c.robotClass = "Pioneer";
    c.subclass = "p3at";
    c.serialNumber = "SIM";
    c.rotVelTop = 9999;
    c.pwmMax = 400;
    c.name = "AMRISim";
    c.sipCycleMs = 100;
    c.watchdogMs = 2000;
    c.rotVelMax = 150;
    c.transVelMax = 3000;
    c.rotAccel = c.rotDecel = 100;
    c.transAccel = c.transDecel = 300;
    c.autobaud = 2;
    c.driftFactor = -5;
    c.firmwareVersion = "S.0";
    c.kinematicsDelay = 7;
    c.fieldsAfterWatchdog = RobotConfig::kOptionalFields;
    const Packet p = encodeConfig(c);
    const auto back = decodeConfig(p);
    QVERIFY(back);
    QCOMPARE(back->watchdogMs, std::uint16_t(2000));
    QCOMPARE(back->transVelMax, std::uint16_t(3000));
    QCOMPARE(back->driftFactor, std::int16_t(-5));
    QCOMPARE(QString::fromStdString(back->firmwareVersion), QString("S.0"));
    QCOMPARE(back->kinematicsDelay, std::uint8_t(7));
    QCOMPARE(back->fieldsAfterWatchdog, RobotConfig::kOptionalFields);
    QCOMPARE(frame(encodeConfig(*back)), frame(p));
    // Layout check by hand: "Pioneer\0p3at\0SIM\0" (17 bytes), 1 byte, then RotVelTop.
    QCOMPARE(p.data[17 + 1], std::uint8_t(9999 & 0xFF));
    QCOMPARE(p.data[17 + 2], std::uint8_t(9999 >> 8));
    // Older firmware: the packet ends after the watchdog time.
    RobotConfig old = c;
    old.fieldsAfterWatchdog = 0;
    const auto oldBack = decodeConfig(encodeConfig(old));
    QVERIFY(oldBack);
    QCOMPARE(oldBack->watchdogMs, std::uint16_t(2000));
    QCOMPARE(oldBack->fieldsAfterWatchdog, 0);
    QCOMPARE(oldBack->transVelMax, std::uint16_t(0));
    // Cut inside the required part: refused.
    Packet cut = encodeConfig(old);
    cut.data.pop_back();
    QVERIFY(!decodeConfig(cut));
  }

  void factorsFollowTheSubclass() {
    QCOMPARE(ConversionFactors::forSubclass("p3at")->distConv, 0.465);
    QCOMPARE(ConversionFactors::forSubclass("P3AT")->distConv, 0.465);  // ARIA lower-cases
    QCOMPARE(ConversionFactors::forSubclass("p3at-sh")->distConv, 1.0);
    QCOMPARE(ConversionFactors::forSubclass("p3at-sh")->angleConv, 0.001534);
    QVERIFY(!ConversionFactors::forSubclass("p3dx"));
    ConversionFactors bad;
    bad.distConv = 0.0;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, bad.validate());
  }

  // §4: 15-bit positions, deltas above 0x1000 units are wraps.
  void positionDeltaUnwraps() {
    QCOMPARE(OdometryAccumulator::positionDelta(10, 32760), 18);
    QCOMPARE(OdometryAccumulator::positionDelta(32760, 10), -18);
    QCOMPARE(OdometryAccumulator::positionDelta(0x8000 | 5, 3), 2);  // bit 15 is ignored
    QCOMPARE(OdometryAccumulator::positionDelta(4096, 0), 4096);     // the largest forward step
    QCOMPARE(OdometryAccumulator::positionDelta(4097, 0), 4097 - 0x8000);
    QCOMPARE(OdometryAccumulator::signed15(0xFFF6), -10);  // AMRISim's 16-bit truncation of -10
    QCOMPARE(OdometryAccumulator::signed15(0x3FFF), 0x3FFF);
  }

  // A robot driving 40 m along a line at 45 deg and turning 3 full times wraps x, y and
  // theta many times; the accumulated pose still matches the truth.
  void odometryAccumulatesAcrossWraps() {
    const ConversionFactors f = *ConversionFactors::forSubclass("p3at");
    OdometryAccumulator odo(f);
    const auto encode = [&](double xm, double ym, double th) {
      const auto u16 = [&](double m) {
        return static_cast<std::uint16_t>(std::llround(m * 1000.0 / f.distConv) & 0xFFFF);
      };
      return sipAt(u16(xm), u16(ym), static_cast<std::int16_t>(std::lround(wrapAngle(th) / f.angleConv)));
    };
    odo.seedRelative(encode(0.3, -0.2, 0.1));
    const int n = 400;  // 0.1 m and 0.047 rad per SIP
    double x = 0.3, y = -0.2, th = 0.1;
    for (int i = 1; i <= n; ++i) {
      x += 0.1 * std::cos(M_PI / 4);
      y += 0.1 * std::sin(M_PI / 4);
      th += 6 * M_PI / n;
      QVERIFY(odo.update(encode(x, y, th), 0.5, 1.0));
    }
    const State p = odo.pose();
    const double unit = f.distConv / 1000.0;
    QVERIFY2(std::abs(p(0) - (x - 0.3)) < unit && std::abs(p(1) - (y + 0.2)) < unit,
             qPrintable(QString("pose %1 %2").arg(p(0)).arg(p(1))));
    // Heading is continuous: six pi turned, within the angle unit's rounding.
    QVERIFY2(std::abs(p(2) - 6 * M_PI) < 0.01, qPrintable(QString("theta %1").arg(p(2))));
  }

  void odometryRefusesJumps() {
    OdometryAccumulator odo;
    odo.seedRelative(sipAt(1000, 1000, 0));
    std::string why;
    QVERIFY(!odo.update(sipAt(3000, 1000, 0), 0.3, 1.0, &why));  // 930 mm in one SIP
    QVERIFY(why.find("jumped") != std::string::npos);
    QCOMPARE(odo.pose(), State(State::Zero()));
    QVERIFY(!odo.update(sipAt(1000, 1000, 1000), 0.3, 1.0));  // 1.5 rad in one SIP
    QVERIFY(odo.update(sipAt(1100, 1000, 0), 0.3, 1.0));       // 46.5 mm: fine
    QVERIFY(std::abs(odo.pose()(0) - 0.0465) < 1e-12);
  }

  void odometrySeedAbsoluteAfterSeto() {
    OdometryAccumulator odo;
    odo.seedAbsolute(sipAt(0xFFF6, 20, -10));
    QVERIFY(std::abs(odo.pose()(0) + 10 * 0.465e-3) < 1e-12);
    QVERIFY(std::abs(odo.pose()(1) - 20 * 0.465e-3) < 1e-12);
    QVERIFY(std::abs(odo.pose()(2) + 10 * 0.001534) < 1e-12);
    // Seeded from a SIP just before SETO took effect, the next one (0, 0, 0) brings the
    // pose to the robot's new origin.
    QVERIFY(odo.update(sipAt(0, 0, 0), 0.3, 1.0));
    QVERIFY(odo.pose().norm() < 1e-12);
  }

  void endpointsParse() {
    RobotEndpoint e = parseRobotEndpoint("tcp:localhost");
    QVERIFY(e.kind == RobotEndpoint::Kind::Tcp);
    QCOMPARE(QString::fromStdString(e.host), QString("localhost"));
    QCOMPARE(e.port, std::uint16_t(8101));
    e = parseRobotEndpoint("tcp:10.0.0.5:8102");
    QCOMPARE(e.port, std::uint16_t(8102));
    QCOMPARE(QString::fromStdString(e.describe()), QString("tcp:10.0.0.5:8102"));
    e = parseRobotEndpoint("tcp:[::1]:9000");
    QCOMPARE(QString::fromStdString(e.host), QString("::1"));
    QCOMPARE(QString::fromStdString(e.describe()), QString("tcp:[::1]:9000"));
    e = parseRobotEndpoint("serial:/dev/ttyS0");
    QVERIFY(e.kind == RobotEndpoint::Kind::Serial);
    QCOMPARE(e.baud, 9600u);
    e = parseRobotEndpoint("serial:/dev/ttyUSB1:38400");
    QCOMPARE(QString::fromStdString(e.device), QString("/dev/ttyUSB1"));
    QCOMPARE(e.baud, 38400u);
    QCOMPARE(QString::fromStdString(parseRobotEndpoint(e.describe()).describe()),
             QString::fromStdString(e.describe()));
    const std::vector<std::pair<std::string, std::string>> bad = {
        {"localhost:8101", "prefix"},        {"udp:host:1", "unknown kind 'udp'"},
        {"tcp:", "no host"},                 {"tcp:host:", "empty port"},
        {"tcp:host:0", "1..65535"},          {"tcp:host:70000", "1..65535"},
        {"tcp:host:81x", "not a number"},    {"tcp:::1:80", "[brackets]"},
        {"tcp:[::1", "missing ']'"},         {"serial:", "no serial device"},
        {"serial:/dev/ttyS0:12345", "baud rate 12345"}};
    for (const auto& [spec, part] : bad) {
      try {
        parseRobotEndpoint(spec);
        QFAIL(qPrintable(QString::fromStdString("accepted " + spec)));
      } catch (const EndpointError& err) {
        const std::string msg = err.what();
        QVERIFY2(msg.find(part) != std::string::npos && msg.find("tcp:HOST[:PORT]") != std::string::npos,
                 qPrintable(QString::fromStdString(spec + " -> " + msg)));
      }
    }
  }
};

QTEST_GUILESS_MAIN(TestRobotSip)
#include "test_robot_sip.moc"
