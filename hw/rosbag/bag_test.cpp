// Unit tests of the bag 2.0 writer and reader on self-made bags: round trips, chunking, bz2, ordering
// and clean errors on truncated, corrupt and foreign files.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

#include "hw/rosbag/bag_reader.hpp"
#include "hw/rosbag/bag_writer.hpp"
#include "hw/rosbag/record_io.hpp"
#ifdef MWF_HAVE_LZ4
#include <lz4frame.h>
#endif

namespace mwf::rosbag {
namespace {

namespace fs = std::filesystem;

// A per-process scratch folder, removed when the test program exits.
fs::path TempDir() {
  struct Scratch {
    fs::path dir = fs::temp_directory_path() / ("mwf_hw_bag_test_" + std::to_string(::getpid()));
    ~Scratch() {
      std::error_code ec;
      fs::remove_all(dir, ec);
    }
  };
  static const Scratch scratch;
  fs::create_directories(scratch.dir);
  return scratch.dir;
}

std::vector<std::uint8_t> ReadFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}
void WriteFile(const fs::path& p, const std::vector<std::uint8_t>& b) {
  std::ofstream out(p, std::ios::binary);
  out.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
}

const MessageType kTypeA{"pkg/A", "0123456789abcdef0123456789abcdef", "uint32 x\n"};
const MessageType kTypeB{"pkg/B", "fedcba9876543210fedcba9876543210", "string s\n"};

struct Sent {
  std::string topic;
  Time time;
  std::vector<std::uint8_t> data;
};

// Three topics, 60 messages with payloads of varied size, times interleaved and partly out of order.
std::vector<Sent> MakeMessages() {
  std::vector<Sent> v;
  for (std::uint32_t i = 0; i < 60; ++i) {
    static const char* const kTopics[] = {"/a", "/b", "/c"};
    Sent s{kTopics[i % 3], Time{100 + i / 2, (i % 2) * 500000000u}, {}};
    if (i == 7) s.time = Time{50, 1};  // earlier than everything
    s.data.resize(1 + (i * 37) % 300);
    for (std::size_t k = 0; k < s.data.size(); ++k) s.data[k] = static_cast<std::uint8_t>(i * 7 + k);
    v.push_back(std::move(s));
  }
  return v;
}

fs::path WriteBag(const std::string& name, const std::vector<Sent>& msgs, BagWriterOptions opt) {
  const fs::path p = TempDir() / name;
  BagWriter w(p.string(), opt);
  for (const Sent& s : msgs) w.Write(s.topic, s.topic == "/b" ? kTypeB : kTypeA, s.time, s.data);
  w.Close();
  return p;
}

void ExpectSameMessages(const BagReader& r, const std::vector<Sent>& msgs) {
  std::vector<Sent> expect = msgs;
  std::stable_sort(expect.begin(), expect.end(), [](const Sent& a, const Sent& b) { return a.time < b.time; });
  const std::vector<BagMessage> got = r.ReadAll();
  ASSERT_EQ(got.size(), expect.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].topic(), expect[i].topic) << i;
    EXPECT_EQ(got[i].time, expect[i].time) << i;
    EXPECT_EQ(got[i].data, expect[i].data) << i;
    EXPECT_EQ(got[i].type().name, expect[i].topic == "/b" ? "pkg/B" : "pkg/A");
  }
}

TEST(BagTime, FromSecRoundsToNanoseconds) {
  EXPECT_EQ(Time::FromSec(0.0), (Time{0, 0}));
  EXPECT_EQ(Time::FromSec(1.5), (Time{1, 500000000}));
  EXPECT_EQ(Time::FromSec(2.9999999999), (Time{3, 0}));
  EXPECT_DOUBLE_EQ((Time{12, 250000000}).ToSec(), 12.25);
  EXPECT_THROW(Time::FromSec(-1.0), std::invalid_argument);
  EXPECT_THROW(Time::FromSec(std::nan("")), std::invalid_argument);
  EXPECT_THROW(Time::FromSec(5e9), std::invalid_argument);
}

TEST(BagRoundTrip, SeveralTopicsOneChunk) {
  const auto msgs = MakeMessages();
  const fs::path p = WriteBag("one_chunk.bag", msgs, {});
  BagReader r(p.string());
  EXPECT_EQ(r.Topics(), (std::vector<std::string>{"/a", "/b", "/c"}));
  EXPECT_EQ(r.MessageCount(), 60u);
  EXPECT_EQ(r.MessageCount("/b"), 20u);
  ASSERT_NE(r.FindConnection("/b"), nullptr);
  EXPECT_EQ(r.FindConnection("/b")->type.md5sum, kTypeB.md5sum);
  EXPECT_EQ(r.FindConnection("/b")->type.definition, kTypeB.definition);
  EXPECT_EQ(r.FindConnection("/nope"), nullptr);
  EXPECT_EQ(r.StartTime(), (Time{50, 1}));
  EXPECT_EQ(r.EndTime(), (Time{129, 500000000}));
  ExpectSameMessages(r, msgs);
}

TEST(BagRoundTrip, ManySmallChunksAndTopicFilter) {
  const auto msgs = MakeMessages();
  BagWriterOptions opt;
  opt.chunk_threshold_bytes = 500;
  const fs::path p = WriteBag("many_chunks.bag", msgs, opt);
  BagReader r(p.string());
  ExpectSameMessages(r, msgs);
  std::size_t n = 0;
  Time last{};
  r.ForEach(
      [&](const BagMessage& m) {
        EXPECT_EQ(m.topic(), "/c");
        EXPECT_LE(last, m.time);
        last = m.time;
        ++n;
      },
      {"/c"});
  EXPECT_EQ(n, 20u);
}

TEST(BagRoundTrip, Bz2Chunks) {
  const auto msgs = MakeMessages();
  BagWriterOptions opt;
  opt.bz2 = true;
  opt.chunk_threshold_bytes = 2000;
  const fs::path p = WriteBag("bz2.bag", msgs, opt);
  BagReader r(p.string());
  ExpectSameMessages(r, msgs);
}

TEST(BagRoundTrip, DeterministicBytesAndHeaderLayout) {
  const auto msgs = MakeMessages();
  const auto a = ReadFile(WriteBag("det_a.bag", msgs, {}));
  const auto b = ReadFile(WriteBag("det_b.bag", msgs, {}));
  EXPECT_EQ(a, b);
  ASSERT_GT(a.size(), 13u + 4096u);
  EXPECT_EQ(std::string(a.begin(), a.begin() + 13), "#ROSBAG V2.0\n");
  // Header and data of the bag header record fill exactly 4096 bytes (rosbag's layout).
  const std::uint32_t hlen = internal::Load<std::uint32_t>(&a[13]);
  const std::uint32_t dlen = internal::Load<std::uint32_t>(&a[13 + 4 + hlen]);
  EXPECT_EQ(hlen + dlen, 4096u);
}

TEST(BagRoundTrip, EmptyBag) {
  const fs::path p = TempDir() / "empty.bag";
  { BagWriter w(p.string()); }
  BagReader r(p.string());
  EXPECT_EQ(r.MessageCount(), 0u);
  EXPECT_TRUE(r.connections().empty());
}

TEST(BagWriter, RejectsTypeChangeOnATopic) {
  const fs::path p = TempDir() / "clash.bag";
  BagWriter w(p.string());
  const std::vector<std::uint8_t> d{1, 2, 3, 4};
  w.Write("/a", kTypeA, Time{1, 0}, d);
  EXPECT_THROW(w.Write("/a", kTypeB, Time{2, 0}, d), BagError);
  EXPECT_THROW(w.Write("/x", kTypeA, Time{2, 1000000000u}, d), BagError);
}

TEST(BagWriter, LatchedConnectionKeepsCallerid) {
  const fs::path p = TempDir() / "latched.bag";
  {
    BagWriter w(p.string());
    w.WriteLatched("/map", kTypeA, Time{1, 0}, std::vector<std::uint8_t>{9}, "/mwf");
  }
  BagReader r(p.string());
  ASSERT_EQ(r.connections().size(), 1u);
  EXPECT_TRUE(r.connections()[0].latching);
  EXPECT_EQ(r.connections()[0].callerid, "/mwf");
}

// Every prefix of a valid bag is either rejected with a BagError naming the file, or (only the full
// file) read completely: never a crash, a hang or a silent partial read.
TEST(BagErrors, EveryTruncationIsAnError) {
  std::vector<Sent> msgs = MakeMessages();
  msgs.resize(12);
  BagWriterOptions opt;
  opt.chunk_threshold_bytes = 400;
  const fs::path p = WriteBag("full.bag", msgs, opt);
  const auto bytes = ReadFile(p);
  const fs::path cut = TempDir() / "cut.bag";
  for (std::size_t n = 0; n < bytes.size(); n += (n < 4200 || n + 400 < bytes.size() ? 13 : 1)) {
    WriteFile(cut, std::vector<std::uint8_t>(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(n)));
    try {
      BagReader r(cut.string());
      r.ReadAll();
      ADD_FAILURE() << "a " << n << "-byte prefix of " << bytes.size() << " read without error";
    } catch (const BagError& e) {
      EXPECT_NE(std::string(e.what()).find(cut.string()), std::string::npos) << e.what();
    }
  }
}

TEST(BagErrors, TruncationMessageNamesOffsetAndExpectation) {
  const auto bytes = ReadFile(WriteBag("t.bag", MakeMessages(), {}));
  const fs::path cut = TempDir() / "t_cut.bag";
  WriteFile(cut, std::vector<std::uint8_t>(bytes.begin(), bytes.begin() + 5000));
  try {
    BagReader r(cut.string());
    FAIL() << "no error";
  } catch (const BagError& e) {
    const std::string m = e.what();
    // The bag header (after the 13-byte magic line) points beyond the end of the file.
    EXPECT_NE(m.find("offset 13: bag header puts the index at byte"), std::string::npos) << m;
    EXPECT_NE(m.find("truncated"), std::string::npos) << m;
  }
}

// Random byte corruption: a BagError or a successful read, never a crash or a hang.
// An unindexed bag (index_pos 0, as left by an interrupted recording) cut inside a chunk: the error
// names the chunk record's offset and the missing bytes.
TEST(BagErrors, TruncatedUnindexedBagNamesTheRecord) {
  auto bytes = ReadFile(WriteBag("u.bag", MakeMessages(), {}));
  // Zero the index_pos field of the bag header record.
  const std::string key = "index_pos=";
  auto it = std::search(bytes.begin(), bytes.end(), key.begin(), key.end());
  ASSERT_NE(it, bytes.end());
  std::fill(it + static_cast<std::ptrdiff_t>(key.size()), it + static_cast<std::ptrdiff_t>(key.size()) + 8, 0);
  bytes.resize(5000);
  const fs::path cut = TempDir() / "u_cut.bag";
  WriteFile(cut, bytes);
  try {
    BagReader r(cut.string());
    FAIL() << "no error";
  } catch (const BagError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(cut.string() + ": offset "), std::string::npos) << m;
    EXPECT_NE(m.find("bytes left in the file (truncated?)"), std::string::npos) << m;
  }
}

TEST(BagErrors, CorruptBytesNeverCrash) {
  std::vector<Sent> msgs = MakeMessages();
  BagWriterOptions opt;
  opt.chunk_threshold_bytes = 1500;
  const auto bytes = ReadFile(WriteBag("c.bag", msgs, opt));
  const fs::path bad = TempDir() / "corrupt.bag";
  std::mt19937 gen(7);
  int errors = 0;
  for (int trial = 0; trial < 300; ++trial) {
    auto b = bytes;
    const int flips = 1 + trial % 4;
    for (int f = 0; f < flips; ++f) {
      std::size_t at = gen() % b.size();
      if (trial % 2 == 0) at = 13 + gen() % 200;  // often hit the bag header / first records
      if (trial % 3 == 0 && at > 4109) at = 4109 + gen() % 64;
      b[at] = static_cast<std::uint8_t>(gen());
    }
    WriteFile(bad, b);
    try {
      BagReader r(bad.string());
      r.ReadAll();
    } catch (const BagError& e) {
      ++errors;
      EXPECT_NE(std::string(e.what()).find("offset"), std::string::npos) << e.what();
    }
  }
  EXPECT_GT(errors, 100);
}

TEST(BagErrors, ForeignFilesAndMissingFile) {
  const fs::path p = TempDir() / "not_a_bag.bag";
  WriteFile(p, std::vector<std::uint8_t>{'h', 'e', 'l', 'l', 'o', '\n'});
  EXPECT_THROW(BagReader(p.string()), BagError);
  const std::string v12 = "#ROSBAG V1.2\nxxxxxxxxxxxx";
  WriteFile(p, std::vector<std::uint8_t>(v12.begin(), v12.end()));
  try {
    BagReader r(p.string());
    FAIL();
  } catch (const BagError& e) {
    EXPECT_NE(std::string(e.what()).find("only 2.0"), std::string::npos) << e.what();
  }
  EXPECT_THROW(BagReader((TempDir() / "missing.bag").string()), BagError);
}

// A hand-made bag with one chunk of the given compression holding one connection and one message.
std::vector<std::uint8_t> HandMadeBag(const std::string& compression, const std::vector<std::uint8_t>& stored,
                                      std::uint32_t size) {
  using internal::Pack;
  std::vector<std::uint8_t> b(internal::kMagic, internal::kMagic + internal::kMagicSize);
  internal::AppendRecord(b, {{"op", Pack(internal::kOpBagHeader)}, {"index_pos", Pack(std::uint64_t{0})},
                             {"conn_count", Pack(std::uint32_t{0})}, {"chunk_count", Pack(std::uint32_t{0})}},
                         std::vector<std::uint8_t>(10, ' '));
  internal::AppendRecord(b, {{"op", Pack(internal::kOpChunk)}, {"compression", compression}, {"size", Pack(size)}},
                         stored);
  return b;
}

std::vector<std::uint8_t> ChunkContent() {
  using internal::Pack;
  std::vector<std::uint8_t> chunk;
  const std::vector<std::uint8_t> conn = internal::EncodeFields(
      {{"topic", "/t"}, {"type", kTypeA.name}, {"md5sum", kTypeA.md5sum}, {"message_definition", kTypeA.definition}});
  internal::AppendRecord(chunk, {{"op", Pack(internal::kOpConnection)}, {"conn", Pack(std::uint32_t{0})}, {"topic", "/t"}},
                         conn);
  internal::AppendRecord(chunk, {{"op", Pack(internal::kOpMessageData)}, {"conn", Pack(std::uint32_t{0})},
                                 {"time", internal::PackTime(Time{3, 4})}},
                         std::vector<std::uint8_t>(1000, 7));
  return chunk;
}

#ifdef MWF_HAVE_LZ4
TEST(BagLz4, Lz4FrameChunkReads) {
  const std::vector<std::uint8_t> chunk = ChunkContent();
  std::vector<std::uint8_t> packed(LZ4F_compressFrameBound(chunk.size(), nullptr));
  const std::size_t n = LZ4F_compressFrame(packed.data(), packed.size(), chunk.data(), chunk.size(), nullptr);
  ASSERT_FALSE(LZ4F_isError(n));
  packed.resize(n);
  const fs::path p = TempDir() / "lz4.bag";
  WriteFile(p, HandMadeBag("lz4", packed, static_cast<std::uint32_t>(chunk.size())));
  BagReader r(p.string());
  const auto all = r.ReadAll();
  ASSERT_EQ(all.size(), 1u);
  EXPECT_EQ(all[0].data, std::vector<std::uint8_t>(1000, 7));
  EXPECT_EQ(all[0].time, (Time{3, 4}));
  // Corrupt frame and wrong size: clean errors.
  packed[packed.size() / 2] ^= 0xff;
  WriteFile(p, HandMadeBag("lz4", packed, static_cast<std::uint32_t>(chunk.size())));
  EXPECT_THROW(BagReader(p.string()).ReadAll(), BagError);
  packed.resize(packed.size() / 2);
  WriteFile(p, HandMadeBag("lz4", packed, static_cast<std::uint32_t>(chunk.size())));
  EXPECT_THROW(BagReader(p.string()).ReadAll(), BagError);
}
#else
TEST(BagLz4, Lz4ChunkIsReportedAsUnsupported) {
  const fs::path p = TempDir() / "lz4.bag";
  WriteFile(p, HandMadeBag("lz4", std::vector<std::uint8_t>(20, 0), 100));
  try {
    BagReader r(p.string());
    FAIL();
  } catch (const BagError& e) {
    EXPECT_NE(std::string(e.what()).find("lz4 chunks not supported"), std::string::npos) << e.what();
  }
}
#endif

TEST(BagErrors, UnknownCompressionAndBadBz2) {
  const std::vector<std::uint8_t> chunk = ChunkContent();
  const fs::path p = TempDir() / "hand.bag";
  WriteFile(p, HandMadeBag("none", chunk, static_cast<std::uint32_t>(chunk.size())));
  EXPECT_EQ(BagReader(p.string()).ReadAll().size(), 1u);
  WriteFile(p, HandMadeBag("none", chunk, static_cast<std::uint32_t>(chunk.size() + 1)));
  EXPECT_THROW(BagReader(p.string()), BagError);
  WriteFile(p, HandMadeBag("zip", chunk, static_cast<std::uint32_t>(chunk.size())));
  try {
    BagReader r(p.string());
    FAIL();
  } catch (const BagError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown chunk compression 'zip'"), std::string::npos) << e.what();
  }
  WriteFile(p, HandMadeBag("bz2", chunk, static_cast<std::uint32_t>(chunk.size())));
  EXPECT_THROW(BagReader(p.string()), BagError);
  WriteFile(p, HandMadeBag("bz2", chunk, 0xfffffff0u));
  EXPECT_THROW(BagReader(p.string()), BagError);  // size beyond the chunk limit: no huge allocation
}

}  // namespace
}  // namespace mwf::rosbag
