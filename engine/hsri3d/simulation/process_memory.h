#pragma once
// How a process that makes many runs keeps its memory (docs/performance.md, "Seventh round").
// A run allocates and frees the same few megabytes each time (its records, its pages and results
// files). glibc gives the freed top of its heap back to the system once it exceeds 128 KB, so the
// next run faults every page in again: 40 to 140 pages a run of the sample deck (a study run
// the most), at about 20 us a page on the virtual machine this was measured on (up to a quarter
// of `simulate`'s time), and the page faults of a study's threads wait on one lock of the
// process.
// The program and the benchmarks keep freed memory for reuse instead; the Python module leaves
// its host's allocator as it is (docs/python.md).

namespace hsri3d {

// glibc's trim threshold to 256 MB (freed memory stays with the process up to that much) and
// its mmap threshold to 32 MB, its largest (blocks below it come from the heap, where they are
// reused, instead of being mapped and unmapped each time). True when both took; false without
// glibc, or under a sanitizer's allocator, which has its own.
bool keep_freed_memory();

}  // namespace hsri3d
