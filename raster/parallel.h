// raster/parallel.h — the only place threads exist: run body(0 .. count-1) with OpenMP's
// dynamic schedule, or serially without OpenMP. Callers make each item own its output (a chunk
// of triangles, a band of rows), so the result does not depend on the thread count.
#pragma once

#include <functional>

namespace ffr {

// threads = 0: OpenMP's default team size; 1: serial in the calling thread.
void parallel_for(int count, int threads, const std::function<void(int)>& body);

// The number of threads parallel_for(count, threads, ...) runs with for count > 1: 1 without
// OpenMP, else `threads`, or OpenMP's default team size for 0.
int team_size(int threads);

// Whether this build has OpenMP.
bool have_openmp();

}  // namespace ffr
