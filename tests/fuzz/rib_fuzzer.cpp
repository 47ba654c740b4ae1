// libFuzzer target: RIB bytes through the lexer and parser only.
#include <cstddef>
#include <cstdint>

#include "core/rib/fuzz_entry.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) { return reyes::fuzzRibBytes(data, size); }
