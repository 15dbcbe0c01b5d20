// Peak resident memory of this process (bench only: core reads no process state), reported in
// metrics.json as the whole run's peak memory (the "peak memory of that run reported").
#pragma once

namespace mwf::run {

// The largest resident set this process has had so far, in MB (getrusage's ru_maxrss); 0 when the
// system does not say.
double PeakResidentMb();

}  // namespace mwf::run
