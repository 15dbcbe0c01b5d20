// Trajectory files: TUM RGB-D format (`t x y z qx qy qz qw`, z = 0, yaw-only quaternion) and the
// plain 2-D `t x y theta` format that shared/tools/ate.py reads. One pose per line, '#' comments.
#pragma once

#include <string>
#include <vector>

#include "core/slam/slam.hpp"

namespace mwf::exporter {

using StampedPose = slam::StampedPose;

// Writes a TUM trajectory (header comment, then one line per pose, %.9g stamps and %.6f metres /
// quaternion components); throws ExportError naming the path on failure.
void WriteTum(const std::vector<StampedPose>& poses, const std::string& path);
// Writes `t x y theta` lines; throws ExportError naming the path on failure.
void WritePoseText(const std::vector<StampedPose>& poses, const std::string& path);
// Reads a TUM file (theta = yaw of the quaternion); throws ExportError naming path:line.
std::vector<StampedPose> ReadTum(const std::string& path);
// Reads a `t x y theta` file (further columns ignored, as ate.py); throws ExportError naming path:line.
std::vector<StampedPose> ReadPoseText(const std::string& path);

}  // namespace mwf::exporter
