// Truth messages → one frame per scan (truth_frames.hpp).
#include "bench/eval_tracking/truth_frames.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace mwf::eval_tracking {

TruthPerScan GroupTruthByScan(const std::vector<TruthMessage>& messages, const std::vector<double>& stamps) {
  TruthPerScan out;
  out.people.resize(stamps.size());
  const long n = static_cast<long>(stamps.size());
  for (const TruthMessage& m : messages) {
    long idx = m.scan_before;
    if (m.stamp_s) {
      idx = static_cast<long>(std::lower_bound(stamps.begin(), stamps.end(), *m.stamp_s) - stamps.begin());
      if (idx == n || (idx > 0 && *m.stamp_s - stamps[static_cast<std::size_t>(idx - 1)] <=
                                      stamps[static_cast<std::size_t>(idx)] - *m.stamp_s))
        --idx;
    }
    if (idx < 0 || idx >= n) {
      ++out.unmatched;
      continue;
    }
    std::vector<MotObject>& frame = out.people[static_cast<std::size_t>(idx)];
    for (const MotObject& p : m.people) {
      for (const MotObject& q : frame)
        if (q.id == p.id)
          throw std::runtime_error("truth: person id " + std::to_string(p.id) + " annotated twice for scan " +
                                   std::to_string(idx) + " (one frame per scan: ids must be unique in it)");
      frame.push_back(p);
    }
  }
  return out;
}

}  // namespace mwf::eval_tracking
