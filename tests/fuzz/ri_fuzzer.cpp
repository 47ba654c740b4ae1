// libFuzzer target: RIB bytes through the parser into the RenderMan interface
// (graphics state, geometry factories, shaders); frames are built and dropped.
#include <cstddef>
#include <cstdint>

#include "core/ri/ri_fuzz_entry.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) { return reyes::fuzzRiBytes(data, size); }
