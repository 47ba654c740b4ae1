// RiSubdivisionMesh: the control mesh and its tags become an OpenSubdiv
// topology (Far::TopologyRefiner, never refined as a whole), and Bfr makes
// each base face's limit surface from its neighbourhood. See
// subdivision_mesh.h for what each face becomes.
//
// Tags (the RenderMan names, OpenSubdiv's rules):
//   "crease" [v0 v1 ... vk] [sharpness]: the edges of the chain, one
//     sharpness for all (or one per edge); 10 or more is infinitely sharp;
//   "corner" [v...] [sharpness (one, or one per vertex)];
//   "hole" [faces...]: those faces are not rendered (they still shape
//     their neighbours);
//   "interpolateboundary" [] or [0|1|2]: none (faces along the boundary are
//     not rendered), edges and corners (the default when the tag has no
//     argument), edges only. Without the tag: none;
//   "facevaryinginterpolateboundary" [0|1|2|3]: face-varying values
//     interpolated linearly over each face (0, the default: RenderMan's
//     "like varying"), smoothly with sharp corners (1), smoothly everywhere
//     (2), smoothly inside with linear boundaries (3), as OpenSubdiv's
//     FVAR_LINEAR_ALL, CORNERS_PLUS1, NONE and BOUNDARIES.
#include "core/geometry/subdivision_mesh.h"

#include <algorithm>
#include <cmath>
#include <cfloat>
#include <cstdint>
#include <numeric>
#include <unordered_set>

#include <opensubdiv/bfr/refinerSurfaceFactory.h>
#include <opensubdiv/far/error.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

#include "core/geometry/primvar_reader.h"
#include "core/geometry/subdivision_face.h"
#include "core/util/diagnostics.h"

namespace reyes {

namespace Far = OpenSubdiv::Far;
namespace Bfr = OpenSubdiv::Bfr;
namespace Sdc = OpenSubdiv::Sdc;

bool isKnownSubdivisionTag(const std::string& name) {
  return name == "crease" || name == "corner" || name == "hole" || name == "interpolateboundary" ||
         name == "facevaryinginterpolateboundary";
}

namespace {

// OpenSubdiv reports what it refuses through process-wide callbacks; they
// write to the message of the request being built on this thread.
thread_local std::string* osdMessage = nullptr;

void onOsdError(Far::ErrorType, const char* message) {
  if (osdMessage && osdMessage->empty()) *osdMessage = message;
}
void onOsdWarning(const char* message) {}

struct CaptureOsdMessages {
  explicit CaptureOsdMessages(std::string& message) {
    static const bool installed = [] {
      Far::SetErrorCallback(onOsdError);
      Far::SetWarningCallback(onOsdWarning);
      return true;
    }();
    (void)installed;
    osdMessage = &message;
  }
  ~CaptureOsdMessages() { osdMessage = nullptr; }
};

[[noreturn]] void fail(const PrimitiveSetup& setup, const std::string& message) {
  throw RibError(setup.loc, setup.request, message);
}

uint64_t edgeKey(int a, int b) {
  const uint32_t lo = uint32_t(std::min(a, b)), hi = uint32_t(std::max(a, b));
  return (uint64_t(hi) << 32) | lo;
}

double checkedSharpness(const PrimitiveSetup& setup, const std::string& tag, double s) {
  if (!std::isfinite(s) || s < 0)
    fail(setup, "\"" + tag + "\" tag: sharpness must be a non-negative number, got " + std::to_string(s));
  return s;
}

// The tags as OpenSubdiv takes them.
struct TagData {
  std::vector<int> creasePairs;
  std::vector<float> creaseWeights;
  std::vector<int> corners;
  std::vector<float> cornerWeights;
  std::vector<int> holes;
  Sdc::Options::VtxBoundaryInterpolation boundary = Sdc::Options::VTX_BOUNDARY_NONE;
  bool linearFaceVarying = true;
  Sdc::Options::FVarLinearInterpolation faceVarying = Sdc::Options::FVAR_LINEAR_ALL;
};

TagData readTags(const PrimitiveSetup& setup, const std::vector<SubdivisionTag>& tags, size_t faceCount,
                 size_t vertexCount, const std::vector<int>& nvertices, const std::vector<int>& vertices) {
  TagData t;
  std::unordered_set<uint64_t> edges;
  auto needEdges = [&] {
    if (!edges.empty()) return;
    size_t offset = 0;
    for (int n : nvertices) {
      for (int k = 0; k < n; ++k) edges.insert(edgeKey(vertices[offset + size_t(k)], vertices[offset + size_t((k + 1) % n)]));
      offset += size_t(n);
    }
  };
  auto vertexIndex = [&](const std::string& tag, int v) {
    if (v < 0 || size_t(v) >= vertexCount)
      fail(setup, "\"" + tag + "\" tag: vertex " + std::to_string(v) + " is not one of the mesh's " +
                      std::to_string(vertexCount) + " vertices");
    return v;
  };
  for (const SubdivisionTag& tag : tags) {
    const std::string& name = tag.name;
    if (name == "hole") {
      for (int f : tag.ints) {
        if (f < 0 || size_t(f) >= faceCount)
          fail(setup, "\"hole\" tag: face " + std::to_string(f) + " is not one of the mesh's " +
                          std::to_string(faceCount) + " faces");
        t.holes.push_back(f);
      }
    } else if (name == "crease") {
      if (tag.ints.size() < 2) fail(setup, "\"crease\" tag: needs at least 2 vertices, got " + std::to_string(tag.ints.size()));
      const size_t edgeCount = tag.ints.size() - 1;
      if (tag.floats.size() != 1 && tag.floats.size() != edgeCount)
        fail(setup, "\"crease\" tag: needs 1 sharpness (or 1 per edge, " + std::to_string(edgeCount) + "), got " +
                        std::to_string(tag.floats.size()));
      needEdges();
      for (size_t k = 0; k < edgeCount; ++k) {
        const int a = vertexIndex(name, tag.ints[k]), b = vertexIndex(name, tag.ints[k + 1]);
        if (!edges.count(edgeKey(a, b)))
          fail(setup, "\"crease\" tag: vertices " + std::to_string(a) + " and " + std::to_string(b) +
                          " are not joined by an edge of the mesh");
        t.creasePairs.push_back(a);
        t.creasePairs.push_back(b);
        t.creaseWeights.push_back(float(checkedSharpness(setup, name, tag.floats[tag.floats.size() == 1 ? 0 : k])));
      }
    } else if (name == "corner") {
      if (tag.floats.size() != 1 && tag.floats.size() != tag.ints.size())
        fail(setup, "\"corner\" tag: needs 1 sharpness (or 1 per vertex, " + std::to_string(tag.ints.size()) +
                        "), got " + std::to_string(tag.floats.size()));
      for (size_t k = 0; k < tag.ints.size(); ++k) {
        t.corners.push_back(vertexIndex(name, tag.ints[k]));
        t.cornerWeights.push_back(float(checkedSharpness(setup, name, tag.floats[tag.floats.size() == 1 ? 0 : k])));
      }
    } else if (name == "interpolateboundary") {
      const int mode = tag.ints.empty() ? 1 : tag.ints[0];
      switch (mode) {
        case 0: t.boundary = Sdc::Options::VTX_BOUNDARY_NONE; break;
        case 1: t.boundary = Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER; break;
        case 2: t.boundary = Sdc::Options::VTX_BOUNDARY_EDGE_ONLY; break;
        default: fail(setup, "\"interpolateboundary\" tag: expected 0, 1 or 2, got " + std::to_string(mode));
      }
    } else if (name == "facevaryinginterpolateboundary") {
      const int mode = tag.ints.empty() ? 1 : tag.ints[0];
      t.linearFaceVarying = mode == 0;
      switch (mode) {
        case 0: t.faceVarying = Sdc::Options::FVAR_LINEAR_ALL; break;
        case 1: t.faceVarying = Sdc::Options::FVAR_LINEAR_CORNERS_PLUS1; break;
        case 2: t.faceVarying = Sdc::Options::FVAR_LINEAR_NONE; break;
        case 3: t.faceVarying = Sdc::Options::FVAR_LINEAR_BOUNDARIES; break;
        default: fail(setup, "\"facevaryinginterpolateboundary\" tag: expected 0, 1, 2 or 3, got " + std::to_string(mode));
      }
    }
  }
  return t;
}

// A face-varying variable as an OpenSubdiv channel: the corners of a vertex
// with equal values share one value, so the variable is smooth across edges
// where its values agree and has a seam where they do not.
struct FaceVaryingChannel {
  std::vector<int> valueIndices;  // one per face corner
  std::shared_ptr<std::vector<double>> values;
  int count = 0;  // of values
};

FaceVaryingChannel makeChannel(const std::vector<double>& cornerValues, int components, const std::vector<int>& vertices) {
  const size_t n = vertices.size(), c = size_t(components);
  std::vector<uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  auto less = [&](uint32_t a, uint32_t b) {
    if (vertices[a] != vertices[b]) return vertices[a] < vertices[b];
    return std::lexicographical_compare(cornerValues.begin() + ptrdiff_t(a * c), cornerValues.begin() + ptrdiff_t(a * c + c),
                                        cornerValues.begin() + ptrdiff_t(b * c), cornerValues.begin() + ptrdiff_t(b * c + c));
  };
  std::sort(order.begin(), order.end(), less);
  FaceVaryingChannel ch;
  ch.valueIndices.resize(n);
  ch.values = std::make_shared<std::vector<double>>();
  int next = -1;
  for (size_t k = 0; k < n; ++k) {
    const uint32_t corner = order[k];
    if (k == 0 || less(order[k - 1], corner)) {
      ++next;
      ch.values->insert(ch.values->end(), cornerValues.begin() + ptrdiff_t(corner * c),
                        cornerValues.begin() + ptrdiff_t(corner * c + c));
    }
    ch.valueIndices[corner] = next;
  }
  ch.count = next + 1;
  return ch;
}

// The four corners (u0,v0), (u1,v0), (u0,v1), (u1,v1) of a Surface's domain
// as values of a variable that is linear over the face, from the face's
// corner values `at(k)` (k = 0 .. n-1).
template <typename At>
std::vector<double> domainCorners(const SubdivisionDomain& domain, int subFace, int n, int components, At at) {
  const size_t c = size_t(components);
  std::vector<double> out(4 * c);
  auto set = [&](int corner, auto value) {
    for (size_t m = 0; m < c; ++m) out[size_t(corner) * c + m] = value(m);
  };
  if (domain.kind == SubdivisionDomain::Kind::Triangle) {
    set(0, [&](size_t m) { return at(0)[m]; });
    set(1, [&](size_t m) { return at(1)[m]; });
    set(2, [&](size_t m) { return at(2)[m]; });
    set(3, [&](size_t m) { return at(2)[m]; });
  } else if (subFace < 0) {  // a quad
    set(0, [&](size_t m) { return at(0)[m]; });
    set(1, [&](size_t m) { return at(1)[m]; });
    set(2, [&](size_t m) { return at(3)[m]; });
    set(3, [&](size_t m) { return at(2)[m]; });
  } else {  // sub-face k: the corner, the midpoints of its two edges, the centre
    const int k = subFace, next = (k + 1) % n, prev = (k + n - 1) % n;
    set(0, [&](size_t m) { return at(k)[m]; });
    set(1, [&](size_t m) { return 0.5 * (at(k)[m] + at(next)[m]); });
    set(2, [&](size_t m) { return 0.5 * (at(prev)[m] + at(k)[m]); });
    set(3, [&](size_t m) {
      double sum = 0;
      for (int q = 0; q < n; ++q) sum += at(q)[m];
      return sum / n;
    });
  }
  return out;
}

}  // namespace

void makeSubdivisionMesh(const PrimitiveSetup& setup, const std::string& scheme, const std::vector<int>& nvertices,
                         const std::vector<int>& vertices, const std::vector<SubdivisionTag>& tags,
                         const ParamList& params, SurfaceList& out) {
  Sdc::SchemeType type;
  if (scheme == "catmull-clark")
    type = Sdc::SCHEME_CATMARK;
  else if (scheme == "loop")
    type = Sdc::SCHEME_LOOP;
  else if (scheme == "bilinear")
    type = Sdc::SCHEME_BILINEAR;
  else
    fail(setup, "unknown subdivision scheme \"" + scheme + "\" (expected \"catmull-clark\", \"loop\" or \"bilinear\")");

  // Counts and indices.
  size_t corners = 0;
  for (size_t f = 0; f < nvertices.size(); ++f) {
    if (nvertices[f] < 3)
      fail(setup, "nvertices[" + std::to_string(f) + "] is " + std::to_string(nvertices[f]) +
                      "; a face needs at least 3 vertices");
    if (type == Sdc::SCHEME_LOOP && nvertices[f] != 3)
      fail(setup, "\"loop\" subdivision needs triangles; face " + std::to_string(f) + " has " +
                      std::to_string(nvertices[f]) + " vertices");
    corners += size_t(nvertices[f]);
  }
  if (corners != vertices.size())
    fail(setup, "nvertices adds up to " + std::to_string(corners) + " but vertices has " +
                    std::to_string(vertices.size()));
  int maxIndex = -1;
  for (size_t k = 0; k < vertices.size(); ++k) {
    if (vertices[k] < 0)
      fail(setup, "vertices[" + std::to_string(k) + "] is negative (" + std::to_string(vertices[k]) + ")");
    maxIndex = std::max(maxIndex, vertices[k]);
  }
  if (nvertices.empty()) fail(setup, "the mesh has no faces");
  PrimvarCounts counts;
  counts.uniform = nvertices.size();
  counts.varying = counts.vertex = size_t(maxIndex) + 1;
  counts.faceVarying = vertices.size();
  PrimitiveData data = readPrimitiveData(setup, params, counts, Positions::Required);
  const TagData tagData = readTags(setup, tags, nvertices.size(), counts.vertex, nvertices, vertices);

  // Face-varying variables interpolated smoothly get a channel each.
  std::vector<FaceVaryingChannel> channels;
  std::vector<int> channelOf(data.vars.size(), -1);
  if (!tagData.linearFaceVarying)
    for (size_t k = 0; k < data.vars.size(); ++k) {
      const StorageClass s = data.vars[k].decl.storage;
      if (s != StorageClass::FaceVarying && s != StorageClass::FaceVertex) continue;
      channelOf[k] = int(channels.size());
      channels.push_back(makeChannel(data.vars[k].values, data.vars[k].components, vertices));
    }

  // The topology.
  Far::TopologyDescriptor desc;
  desc.numVertices = int(counts.vertex);
  desc.numFaces = int(nvertices.size());
  desc.numVertsPerFace = nvertices.data();
  desc.vertIndicesPerFace = vertices.data();
  desc.numCreases = int(tagData.creaseWeights.size());
  desc.creaseVertexIndexPairs = tagData.creasePairs.data();
  desc.creaseWeights = tagData.creaseWeights.data();
  desc.numCorners = int(tagData.corners.size());
  desc.cornerVertexIndices = tagData.corners.data();
  desc.cornerWeights = tagData.cornerWeights.data();
  desc.numHoles = int(tagData.holes.size());
  desc.holeIndices = tagData.holes.data();
  std::vector<Far::TopologyDescriptor::FVarChannel> fvar(channels.size());
  for (size_t k = 0; k < channels.size(); ++k) {
    fvar[k].numValues = channels[k].count;
    fvar[k].valueIndices = channels[k].valueIndices.data();
  }
  desc.numFVarChannels = int(fvar.size());
  desc.fvarChannels = fvar.data();
  Sdc::Options sdc;
  sdc.SetVtxBoundaryInterpolation(tagData.boundary);
  sdc.SetFVarLinearInterpolation(tagData.faceVarying);
  using RefinerFactory = Far::TopologyRefinerFactory<Far::TopologyDescriptor>;
  std::string osdError;
  std::unique_ptr<Far::TopologyRefiner> refiner;
  {
    CaptureOsdMessages capture(osdError);
    refiner.reset(RefinerFactory::Create(desc, RefinerFactory::Options(type, sdc)));
  }
  if (!refiner) fail(setup, "OpenSubdiv cannot use this mesh" + (osdError.empty() ? "" : ": " + osdError));
  const Far::TopologyLevel& level = refiner->GetLevel(0);

  // Camera-space positions for the patch points (divided by w: subdivision
  // is affine, so evaluating in camera space is the transformed limit).
  std::vector<double> points(3 * counts.vertex);
  for (size_t k = 0; k < counts.vertex; ++k) {
    const glm::dvec4 h = data.P[k];
    points[3 * k] = h.x / h.w, points[3 * k + 1] = h.y / h.w, points[3 * k + 2] = h.z / h.w;
  }
  // Vertex variables, shared by the faces' primvar sources.
  std::vector<std::shared_ptr<const std::vector<double>>> shared(data.vars.size());
  for (size_t k = 0; k < data.vars.size(); ++k) {
    if (data.vars[k].decl.storage == StorageClass::Vertex)
      shared[k] = std::make_shared<const std::vector<double>>(std::move(data.vars[k].values));
    else if (channelOf[k] >= 0)
      shared[k] = channels[size_t(channelOf[k])].values;
  }

  Bfr::RefinerSurfaceFactory<> factory(*refiner);
  std::vector<size_t> offsets(nvertices.size());
  for (size_t f = 0, o = 0; f < nvertices.size(); o += size_t(nvertices[f]), ++f) offsets[f] = o;

  for (size_t f = 0; f < nvertices.size(); ++f) {
    auto limit = std::make_shared<SubdivisionFaceLimit>();
    // False for a hole, and for a face with no limit surface (along a
    // boundary that is not interpolated).
    if (!factory.InitVertexSurface<double>(int(f), &limit->surface)) continue;
    limit->patchPoints.resize(3 * size_t(limit->surface.GetNumPatchPoints()));
    limit->surface.PreparePatchPoints(points.data(), 3, limit->patchPoints.data(), 3);
    glm::vec3 mag(0.0f);
    for (size_t k = 0; k < limit->patchPoints.size(); k += 3) {
      const glm::vec3 p(float(limit->patchPoints[k]), float(limit->patchPoints[k + 1]), float(limit->patchPoints[k + 2]));
      limit->hull.extend(p);
      mag = glm::max(mag, glm::abs(p));
    }
    limit->hull.min -= mag * (8.0f * FLT_EPSILON) + glm::vec3(FLT_MIN);
    limit->hull.max += mag * (8.0f * FLT_EPSILON) + glm::vec3(FLT_MIN);
    limit->faceVarying.resize(channels.size());
    for (size_t ch = 0; ch < channels.size(); ++ch)
      if (!factory.InitFaceVaryingSurface<double>(int(f), &limit->faceVarying[ch], int(ch)))
        fail(setup, "OpenSubdiv has no face-varying surface for face " + std::to_string(f));

    const int n = nvertices[f];
    const int* faceVertices = vertices.data() + offsets[f];
    const Bfr::Parameterization param = limit->surface.GetParameterization();
    struct Part {
      SubdivisionDomain domain;
      int subFace;
      unsigned midpointSides;
    };
    std::vector<Part> parts;
    if (param.GetType() == Bfr::Parameterization::QUAD) {
      // Sides v = 0, u = 1, v = 1, u = 0 are edges 0, 1, 2, 3 (counter-clockwise).
      static const int kSideOfEdge[4] = {0, 3, 1, 2};
      unsigned sides = 0;
      const auto edges = level.GetFaceEdges(int(f));
      for (int e = 0; e < edges.size() && e < 4; ++e) {
        const auto faces = level.GetEdgeFaces(edges[e]);
        for (int q = 0; q < faces.size(); ++q)
          if (faces[q] != int(f) && level.GetFaceVertices(faces[q]).size() != 4) sides |= 1u << kSideOfEdge[e];
      }
      parts.push_back({SubdivisionDomain{}, -1, sides});
    } else if (param.GetType() == Bfr::Parameterization::TRI) {
      SubdivisionDomain d;
      d.kind = SubdivisionDomain::Kind::Triangle;
      parts.push_back({d, -1, 0});
    } else {
      for (int k = 0; k < n; ++k) {
        const double origin[2] = {0, 0}, unit[2] = {1, 0};
        double a[2], b[2];
        param.ConvertNormalizedSubFaceToCoord(k, origin, a);
        param.ConvertNormalizedSubFaceToCoord(k, unit, b);
        SubdivisionDomain d;
        d.u0 = a[0], d.v0 = a[1], d.scale = b[0] - a[0];
        parts.push_back({d, k, 0});
      }
    }

    for (const Part& part : parts) {
      auto surface = std::make_unique<SubdivisionFace>(setup, limit, part.domain, part.midpointSides);
      for (size_t k = 0; k < data.vars.size(); ++k) {
        const PrimvarArray& a = data.vars[k];
        Primvar pv;
        pv.name = a.name;
        pv.decl = a.decl;
        pv.components = a.components;
        const size_t c = size_t(a.components);
        switch (a.decl.storage) {
          case StorageClass::Constant:
            pv.interp = Primvar::Interp::Constant;
            pv.values.assign(a.values.begin(), a.values.begin() + ptrdiff_t(c));
            break;
          case StorageClass::Uniform:
            pv.interp = Primvar::Interp::Constant;
            pv.values.assign(a.values.begin() + ptrdiff_t(f * c), a.values.begin() + ptrdiff_t(f * c + c));
            break;
          case StorageClass::Varying:
            pv.interp = Primvar::Interp::Bilinear;
            pv.values = domainCorners(part.domain, part.subFace, n, a.components,
                                      [&](int q) { return a.values.data() + size_t(faceVertices[q]) * c; });
            break;
          case StorageClass::FaceVarying:
          case StorageClass::FaceVertex:
            if (channelOf[k] < 0) {
              pv.interp = Primvar::Interp::Bilinear;
              pv.values = domainCorners(part.domain, part.subFace, n, a.components,
                                        [&](int q) { return a.values.data() + (offsets[f] + size_t(q)) * c; });
            } else {
              pv.interp = Primvar::Interp::Custom;
              pv.source = std::make_shared<SubdivisionPrimvarSource>(limit, channelOf[k], part.domain, shared[k],
                                                                     a.components);
            }
            break;
          case StorageClass::Vertex:
            pv.interp = Primvar::Interp::Custom;
            pv.source = std::make_shared<SubdivisionPrimvarSource>(limit, -1, part.domain, shared[k], a.components);
            break;
        }
        surface->primvars().vars.push_back(std::move(pv));
      }
      out.push_back(std::move(surface));
    }
  }
}

}  // namespace reyes
