#include "core/geometry/polygon_face.h"

#include <cmath>
#include <numbers>
#include <numeric>

#include "core/geometry/bilinear_patch.h"

namespace reyes {

namespace {

// The polygon in its dominant plane, wound counter-clockwise for `normal`.
struct Plane2D {
  int ax, ay;
  double flip;
  explicit Plane2D(const glm::dvec3& n) {
    const glm::dvec3 a = glm::abs(n);
    const int k = a.x >= a.y && a.x >= a.z ? 0 : a.y >= a.z ? 1 : 2;
    ax = (k + 1) % 3;
    ay = (k + 2) % 3;
    flip = n[k] < 0 ? -1.0 : 1.0;
  }
  glm::dvec2 operator()(const glm::dvec3& p) const { return {p[ax], flip * p[ay]}; }
};

double cross2(const glm::dvec2& a, const glm::dvec2& b) { return a.x * b.y - a.y * b.x; }

// Convex and simple (all turns left or straight, turning once around).
bool isConvex(const std::vector<glm::dvec3>& pts, const glm::dvec3& n, bool strict) {
  const Plane2D plane(n);
  const size_t m = pts.size();
  double turning = 0;
  for (size_t i = 0; i < m; ++i) {
    const glm::dvec2 a = plane(pts[i]), b = plane(pts[(i + 1) % m]), c = plane(pts[(i + 2) % m]);
    const glm::dvec2 e0 = b - a, e1 = c - b;
    const double x = cross2(e0, e1);
    if (x < 0 || (strict && !(x > 0))) return false;
    turning += std::atan2(x, glm::dot(e0, e1));
  }
  return std::abs(turning - 2.0 * std::numbers::pi) < 1e-6;
}

bool isPlanar(const std::vector<glm::dvec3>& pts, const glm::dvec3& n) {
  const glm::dvec3 u = glm::normalize(n);
  glm::dvec3 c(0.0);
  double size = 0;
  for (const glm::dvec3& p : pts) c += p;
  c /= double(pts.size());
  for (const glm::dvec3& p : pts) size = std::max(size, glm::length(p - c));
  for (const glm::dvec3& p : pts)
    if (std::abs(glm::dot(p - c, u)) > 1e-4 * size) return false;
  return true;
}

// A triangle with (numerically) no area.
bool degenerate(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const glm::dvec3 e0 = b - a, e1 = c - a;
  const double x = glm::length(glm::cross(e0, e1));
  return !(x > 1e-14 * glm::length(e0) * glm::length(e1));
}

}  // namespace

void PolygonFaceBuilder::addPatch(const PolygonFace& face, const std::array<uint32_t, 4>& corners,
                                  const glm::dvec3& normal, SurfaceList& out) {
  std::array<glm::dvec4, 4> P;
  std::array<glm::dvec2, 4> st;
  PrimvarSelection sel;
  sel.uniform = face.uniformIndex;
  for (size_t k = 0; k < 4; ++k) {
    const size_t vi = size_t(face.vertexIndex[corners[k]]);
    P[k] = glm::dvec4(points_[corners[k]], 1.0);
    st[k] = glm::dvec2(data_.objectP(vi));
    sel.varying[k] = sel.vertex[k] = vi;
    sel.faceVarying[k] = face.faceVaryingOffset + corners[k];
  }
  auto patch = std::make_unique<BilinearPatch>(setup_, P);
  patch->setPlaneNormal(normal);
  patch->setDefaultTextureCoordinates(st);
  selectPrimvars(data_, sel, Basis::bezier(), Basis::bezier(), patch->primvars());
  out.push_back(std::move(patch));
}

bool PolygonFaceBuilder::add(const PolygonFace& face, SurfaceList& out) {
  const size_t total = std::accumulate(face.loopSizes.begin(), face.loopSizes.end(), size_t(0));
  points_.resize(total);
  for (size_t k = 0; k < total; ++k) {
    const glm::dvec4 h = data_.P[size_t(face.vertexIndex[k])];
    points_[k] = glm::dvec3(h) / h.w;
  }
  const size_t before = out.size();
  const size_t n0 = face.loopSizes.empty() ? 0 : face.loopSizes[0];
  if (n0 >= 3) {
    const glm::dvec3 normal = newellNormal(points_.data(), n0);
    const double area = glm::length(normal);
    if (area > 0 && std::isfinite(area)) {
      bool done = false;
      const bool simple = face.loopSizes.size() == 1;
      if (simple && n0 == 3) {
        if (!degenerate(points_[0], points_[1], points_[2])) addPatch(face, {0, 1, 2, 2}, normal, out);
        done = true;
      } else if (simple && n0 == 4 && isConvex(points_, normal, true) && isPlanar(points_, normal)) {
        addPatch(face, {0, 1, 3, 2}, normal, out);
        done = true;
      } else if (simple && isConvex(points_, normal, false)) {
        for (uint32_t i = 1; i + 1 < n0; ++i)
          if (!degenerate(points_[0], points_[i], points_[i + 1])) addPatch(face, {0, i, i + 1, i + 1}, normal, out);
        done = true;
      }
      if (!done && triangulate(points_.data(), face.loopSizes, tri_)) {
        for (const auto& t : tri_.triangles)
          if (!degenerate(points_[t[0]], points_[t[1]], points_[t[2]]))
            addPatch(face, {t[0], t[1], t[2], t[2]}, normal, out);
      }
    }
  }
  if (out.size() > before) return true;
  if (setup_.degenerateFaces) ++*setup_.degenerateFaces;
  return false;
}

}  // namespace reyes
