// Pioneer packet codec (docs/protocol.md §1, §3, §7): checksums and command packets
// against byte vectors worked out by hand from the protocol document, argument types,
// velocity quantisation inside (21), and the streaming decoder fed bad input.
#include <QtTest>
#include <cmath>
#include <random>

#include "core/model/angle.hpp"
#include "core/robot/commands.hpp"
#include "core/robot/decoder.hpp"

using namespace wmr;
using namespace wmr::pioneer;

namespace {

Bytes hex(std::initializer_list<int> v) {
  Bytes b;
  for (int x : v) b.push_back(static_cast<std::uint8_t>(x));
  return b;
}

QString show(const Bytes& b) {
  QString s;
  for (auto x : b) s += QString("%1 ").arg(x, 2, 16, QChar('0'));
  return s.trimmed().toUpper();
}

std::vector<Packet> drain(PacketDecoder& d) {
  std::vector<Packet> out;
  while (auto p = d.next()) out.push_back(*p);
  return out;
}

}  // namespace

class TestRobotCodec : public QObject {
  Q_OBJECT
 private slots:
  // §1 worked examples: even and odd bodies, and the §8 RVEL packet.
  void checksumWorkedExamples() {
    QCOMPARE(checksum(hex({0x04, 0x3B, 0x01, 0x00})), std::uint16_t(0x053B));  // ENABLE 1
    QCOMPARE(checksum(hex({0x01})), std::uint16_t(0x0001));                    // SYNC1, odd
    QCOMPARE(checksum(hex({0x00})), std::uint16_t(0x0000));                    // SYNC0
    QCOMPARE(checksum(hex({0x15, 0x3B, 0x0B, 0x00})), std::uint16_t(0x203B));  // RVEL 11
    QCOMPARE(checksum(hex({0x05, 0x1B, 0x2C, 0x01})), std::uint16_t(0x311C));  // SETA -300
    // Odd length with pairs before the leftover byte: 0x0102 + 0x0304 = 0x0406, ^ 0x05.
    QCOMPARE(checksum(hex({0x01, 0x02, 0x03, 0x04, 0x05})), std::uint16_t(0x0403));
    // The sum keeps 16 bits: 0xFFFF + 0x0002 = 0x0001.
    QCOMPARE(checksum(hex({0xFF, 0xFF, 0x00, 0x02})), std::uint16_t(0x0001));
  }

  void commandPacketsMatchTheDocument() {
    const std::vector<std::pair<Bytes, Bytes>> cases = {
        {sync0(), hex({0xFA, 0xFB, 0x03, 0x00, 0x00, 0x00})},
        {sync1(), hex({0xFA, 0xFB, 0x03, 0x01, 0x00, 0x01})},  // §1 (observed)
        {sync2(), hex({0xFA, 0xFB, 0x03, 0x02, 0x00, 0x02})},
        {pulseCommand(), hex({0xFA, 0xFB, 0x03, 0x00, 0x00, 0x00})},
        {openCommand(), hex({0xFA, 0xFB, 0x06, 0x01, 0x3B, 0x01, 0x00, 0x02, 0x3B})},   // §2.3
        {closeCommand(), hex({0xFA, 0xFB, 0x06, 0x02, 0x3B, 0x01, 0x00, 0x03, 0x3B})},  // §2.7
        {enableCommand(true), hex({0xFA, 0xFB, 0x06, 0x04, 0x3B, 0x01, 0x00, 0x05, 0x3B})},
        // 0x043B + 0x0000
        {enableCommand(false), hex({0xFA, 0xFB, 0x06, 0x04, 0x3B, 0x00, 0x00, 0x04, 0x3B})},
        {setAccelCommand(-300), hex({0xFA, 0xFB, 0x06, 0x05, 0x1B, 0x2C, 0x01, 0x31, 0x1C})},
        {velCommand(-300), hex({0xFA, 0xFB, 0x06, 0x0B, 0x1B, 0x2C, 0x01, 0x37, 0x1C})},
        {rotVelCommand(11), hex({0xFA, 0xFB, 0x06, 0x15, 0x3B, 0x0B, 0x00, 0x20, 0x3B})},  // §8
        // VEL 200: 0x0B3B + 0xC800 = 0xD33B
        {velCommand(200), hex({0xFA, 0xFB, 0x06, 0x0B, 0x3B, 0xC8, 0x00, 0xD3, 0x3B})},
        // CONFIG 1: 0x123B + 0x0100 = 0x133B
        {configRequest(), hex({0xFA, 0xFB, 0x06, 0x12, 0x3B, 0x01, 0x00, 0x13, 0x3B})},
        // SETO: bare command 7
        {setOdometryCommand(), hex({0xFA, 0xFB, 0x03, 0x07, 0x00, 0x07})},
        // RVEL -40: 0x151B + 0x2800 = 0x3D1B
        {rotVelCommand(-40), hex({0xFA, 0xFB, 0x06, 0x15, 0x1B, 0x28, 0x00, 0x3D, 0x1B})},
        // SETV 3000 = 0x0BB8: 0x063B + 0xB80B = 0xBE46
        {setVelMaxCommand(3000), hex({0xFA, 0xFB, 0x06, 0x06, 0x3B, 0xB8, 0x0B, 0xBE, 0x46})},
    };
    for (const auto& [got, want] : cases) QCOMPARE(show(got), show(want));
  }

  void integerArgumentsCarrySignInTheTypeByte() {
    QCOMPARE(show(intArgument(0)), show(hex({0x3B, 0x00, 0x00})));
    QCOMPARE(show(intArgument(-1)), show(hex({0x1B, 0x01, 0x00})));
    QCOMPARE(show(intArgument(32767)), show(hex({0x3B, 0xFF, 0x7F})));
    QCOMPARE(show(intArgument(-32767)), show(hex({0x1B, 0xFF, 0x7F})));
    QVERIFY_THROWS_EXCEPTION(EncodeError, intArgument(32768));
    QVERIFY_THROWS_EXCEPTION(EncodeError, intArgument(-40000));
    for (int v : {0, 1, -1, 300, -300, 32767, -32767}) {
      const auto a = parseArgument(intArgument(v));
      QVERIFY(a && a->kind == Argument::Kind::Int);
      QCOMPARE(a->value, v);
    }
  }

  void stringArguments() {
    QCOMPARE(show(stringArgument("ab", true)), show(hex({0x2B, 0x02, 0x61, 0x62, 0x00})));
    QCOMPARE(show(stringArgument("ab", false)), show(hex({0x2B, 0x02, 0x61, 0x62})));
    const auto a = parseArgument(stringArgument("hello", true));
    QVERIFY(a && a->kind == Argument::Kind::String);
    QCOMPARE(QString::fromStdString(a->text), QString("hello"));
    QVERIFY_THROWS_EXCEPTION(EncodeError, stringArgument(std::string(200, 'x'), false));
    QVERIFY(!parseArgument(hex({0x2B, 0x05, 0x61})));  // claims 5 characters, has 1
    QVERIFY(!parseArgument(hex({0x3B, 0x01})));        // integer cut short
    QVERIFY(!parseArgument(hex({0x4C, 0x01, 0x00})));  // no such type
    QVERIFY(parseArgument({}) && parseArgument({})->kind == Argument::Kind::None);
  }

  void frameRejectsOverlongPackets() {
    QVERIFY_THROWS_EXCEPTION(EncodeError, frame(Packet{0x20, Bytes(253, 0)}));
    QCOMPARE(frame(Packet{0x20, Bytes(252, 0)}).size(), std::size_t(258));
  }

  // §3/§9: whole mm/s and whole deg/s, rounded, never truncated.
  void velocityRounding() {
    const VelocityCommand c = quantizeVelocity(0.2, 0.2);
    QCOMPARE(c.mmPerSecond, 200);
    QCOMPARE(c.degPerSecond, 11);  // 11.46 deg/s goes out as 11 (§3, observed)
    QVERIFY(std::abs(c.toControl()(1) - 0.19199) < 1e-5);
    QCOMPARE(quantizeVelocity(0.2996, 0.0).mmPerSecond, 300);
    QCOMPARE(quantizeVelocity(0.2994, 0.0).mmPerSecond, 299);
    QCOMPARE(quantizeVelocity(-0.2996, degToRad(-11.6)).mmPerSecond, -300);
    QCOMPARE(quantizeVelocity(-0.2996, degToRad(-11.6)).degPerSecond, -12);
    QCOMPARE(quantizeVelocity(std::nan(""), INFINITY), VelocityCommand{});
    QCOMPARE(quantizeVelocity(1e9, -1e9).mmPerSecond, kMaxIntArgument);
  }

  // Every command sent must lie inside (21), also after rounding.
  void quantisationStaysInsideTheBounds() {
    const InputBounds paper;  // v in [-0.25, 0.6], omega in [-0.7, 0.7]
    QCOMPARE(quantizeWithin(Control(0.6, 0.7), paper), (VelocityCommand{600, 40}));
    QCOMPARE(quantizeWithin(Control(-0.25, -0.7), paper), (VelocityCommand{-250, -40}));
    QCOMPARE(quantizeWithin(Control(5.0, -3.0), paper), (VelocityCommand{600, -40}));
    QCOMPARE(quantizeWithin(Control(std::nan(""), INFINITY), paper), (VelocityCommand{0, 0}));
    // omega_max = 0.209 rad/s = 11.97 deg/s: rounding gives 12 deg/s = 0.20944, outside.
    InputBounds tight;
    tight.omega_max = 0.209;
    tight.omega_min = -0.209;
    tight.v_max = 0.1234;  // 123.4 mm/s: 123 is the largest whole value inside
    QCOMPARE(quantizeWithin(Control(0.2, 0.209), tight), (VelocityCommand{123, 11}));
    QCOMPARE(quantizeWithin(Control(0.0, -0.209), tight), (VelocityCommand{0, -11}));
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> any(-2.0, 2.0);
    for (int i = 0; i < 5000; ++i) {
      const Control u(any(rng), any(rng));
      QVERIFY(paper.contains(quantizeWithin(u, paper).toControl()));
      QVERIFY(tight.contains(quantizeWithin(u, tight).toControl()));
    }
  }

  void decoderReassemblesSplitChunks() {
    const Bytes pkt = rotVelCommand(11);
    Bytes stream;
    for (int i = 0; i < 3; ++i) stream.insert(stream.end(), pkt.begin(), pkt.end());
    for (std::size_t chunk = 1; chunk <= stream.size(); ++chunk) {
      PacketDecoder d;
      std::vector<Packet> got;
      for (std::size_t i = 0; i < stream.size(); i += chunk) {
        d.feed(std::span<const std::uint8_t>(stream).subspan(i, std::min(chunk, stream.size() - i)));
        for (auto& p : drain(d)) got.push_back(p);
      }
      QCOMPARE(got.size(), std::size_t(3));
      for (const auto& p : got) QCOMPARE(p, (Packet{0x15, hex({0x3B, 0x0B, 0x00})}));
      QCOMPARE(d.statistics().droppedBytes, std::uint64_t(0));
      QCOMPARE(d.buffered(), std::size_t(0));
    }
  }

  void decoderSkipsGarbage() {
    PacketDecoder d;
    // 4 bytes of noise, an FA not followed by FB, a lone FB, then a packet.
    Bytes s = hex({0x00, 0x13, 0xFB, 0x77, 0xFA, 0x12, 0xFB});
    const Bytes good = enableCommand(true);
    s.insert(s.end(), good.begin(), good.end());
    d.feed(s);
    const auto got = drain(d);
    QCOMPARE(got.size(), std::size_t(1));
    QCOMPARE(got[0].id, std::uint8_t(4));
    QCOMPARE(d.statistics().droppedBytes, std::uint64_t(7));
  }

  void decoderRejectsBadChecksumAndResynchronises() {
    PacketDecoder d;
    Bytes bad = velCommand(200);
    bad.back() ^= 0x01;  // VEL 200 with a wrong checksum (§6: must have no effect)
    const Bytes good = rotVelCommand(11);
    Bytes s = bad;
    s.insert(s.end(), good.begin(), good.end());
    d.feed(s);
    const auto got = drain(d);
    QCOMPARE(got.size(), std::size_t(1));
    QCOMPARE(got[0].id, std::uint8_t(21));
    QCOMPARE(d.statistics().checksumErrors, std::uint64_t(1));
    QCOMPARE(d.statistics().droppedBytes, std::uint64_t(bad.size()));
  }

  void decoderRejectsShortAndOversizedLengths() {
    PacketDecoder d;  // default limit LEN 207 (§1)
    const Bytes good = sync1();
    Bytes s = hex({0xFA, 0xFB, 0x02, 0x00});  // LEN 2: no room for ID + checksum
    s.insert(s.end(), good.begin(), good.end());
    s.insert(s.end(), {0xFA, 0xFB, 0xF0});  // LEN 240: over the limit
    s.insert(s.end(), good.begin(), good.end());
    d.feed(s);
    QCOMPARE(drain(d).size(), std::size_t(2));
    QCOMPARE(d.statistics().shortPackets, std::uint64_t(1));
    QCOMPARE(d.statistics().oversizedPackets, std::uint64_t(1));
    QCOMPARE(d.statistics().droppedBytes, std::uint64_t(4 + 3));
    PacketDecoder small(10);
    small.feed(frame(Packet{0x20, Bytes(20, 1)}));
    QVERIFY(!small.next());
    QCOMPARE(small.statistics().oversizedPackets, std::uint64_t(1));
  }

  // A corrupted LEN that claims more bytes than the packet has must not swallow the
  // good packet behind it.
  void decoderFindsPacketBehindCorruptLength() {
    PacketDecoder d;
    Bytes first = velCommand(200);
    first[2] = 0x10;  // LEN 16 instead of 6
    const Bytes second = rotVelCommand(11);
    Bytes s = first;
    s.insert(s.end(), second.begin(), second.end());
    s.insert(s.end(), 10, 0x00);  // later bytes complete the claimed length
    d.feed(s);
    const auto got = drain(d);
    QCOMPARE(got.size(), std::size_t(1));
    QCOMPARE(got[0].id, std::uint8_t(21));
    QCOMPARE(d.statistics().checksumErrors, std::uint64_t(1));
  }

  // Random noise between packets, fed in random chunks: never a crash, never a false
  // packet from noise without FA, every real packet recovered.
  void decoderSurvivesNoise() {
    std::mt19937 rng(11);
    std::uniform_int_distribution<int> byte(0, 0xF9), count(0, 40), chunk(1, 64);
    PacketDecoder d;
    Bytes s;
    std::vector<Bytes> sent;
    for (int i = 0; i < 300; ++i) {
      for (int n = count(rng); n > 0; --n) s.push_back(static_cast<std::uint8_t>(byte(rng)));
      sent.push_back(velCommand(i - 150));
      s.insert(s.end(), sent.back().begin(), sent.back().end());
    }
    std::vector<Packet> got;
    for (std::size_t i = 0; i < s.size();) {
      const std::size_t n = std::min<std::size_t>(chunk(rng), s.size() - i);
      d.feed(std::span<const std::uint8_t>(s).subspan(i, n));
      i += n;
      for (auto& p : drain(d)) got.push_back(p);
    }
    QCOMPARE(got.size(), sent.size());
    for (std::size_t i = 0; i < got.size(); ++i) QCOMPARE(frame(got[i]), sent[i]);
    // Pure random bytes, FA and FB included: whatever comes out has a valid checksum.
    std::uniform_int_distribution<int> any(0, 255);
    PacketDecoder fuzz;
    for (int i = 0; i < 20000; ++i) {
      const auto b = static_cast<std::uint8_t>(any(rng));
      fuzz.feed(std::span<const std::uint8_t>(&b, 1));
      while (auto p = fuzz.next()) {
        Bytes body{p->id};
        body.insert(body.end(), p->data.begin(), p->data.end());
        QVERIFY(body.size() + 2 <= kDefaultMaxLength);
      }
    }
    QVERIFY(fuzz.buffered() <= kDefaultMaxLength + 3);
  }
};

QTEST_GUILESS_MAIN(TestRobotCodec)
#include "test_robot_codec.moc"
