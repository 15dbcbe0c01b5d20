// Hokuyo UTM-30LX geometry in SCIP terms (steps of 360/1440 deg, step 540 straight ahead, steps
// 0..1080, 23..60000 mm, 2400 rpm) and conversions between SCIP measurements and mwf::LaserScan.
#pragma once

#include "core/types/laser_scan.hpp"
#include "hw/scip/scip_codec.hpp"

namespace mwf::scip {

// The PP ("parameters") values of the sensor.
struct SensorSpec {
  std::string model = "UTM-30LX";
  int dmin_mm = 23;
  int dmax_mm = 60000;
  int ares = 1440;  // steps per revolution
  int amin = 0;
  int amax = 1080;
  int afrt = 540;   // step pointing along +x
  int scan_rpm = 2400;

  // Angle (rad, counter-clockwise from +x) of `step`.
  double StepAngle(double step) const { return (step - afrt) * 2.0 * M_PI / ares; }
};

// The LaserScan of a measurement taken with `cmd`: one beam per cluster, at the angle of the
// cluster's middle step; ranges in m (values below dmin, SCIP error codes, are no-returns);
// range limits from `spec`; stamp_s as given (the sensor's 24-bit ms clock is the caller's business).
LaserScan ScanFromScip(const ScanData& data, const MeasureCommand& cmd, double stamp_s, const SensorSpec& spec = {});

// The measurement `cmd` would return for `scan` (a scan in the sensor's own geometry, e.g. the
// simulated UTM-30LX): each step takes the beam nearest its angle, a cluster the minimum of its steps,
// a no-return reads 1 (SCIP error code), ranges rounded to mm. For an ME/GE `cmd` also the intensity
// of each cluster's chosen step: the scan's intensity, or 4e6 / range_mm when the scan has none
// (0 for a no-return).
ScanData ScipFromScan(const LaserScan& scan, const MeasureCommand& cmd, std::uint32_t timestamp_ms,
                      const SensorSpec& spec = {});

}  // namespace mwf::scip
