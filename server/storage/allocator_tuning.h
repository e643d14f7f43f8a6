// The C library's allocator, set for the ingest path's large buffers.
//
// A pushed batch of 10 000 rows × 20 channels is 1.7 MB, and ingesting it
// makes ~5 buffers of that size (the parsed request, the chunk blob, SQLite's
// record and page copies). With glibc's defaults each is mmap'ed or, once
// freed at the heap's top, trimmed back to the kernel, so the next batch
// page-faults all of it again: in bench/worker_service_bench ingest, page
// faults and the copies they sit in were ~70 % of the server's CPU
// (perf, docs/performance.md).
#pragma once

namespace seaprop::server {

// Buffers below 32 MiB come from the heap and stay there while up to 64 MiB
// of free memory sits at an arena's top; larger ones are still mmap'ed and
// returned at once. At most one arena per core (glibc's default is 8 per
// core): PushSamples' batches are read on gRPC's threads and committed on
// the commit pool's, and with an arena per thread each kept its own free
// batches, ~25 MB more peak RSS with 100 watchers (docs/performance.md).
// Call once, before threads are started.
void tune_allocator_for_large_buffers();

}  // namespace seaprop::server
