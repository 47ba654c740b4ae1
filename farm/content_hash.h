#pragma once
// Content hashes naming shipped files and scenes (BLAKE2b-256 from libsodium, hex): a server keeps
// what it has by hash and never loads the same bytes twice.
#include <string>
#include <string_view>

namespace reyes::farm {

std::string contentHash(std::string_view bytes);

}  // namespace reyes::farm
