#include "core/sl/preprocess.h"

extern "C" {
#include <mcpp_lib.h>
}

#include <cstdlib>
#include <fstream>
#include <mutex>
#include <sstream>

#include "core/sl/error.h"

namespace reyes::sl {

namespace {

std::mutex mcppMutex;

FileLoc locOf(const std::string& file, int line) {
  FileLoc l;
  l.file = std::make_shared<const std::string>(file);
  l.line = line;
  l.column = 1;
  return l;
}

// The first error in mcpp's diagnostics ("file:12: error: text"), if any.
bool firstError(const std::string& diagnostics, FileLoc& loc, std::string& message) {
  std::istringstream in(diagnostics);
  std::string line;
  while (std::getline(in, line)) {
    const size_t tag = line.find(": error: ");
    const size_t fatal = line.find(": fatal error: ");
    const size_t at = tag != std::string::npos ? tag : fatal;
    if (at == std::string::npos) continue;
    message = line.substr(at + (tag != std::string::npos ? 9 : 15));
    std::string where = line.substr(0, at);
    const size_t colon = where.rfind(':');
    int lineNo = 0;
    if (colon != std::string::npos) {
      lineNo = std::atoi(where.c_str() + colon + 1);
      where = where.substr(0, colon);
    }
    loc = locOf(where, lineNo);
    return true;
  }
  return false;
}

}  // namespace

std::string preprocessSl(const std::string& path, const std::vector<std::string>& includeDirs,
                         const std::vector<std::string>& defines) {
  {
    std::ifstream probe(path);
    if (!probe) throw SlError(locOf(path, 0), "cannot read the file");
  }
  std::vector<std::string> argv = {"mcpp", "-e", "utf8", "-W0"};
  for (auto& d : includeDirs) {
    argv.push_back("-I");
    argv.push_back(d);
  }
  for (auto& d : defines) {
    argv.push_back("-D");
    argv.push_back(d);
  }
  argv.push_back(path);
  std::vector<char*> cargv;
  for (auto& a : argv) cargv.push_back(a.data());
  cargv.push_back(nullptr);

  std::lock_guard<std::mutex> lock(mcppMutex);
  mcpp_use_mem_buffers(1);
  const int rc = mcpp_lib_main(int(cargv.size() - 1), cargv.data());
  const char* out = mcpp_get_mem_buffer(OUT);
  const char* err = mcpp_get_mem_buffer(ERR);
  std::string text = out ? out : "";
  std::string diagnostics = err ? err : "";
  FileLoc loc;
  std::string message;
  if (firstError(diagnostics, loc, message)) throw SlError(loc, message);
  if (rc != 0) throw SlError(locOf(path, 0), "the preprocessor failed: " + diagnostics);
  return text;
}

}  // namespace reyes::sl
