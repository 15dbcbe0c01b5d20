// Tests of map_server, PGM, OctoMap and trajectory files.
#include <gtest/gtest.h>

#include <octomap/OcTree.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "bench/export/map_io.hpp"
#include "bench/export/trajectory_io.hpp"
#include "core/config/yaml_reader.hpp"

namespace mwf::exporter {
namespace {

namespace fs = std::filesystem;

fs::path TempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("mwf_export_test_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void WriteText(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

OccupancyGrid SampleGrid() {
  OccupancyGrid g(0.05, Pose2{-1.25, 2.5, 0.0}, 5, 3);
  g.at(0, 0) = 1.0f;   // occupied
  g.at(1, 0) = 0.7f;   // occupied (>= 0.65)
  g.at(2, 0) = 0.0f;   // free
  g.at(3, 0) = 0.19f;  // free (<= 0.196)
  g.at(4, 2) = 0.5f;   // unknown (in between)
  g.at(0, 2) = 0.0f;   // free, top row
  return g;
}

TEST(MapServer, TrinaryPixels) {
  EXPECT_EQ(TrinaryPixel(1.0f), 0);
  EXPECT_EQ(TrinaryPixel(0.65f), 0);
  EXPECT_EQ(TrinaryPixel(0.0f), 254);
  EXPECT_EQ(TrinaryPixel(0.5f), 205);
  EXPECT_EQ(TrinaryPixel(-1.0f), 205);
}

TEST(MapServer, SaveWritesTopRowFirstAndYaml) {
  const fs::path d = TempDir("save");
  SaveMap(SampleGrid(), (d / "map").string());
  const GreyImage img = ReadPgm((d / "map.pgm").string());
  ASSERT_EQ(img.width, 5);
  ASSERT_EQ(img.height, 3);
  EXPECT_EQ(img.pixels[0], 254);           // row 0 = top = iy 2, cell (0,2) free
  EXPECT_EQ(img.pixels[4], 205);           // cell (4,2) unknown
  EXPECT_EQ(img.pixels[2 * 5 + 0], 0);     // bottom row, cell (0,0) occupied
  EXPECT_EQ(img.pixels[2 * 5 + 1], 0);
  EXPECT_EQ(img.pixels[2 * 5 + 2], 254);
  EXPECT_EQ(img.pixels[2 * 5 + 4], 205);   // never observed
  const config::Document doc = config::LoadFile((d / "map.yaml").string());
  EXPECT_EQ(doc.root["image"].as<std::string>(), "map.pgm");
  EXPECT_DOUBLE_EQ(doc.root["resolution"].as<double>(), 0.05);
  EXPECT_DOUBLE_EQ(doc.root["origin"][0].as<double>(), -1.25);
  EXPECT_DOUBLE_EQ(doc.root["occupied_thresh"].as<double>(), 0.65);
  EXPECT_DOUBLE_EQ(doc.root["free_thresh"].as<double>(), 0.196);
  EXPECT_EQ(doc.root["negate"].as<int>(), 0);
}

TEST(MapServer, RoundTripGivesTrinaryCells) {
  const fs::path d = TempDir("roundtrip");
  const OccupancyGrid g = SampleGrid();
  SaveMap(g, (d / "map").string());
  MapMetadata meta;
  const OccupancyGrid back = LoadMap((d / "map.yaml").string(), &meta);
  EXPECT_EQ(meta.image, "map.pgm");
  ASSERT_EQ(back.width, g.width);
  ASSERT_EQ(back.height, g.height);
  EXPECT_DOUBLE_EQ(back.resolution_m, 0.05);
  EXPECT_DOUBLE_EQ(back.origin.x, -1.25);
  EXPECT_DOUBLE_EQ(back.origin.y, 2.5);
  for (int iy = 0; iy < g.height; ++iy) {
    for (int ix = 0; ix < g.width; ++ix) {
      const float p = g.at(ix, iy);
      const float want = p >= 0.65f ? 1.0f : (p >= 0.0f && p <= 0.196f) ? 0.0f : OccupancyGrid::kUnknown;
      EXPECT_EQ(back.at(ix, iy), want) << ix << "," << iy;
    }
  }
  // Saving what was loaded gives the same bytes.
  SaveMap(back, (d / "again").string());
  EXPECT_EQ(ReadPgm((d / "again.pgm").string()).pixels, ReadPgm((d / "map.pgm").string()).pixels);
}

TEST(MapServer, AsciiPgmNegateAndComments) {
  const fs::path d = TempDir("ascii");
  WriteText(d / "m.pgm", "P2\n# comment\n3 1\n255\n0 128 255\n");
  WriteText(d / "m.yaml", "image: m.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 1\n"
                          "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  const OccupancyGrid g = LoadMap((d / "m.yaml").string());
  EXPECT_EQ(g.at(0, 0), 0.0f);  // negate: p = v / 255
  EXPECT_EQ(g.at(1, 0), OccupancyGrid::kUnknown);
  EXPECT_EQ(g.at(2, 0), 1.0f);
}

TEST(MapServer, BadInputsGiveClearErrors) {
  const fs::path d = TempDir("bad");
  WriteText(d / "trunc.pgm", std::string("P5\n4 4\n255\n") + std::string(5, '\0'));
  try {
    ReadPgm((d / "trunc.pgm").string());
    FAIL() << "no error";
  } catch (const ExportError& e) {
    EXPECT_NE(std::string(e.what()).find("truncated pixel data: 16 bytes expected, 5 present"), std::string::npos)
        << e.what();
  }
  WriteText(d / "magic.pgm", "P6\n1 1\n255\n\xff\xff\xff");
  EXPECT_THROW(ReadPgm((d / "magic.pgm").string()), ExportError);
  WriteText(d / "noheight.pgm", "P5\n4");
  EXPECT_THROW(ReadPgm((d / "noheight.pgm").string()), ExportError);
  EXPECT_THROW(ReadPgm((d / "missing.pgm").string()), ExportError);
  WriteText(d / "m.yaml", "image: m.pgm\nresolution: -0.1\norigin: [0, 0, 0]\nnegate: 0\n"
                          "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  try {
    LoadMap((d / "m.yaml").string());
    FAIL() << "no error";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("resolution"), std::string::npos) << e.what();
  }
  WriteText(d / "k.yaml", "image: m.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 0\n"
                          "occupied_thresh: 0.65\nfree_thresh: 0.196\ncolour: red\n");
  EXPECT_THROW(LoadMap((d / "k.yaml").string()), config::ConfigError);
  OccupancyGrid rotated = SampleGrid();
  rotated.origin.theta = 0.1;
  EXPECT_THROW(SaveMap(rotated, (d / "r").string()), ExportError);
}

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

// The fuzzer's maps: an origin of 1e30 (or 1e12) and resolutions of 1e300 or 5e-324 loaded fine and
// crashed the overlay renderer; now LoadMap names the file, line and key and the accepted range.
TEST(MapServer, OutOfRangeResolutionAndOriginAreRejected) {
  const fs::path d = TempDir("range");
  WriteText(d / "m.pgm", std::string("P5\n2 2\n255\n") + std::string(4, '\xfe'));
  auto load = [&](const std::string& resolution, const std::string& origin) {
    WriteText(d / "m.yaml", "image: m.pgm\nresolution: " + resolution + "\norigin: " + origin +
                                "\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
    return ErrorOf([&] { LoadMap((d / "m.yaml").string()); });
  };
  const std::string yaml = (d / "m.yaml").string();
  EXPECT_EQ(load("0.05", "[-1e7, 1e7, 0]"), "");
  EXPECT_EQ(load("1e-4", "[0, 0, 0]"), "");
  EXPECT_EQ(load("1e3", "[0, 0, 0]"), "");
  for (const char* res : {"1e300", "5e-324", "1e-5", "1000.5"}) {
    const std::string e = load(res, "[0, 0, 0]");
    EXPECT_NE(e.find(yaml + ":2:"), std::string::npos) << e;
    EXPECT_NE(e.find("key 'resolution': expected a resolution from 1e-4 to 1e3 metres per cell"), std::string::npos) << e;
  }
  for (const char* origin : {"[1e30, 0.0, 0.0]", "[0, -1e12, 0]", "[10000001, 0, 0]"}) {
    const std::string e = load("0.05", origin);
    EXPECT_NE(e.find(yaml + ":3:"), std::string::npos) << e;
    EXPECT_NE(e.find("key 'origin': expected x and y within [-1e7, 1e7] metres"), std::string::npos) << e;
  }
}

// Bytes after the raster: a header height smaller than the data, or garbage (the fuzzer's 8x7 image
// with an 8th row plus "GARBAGE"). One trailing whitespace byte after P5 and whitespace after P2 are fine.
TEST(MapServer, PgmTrailingBytesAreAnErrorNamingTheOffset) {
  const fs::path d = TempDir("trailing");
  const std::string header = "P5\n8 7\n255\n";  // 11 bytes
  const std::string raster(56, '\xfe');
  WriteText(d / "garbage.pgm", header + raster + std::string(8, '\xfe') + "GARBAGE");
  const std::string e = ErrorOf([&] { ReadPgm((d / "garbage.pgm").string()); });
  EXPECT_NE(e.find((d / "garbage.pgm").string() + ": byte 67: 15 bytes after the 8x7 image's pixel data"),
            std::string::npos) << e;
  EXPECT_NE(e.find("expected the file to end"), std::string::npos) << e;
  WriteText(d / "two_newlines.pgm", header + raster + "\n\n");
  EXPECT_NE(ErrorOf([&] { ReadPgm((d / "two_newlines.pgm").string()); }).find("byte 68: 1 bytes after"),
            std::string::npos);
  WriteText(d / "newline.pgm", header + raster + "\n");
  EXPECT_EQ(ReadPgm((d / "newline.pgm").string()).height, 7);
  WriteText(d / "exact.pgm", header + raster);
  EXPECT_EQ(ReadPgm((d / "exact.pgm").string()).pixels.size(), 56u);
  WriteText(d / "plain.pgm", "P2\n2 1\n255\n0 255\n\n  \n");
  EXPECT_EQ(ReadPgm((d / "plain.pgm").string()).width, 2);
  WriteText(d / "plain_extra.pgm", "P2\n2 1\n255\n0 255 7\n");
  EXPECT_NE(ErrorOf([&] { ReadPgm((d / "plain_extra.pgm").string()); }).find("byte 17: 2 bytes after the 2x1 image"),
            std::string::npos);
  // Through LoadMap the error names the image file.
  WriteText(d / "m.yaml", "image: garbage.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
                          "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  EXPECT_NE(ErrorOf([&] { LoadMap((d / "m.yaml").string()); }).find("garbage.pgm: byte 67"), std::string::npos);
}

TEST(Octomap, ExportReadsBackWithOccupiedVoxelCount) {
  const fs::path d = TempDir("octo");
  OccupancyGrid g(0.1, Pose2{-0.5, -0.5, 0}, 10, 10);
  for (float& c : g.cells) c = 0.0f;
  for (int i = 0; i < 10; ++i) g.at(i, 0) = 1.0f;  // 10 occupied
  g.at(5, 5) = 0.9f;                               // 11
  g.at(7, 7) = -1.0f;                              // unknown: left out
  SaveOctomap(g, (d / "map.bt").string());
  octomap::OcTree tree(0.1);
  ASSERT_TRUE(tree.readBinary((d / "map.bt").string()));
  EXPECT_DOUBLE_EQ(tree.getResolution(), 0.1);
  int occupied = 0, free = 0;
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it) {
    EXPECT_NEAR(it.getSize(), 0.1, 1e-9);
    (tree.isNodeOccupied(*it) ? occupied : free) += 1;
  }
  EXPECT_EQ(occupied, 11);
  EXPECT_EQ(free, 100 - 11 - 1);
  const octomap::OcTreeNode* n = tree.search(0.05, -0.45, 0.0);  // centre of cell (5, 0)
  ASSERT_NE(n, nullptr);
  EXPECT_TRUE(tree.isNodeOccupied(n));
}

TEST(Trajectory, TumAndPoseTextRoundTrip) {
  const fs::path d = TempDir("traj");
  const std::vector<StampedPose> poses = {{0.0, {1.0, 2.0, 0.5}}, {0.025, {1.5, -2.0, -3.0}}, {10.5, {0, 0, M_PI / 2}}};
  WriteTum(poses, (d / "t.tum").string());
  WritePoseText(poses, (d / "t.txt").string());
  const auto tum = ReadTum((d / "t.tum").string());
  const auto txt = ReadPoseText((d / "t.txt").string());
  ASSERT_EQ(tum.size(), 3u);
  ASSERT_EQ(txt.size(), 3u);
  for (std::size_t i = 0; i < poses.size(); ++i) {
    EXPECT_NEAR(tum[i].stamp_s, poses[i].stamp_s, 1e-9);
    EXPECT_NEAR(tum[i].pose.x, poses[i].pose.x, 1e-6);
    EXPECT_NEAR(tum[i].pose.y, poses[i].pose.y, 1e-6);
    EXPECT_NEAR(tum[i].pose.theta, poses[i].pose.theta, 1e-8);
    EXPECT_NEAR(txt[i].pose.theta, poses[i].pose.theta, 1e-8);
  }
  std::ifstream in(d / "t.tum");
  std::string header, first;
  std::getline(in, header);
  std::getline(in, first);
  EXPECT_EQ(first, "0.000000000 1.000000 2.000000 0.000000 0.000000 0.000000 0.247403959 0.968912422");
}

TEST(Trajectory, BadLinesNameFileAndLine) {
  const fs::path d = TempDir("badtraj");
  WriteText(d / "t.txt", "# t x y theta\n0 1 2 3\n1 2 three 4\n");
  try {
    ReadPoseText((d / "t.txt").string());
    FAIL() << "no error";
  } catch (const ExportError& e) {
    EXPECT_NE(std::string(e.what()).find("t.txt:3:"), std::string::npos) << e.what();
  }
  WriteText(d / "extra.txt", "0 1 2 3 extra 5\n");
  EXPECT_EQ(ReadPoseText((d / "extra.txt").string()).size(), 1u);
  EXPECT_THROW(ReadTum((d / "missing.tum").string()), ExportError);
}

}  // namespace
}  // namespace mwf::exporter
