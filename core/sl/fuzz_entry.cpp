#include "core/sl/fuzz_entry.h"

#include <cstdlib>
#include <string>

#include "core/sl/bytecode.h"
#include "core/sl/compiler.h"
#include "core/sl/error.h"
#include "core/sl/lexer.h"
#include "core/sl/parser.h"

namespace reyes::sl {

int fuzzSlBytes(const uint8_t* data, size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  std::string error;
  readProgram(bytes, &error);
  try {
    for (const Program& p : compileSl(parseSl(lexSl(bytes, "fuzz.sl")))) {
      const std::string written = writeProgram(p);
      auto back = readProgram(written, &error);
      if (!back || writeProgram(*back) != written) std::abort();
    }
  } catch (const SlError&) {
  }
  return 0;
}

}  // namespace reyes::sl
