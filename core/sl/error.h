#pragma once
// A Shading Language compile error at a source location. what() reads like a
// compiler's message: "shader.sl:12:5: error: ...".
#include <stdexcept>
#include <string>

#include "core/util/fileloc.h"

namespace reyes::sl {

class SlError : public std::runtime_error {
 public:
  SlError(const FileLoc& loc, const std::string& message)
      : std::runtime_error(loc.toString() + ": error: " + message), loc_(loc), message_(message) {}
  const FileLoc& loc() const { return loc_; }
  const std::string& message() const { return message_; }

 private:
  FileLoc loc_;
  std::string message_;
};

}  // namespace reyes::sl
