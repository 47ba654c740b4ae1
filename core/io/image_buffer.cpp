#include "core/io/image_buffer.h"

#include <stdexcept>

#include "core/util/quote.h"

namespace reyes {

std::vector<std::string> channelNamesForMode(const std::string& mode) {
  static const char* const known[] = {"rgb", "rgba", "a", "z", "az", "rgbz", "rgbaz"};
  for (const char* m : known)
    if (mode == m) {
      std::vector<std::string> names;
      for (const char* c = m; *c; ++c) names.push_back(std::string(1, char(*c - 'a' + 'A')));
      return names;
    }
  throw std::runtime_error("unknown display mode " + quote(mode) + " (expected rgb, rgba, a, z, az, rgbz or rgbaz)");
}

}  // namespace reyes
