#pragma once
// The body of the Shading Language compiler's libFuzzer target. Kept in the
// library so the unit tests run it on garbage as well.
#include <cstddef>
#include <cstdint>

namespace reyes::sl {

// The bytes as preprocessed .sl source through the lexer, parser and
// compiler, each compiled program through the byte-code writer and reader;
// and the bytes themselves through the byte-code reader. Never throws;
// aborts if a written program does not read back the same.
int fuzzSlBytes(const uint8_t* data, size_t size);

}  // namespace reyes::sl
