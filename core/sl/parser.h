#pragma once
// A recursive-descent parser for the Shading Language (RISpec 3.2 chapter 11
// and 12): shader and function definitions, declarations, statements and
// expressions with the Shading Language's operator precedence
// (lowest first: = ?: || && ==,!= <,> +,- ^ *,/ . unary cast).
#include <vector>

#include "core/sl/ast.h"
#include "core/sl/lexer.h"

namespace reyes::sl {

// Throws SlError at the first syntax error.
SourceFile parseSl(const std::vector<Token>& tokens);

}  // namespace reyes::sl
