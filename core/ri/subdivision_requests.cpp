// SubdivisionMesh and HierarchicalSubdivisionMesh: the tag arrays split into
// one SubdivisionTag each, then core/geometry/subdivision_mesh.h builds it.
#include "core/geometry/subdivision_mesh.h"
#include "core/ri/context.h"
#include "core/ri/request_args.h"
#include "core/util/quote.h"

namespace reyes {

namespace {

std::vector<int> nonNegative(RequestArgs& args, const std::string& what, int minimum) {
  const FileLoc at = args.nextLoc();
  std::vector<int> v = args.integerArray(what);
  for (int x : v)
    if (x < minimum) args.fail(at, what + " must be at least " + std::to_string(minimum) + ", got " + std::to_string(x));
  return v;
}

// tags nargs intargs floatargs [stringargs]: nargs gives, per tag, how many
// integers and floats (and, when it has three entries per tag, strings) it
// takes from the arrays, in order. Arrays longer than the counts ask for are
// accepted (exporters write [0] for an empty array).
std::vector<SubdivisionTag> readTags(RequestArgs& args, bool hierarchical) {
  std::vector<SubdivisionTag> tags;
  if (args.atEnd() || args.nextIsString()) return tags;  // no tags: the parameter list follows
  const Value& names = args.value("the tag names");
  if (!names.isStringy() || names.kind == Value::Kind::String)
    args.fail(names.loc, "expected the tag names (an array of strings), got " + names.describe());
  const FileLoc nargsAt = args.nextLoc();
  const std::vector<int> nargs = nonNegative(args, "the tag argument counts", 0);
  const std::vector<int> ints = args.integerArray("the integer tag arguments");
  const std::vector<double> floats = args.numberArray("the float tag arguments");
  const size_t ntags = names.strings.size();
  const bool withStrings = hierarchical || (ntags > 0 && nargs.size() == 3 * ntags && nargs.size() != 2 * ntags);
  if (withStrings) {
    const Value& strings = args.value("the string tag arguments");
    if (!strings.isStringy() || strings.kind == Value::Kind::String)
      args.fail(strings.loc, "expected the string tag arguments (an array of strings), got " + strings.describe());
  }
  const size_t per = withStrings ? 3 : 2;
  if (nargs.size() != per * ntags)
    args.fail(nargsAt, "expected " + std::to_string(per * ntags) + " tag argument counts (" + std::to_string(per) +
                           " per tag), got " + std::to_string(nargs.size()));
  size_t nextInt = 0, nextFloat = 0;
  for (size_t k = 0; k < ntags; ++k) {
    const size_t ni = size_t(nargs[per * k]), nf = size_t(nargs[per * k + 1]);
    if (nextInt + ni > ints.size() || nextFloat + nf > floats.size())
      args.fail(nargsAt, "tag " + quote(names.strings[k]) + " takes " + std::to_string(ni) + " integer and " +
                             std::to_string(nf) + " float arguments, more than the arrays have left");
    SubdivisionTag tag;
    tag.name = names.strings[k];
    tag.ints.assign(ints.begin() + ptrdiff_t(nextInt), ints.begin() + ptrdiff_t(nextInt + ni));
    tag.floats.assign(floats.begin() + ptrdiff_t(nextFloat), floats.begin() + ptrdiff_t(nextFloat + nf));
    nextInt += ni;
    nextFloat += nf;
    if (!isKnownSubdivisionTag(tag.name)) {
      args.sink().warning(names.loc, args.name(), "unknown subdivision tag " + quote(tag.name) + "; ignored");
      continue;
    }
    tags.push_back(std::move(tag));
  }
  return tags;
}

}  // namespace

// SubdivisionMesh scheme [nvertices] [vertices] [tags] [nargs] [intargs] [floatargs] ...parameterlist...
// (the four tag arrays may be left out together).
void RiContext::subdivisionMesh(RequestArgs& args) {
  const std::string scheme = args.string("the subdivision scheme");
  std::vector<int> nvertices = nonNegative(args, "the vertex counts", 1);
  std::vector<int> vertices = nonNegative(args, "the vertex indices", 0);
  std::vector<SubdivisionTag> tags = readTags(args, args.name() == "HierarchicalSubdivisionMesh");
  ParamList params = args.params();
  addPrimitive(args, params, [&](const PrimitiveSetup& setup, SurfaceList& built) {
    makeSubdivisionMesh(setup, scheme, nvertices, vertices, tags, params, built);
  });
}

}  // namespace reyes
