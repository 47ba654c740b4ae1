// libFuzzer target: Shading Language source through the compiler, and bytes
// through the byte-code reader.
#include <cstddef>
#include <cstdint>

#include "core/sl/fuzz_entry.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) { return reyes::sl::fuzzSlBytes(data, size); }
