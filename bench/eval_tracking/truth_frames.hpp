// Ground-truth people messages of a bag → one truth frame per scan, as the leg_tracker_benchmarks
// scorer reads them (clear_mot.py collects every truth message recorded between one scan and the
// next into the frame of the first of the two).
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "bench/eval_tracking/clear_mot.hpp"

namespace mwf::eval_tracking {

// One truth message as read from the bag.
struct TruthMessage {
  long scan_before = -1;           // index of the last scan recorded before it, -1 if none
  std::optional<double> stamp_s;   // header stamp, for message types that have a header
  std::vector<MotObject> people;   // positions in the scan frame
};

struct TruthPerScan {
  std::vector<std::vector<MotObject>> people;  // one entry per scan, empty where nothing is annotated
  std::size_t unmatched = 0;                   // messages with no scan to belong to
};

// Groups truth messages by scan: a message without a header belongs to scan_before (messages
// before the first scan belong to none, as in clear_mot.py), one with a header to the scan of
// nearest stamp (scan_stamps_s sorted, ties to the earlier scan). All messages of one scan form
// ONE frame: two people annotated by two messages are two objects of that frame. Throws
// std::runtime_error naming the scan and the id when one id occurs twice in a scan's frame.
TruthPerScan GroupTruthByScan(const std::vector<TruthMessage>& messages, const std::vector<double>& scan_stamps_s);

}  // namespace mwf::eval_tracking
