#include "farm/content_hash.h"

#include <OpenImageIO/hash.h>

namespace reyes::farm {

std::string contentHash(std::string_view bytes) { return OIIO::SHA1::digest(bytes.data(), bytes.size()); }

}  // namespace reyes::farm
