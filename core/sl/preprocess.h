#pragma once
// The C preprocessor for Shading Language source: Debian's libmcpp (#include,
// #define with arguments, #if), whose output keeps `#line` markers so that the
// lexer can name the file and line of every token through includes.
#include <string>
#include <vector>

namespace reyes::sl {

// The preprocessed text of `path`. Throws SlError for a missing file or a
// preprocessor error ("file.sl:3:1: error: ..."). libmcpp keeps global state,
// so calls are serialised.
std::string preprocessSl(const std::string& path, const std::vector<std::string>& includeDirs,
                         const std::vector<std::string>& defines);

}  // namespace reyes::sl
