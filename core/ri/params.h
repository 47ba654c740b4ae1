#pragma once
// Moved to core/scene/params.h (the graphics state's plain values sit below
// geometry and shading); this forward keeps code written against the old
// path building until it is updated.
#include "core/scene/params.h"
