#include "core/util/malloc_tuning.h"

#include <malloc.h>

namespace reyes {

void keepFreedMemoryForReuse() {
  // Setting the trim threshold turns off glibc's sliding mmap threshold, so
  // the mmap threshold is set too: without it, a bucket's arrays would be
  // mapped and unmapped afresh each time.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  mallopt(M_TOP_PAD, 16 << 20);
}

}  // namespace reyes
