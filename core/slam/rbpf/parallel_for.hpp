// The rbpf back end's threads (RbpfConfig::threads): the particles of an update, and the poses of
// the search after an odometry fault, share out over a few threads with results that do not depend
// on which thread ran what.
#pragma once

#include <cstddef>
#include <functional>

namespace mwf::slam::rbpf {

// Calls work(i, worker) for every i in [0, n) on up to `threads` threads, the calling one included
// (worker is the thread's number, 0 for the calling one, below max(threads, 1)). Each thread takes
// the next index not yet taken, so a long work item does not hold up a fixed share of the others.
// A thread's indices increase. When work throws, the exception of the lowest index is rethrown
// after every thread has finished (the same one whatever the interleaving). When no further thread
// can be started (resource limits), the threads running take its share.
void ParallelFor(std::size_t n, int threads, const std::function<void(std::size_t i, int worker)>& work);

}  // namespace mwf::slam::rbpf
