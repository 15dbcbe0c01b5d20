// A CARMEN log as a recording for the Runner (core/runner/recording.hpp): its laser lines, each
// with the odometry pose the line states, and the laser's mounting pose the log states
// (hw/carmen/carmen_log.hpp).
#pragma once

#include <optional>
#include <string>

#include "core/runner/recording.hpp"
#include "hw/carmen/carmen_log.hpp"

namespace mwf::recordings {

// Reads the log (gzip or plain); `laser_in_base` overrides the mount the log states. Throws
// carmen::CarmenError ("file:line: ...") on a malformed log, std::runtime_error when it has no scan.
runner::Recording LoadCarmenRecording(const std::string& path, const std::optional<Pose2>& laser_in_base = std::nullopt,
                                      const carmen::CarmenReadOptions& options = {});

}  // namespace mwf::recordings
