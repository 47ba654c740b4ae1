// RiPolygon (convex; concave input is triangulated anyway) and RiGeneralPolygon
// (an outer loop and holes). Uniform: 1; varying, vertex, facevarying: one per vertex.
#include <cstdint>

#include "core/geometry/polygon_face.h"
#include "core/util/diagnostics.h"

namespace reyes {

namespace {

// "P" (or "Pw"), the positions readPrimitiveData will use.
const Param& positions(const PrimitiveSetup& setup, const ParamList& params) {
  for (const char* name : {"P", "Pw"}) {
    const Param* p = params.find(name);
    if (p && !p->decl.isString()) return *p;
  }
  throw RibError(setup.loc, setup.request, "missing \"P\" (or \"Pw\")");
}

// The vertex count the positions imply, before the full check.
size_t impliedVertexCount(const Param& positions) { return positions.numbers.size() / (positions.name == "P" ? 3 : 4); }

// Whether the first n vertices lie on one line, exactly, read straight from
// "P" or "Pw". Such a loop has no area in any space (linear and projective
// maps keep a line a line), so the polygon is dropped before its vertices
// are copied and transformed: a "P" of 30 million zeros costs no more than
// its array. (A w of 0 gives no line; readPrimitiveData reports it.)
bool onOneLine(const Param& positions, size_t n) {
  const size_t stride = positions.name == "P" ? 3 : 4;
  auto point = [&](size_t k) {
    const double* x = &positions.numbers[k * stride];
    return glm::dvec3(x[0], x[1], x[2]) / (stride == 4 ? x[3] : 1.0);
  };
  const glm::dvec3 a = point(0);
  size_t k = 1;
  while (k < n && point(k) == a) ++k;
  if (k == n) return true;
  const glm::dvec3 direction = point(k) - a;
  for (++k; k < n; ++k)
    if (glm::cross(direction, point(k) - a) != glm::dvec3(0.0)) return false;
  return true;
}

// A face with no area, as PolygonFaceBuilder counts it; its primitive
// variables count as read (they would have been, had it an area).
void dropWithoutArea(const PrimitiveSetup& setup, const ParamList& params) {
  for (const Param& p : params.params())
    if (!p.decl.isString()) p.used = true;
  if (setup.degenerateFaces) ++*setup.degenerateFaces;
}

void addFace(const PrimitiveSetup& setup, const ParamList& params, std::vector<size_t> loops, size_t n,
             SurfaceList& out) {
  if (onOneLine(positions(setup, params), loops[0])) return dropWithoutArea(setup, params);
  PrimvarCounts counts;
  counts.uniform = 1;
  counts.varying = counts.vertex = counts.faceVarying = n;
  const PrimitiveData data = readPrimitiveData(setup, params, counts, Positions::Required);
  std::vector<int> identity(n);
  for (size_t k = 0; k < n; ++k) identity[k] = int(k);
  PolygonFace face;
  face.loopSizes = std::move(loops);
  face.vertexIndex = identity.data();
  PolygonFaceBuilder(setup, data).add(face, out);
}

}  // namespace

void makePolygon(const PrimitiveSetup& setup, const ParamList& params, SurfaceList& out) {
  const size_t n = impliedVertexCount(positions(setup, params));
  if (n < 3) throw RibError(setup.loc, setup.request, "expected at least 3 vertices, got " + std::to_string(n));
  if (n > size_t(INT32_MAX)) throw RibError(setup.loc, setup.request, "too many vertices");
  addFace(setup, params, {n}, n, out);
}

void makeGeneralPolygon(const PrimitiveSetup& setup, const std::vector<int>& nverticesPerLoop, const ParamList& params,
                        SurfaceList& out) {
  if (nverticesPerLoop.empty()) throw RibError(setup.loc, setup.request, "expected at least one loop");
  std::vector<size_t> loops;
  uint64_t total = 0;
  for (size_t l = 0; l < nverticesPerLoop.size(); ++l) {
    const int c = nverticesPerLoop[l];
    if (c < 0)
      throw RibError(setup.loc, setup.request,
                     "nvertices[" + std::to_string(l) + "] is negative (" + std::to_string(c) + ")");
    loops.push_back(size_t(c));
    total += uint64_t(c);
  }
  if (loops[0] < 3)
    throw RibError(setup.loc, setup.request,
                   "the outer loop needs at least 3 vertices, got " + std::to_string(loops[0]));
  if (total > uint64_t(INT32_MAX)) throw RibError(setup.loc, setup.request, "too many vertices");
  const size_t n = impliedVertexCount(positions(setup, params));
  if (n != total)
    throw RibError(setup.loc, setup.request,
                   "nvertices add up to " + std::to_string(total) + " vertices but \"P\" has " + std::to_string(n));
  addFace(setup, params, std::move(loops), n, out);
}

}  // namespace reyes
