#pragma once
// RiSubdivisionMesh: a Catmull-Clark, Loop or bilinear subdivision surface,
// evaluated on its limit through OpenSubdiv's Bfr (base face representation).
// Each face of the control mesh becomes Surfaces of its own (a quad one, a
// Loop triangle one with its v = 1 edge collapsed, any other n-gon one per
// corner, as OpenSubdiv's quadrangulated sub-faces), diced from the exact
// limit surface, so a face is refined only as finely as its own dicing rate
// asks. Storage classes: uniform one per face, varying and vertex one per
// vertex (max(index) + 1), facevarying one per face corner.
#include <string>
#include <vector>

#include "core/geometry/primitives.h"

namespace reyes {

// One tag of the request: its name and the integer and float arguments the
// nargs array gave it ("crease", "corner", "hole", "interpolateboundary",
// "facevaryinginterpolateboundary"; the RI layer drops and reports others).
struct SubdivisionTag {
  std::string name;
  std::vector<int> ints;
  std::vector<double> floats;
};

// The tags makeSubdivisionMesh understands.
bool isKnownSubdivisionTag(const std::string& name);

// scheme: "catmull-clark", "loop" or "bilinear". Throws RibError for bad
// counts, indices, tags or topology OpenSubdiv cannot use.
void makeSubdivisionMesh(const PrimitiveSetup& setup, const std::string& scheme, const std::vector<int>& nvertices,
                         const std::vector<int>& vertices, const std::vector<SubdivisionTag>& tags,
                         const ParamList& params, SurfaceList& out);

}  // namespace reyes
