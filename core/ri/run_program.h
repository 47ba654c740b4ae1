#pragma once
// Procedural "RunProgram": a child process that speaks RIB on a pipe
// (RISpec 3.2, 5.7). It is sent one request, "detail data\n", and answers
// with RIB ended by a byte 0377 (or by closing its output).
#include <cstddef>
#include <string>

namespace reyes {

struct ProgramOutput {
  std::string rib;    // what it wrote before the 0377
  std::string error;  // why there is no answer, if there is none
};

// `commandLine` is the program and its arguments, split at white space. A
// program named with a '/' is found relative to `includingFile`'s
// directory; a bare name beside it, else on PATH. It has `timeoutSeconds`
// to answer, and at most `maxBytes` of answer; then it is killed.
ProgramOutput runProgram(const std::string& commandLine, const std::string& data, double detail,
                         const std::string& includingFile, double timeoutSeconds, size_t maxBytes);

}  // namespace reyes
