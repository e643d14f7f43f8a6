#include "server/storage/allocator_tuning.h"

#include <malloc.h>

#include <algorithm>
#include <thread>

namespace seaprop::server {

void tune_allocator_for_large_buffers() {
  // Setting either threshold also turns off glibc's dynamic threshold,
  // which re-mmaps a block of exactly the size last freed.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 64 << 20);
  mallopt(M_ARENA_MAX, static_cast<int>(std::max(2u, std::thread::hardware_concurrency())));
}

}  // namespace seaprop::server
