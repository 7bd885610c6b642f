#pragma once
// Deterministic parallel loops: jobs write only their own result slot, so the results do not
// depend on the thread count or scheduling.
#include <functional>

namespace hsm::learn {

// Runs fn(0), ..., fn(n - 1) on min(threads, n) std::threads (threads <= 1: in this thread, in
// order). Jobs are taken in index order from a shared counter. If jobs throw, the remaining jobs
// are skipped and the exception of the lowest-numbered failed job is rethrown after all threads
// have joined.
void ParallelFor(int n, int threads, const std::function<void(int)>& fn);

}  // namespace hsm::learn
