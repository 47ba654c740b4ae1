#pragma once
// The texture functions of the built-in table (texture_builtins.cpp).
#include <string>
#include <vector>

#include "core/sl/builtins.h"

namespace reyes::sl {

void addTextureBuiltins(std::vector<Builtin>& table);
// texture, environment and shadow: the compiler passes "name"[channel]'s
// channel as their second argument.
bool isTextureLookup(const std::string& name);

}  // namespace reyes::sl
