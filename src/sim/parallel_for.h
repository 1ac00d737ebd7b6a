#pragma once
// Independent runs on a few threads. Callers store results by index, so output order never depends on
// which thread finished first.

#include <functional>

namespace xquad {

/// Calls fn(i) once for every i in [0, n), on min(jobs, n) threads (jobs < 1 counts as 1), and returns when
/// all have returned. The first exception thrown by any call is rethrown here after every thread has joined;
/// indices not yet started are then skipped.
void ParallelFor(int n, int jobs, const std::function<void(int)>& fn);

}  // namespace xquad
