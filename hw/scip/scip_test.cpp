// SCIP 2.0 codec tests (values from the specification's encoding examples), UTM-30LX conversions and
// the emulator, directly and over TCP on 127.0.0.1.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cmath>

#include "hw/scip/scip_client.hpp"
#include "hw/scip/scip_codec.hpp"
#include "hw/scip/scip_emulator.hpp"
#include "hw/scip/utm30lx.hpp"

namespace mwf::scip {
namespace {

TEST(ScipEncoding, SpecificationExamples) {
  EXPECT_EQ(Encode(1234, 2), "CB");
  EXPECT_EQ(Decode("CB"), 1234u);
  EXPECT_EQ(Encode(5432, 3), "1Dh");
  EXPECT_EQ(Decode("1Dh"), 5432u);
  EXPECT_EQ(Encode(16000000, 4), "m2@0");
  EXPECT_EQ(Decode("m2@0"), 16000000u);
  EXPECT_EQ(Encode(0, 3), "000");
  EXPECT_EQ(Encode(4095, 2), "oo");
  EXPECT_FALSE(Encode(4096, 2).has_value());
  EXPECT_FALSE(Encode(262144, 3).has_value());
  EXPECT_FALSE(Decode("0p").has_value());  // 'p' is beyond 0x6f
  EXPECT_FALSE(Decode("").has_value());
  for (std::uint32_t v : {0u, 1u, 63u, 64u, 30000u, 60000u, 262143u}) EXPECT_EQ(Decode(*Encode(v, 3)), v);
}

TEST(ScipChecksum, StatusLines) {
  EXPECT_EQ(Checksum("00"), 'P');  // "00P": command accepted
  EXPECT_EQ(Checksum("99"), 'b');  // "99b": measurement data follow
  EXPECT_EQ(Checksum(""), '0');
}

TEST(ScipCommands, FormatAndParse) {
  MeasureCommand gd;
  EXPECT_EQ(FormatCommand(gd), "GD0000108001\n");
  MeasureCommand md;
  md.continuous = true;
  md.start_step = 44;
  md.end_step = 725;
  md.cluster = 2;
  md.skip = 1;
  md.num_scans = 5;
  md.tag = "abc";
  EXPECT_EQ(FormatCommand(md), "MD0044072502105;abc\n");
  std::string err;
  const auto back = ParseMeasureCommand("MD0044072502105;abc", &err);
  ASSERT_TRUE(back) << err;
  EXPECT_EQ(back->start_step, 44);
  EXPECT_EQ(back->end_step, 725);
  EXPECT_EQ(back->cluster, 2);
  EXPECT_EQ(back->skip, 1);
  EXPECT_EQ(back->num_scans, 5);
  EXPECT_EQ(back->tag, "abc");
  EXPECT_FALSE(ParseMeasureCommand("GD00001080", &err));
  EXPECT_FALSE(ParseMeasureCommand("GD1080000001", &err));  // end before start
  EXPECT_FALSE(ParseMeasureCommand("XX0000108001", &err));
  md.end_step = 10000;
  EXPECT_FALSE(FormatCommand(md));
}

TEST(ScipFraming, ResponseRoundTripAndChecksumErrors) {
  ScanData d;
  d.timestamp_ms = 123456;
  for (std::uint32_t i = 0; i < 100; ++i) d.ranges_mm.push_back(20 + 577 * i % 60000);
  const std::vector<std::string> lines = EncodeScan(d);
  ASSERT_EQ(lines.size(), 1u + 5u);  // stamp + 300 characters in lines of 64
  EXPECT_EQ(lines[1].size(), 64u);
  EXPECT_EQ(lines[5].size(), 300u - 4 * 64);
  const std::string block = FormatResponse("GD0000009901", "00", lines);
  EXPECT_EQ(block.substr(0, 17), "GD0000009901\n00P\n");
  EXPECT_EQ(block.substr(block.size() - 2), "\n\n");
  std::string err;
  const auto r = ParseResponse(block, &err);
  ASSERT_TRUE(r) << err;
  EXPECT_EQ(r->echo, "GD0000009901");
  const auto back = DecodeScan(*r, &err);
  ASSERT_TRUE(back) << err;
  EXPECT_EQ(back->timestamp_ms, 123456u);
  EXPECT_EQ(back->ranges_mm, d.ranges_mm);
  std::string bad = block;
  bad[30] = bad[30] == '0' ? '1' : '0';
  EXPECT_FALSE(ParseResponse(bad, &err));
  EXPECT_NE(err.find("checksum"), std::string::npos) << err;
  EXPECT_FALSE(ParseResponse("GD0000108001\n", &err));
}

LaserScan SimScan() {
  LaserScan s;
  s.angle_min = -135.0 * M_PI / 180.0;
  s.angle_increment = 0.25 * M_PI / 180.0;
  s.angle_max = s.angle_min + 1080 * s.angle_increment;
  s.range_min = 0.1;
  s.range_max = 30.0;
  for (int i = 0; i < 1081; ++i) s.ranges.push_back(i % 50 == 0 ? NAN : 0.5f + 0.0123f * static_cast<float>(i));
  return s;
}

TEST(Utm30lx, ScanConversions) {
  const LaserScan s = SimScan();
  MeasureCommand cmd;  // all 1081 steps
  const ScanData d = ScipFromScan(s, cmd, 77);
  ASSERT_EQ(d.ranges_mm.size(), 1081u);
  EXPECT_EQ(d.ranges_mm[0], 1u);  // no-return: error code
  EXPECT_EQ(d.ranges_mm[1], static_cast<std::uint32_t>(std::lround((0.5f + 0.0123f) * 1000.0)));
  const LaserScan back = ScanFromScip(d, cmd, 2.5);
  EXPECT_NEAR(back.angle_min, s.angle_min, 1e-12);
  EXPECT_NEAR(back.angle_increment, s.angle_increment, 1e-12);
  EXPECT_FALSE(back.IsValid(0));
  EXPECT_NEAR(back.ranges[540], s.ranges[540], 0.0005);
  EXPECT_FALSE(CheckScanConsistency(back).has_value());
  // Clustering by 3: the minimum of each group, centred angles.
  cmd.cluster = 3;
  cmd.start_step = 0;
  cmd.end_step = 8;
  const ScanData c = ScipFromScan(s, cmd, 0);
  ASSERT_EQ(c.ranges_mm.size(), 3u);
  EXPECT_EQ(c.ranges_mm[0], d.ranges_mm[1]);
  EXPECT_EQ(c.ranges_mm[1], d.ranges_mm[3]);
  EXPECT_NEAR(ScanFromScip(c, cmd, 0).angle_min, s.angle_min + s.angle_increment, 1e-12);
}

TEST(ScipEmulator, RespondsLikeTheSensor) {
  ScipEmulator emu([] { return SimScan(); });
  std::string err;
  auto pp = ParseResponse(emu.Respond("PP"), &err);
  ASSERT_TRUE(pp) << err;
  EXPECT_EQ(pp->status, "00");
  ASSERT_EQ(pp->data.size(), 8u);
  EXPECT_EQ(pp->data[0], "MODL:UTM-30LX;");
  EXPECT_EQ(pp->data[6], "AFRT:540;");
  EXPECT_EQ(ParseResponse(emu.Respond("GD0000108001"), &err)->status, "10");  // laser off
  EXPECT_EQ(emu.Respond("BM"), "BM\n00P\n\n");
  const auto gd = ParseResponse(emu.Respond("GD0000108001"), &err);
  ASSERT_TRUE(gd) << err;
  const auto scan = DecodeScan(*gd, &err);
  ASSERT_TRUE(scan) << err;
  EXPECT_EQ(scan->ranges_mm, ScipFromScan(SimScan(), MeasureCommand{}, 0).ranges_mm);
  EXPECT_EQ(ParseResponse(emu.Respond("GD0000200001"), &err)->status, "04");  // beyond AMAX
  EXPECT_EQ(ParseResponse(emu.Respond("XY"), &err)->status, "0E");
  // MD with 2 scans: acknowledgement, then two "99" blocks whose echo counts down.
  const std::string md = emu.Respond("MD0000108001002;t");
  std::vector<std::string> blocks;
  for (std::size_t pos = 0; pos < md.size();) {
    const std::size_t end = md.find("\n\n", pos);
    ASSERT_NE(end, std::string::npos);
    blocks.push_back(md.substr(pos, end + 2 - pos));
    pos = end + 2;
  }
  ASSERT_EQ(blocks.size(), 3u);
  EXPECT_EQ(blocks[0], "MD0000108001002;t\n00P\n\n");
  EXPECT_EQ(ParseResponse(blocks[1], &err)->echo, "MD0000108001001;t");
  EXPECT_EQ(ParseResponse(blocks[2], &err)->echo, "MD0000108001000;t");
  EXPECT_EQ(ParseResponse(blocks[2], &err)->status, "99");
}

// Reads from `fd` until `blocks` responses (each ending in a blank line) arrived or 5 s passed.
std::string ReadBlocks(int fd, int blocks) {
  std::string got;
  for (int waited = 0; waited < 5000;) {
    int n = 0;
    for (std::size_t p = got.find("\n\n"); p != std::string::npos; p = got.find("\n\n", p + 2)) ++n;
    if (n >= blocks) break;
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, 100) <= 0) {
      waited += 100;
      continue;
    }
    char buf[4096];
    const ssize_t r = ::recv(fd, buf, sizeof(buf), 0);
    if (r <= 0) break;
    got.append(buf, static_cast<std::size_t>(r));
  }
  return got;
}

TEST(ScipEmulator, ServesOverTcp) {
  ScipEmulator emu([] { return SimScan(); });
  emu.Start(0);
  ASSERT_GT(emu.port(), 0);
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(emu.port());
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)), 0);
  const std::string cmds = "BM\nGD0000108001\n";
  ASSERT_EQ(::send(fd, cmds.data(), cmds.size(), 0), static_cast<ssize_t>(cmds.size()));
  const std::string got = ReadBlocks(fd, 2);
  const std::size_t second = got.find("\n\n") + 2;
  std::string err;
  const auto gd = ParseResponse(got.substr(second), &err);
  ASSERT_TRUE(gd) << err << " in: " << got.substr(0, 80);
  const auto scan = DecodeScan(*gd, &err);
  ASSERT_TRUE(scan) << err;
  EXPECT_EQ(scan->ranges_mm.size(), 1081u);
  // Endless MD streams "99" scans until QT.
  const std::string md = "MD0000108001000\n";
  ::send(fd, md.data(), md.size(), 0);
  const std::string stream = ReadBlocks(fd, 4);
  EXPECT_NE(stream.find("MD0000108001000\n99b\n"), std::string::npos);
  ::send(fd, "QT\n", 3, 0);
  ::close(fd);
  emu.Stop();
}

TEST(ScipClient, GrabsScansFromTheEmulator) {
  int calls = 0;
  ScipEmulator emu([&] {
    LaserScan s = SimScan();
    s.ranges[540] = 1.0f + 0.5f * static_cast<float>(calls++);
    return s;
  });
  emu.Start(0);
  ScipTcpClient client("127.0.0.1", emu.port(), 2000);
  const SensorSpec spec = client.ReadSpec();
  EXPECT_EQ(spec.model, "UTM-30LX");
  EXPECT_EQ(spec.ares, 1440);
  EXPECT_EQ(spec.afrt, 540);
  EXPECT_EQ(spec.dmax_mm, 60000);
  const LaserScan a = client.GrabScan(MeasureCommand{}, 1.0, spec);
  const LaserScan b = client.GrabScan(MeasureCommand{}, 1.025, spec);
  ASSERT_EQ(a.size(), 1081u);
  EXPECT_FLOAT_EQ(a.ranges[540], 1.0f);
  EXPECT_FLOAT_EQ(b.ranges[540], 1.5f);
  EXPECT_DOUBLE_EQ(a.Angle(540), 0.0);
  EXPECT_EQ(client.Command("VV").status, "00");
  EXPECT_THROW(ScipTcpClient("127.0.0.1", 1, 100), std::runtime_error);  // nothing listens on port 1
  EXPECT_THROW(ScipTcpClient("localhost", emu.port(), 100), std::runtime_error);  // IPv4 literal only
}

}  // namespace
}  // namespace mwf::scip
