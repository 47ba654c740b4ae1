#pragma once
// A render frees memory it needs again soon, at the same sizes: every bucket
// allocates and frees the same arrays (about 40 bytes a sample, 650 KiB for
// a 16x16 bucket at 8x8 samples). With glibc's defaults a heap whose top is
// free goes back to the kernel and grows again 128 KiB at a time: on a
// render thread (a heap of its own, grown with mprotect) that is about two
// system calls a bucket, 4,400 for a 2,040-bucket frame.
namespace reyes {

// Keeps freed memory for reuse: blocks up to 32 MiB come from the heap, a
// heap grows 16 MiB at a time (address space; pages count once touched) and
// keeps up to 256 MiB free at its top. Call first thing in main(), before
// any thread starts.
void keepFreedMemoryForReuse();

}  // namespace reyes
