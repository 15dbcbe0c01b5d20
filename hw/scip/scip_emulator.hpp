// A SCIP 2.0 sensor emulator: answers VV, PP, II, BM, QT, RS, TM0/1/2, SCIP2.0, GD, GE, MD and ME like a
// UTM-30LX (reply formats in hw/scip/README.md),
// with distances taken from a scan source (e.g. the simulator's laser), over TCP on 127.0.0.1 (the
// UTM-30LX's Ethernet sibling UST/UTM-30LX-EW speaks the same protocol over TCP).
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

#include "core/types/laser_scan.hpp"
#include "hw/scip/utm30lx.hpp"

namespace mwf::scip {

class ScipEmulator {
 public:
  // Returns the scan to report for the next measurement (called once per GD/GE and per MD/ME scan).
  using ScanSource = std::function<LaserScan()>;

  explicit ScipEmulator(ScanSource source, SensorSpec spec = {});
  ~ScipEmulator();  // Stop()s
  ScipEmulator(const ScipEmulator&) = delete;
  ScipEmulator& operator=(const ScipEmulator&) = delete;

  // The complete reply to one command line (without its LF), as the sensor would send it; an MD/ME
  // command returns its acknowledgement followed by its num_scans scans (num_scans 0 = endless is
  // served by the TCP loop only; here it gives the acknowledgement alone). No sockets involved.
  std::string Respond(const std::string& line);

  // Listens on 127.0.0.1:`port` (0 = a free port) and serves one client at a time on a background
  // thread until Stop(); endless MD/ME scans are paced at (scan interval + 1) scan periods. Throws
  // std::runtime_error on socket errors.
  void Start(std::uint16_t port = 0);
  // The sensor's time stamp: ms since construction plus an offset, modulo 2^24 (24-bit clock, as
  // reported by TM1, II TIME and every scan).
  std::uint32_t TimeStamp();
  // Sets the current time stamp (e.g. close to 2^24 to test the wrap); the clock keeps running.
  void SetTimeStamp(std::uint32_t ms);

  // The bound port (after Start).
  std::uint16_t port() const { return port_; }
  // Stops serving and joins the thread; idempotent.
  void Stop();

 private:
  std::string MeasurementReply(const MeasureCommand& cmd, const std::string& echo, const std::string& status);
  std::uint32_t TimeStampLocked() const;
  void Serve();
  void ServeClient(int fd);

  ScanSource source_;
  SensorSpec spec_;
  std::mutex mutex_;  // guards source_, laser_on_ and the time stamp between Respond and the server
  bool laser_on_ = false;
  bool adjust_mode_ = false;  // between TM0 and TM2
  std::chrono::steady_clock::time_point epoch_ = std::chrono::steady_clock::now();
  std::uint32_t time_offset_ms_ = 0;
  int listen_fd_ = -1;
  std::uint16_t port_ = 0;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace mwf::scip
