// A fingerprint of everything a simulation emits (FNV-1a 64 over the exact bits), so tests and
// `mwf sim` can show that the same scenario and seed reproduce bit-identical outputs.
#pragma once

#include <cstdint>
#include <cstring>

#include "sim/engine/ground_truth.hpp"

namespace mwf::sim {

class OutputHash : public SimObserver {
 public:
  void OnOdometry(const Odometry& o) override;
  void OnScan(const ScanFrame& f) override;
  void OnCommand(double stamp_s, const Twist& cmd) override;

  std::uint64_t value() const { return h_; }
  long scans() const { return scans_; }
  long odometry() const { return odometry_; }

 private:
  template <class T>
  void Add(const T& v) {
    unsigned char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    for (unsigned char c : b) h_ = (h_ ^ c) * 0x100000001b3ull;
  }
  void Add(const Pose2& p) { Add(p.x), Add(p.y), Add(p.theta); }
  void Add(const Twist& t) { Add(t.vx), Add(t.vy), Add(t.wz); }
  std::uint64_t h_ = 0xcbf29ce484222325ull;
  long scans_ = 0, odometry_ = 0;
};

}  // namespace mwf::sim
