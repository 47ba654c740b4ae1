#pragma once
// The hash naming a shipped scene: over its main path and every file's path
// and content hash, so a change to any archive makes a new scene.
#include <string>

#include "farm/protocol.h"

namespace reyes::farm {

std::string sceneHash(const wire::Scene& scene);

}  // namespace reyes::farm
