#pragma once
// A string as a JSON string literal (quotes, backslashes and control
// characters escaped), for the statistics files the commands write.
#include <string>

namespace reyes {

std::string jsonString(const std::string& s);

}  // namespace reyes
