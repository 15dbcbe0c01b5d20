// SCIP 2.0 codec tests (values from the specification's encoding examples), UTM-30LX conversions and
// the emulator, directly and over TCP on 127.0.0.1.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cctype>
#include <chrono>
#include <cmath>
#include <thread>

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

TEST(ScipEmulator, EndlessMeStreamHonoursTheScanInterval) {
  ScipEmulator emu([] { return SimScan(); });
  emu.Start(0);
  ScipTcpClient client("127.0.0.1", emu.port(), 2000);
  // Interval 1: every 2nd scan, i.e. one block per 50 ms at 2400 rpm, stamped by the 24-bit clock.
  EXPECT_EQ(client.Command("ME0000108001100").status, "00");
  std::vector<std::uint32_t> stamps;
  std::string err;
  for (int i = 0; i < 6; ++i) {
    const Response r = client.ReadResponse();
    EXPECT_EQ(r.status, "99");
    EXPECT_EQ(r.echo, "ME0000108001100");
    const auto d = DecodeScan(r, &err);
    ASSERT_TRUE(d) << err;
    EXPECT_EQ(d->intensities.size(), 1081u);
    stamps.push_back(d->timestamp_ms);
  }
  // The first block may be late; a loaded machine (ctest -j2 on 2 cores) may pace slower, never faster.
  const double mean = StampDelta(stamps[1], stamps.back()) / 4.0;
  EXPECT_GT(mean, 40.0);   // every 2nd scan (50 ms), not every scan (25 ms)
  EXPECT_LT(mean, 250.0);  // still streaming
  emu.Stop();  // ends the stream (a QT here could race the next block)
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

// The value of info line `key` ("FIRM") in a VV/PP/II reply, without the ';'.
std::string Info(const Response& r, const std::string& key) {
  for (const std::string& l : r.data) {
    if (l.rfind(key + ":", 0) == 0 && l.back() == ';') return l.substr(key.size() + 1, l.size() - key.size() - 2);
  }
  return "";
}

TEST(ScipEmulator, InfoRepliesFollowTheSpecification) {
  ScipEmulator emu([] { return SimScan(); });
  std::string err;
  const auto vv = ParseResponse(emu.Respond("VV"), &err);  // every line's own sum checked
  ASSERT_TRUE(vv) << err;
  ASSERT_EQ(vv->data.size(), 5u);
  const char* keys[] = {"VEND", "PROD", "FIRM", "PROT", "SERI"};
  for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(vv->data[i].rfind(std::string(keys[i]) + ":", 0), 0u) << vv->data[i];
  const std::string firm = Info(*vv, "FIRM");
  ASSERT_FALSE(firm.empty());
  EXPECT_TRUE(std::isdigit(static_cast<unsigned char>(firm[0]))) << firm;  // a version number first
  EXPECT_EQ(Info(*vv, "PROT"), "SCIP 2.0");
  const auto ii = ParseResponse(emu.Respond("II"), &err);
  ASSERT_TRUE(ii) << err;
  ASSERT_EQ(ii->data.size(), 7u);
  const char* ii_keys[] = {"MODL", "LASR", "SCSP", "MESM", "SBPS", "TIME", "STAT"};
  for (std::size_t i = 0; i < 7; ++i) EXPECT_EQ(ii->data[i].rfind(std::string(ii_keys[i]) + ":", 0), 0u) << ii->data[i];
  emu.SetTimeStamp(0xabcdef);
  const std::string time = Info(*ParseResponse(emu.Respond("II"), &err), "TIME");
  ASSERT_EQ(time.size(), 6u);
  const unsigned long t = std::stoul(time, nullptr, 16);
  EXPECT_GE(t, 0xabcdefu);
  EXPECT_LT(t, 0xabcdefu + 1000u);
}

TEST(ScipEmulator, StatusCodesOfTheSpecification) {
  ScipEmulator emu([] { return SimScan(); });
  std::string err;
  auto status = [&](const std::string& cmd) {
    const auto r = ParseResponse(emu.Respond(cmd), &err);
    return r ? r->status : "parse error: " + err;
  };
  EXPECT_EQ(status("MD00x0108001000"), "01");
  EXPECT_EQ(status("MD0000108x01000"), "02");
  EXPECT_EQ(status("MD000010800x000"), "03");
  EXPECT_EQ(status("MD0000200001000"), "04");
  EXPECT_EQ(status("MD0100005001000"), "05");
  EXPECT_EQ(status("MD000010800100x"), "07");
  EXPECT_EQ(status("MD00001080010x0"), "07");
  EXPECT_EQ(status("MD0000108001x00"), "06");
  EXPECT_EQ(status("MD00001080"), "0C");
  EXPECT_EQ(status("GE0000108001"), "10");  // laser off
  EXPECT_EQ(status("HELLO"), "0E");
  EXPECT_EQ(status("BM"), "00");
  EXPECT_EQ(status("BM"), "02");
  // TM: 04 before adjust mode, 02 twice on, 03 twice off, 01 bad control code.
  EXPECT_EQ(status("TM1"), "04");
  EXPECT_EQ(status("TM0"), "00");
  EXPECT_EQ(status("TM0"), "02");
  EXPECT_EQ(status("TM1"), "00");
  EXPECT_EQ(status("TM2"), "00");
  EXPECT_EQ(status("TM2"), "03");
  EXPECT_EQ(status("TM3"), "01");
}

TEST(ScipEmulator, Tm1TimeStampRunsAndWrapsAt24Bits) {
  ScipEmulator emu([] { return SimScan(); });
  std::string err;
  ASSERT_EQ(ParseResponse(emu.Respond("TM0"), &err)->status, "00");
  auto tm1 = [&] {
    const auto r = ParseResponse(emu.Respond("TM1"), &err);
    EXPECT_TRUE(r && r->status == "00" && r->data.size() == 1u && r->data[0].size() == 4u) << err;
    return r && !r->data.empty() ? Decode(r->data[0]).value_or(0) : 0u;
  };
  emu.SetTimeStamp((1u << 24) - 15);
  const std::uint32_t a = tm1();
  std::this_thread::sleep_for(std::chrono::milliseconds(40));
  const std::uint32_t b = tm1();
  EXPECT_GE(a, (1u << 24) - 15);
  EXPECT_LT(b, 1000u);  // wrapped
  EXPECT_GE(StampDelta(a, b), 40u);
  EXPECT_LT(StampDelta(a, b), 1000u);
  // Scans carry the same clock.
  ASSERT_EQ(ParseResponse(emu.Respond("TM2"), &err)->status, "00");
  emu.Respond("BM");
  const auto scan = DecodeScan(*ParseResponse(emu.Respond("GD0000108001"), &err), &err);
  ASSERT_TRUE(scan) << err;
  EXPECT_LT(StampDelta(b, scan->timestamp_ms), 1000u);
}

TEST(ScipClient, VersionIntensitiesAndTimeStampsFromTheEmulator) {
  ScipEmulator emu([] {
    LaserScan s = SimScan();
    s.intensities.assign(s.ranges.size(), 0.0f);
    s.intensities[540] = 4321.0f;
    return s;
  });
  emu.Start(0);
  ScipTcpClient client("127.0.0.1", emu.port(), 2000);
  // VV: the firmware version.
  const Response vv = client.Command("VV");
  EXPECT_EQ(vv.status, "00");
  const std::string firm = Info(vv, "FIRM");
  EXPECT_EQ(firm.substr(0, 6), "1.0.0(") << firm;
  // ME, one scan: acknowledgement, then a "99" block with distance/intensity pairs.
  const Response ack = client.Command("ME0000108001001");
  EXPECT_EQ(ack.status, "00");
  const Response me = client.ReadResponse();
  EXPECT_EQ(me.status, "99");
  EXPECT_EQ(me.echo, "ME0000108001000");
  std::string err;
  const auto data = DecodeScan(me, &err);
  ASSERT_TRUE(data) << err;
  ASSERT_EQ(data->ranges_mm.size(), 1081u);
  ASSERT_EQ(data->intensities.size(), 1081u);
  EXPECT_EQ(data->ranges_mm[540], ScipFromScan(SimScan(), MeasureCommand{}, 0).ranges_mm[540]);
  EXPECT_EQ(data->intensities[540], 4321u);
  EXPECT_EQ(data->intensities[541], 0u);
  const LaserScan scan = ScanFromScip(*data, *ParseMeasureCommand("ME0000108001001", &err), 0.0);
  ASSERT_EQ(scan.intensities.size(), 1081u);
  EXPECT_FLOAT_EQ(scan.intensities[540], 4321.0f);
  // TM0, TM1 twice: the time stamps increase with wall time; TM2.
  EXPECT_EQ(client.Command("TM0").status, "00");
  const Response t1 = client.Command("TM1");
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  const Response t2 = client.Command("TM1");
  EXPECT_EQ(client.Command("TM2").status, "00");
  ASSERT_EQ(t1.data.size(), 1u);
  ASSERT_EQ(t2.data.size(), 1u);
  const std::uint32_t a = Decode(t1.data[0]).value_or(0), b = Decode(t2.data[0]).value_or(0);
  EXPECT_GE(StampDelta(a, b), 30u);
  EXPECT_LT(StampDelta(a, b), 2000u);
  emu.Stop();
}

}  // namespace
}  // namespace mwf::scip
