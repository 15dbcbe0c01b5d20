#include "hw/recordings/carmen_recording.hpp"

#include <stdexcept>

namespace mwf::recordings {

runner::Recording LoadCarmenRecording(const std::string& path, const std::optional<Pose2>& laser_in_base,
                                      const carmen::CarmenReadOptions& options) {
  const carmen::CarmenLog log = carmen::ReadCarmenLog(path, options);
  runner::Recording rec;
  rec.info.kind = "carmen";
  rec.info.name = path;
  for (const carmen::LaserRecord& r : log.lasers) {
    rec.scans.push_back(r.scan);
    rec.odom_at_scan.push_back(Odometry{r.scan.stamp_s, r.odom_pose, {}});
  }
  if (rec.scans.empty()) throw std::runtime_error(path + ": no laser scans");
  rec.info.angle_increment_rad = rec.scans.front().angle_increment;
  rec.info.notes = log.fov_note;
  if (laser_in_base) {
    rec.info.laser_in_base = *laser_in_base;
    rec.info.laser_in_base_source = "--laser-pose (given)";
  } else if (log.laser_in_base) {
    rec.info.laser_in_base = *log.laser_in_base;
    rec.info.laser_in_base_source = log.laser_in_base_source;
  } else {
    rec.info.laser_in_base_source = log.laser_in_base_source + "; identity (give --laser-pose X Y THETA_RAD)";
  }
  return rec;
}

}  // namespace mwf::recordings
