// A seeded protocol fuzzer for both ends of the Pioneer link, a bounded number of cases:
//  - the client's receive path (PacketDecoder, decodeSip, readSip) on streams of good SIPs,
//    corrupted copies and noise in chunks of any size: no crash, every byte accounted for,
//    only checksum-verified packets out, every reading finite;
//  - the emulator on garbage over real loopback TCP (noise, frames of random commands and
//    arguments, half packets): it keeps serving a well-behaved client after every attack;
//  - a plant over a lossy, corrupting link asked for any control, NaN and 1e300 included:
//    what the robot executes is always inside the bounds (21).
#include <QtTest>

#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/write.hpp>
#include <limits>
#include <random>
#include <thread>

#include "core/robot/commands.hpp"
#include "core/robot/decoder.hpp"
#include "core/robot/emulator.hpp"
#include "core/robot/pioneer_plant.hpp"
#include "core/robot/sip.hpp"
#include "tests/robot_test_support.hpp"

using namespace wmr;
using namespace wmr::pioneer;
using namespace wmr::pioneer::testing;
using namespace std::chrono_literals;

namespace {

Sip randomSip(std::mt19937& rng) {
  std::uniform_int_distribution<int> b(0, 255), w(-32768, 32767);
  Sip s;
  s.type = b(rng) % 2 ? kSipMoving : kSipStopped;
  s.xpos = std::uint16_t(w(rng)), s.ypos = std::uint16_t(w(rng));
  s.thpos = std::int16_t(w(rng));
  s.leftVel = std::int16_t(w(rng)), s.rightVel = std::int16_t(w(rng));
  s.battery = std::uint8_t(b(rng));
  s.flags = std::uint16_t(w(rng));
  s.stallBumpers = std::uint16_t(w(rng));
  for (int i = 0, n = b(rng) % 9; i < n; ++i)
    s.sonar.push_back({std::uint8_t(b(rng) % 16), std::uint16_t(w(rng) & 0x7FFF)});
  s.tailLength = std::vector<std::size_t>{0, Sip::kTailBatteryEnd, Sip::kTailRotVelEnd, Sip::kTailFull}[b(rng) % 4];
  s.rotVel = std::int16_t(w(rng));
  return s;
}

Bytes noise(std::mt19937& rng, std::size_t n) {
  std::uniform_int_distribution<int> b(0, 255);
  Bytes out(n);
  for (auto& x : out) x = std::uint8_t(b(rng));
  // Headers in the noise, so that false starts are exercised too.
  for (std::size_t i = 0; i + 1 < n; i += 1 + std::size_t(b(rng)))
    if (b(rng) < 40) out[i] = kHeader0, out[i + 1] = kHeader1;
  return out;
}

// A frame of a random client command with random arguments (what a confused or hostile
// client might send).
Bytes randomCommand(std::mt19937& rng) {
  std::uniform_int_distribution<int> b(0, 255);
  Packet p;
  p.id = std::uint8_t(b(rng));
  for (int i = 0, n = b(rng) % 12; i < n; ++i) p.data.push_back(std::uint8_t(b(rng)));
  if (b(rng) % 2) {
    const Bytes arg = intArgument(std::uniform_int_distribution<int>(-32767, 32767)(rng));
    p.data.insert(p.data.begin(), arg.begin(), arg.end());
  }
  return frame(p);
}

class Attacker {
 public:
  explicit Attacker(std::uint16_t port) : socket_(io_) {
    socket_.connect({boost::asio::ip::make_address("127.0.0.1"), port});
  }
  void send(const Bytes& b) {
    boost::system::error_code ec;
    boost::asio::write(socket_, boost::asio::buffer(b), ec);  // the server may hang up
  }

 private:
  boost::asio::io_context io_;
  boost::asio::ip::tcp::socket socket_;
};

// A well-behaved client: connects, resets and drives a short step. Empty when it worked.
std::string wellBehaved(PioneerEmulator& emu) {
  PioneerPlant plant(parseRobotEndpoint(emu.address()), InputBounds{}, {}, clientOptions());
  Measurement m = plant.reset(Pose{});
  if (!m.ok) return "reset: " + m.error;
  m = plant.step(Control(0.1, 0.1), 0.2);
  if (!m.ok) return "step: " + m.error;
  return {};
}

}  // namespace

class TestFuzzProtocol : public QObject {
  Q_OBJECT
 private slots:
  void receivePathOnAnyStream() {
    std::mt19937 rng(7);
    const ConversionFactors factors;
    std::uint64_t packets = 0, sips = 0;
    for (int stream = 0; stream < 300; ++stream) {
      Bytes bytes;
      int framedSips = 0;
      for (int part = 0; part < 40; ++part) {
        switch (rng() % 4) {
          case 0: {
            const Bytes n = noise(rng, rng() % 64);
            bytes.insert(bytes.end(), n.begin(), n.end());
            break;
          }
          case 1: {  // a SIP with one byte flipped
            Bytes f = frame(encodeSip(randomSip(rng)));
            f[rng() % f.size()] ^= std::uint8_t(1u << (rng() % 8));
            bytes.insert(bytes.end(), f.begin(), f.end());
            break;
          }
          default: {
            const Bytes f = frame(encodeSip(randomSip(rng)));
            bytes.insert(bytes.end(), f.begin(), f.end());
            ++framedSips;
          }
        }
      }
      PacketDecoder d;
      std::size_t fed = 0, inPackets = 0;
      while (fed < bytes.size()) {  // chunks of any size, as a socket or serial port gives them
        const std::size_t n = std::min<std::size_t>(bytes.size() - fed, 1 + rng() % 97);
        d.feed({bytes.data() + fed, n});
        fed += n;
        while (auto p = d.next()) {
          ++packets;
          const Bytes again = frame(*p);  // what came out is a whole, checksummed packet
          inPackets += again.size();
          if (auto sip = decodeSip(*p)) {
            ++sips;
            const SipReading r = readSip(*sip, factors);
            QVERIFY(std::isfinite(r.v) && std::isfinite(r.omega) && std::isfinite(r.battery));
          }
        }
      }
      // Zeros after the stream: a false start near its end claims more bytes than are left
      // and would keep the SIPs behind it waiting; with the bytes it claims it fails.
      const Bytes tail(260, 0);
      d.feed(tail);
      bytes.insert(bytes.end(), tail.begin(), tail.end());
      while (auto p = d.next()) {
        ++packets;
        inPackets += frame(*p).size();
        if (decodeSip(*p)) ++sips;
      }
      const DecoderStatistics& st = d.statistics();
      QCOMPARE(std::size_t(st.droppedBytes) + inPackets + d.buffered(), bytes.size());
      // Noise and broken copies never hide a good packet: the decoder resynchronises after
      // each false start, so every intact SIP comes out.
      QVERIFY2(st.packets >= std::uint64_t(framedSips),
               qPrintable(QString("stream %1: %2 packets out of %3 intact SIPs").arg(stream).arg(st.packets).arg(framedSips)));
    }
    qInfo("300 streams: %llu packets out, %llu of them SIPs", (unsigned long long)packets,
          (unsigned long long)sips);
    QVERIFY(sips > 300 * 10);
  }

  void emulatorSurvivesGarbage() {
    PioneerEmulator emu(emulatorOptions());
    emu.start();
    std::mt19937 rng(11);
    for (int attack = 0; attack < 12; ++attack) {
      {
        Attacker a(emu.port());
        if (attack % 2 == 0) {  // past the handshake, so that the command handler sees it all
          for (const Bytes& b : {sync0(), sync1(), sync2(), openCommand(), enableCommand(true)}) {
            a.send(b);
            std::this_thread::sleep_for(20ms);
          }
        }
        for (int burst = 0; burst < 50; ++burst) {
          if (rng() % 2) a.send(noise(rng, 512 + rng() % 2048));
          else a.send(randomCommand(rng));
        }
        if (attack % 3 == 0) a.send({kHeader0, kHeader1, 200, 1, 2});  // a half packet, then gone
      }
      const std::string why = wellBehaved(emu);
      QVERIFY2(why.empty(), qPrintable(QString("after attack %1: %2").arg(attack).arg(why.c_str())));
    }
    const EmulatorStatistics es = emu.statistics();
    qInfo("emulator: %llu connections, %llu bad checksums, %llu dropped bytes, %llu malformed and %llu unknown commands",
          (unsigned long long)es.connections, (unsigned long long)es.badChecksums,
          (unsigned long long)es.droppedBytes, (unsigned long long)es.malformedCommands,
          (unsigned long long)es.unknownCommands);
    QVERIFY(es.badChecksums + es.droppedBytes > 0);
  }

  void anyControlReachesTheRobotInsideTheBounds() {
    EmulatorOptions eo = emulatorOptions();
    eo.dropRate = 0.05;
    eo.corruptRate = 0.05;
    eo.faultSeed = 5;
    PioneerEmulator emu(eo);
    emu.start();
    const InputBounds bounds{-0.25, 0.6, -0.7, 0.7};
    PioneerPlantOptions po;
    po.lostTimeout = 2000ms;  // a lossy link, not a dead one
    PioneerPlant plant(parseRobotEndpoint(emu.address()), bounds, po, clientOptions());
    Measurement m = plant.reset(Pose{});
    QVERIFY2(m.ok, m.error.c_str());
    std::mt19937 rng(13);
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    const std::vector<double> odd = {nan, inf, -inf, 1e300, -1e300, 0.6000001, -0.2500001, 5e-324};
    std::uniform_real_distribution<double> any(-3, 3);
    const auto pick = [&] { return rng() % 3 == 0 ? odd[rng() % odd.size()] : any(rng); };
    const double v_max = bounds.v_max * 1000 + 0.5, v_min = bounds.v_min * 1000 - 0.5;
    const double wMax = bounds.omega_max * 180 / M_PI + 0.5, wMin = bounds.omega_min * 180 / M_PI - 0.5;
    for (int k = 0; k < 40; ++k) {
      const Control u(pick(), pick());
      m = plant.step(u, 0.05);
      QVERIFY2(m.ok, m.error.c_str());
      const VelocityCommand c = emu.statistics().command;
      QVERIFY2(c.mmPerSecond >= v_min && c.mmPerSecond <= v_max && c.degPerSecond >= wMin && c.degPerSecond <= wMax,
               qPrintable(QString("step %1: asked (%2, %3), robot runs %4 mm/s, %5 deg/s")
                              .arg(k).arg(u(0)).arg(u(1)).arg(c.mmPerSecond).arg(c.degPerSecond)));
      const Control sent = plant.lastCommand();
      QVERIFY(sent.allFinite() && bounds.contains(sent, 1e-3));
    }
  }
};

QTEST_GUILESS_MAIN(TestFuzzProtocol)
#include "test_fuzz_protocol.moc"
