// A SCIP 2.0 client over TCP (UTM-30LX-EW / UST class sensors, or ScipEmulator): sends command lines,
// reads framed responses with checksums verified, grabs scans as mwf::LaserScan.
#pragma once

#include <cstdint>
#include <string>

#include "core/types/laser_scan.hpp"
#include "hw/scip/scip_codec.hpp"
#include "hw/scip/utm30lx.hpp"

namespace mwf::scip {

class ScipTcpClient {
 public:
  // Connects to an IPv4 `host` ("127.0.0.1") and `port`; every read waits at most timeout_ms.
  // Throws std::runtime_error naming host:port on failure.
  ScipTcpClient(const std::string& host, std::uint16_t port, int timeout_ms = 1000);
  ~ScipTcpClient();
  ScipTcpClient(const ScipTcpClient&) = delete;
  ScipTcpClient& operator=(const ScipTcpClient&) = delete;

  // Sends `line` (LF appended) and returns its response; throws std::runtime_error on a timeout, a
  // closed connection, a bad frame or checksum, or an echo that is not `line`.
  Response Command(const std::string& line);
  // The next response block on the connection (MD streams); throws like Command.
  Response ReadResponse();
  // PP: the sensor's parameters (MODL, DMIN, DMAX, ARES, AMIN, AMAX, AFRT, SCAN).
  SensorSpec ReadSpec();
  // BM then one GD measurement with `cmd` (continuous ignored), as a LaserScan stamped stamp_s.
  LaserScan GrabScan(const MeasureCommand& cmd, double stamp_s, const SensorSpec& spec);

 private:
  std::string endpoint_;
  int fd_ = -1;
  int timeout_ms_;
  std::string buffer_;
};

}  // namespace mwf::scip
