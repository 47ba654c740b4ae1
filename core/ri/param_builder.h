#pragma once
// Turns the "name" value pairs that end most requests into a ParamList typed
// by their declarations (inline, request-specific, or the Declare table).
#include <cstddef>

#include "core/ri/declarations.h"
#include "core/scene/params.h"
#include "core/rib/request.h"
#include "core/util/diagnostics.h"

namespace reyes {

// What to do with a name that nothing declares.
enum class UndeclaredParams {
  WarnAndSkip,  // shader and geometry parameters: a warning at the name, the pair is dropped
  InferType,    // display and hider parameters belong to their drivers: numbers are floats, strings strings
};

// Reads request.values[first...] as "name" value pairs, moving their arrays
// into the list (a 30-million-number "P" is not copied). Each value must match
// its declaration: strings for string types, numbers otherwise (integers for
// integer types), in a multiple of the declaration's components. A mismatch
// throws RibError at the parameter's name. `specific` (if given) is looked up
// before `declarations`, an inline declaration ("uniform float Kd") before both.
ParamList buildParamList(Request& request, size_t first, const DeclarationTable& declarations, DiagnosticSink& sink,
                         UndeclaredParams undeclared = UndeclaredParams::WarnAndSkip,
                         const DeclarationTable* specific = nullptr);

// Warns at each parameter nobody read (a misspelt name, or one the shader or
// primitive does not take).
void warnUnusedParams(const ParamList& params, const std::string& request, const std::string& user,
                      DiagnosticSink& sink);

}  // namespace reyes
