#pragma once
// Content hashes naming shipped files and scenes (SHA-1, hex): a server keeps
// what it has by hash and never loads the same bytes twice.
#include <string>
#include <string_view>

namespace reyes::farm {

std::string contentHash(std::string_view bytes);

}  // namespace reyes::farm
