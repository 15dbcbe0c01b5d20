// SCIP 2.0 codec golden tests: every reply below is a hand-built byte string (values, encodings
// and sums worked out by hand from the specification's rules, not produced by the codec under
// test), plus one reply recorded from a real URG-04LX-UG01 (VV).
#include <gtest/gtest.h>

#include <string>

#include "hw/scip/scip_codec.hpp"

namespace mwf::scip {
namespace {

TEST(ScipCodecGolden, Encodings) {
  // 2 characters: 1234 = 19 * 64 + 18 -> 0x30 + 19 = 'C', 0x30 + 18 = 'B'.
  EXPECT_EQ(Decode("CB"), 1234u);
  EXPECT_EQ(Encode(1234, 2), "CB");
  EXPECT_EQ(Decode("oo"), 4095u);
  // 3 characters: 5432 = 1 * 4096 + 20 * 64 + 56 -> '1' 'D' 'h'.
  EXPECT_EQ(Decode("1Dh"), 5432u);
  EXPECT_EQ(Encode(5432, 3), "1Dh");
  EXPECT_EQ(Decode("ooo"), 262143u);
  EXPECT_EQ(Decode("000"), 0u);
  // 4 characters: 16000000 = 61 * 262144 + 2 * 4096 + 16 * 64 + 0 -> 'm' '2' '@' '0'.
  EXPECT_EQ(Decode("m2@0"), 16000000u);
  EXPECT_EQ(Encode(16000000, 4), "m2@0");
  EXPECT_EQ(Decode("oooo"), 16777215u);
  EXPECT_EQ(Encode(16777215, 4), "oooo");
  EXPECT_FALSE(Encode(16777216, 4));
  EXPECT_FALSE(Decode("/00"));  // 0x2f is below the code range
  EXPECT_FALSE(Decode("00000"));
}

TEST(ScipCodecGolden, ChecksumOfStatusAndInfoLines) {
  EXPECT_EQ(Checksum("00"), 'P');
  EXPECT_EQ(Checksum("99"), 'b');
  EXPECT_EQ(Checksum("0E"), 'e');
  EXPECT_EQ(Checksum("04"), 'T');
  // Info lines: the sum covers the text before ';' (real sensor: "VEND:Hokuyo Automatic Co.,Ltd.;[").
  EXPECT_EQ(Checksum("VEND:Hokuyo Automatic Co.,Ltd."), '[');
  EXPECT_EQ(Checksum("PROT:SCIP 2.0"), 'N');
}

TEST(ScipCodecGolden, RealSensorVersionReply) {
  const std::string vv =
      "VV\n00P\n"
      "VEND:Hokuyo Automatic Co.,Ltd.;[\n"
      "PROD:SOKUIKI Sensor URG-04LX-UG01(Simple-URG);[\n"
      "FIRM:3.4.03(17/Dec./2012);T\n"
      "PROT:SCIP 2.0;N\n"
      "SERI:H1510998;V\n"
      "\n";
  std::string err;
  const auto r = ParseResponse(vv, &err);
  ASSERT_TRUE(r) << err;
  EXPECT_EQ(r->status, "00");
  ASSERT_EQ(r->data.size(), 5u);
  EXPECT_EQ(r->data[2], "FIRM:3.4.03(17/Dec./2012);");
  // Our framing of the same lines gives the same bytes.
  EXPECT_EQ(FormatResponse("VV", "00",
                           {"VEND:Hokuyo Automatic Co.,Ltd.;", "PROD:SOKUIKI Sensor URG-04LX-UG01(Simple-URG);",
                            "FIRM:3.4.03(17/Dec./2012);", "PROT:SCIP 2.0;", "SERI:H1510998;"}),
            vv);
  std::string bad = vv;
  bad[bad.find(";T") + 1] = 'U';  // FIRM line's sum
  EXPECT_FALSE(ParseResponse(bad, &err));
  EXPECT_NE(err.find("checksum"), std::string::npos) << err;
}

// GD steps 0..21, cluster 1: 22 distances = 66 characters, so the 22nd value ("0G9") is split:
// "0" ends the first 64-character line, "G9" starts the second.
const std::string kGdSplit =
    "GD0000002101\n00P\n"
    "ooool\n"
    "0CB1Dh>YP00G001000ooo0?X0@=0@b0AG0Al0BQ0C60C[0D@0De0EJ0Eo0FT0G90m\n"
    "G^U\n"
    "\n";

TEST(ScipCodecGolden, DataSplitAcrossLinesMidValue) {
  std::string err;
  const auto r = ParseResponse(kGdSplit, &err);
  ASSERT_TRUE(r) << err;
  ASSERT_EQ(r->data.size(), 3u);
  EXPECT_EQ(r->data[1].size(), 64u);
  const auto s = DecodeScan(*r, &err);
  ASSERT_TRUE(s) << err;
  EXPECT_EQ(s->timestamp_ms, 16777215u);
  const std::vector<std::uint32_t> want{1234, 5432, 60000, 23,   1,    0,    262143, 1000, 1037, 1074, 1111,
                                        1148, 1185, 1222,  1259, 1296, 1333, 1370,   1407, 1444, 1481, 1518};
  EXPECT_EQ(s->ranges_mm, want);
  EXPECT_TRUE(s->intensities.empty());
  // The encoder cuts the same 64-character lines.
  ScanData d;
  d.timestamp_ms = 16777215;
  d.ranges_mm = want;
  EXPECT_EQ(FormatResponse("GD0000002101", "00", EncodeScan(d)), kGdSplit);
}

TEST(ScipCodecGolden, ChecksumFailuresAreDetected) {
  std::string err;
  // Data line sum wrong ('m' -> 'n').
  std::string bad = kGdSplit;
  bad[bad.find("0m\n") + 1] = 'n';
  EXPECT_FALSE(ParseResponse(bad, &err));
  EXPECT_NE(err.find("checksum"), std::string::npos) << err;
  // A data character changed, sum left: the sum no longer matches.
  bad = kGdSplit;
  bad[bad.find("0CB1Dh")] = '1';
  EXPECT_FALSE(ParseResponse(bad, &err));
  // Time stamp line sum wrong.
  bad = kGdSplit;
  bad[bad.find("ooool") + 4] = 'k';
  EXPECT_FALSE(ParseResponse(bad, &err));
  // Status line sum wrong.
  EXPECT_FALSE(ParseResponse("GD0000002101\n00Q\n\n", &err));
  EXPECT_NE(err.find("status"), std::string::npos) << err;
  // Missing final LF of a line.
  EXPECT_FALSE(ParseResponse("GD0000002101\n00P", &err));
}

TEST(ScipCodecGolden, EveryStatusCodeTheCodecKnows) {
  std::string err;
  // Status-only replies as the sensor sends them.
  const auto e = ParseResponse("XY\n0Ee\n\n", &err);
  ASSERT_TRUE(e) << err;
  EXPECT_EQ(e->status, "0E");
  EXPECT_STREQ(StatusMeaning("XY", "0E"), "undefined command");
  const auto c = ParseResponse("MD00001\n0Cc\n\n", &err);
  ASSERT_TRUE(c) << err;
  EXPECT_EQ(c->status, "0C");
  const auto d = DecodeScan(*ParseResponse("GD0000200001\n04T\n\n", &err), &err);
  EXPECT_FALSE(d);
  EXPECT_NE(err.find("04"), std::string::npos) << err;

  for (const char* cmd : {"MD", "ME", "GD", "GE", "BM", "TM0", "VV", "PP", "II", "QT", "RS"}) {
    EXPECT_NE(StatusMeaning(cmd, "00"), nullptr) << cmd;
  }
  for (const char* st : {"01", "02", "03", "04", "05", "06", "07", "99", "98", "21", "49", "50", "97"}) {
    EXPECT_NE(StatusMeaning("MD", st), nullptr) << st;
    EXPECT_NE(StatusMeaning("ME", st), nullptr) << st;
  }
  EXPECT_NE(StatusMeaning("GD", "10"), nullptr);
  EXPECT_EQ(StatusMeaning("GD", "99"), nullptr);  // single scans answer 00
  EXPECT_EQ(StatusMeaning("GD", "06"), nullptr);  // no scan interval field
  EXPECT_NE(StatusMeaning("BM", "02"), nullptr);
  for (const char* st : {"01", "02", "03", "04"}) EXPECT_NE(StatusMeaning("TM1", st), nullptr) << st;
  EXPECT_EQ(StatusMeaning("TM1", "05"), nullptr);
  EXPECT_NE(StatusMeaning("ZZ", "0C"), nullptr);
  EXPECT_EQ(StatusMeaning("VV", "42"), nullptr);
}

TEST(ScipCodecGolden, MeBlockDecodesRangesAndIntensities) {
  // ME steps 0..2, cluster 1, 1 scan, remaining 01; pairs (1234, 5432), (23, 0), (60000, 262143).
  const std::string me =
      "ME0000000201001\n99b\n"
      "00?Xg\n"
      "0CB1Dh00G000>YPooom\n"
      "\n";
  std::string err;
  const auto r = ParseResponse(me, &err);
  ASSERT_TRUE(r) << err;
  const auto s = DecodeScan(*r, &err);
  ASSERT_TRUE(s) << err;
  EXPECT_EQ(s->timestamp_ms, 1000u);
  EXPECT_EQ(s->ranges_mm, (std::vector<std::uint32_t>{1234, 23, 60000}));
  EXPECT_EQ(s->intensities, (std::vector<std::uint32_t>{5432, 0, 262143}));
  EXPECT_EQ(FormatResponse("ME0000000201001", "99", EncodeScan(*s)), me);
  // A distance without its intensity: 3 characters are not a whole pair.
  const std::string odd = "ME0000000001001\n99b\n00?Xg\n0CBe\n\n";
  const auto ro = ParseResponse(odd, &err);
  ASSERT_TRUE(ro) << err;
  EXPECT_FALSE(DecodeScan(*ro, &err));
  // The command itself.
  MeasureCommand m;
  m.continuous = true;
  m.intensity = true;
  m.end_step = 2;
  m.num_scans = 1;
  EXPECT_EQ(FormatCommand(m), "ME0000000201001\n");
  const auto back = ParseMeasureCommand("ME0000000201001", &err);
  ASSERT_TRUE(back) << err;
  EXPECT_TRUE(back->intensity);
  EXPECT_TRUE(back->continuous);
  const auto ge = ParseMeasureCommand("GE0000108001", &err);
  ASSERT_TRUE(ge) << err;
  EXPECT_TRUE(ge->intensity);
  EXPECT_FALSE(ge->continuous);
}

TEST(ScipCodecGolden, Tm1TimeStampAcrossThe24BitWrap) {
  std::string err;
  const auto before = ParseResponse("TM1\n00P\nooojg\n\n", &err);
  ASSERT_TRUE(before) << err;
  const auto after = ParseResponse("TM1\n00P\n00033\n\n", &err);
  ASSERT_TRUE(after) << err;
  ASSERT_EQ(before->data.size(), 1u);
  const auto a = Decode(before->data[0]), b = Decode(after->data[0]);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(*a, 16777210u);
  EXPECT_EQ(*b, 3u);
  EXPECT_EQ(StampDelta(*a, *b), 9u);  // 16777210 -> 2^24 - 1 -> 0 -> 3
  EXPECT_EQ(StampDelta(*b, *a), 16777207u);
  EXPECT_EQ(StampDelta(5, 5), 0u);
}

}  // namespace
}  // namespace mwf::scip
