// CAN frames over UDP on 127.0.0.1: the framing, filters, timestamps and corrupt datagrams; and
// the one clear error when SocketCAN is missing.

#include "hw/udp_transport.h"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstring>

#include "core/error.h"
#include "hw/socket_io.h"
#include "hw/socketcan_transport.h"
#include "hw/transport_factory.h"
#include "hw/udp_framing.h"

namespace rg::hw {
namespace {

CanFrame sample_frame() {
  CanFrame f;
  f.id = 0x21;
  f.flags = CanFrame::kFd | CanFrame::kBrs;
  f.len = 12;
  for (int i = 0; i < 12; ++i) f.data[i] = static_cast<std::uint8_t>(0xA0 + i);
  return f;
}

RxResult receive_within(Transport& t, RxFrame& rx, double timeout = 1.0) {
  const double end = monotonic_now() + timeout;
  for (;;) {
    const RxResult r = t.receive(rx);
    if (r != RxResult::kEmpty || monotonic_now() > end) return r;
    t.wait(0.01);
  }
}

TEST(UdpFraming, Crc16CcittCheckValue) {
  const char* s = "123456789";
  EXPECT_EQ(crc16_ccitt(reinterpret_cast<const std::uint8_t*>(s), 9), 0x29B1);
}

TEST(UdpFraming, ExactBytesAndRoundTrip) {
  CanFrame f;
  f.id = 0x123;
  f.len = 2;
  f.data[0] = 0xAB;
  f.data[1] = 0xCD;
  std::uint8_t buf[kUdpMaxDatagram];
  const std::size_t n = encode_udp_datagram(f, buf);
  ASSERT_EQ(n, 13u);
  const std::uint8_t head[] = {'r', 'g', 1, 0, 0x00, 0x00, 0x01, 0x23, 2, 0xAB, 0xCD};
  EXPECT_EQ(std::memcmp(buf, head, sizeof(head)), 0);
  const std::uint16_t crc = crc16_ccitt(buf, 11);
  EXPECT_EQ(buf[11], crc >> 8);
  EXPECT_EQ(buf[12], crc & 0xFF);
  CanFrame back;
  ASSERT_EQ(parse_udp_datagram(buf, n, back), UdpParseResult::kOk);
  EXPECT_EQ(back.id, f.id);
  EXPECT_EQ(back.len, 2);
  EXPECT_EQ(back.data[1], 0xCD);
}

TEST(UdpFraming, EveryCorruptionIsRejected) {
  std::uint8_t buf[kUdpMaxDatagram];
  const std::size_t n = encode_udp_datagram(sample_frame(), buf);
  CanFrame out;
  // any single flipped bit breaks a field check or the CRC
  for (std::size_t byte = 0; byte < n; ++byte) {
    for (int bit = 0; bit < 8; ++bit) {
      std::uint8_t bad[kUdpMaxDatagram];
      std::memcpy(bad, buf, n);
      bad[byte] ^= static_cast<std::uint8_t>(1 << bit);
      EXPECT_NE(parse_udp_datagram(bad, n, out), UdpParseResult::kOk) << byte << ":" << bit;
    }
  }
  EXPECT_EQ(parse_udp_datagram(buf, n - 1, out), UdpParseResult::kBadLength);
  EXPECT_EQ(parse_udp_datagram(buf, 5, out), UdpParseResult::kTooShort);
  // a classic frame cannot carry 12 bytes, an 11-bit id cannot be 0x800
  CanFrame classic = sample_frame();
  classic.flags = 0;
  std::size_t m = encode_udp_datagram(classic, buf);
  EXPECT_EQ(parse_udp_datagram(buf, m, out), UdpParseResult::kBadLength);
  CanFrame wide = sample_frame();
  wide.id = 0x800;
  m = encode_udp_datagram(wide, buf);
  EXPECT_EQ(parse_udp_datagram(buf, m, out), UdpParseResult::kBadId);
}

TEST(UdpTransport, LoopbackCarriesFramesBothWaysWithTimestamps) {
  UdpTransport robot("127.0.0.1", 0, UdpTransport::Role::kBind);
  UdpTransport controller("127.0.0.1", robot.local_port(), UdpTransport::Role::kConnect);
  const double before = monotonic_now();
  ASSERT_EQ(controller.send(sample_frame()), Status::kOk);
  RxFrame rx;
  ASSERT_EQ(receive_within(robot, rx), RxResult::kFrame);
  EXPECT_EQ(rx.frame.id, 0x21u);
  EXPECT_EQ(rx.frame.len, 12);
  EXPECT_EQ(rx.frame.data[11], 0xAB);
  EXPECT_TRUE(rx.frame.fd());
  // the kernel stamp, on the monotonic clock, between send and now
  EXPECT_GE(rx.stamp, before - 1e-3);
  EXPECT_LE(rx.stamp, monotonic_now() + 1e-6);
  // the robot side answers whoever spoke last
  CanFrame reply;
  reply.id = 0;
  reply.len = 6;
  ASSERT_EQ(robot.send(reply), Status::kOk);
  ASSERT_EQ(receive_within(controller, rx), RxResult::kFrame);
  EXPECT_EQ(rx.frame.id, 0u);
  EXPECT_EQ(robot.receive(rx), RxResult::kEmpty);
}

TEST(UdpTransport, FilterDropsOtherIds) {
  UdpTransport robot("127.0.0.1", 0, UdpTransport::Role::kBind);
  UdpTransport controller("127.0.0.1", robot.local_port(), UdpTransport::Role::kConnect);
  robot.set_filter({0x21});
  CanFrame other = sample_frame();
  other.id = 0x22;
  ASSERT_EQ(controller.send(other), Status::kOk);
  ASSERT_EQ(controller.send(sample_frame()), Status::kOk);
  RxFrame rx;
  ASSERT_EQ(receive_within(robot, rx), RxResult::kFrame);
  EXPECT_EQ(rx.frame.id, 0x21u);
  EXPECT_EQ(robot.stats().filtered, 1u);
}

TEST(UdpTransport, CorruptDatagramIsRejectedAndCounted) {
  UdpTransport robot("127.0.0.1", 0, UdpTransport::Role::kBind);
  const int raw = socket(AF_INET, SOCK_DGRAM, 0);
  ASSERT_GE(raw, 0);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(static_cast<std::uint16_t>(robot.local_port()));
  inet_pton(AF_INET, "127.0.0.1", &to.sin_addr);
  std::uint8_t buf[kUdpMaxDatagram];
  const std::size_t n = encode_udp_datagram(sample_frame(), buf);
  buf[12] ^= 0x40;  // a data bit: only the CRC notices
  ASSERT_EQ(sendto(raw, buf, n, 0, reinterpret_cast<sockaddr*>(&to), sizeof(to)),
            static_cast<ssize_t>(n));
  const char junk[] = "hello";
  sendto(raw, junk, sizeof(junk), 0, reinterpret_cast<sockaddr*>(&to), sizeof(to));
  buf[12] ^= 0x40;
  sendto(raw, buf, n, 0, reinterpret_cast<sockaddr*>(&to), sizeof(to));
  close(raw);
  RxFrame rx;
  ASSERT_EQ(receive_within(robot, rx), RxResult::kFrame);  // only the intact one
  EXPECT_EQ(robot.stats().rejected, 2u);
  EXPECT_EQ(robot.stats().received, 1u);
}

TEST(UdpTransport, DeadPeerIsAnError) {
  int port = 0;
  {
    UdpTransport gone("127.0.0.1", 0, UdpTransport::Role::kBind);
    port = gone.local_port();
  }
  UdpTransport controller("127.0.0.1", port, UdpTransport::Role::kConnect);
  ASSERT_EQ(controller.send(sample_frame()), Status::kOk);  // the ICMP error comes back later
  RxFrame rx;
  ASSERT_EQ(receive_within(controller, rx), RxResult::kError);
  EXPECT_NE(controller.error().find("refused"), std::string::npos) << controller.error();
}

TEST(TransportFactory, BadSpecsNameTheOptionAndTheFix) {
  auto message = [](const std::string& transport, const std::string& iface) {
    try {
      open_transport(transport, iface, BusSide::kController);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message("", "").find("--iface can0"), std::string::npos);
  EXPECT_NE(message("tcp:1.2.3.4:5", "").find("udp:HOST:PORT"), std::string::npos);
  EXPECT_NE(message("udp:127.0.0.1:99999", "").find("1..65535"), std::string::npos);
  EXPECT_NE(message("udp:127.0.0.1:5000", "can0").find("choose one"), std::string::npos);
  // a host name only when asked for (udp+resolve:), never through a resolver by default
  const std::string named = message("udp:localhost:5000", "");
  EXPECT_NE(named.find("'localhost' is not a numeric IPv4 address"), std::string::npos) << named;
  EXPECT_NE(named.find("udp+resolve:localhost:5000"), std::string::npos) << named;
  EXPECT_EQ(named.find('\n'), std::string::npos);
  EXPECT_NE(message("udp:127.1:5000", "").find("numeric IPv4"), std::string::npos);
  EXPECT_EQ(message("udp+resolve:localhost:5000", ""), "");  // resolved (/etc/hosts), connected
}

TEST(TransportFactory, TheBoardGetsItsOwnBusOnlyWhenOneIsNamed) {
  const std::string arm = "udp:127.0.0.1:5000";
  EXPECT_EQ(open_buses({arm, "", "", ""}, BusSide::kController).board, nullptr);
  // the arm's bus spelled again is that bus, not a second socket on it
  EXPECT_EQ(open_buses({arm, "", arm, ""}, BusSide::kController).board, nullptr);
  const OpenBuses two = open_buses({arm, "", "udp:127.0.0.1:5001", ""}, BusSide::kController);
  ASSERT_NE(two.board, nullptr);
  EXPECT_EQ(two.arm->name(), arm);
  EXPECT_EQ(two.board->name(), "udp:127.0.0.1:5001");
  auto message = [&](const BusOptions& o) {
    try {
      open_buses(o, BusSide::kController);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message({arm, "", "tcp:1.2.3.4:5", ""}).find("--board-transport 'tcp:1.2.3.4:5'"),
            std::string::npos);
  EXPECT_NE(message({arm, "", "udp:127.0.0.1:5001", "can1"})
                .find("--board-transport and --board-iface both given"),
            std::string::npos);
  // a SocketCAN board bus must be an FD interface: named in the error (no such interface here)
  EXPECT_NE(message({arm, "", "", "rgcan8"}).find("rgcan8"), std::string::npos);
}

TEST(SocketCanTransport, MissingCanIsOneClearError) {
  // this machine's kernel has no AF_CAN; where it has, the interface name is still made up
  try {
    SocketCanTransport t("rgcan9", true);
    FAIL() << "opened a CAN interface that should not exist";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("rgcan9: ", 0), 0u) << m;
    EXPECT_NE(m.find("ip link set rgcan9 up type can bitrate 1000000"), std::string::npos) << m;
    EXPECT_NE(m.find("--transport udp:HOST:PORT"), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos);
  }
}

}  // namespace
}  // namespace rg::hw
