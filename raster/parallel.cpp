// raster/parallel.cpp — the one OpenMP loop of ffraster (style.md: OpenMP in exactly one place).
// draw() calls it twice per draw: over chunks of triangles (vertex stage and setup), then over
// bands of rows (traversal and shading). Items are independent; nothing is shared but reads.
#include "raster/parallel.h"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace ffr {

void parallel_for(int count, int threads, const std::function<void(int)>& body) {
  if (count <= 0) return;
#ifdef _OPENMP
  const int n = team_size(threads);
  if (n > 1 && count > 1) {
#pragma omp parallel for schedule(dynamic, 1) num_threads(n)
    for (int i = 0; i < count; ++i) body(i);
    return;
  }
#else
  (void)threads;
#endif
  for (int i = 0; i < count; ++i) body(i);
}

int team_size(int threads) {
#ifdef _OPENMP
  return threads > 0 ? threads : omp_get_max_threads();
#else
  (void)threads;
  return 1;
#endif
}

bool have_openmp() {
#ifdef _OPENMP
  return true;
#else
  return false;
#endif
}

}  // namespace ffr
