// Transformations and named coordinate systems. The current transformation
// (ctm_) maps the current coordinate system to camera space, composed in
// double. Inside the world block, Identity and Transform are relative to the
// world coordinate system (CTM = cameraFromWorld * M), as in PRMan and Aqsis.
#include "core/ri/context.h"
#include "core/ri/request_args.h"
#include "core/ri/transforms.h"
#include "core/util/quote.h"

namespace reyes {

namespace {
glm::dmat4 ribMatrix(RequestArgs& args) {
  const auto v = args.numbers<16>();
  args.expectEnd();
  return matrixFromRib(v.data());
}

bool isStandardSpace(const std::string& name) {
  for (const char* s : {"camera", "world", "object", "current", "shader", "screen", "raster", "NDC"})
    if (name == s) return true;
  return false;
}
}  // namespace

// Identity
void RiContext::identity(RequestArgs& args) {
  args.expectEnd();
  ctm_ = inWorld_ ? cameraFromWorld_ : glm::dmat4(1.0);
}

// Transform [16 numbers]  (RIB row-vector order, translation last)
void RiContext::transform(RequestArgs& args) {
  glm::dmat4 m = ribMatrix(args);
  setTransform(inWorld_ ? cameraFromWorld_ * m : m, args);
}

// ConcatTransform [16 numbers]
void RiContext::concatTransformRequest(RequestArgs& args) { concatTransform(ribMatrix(args), args); }

// Translate dx dy dz
void RiContext::translate(RequestArgs& args) {
  const auto v = args.numbers<3>();
  args.expectEnd();
  concatTransform(translation({v[0], v[1], v[2]}), args);
}

// Rotate angle dx dy dz
void RiContext::rotate(RequestArgs& args) {
  const auto v = args.numbers<4>();
  args.expectEnd();
  std::optional<glm::dmat4> r = rotation(v[0], {v[1], v[2], v[3]});
  if (!r) args.fail("the rotation axis is zero; ignored");
  concatTransform(*r, args);
}

// Scale sx sy sz
void RiContext::scale(RequestArgs& args) {
  const auto v = args.numbers<3>();
  args.expectEnd();
  concatTransform(scaling({v[0], v[1], v[2]}), args);
}

// Skew angle dx1 dy1 dz1 dx2 dy2 dz2
void RiContext::skewRequest(RequestArgs& args) {
  const auto v = args.numbers<7>();
  args.expectEnd();
  std::optional<glm::dmat4> m = skew(v[0], {v[1], v[2], v[3]}, {v[4], v[5], v[6]});
  if (!m)
    args.fail("the axes must be non-zero and not parallel, and the angle less than the angle between them; ignored");
  concatTransform(*m, args);
}

// Perspective fov
void RiContext::perspectiveRequest(RequestArgs& args) {
  double fov = args.number();
  args.expectEnd();
  if (!(fov > 0 && fov < 180)) args.fail("fov must be between 0 and 180 degrees; ignored");
  concatTransform(perspective(fov), args);
}

// CoordinateSystem "name"  (also ScopedCoordinateSystem, not scoped yet)
void RiContext::coordinateSystem(RequestArgs& args) {
  const FileLoc at = args.nextLoc();
  std::string name = args.string("a coordinate system name");
  args.expectEnd();
  if (name.empty() || isStandardSpace(name))
    args.fail(at, quote(name) + " is a standard coordinate system and cannot be redefined");
  coordinateSystems_[name] = ctm_;
}

// CoordSysTransform "name"  ("camera", "world", "object" or a CoordinateSystem name)
void RiContext::coordSysTransform(RequestArgs& args) {
  const FileLoc at = args.nextLoc();
  std::string name = args.string("a coordinate system name");
  args.expectEnd();
  if (name == "camera") {
    ctm_ = glm::dmat4(1.0);
  } else if (name == "world") {
    if (!inWorld_) args.fail(at, "the world coordinate system is defined only after WorldBegin");
    ctm_ = cameraFromWorld_;
  } else if (name == "object" || name == "current") {
    // Already there.
  } else if (auto it = coordinateSystems_.find(name); it != coordinateSystems_.end()) {
    ctm_ = it->second;
  } else if (isStandardSpace(name)) {
    args.fail(at, "CoordSysTransform to " + quote(name) + " is not supported");
  } else {
    args.fail(at, "unknown coordinate system " + quote(name));
  }
}

}  // namespace reyes
