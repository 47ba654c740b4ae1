// SubdivisionMesh: the limit surface each face dices from, against
// OpenSubdiv's other evaluation path (Far: one uniform refinement, then the
// limit masks at the refined vertices, which lie at known (face, u, v) of the
// base mesh) and against analytic values (a cube's corner, infinitely sharp
// creases); tags, storage classes, bounds, normals and bad input.
#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

#include "core/geometry/geometry_test_util.h"
#include "core/geometry/subdivision_face.h"
#include "core/geometry/subdivision_mesh.h"

namespace reyes {
namespace {

using namespace reyes::test;
namespace Far = OpenSubdiv::Far;
namespace Sdc = OpenSubdiv::Sdc;

struct Mesh {
  std::vector<int> nvertices, vertices;
  std::vector<glm::dvec3> P;
};

// Outward faces, counter-clockwise seen from outside (right-handed).
Mesh cube() {
  Mesh m;
  m.P = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1}, {-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}};
  m.nvertices = {4, 4, 4, 4, 4, 4};
  m.vertices = {0, 3, 2, 1, 4, 5, 6, 7, 0, 1, 5, 4, 2, 3, 7, 6, 0, 4, 7, 3, 1, 2, 6, 5};
  return m;
}

// A pentagonal prism, slightly irregular: two pentagons (sub-faces) and five quads.
Mesh prism() {
  Mesh m;
  for (int z = 0; z < 2; ++z)
    for (int k = 0; k < 5; ++k) {
      const double a = 2 * 3.14159265358979 * k / 5 + 0.1 * z;
      m.P.push_back({(1 + 0.1 * k) * std::cos(a), std::sin(a), 2.0 * z - 1});
    }
  m.nvertices = {5, 5};
  m.vertices = {4, 3, 2, 1, 0, 5, 6, 7, 8, 9};
  for (int k = 0; k < 5; ++k) {
    const int n = (k + 1) % 5;
    m.nvertices.push_back(4);
    m.vertices.insert(m.vertices.end(), {k, n, n + 5, k + 5});
  }
  return m;
}

// A tetrahedron for Loop.
Mesh tetrahedron() {
  Mesh m;
  m.P = {{1, 1, 1}, {-1, -1, 1}, {-1, 1, -1}, {1, -1, -1}};
  m.nvertices = {3, 3, 3, 3};
  m.vertices = {0, 1, 3, 0, 2, 1, 0, 3, 2, 1, 2, 3};
  return m;
}

// A 3 x 3 grid of quads in the plane z = x y / 8 (open).
Mesh sheet() {
  Mesh m;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) m.P.push_back({double(i), double(j), i * j / 8.0});
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) {
      m.nvertices.push_back(4);
      m.vertices.insert(m.vertices.end(), {j * 4 + i, j * 4 + i + 1, (j + 1) * 4 + i + 1, (j + 1) * 4 + i});
    }
  return m;
}

Param positions(const Mesh& m) {
  std::vector<double> x;
  for (const glm::dvec3& p : m.P) x.insert(x.end(), {p.x, p.y, p.z});
  return param("P", x);
}

SurfaceList build(const Mesh& m, const std::vector<SubdivisionTag>& tags = {}, const std::string& scheme = "catmull-clark",
                  std::vector<Param> extra = {}, const glm::dmat4& xf = glm::dmat4(1.0)) {
  extra.push_back(positions(m));
  const ParamList ps = params(std::move(extra));
  SurfaceList out;
  makeSubdivisionMesh(makeSetup("SubdivisionMesh", xf), scheme, m.nvertices, m.vertices, tags, ps, out);
  return out;
}

glm::dvec3 at(const Surface& s, float u, float v) {
  glm::vec3 p;
  s.evaluatePositions(&u, &v, 1, &p);
  return glm::dvec3(p);
}

// Far's limit positions of the vertices of one uniform refinement.
struct FarPoint {
  glm::dvec3 p{0.0};
  void Clear() { p = glm::dvec3(0.0); }
  void AddWithWeight(const FarPoint& src, double w) { p += w * src.p; }
};

std::vector<glm::dvec3> farLimit(const Mesh& m, Sdc::SchemeType scheme, const std::vector<SubdivisionTag>& tags,
                                 std::unique_ptr<Far::TopologyRefiner>& refiner) {
  std::vector<int> creasePairs, corners;
  std::vector<float> creaseWeights, cornerWeights;
  Sdc::Options options;
  options.SetVtxBoundaryInterpolation(Sdc::Options::VTX_BOUNDARY_NONE);
  for (const SubdivisionTag& t : tags) {
    if (t.name == "crease")
      for (size_t k = 0; k + 1 < t.ints.size(); ++k) {
        creasePairs.insert(creasePairs.end(), {t.ints[k], t.ints[k + 1]});
        creaseWeights.push_back(float(t.floats[0]));
      }
    if (t.name == "corner")
      for (int v : t.ints) corners.push_back(v), cornerWeights.push_back(float(t.floats[0]));
    if (t.name == "interpolateboundary") options.SetVtxBoundaryInterpolation(Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER);
  }
  Far::TopologyDescriptor d;
  d.numVertices = int(m.P.size());
  d.numFaces = int(m.nvertices.size());
  d.numVertsPerFace = m.nvertices.data();
  d.vertIndicesPerFace = m.vertices.data();
  d.numCreases = int(creaseWeights.size());
  d.creaseVertexIndexPairs = creasePairs.data();
  d.creaseWeights = creaseWeights.data();
  d.numCorners = int(corners.size());
  d.cornerVertexIndices = corners.data();
  d.cornerWeights = cornerWeights.data();
  using Factory = Far::TopologyRefinerFactory<Far::TopologyDescriptor>;
  refiner.reset(Factory::Create(d, Factory::Options(scheme, options)));
  Far::TopologyRefiner::UniformOptions uniform(1);
  uniform.orderVerticesFromFacesFirst = true;  // face points, edge points, vertex points
  uniform.fullTopologyInLastLevel = true;      // Limit() needs it
  refiner->RefineUniform(uniform);
  std::vector<FarPoint> base(m.P.size()), level1(size_t(refiner->GetLevel(1).GetNumVertices()));
  for (size_t k = 0; k < m.P.size(); ++k) base[k].p = m.P[k];
  Far::PrimvarRefinerReal<double> primvars(*refiner);
  FarPoint* src = base.data();
  FarPoint* refined = level1.data();
  primvars.Interpolate(1, src, refined);
  std::vector<FarPoint> limit(level1.size());
  FarPoint* limitPoints = limit.data();
  primvars.Limit(refined, limitPoints);
  std::vector<glm::dvec3> out;
  for (const FarPoint& p : limit) out.push_back(p.p);
  return out;
}

// Where each refined vertex lies on the base mesh, as (surface index, u, v)
// for the Surfaces makeSubdivisionMesh makes (in face order; an n-gon's
// sub-faces in corner order; a Loop triangle's third corner at v = 1).
struct Site {
  size_t surface;
  float u, v;
};
std::vector<Site> refinedSites(const Mesh& m, const Far::TopologyRefiner& refiner, bool loop) {
  const Far::TopologyLevel& level = refiner.GetLevel(0);
  std::vector<size_t> first;  // first surface of each face
  size_t count = 0;
  for (int n : m.nvertices) first.push_back(count), count += (n == 4 || loop) ? 1 : size_t(n);
  auto corner = [&](int f, int k) -> Site {  // vertex k of face f
    const int n = m.nvertices[size_t(f)];
    if (loop) return {first[size_t(f)], k == 1 ? 1.0f : 0.0f, k == 2 ? 1.0f : 0.0f};
    if (n != 4) return {first[size_t(f)] + size_t(k), 0, 0};
    const float uv[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    return {first[size_t(f)], uv[k][0], uv[k][1]};
  };
  auto edgeMid = [&](int f, int k) -> Site {  // midpoint of edge k (vertex k to k + 1) of face f
    const int n = m.nvertices[size_t(f)];
    if (loop) {
      const float uv[3][2] = {{0.5f, 0}, {1, 0.5f}, {0, 0.5f}};
      return {first[size_t(f)], uv[k][0], uv[k][1]};
    }
    if (n != 4) return {first[size_t(f)] + size_t(k), 1, 0};
    const float uv[4][2] = {{0.5f, 0}, {1, 0.5f}, {0.5f, 1}, {0, 0.5f}};
    return {first[size_t(f)], uv[k][0], uv[k][1]};
  };
  std::vector<Site> sites;
  if (!loop)
    for (int f = 0; f < level.GetNumFaces(); ++f)
      sites.push_back(m.nvertices[size_t(f)] == 4 ? Site{first[size_t(f)], 0.5f, 0.5f} : Site{first[size_t(f)], 1, 1});
  for (int e = 0; e < level.GetNumEdges(); ++e) {
    const int f = level.GetEdgeFaces(e)[0];
    const auto edges = level.GetFaceEdges(f);
    int k = 0;
    while (edges[k] != e) ++k;
    sites.push_back(edgeMid(f, k));
  }
  for (int v = 0; v < level.GetNumVertices(); ++v) {
    const int f = level.GetVertexFaces(v)[0];
    const auto verts = level.GetFaceVertices(f);
    int k = 0;
    while (verts[k] != v) ++k;
    sites.push_back(corner(f, k));
  }
  return sites;
}

void expectMatchesFar(const Mesh& m, const std::vector<SubdivisionTag>& tags, const std::string& scheme) {
  const bool loop = scheme == "loop";
  const SurfaceList surfaces = build(m, tags, scheme);
  std::unique_ptr<Far::TopologyRefiner> refiner;
  const std::vector<glm::dvec3> truth = farLimit(m, loop ? Sdc::SCHEME_LOOP : Sdc::SCHEME_CATMARK, tags, refiner);
  const std::vector<Site> sites = refinedSites(m, *refiner, loop);
  ASSERT_EQ(sites.size(), truth.size());
  for (size_t k = 0; k < sites.size(); ++k) {
    ASSERT_LT(sites[k].surface, surfaces.size());
    const glm::dvec3 p = at(*surfaces[sites[k].surface], sites[k].u, sites[k].v);
    // Float positions of points about 1 from the origin.
    EXPECT_LT(glm::length(p - truth[k]), 1e-6) << scheme << " refined vertex " << k << ": " << p.x << " " << p.y
                                               << " " << p.z << " vs " << truth[k].x << " " << truth[k].y << " "
                                               << truth[k].z;
  }
}

TEST(SubdivisionMesh, CubeLimitMatchesOpenSubdivsLimitMasks) { expectMatchesFar(cube(), {}, "catmull-clark"); }

TEST(SubdivisionMesh, NgonSubFacesMatchOpenSubdivsLimitMasks) {
  const Mesh m = prism();
  EXPECT_EQ(build(m).size(), 5u + 5u + 5u);  // two pentagons of 5 sub-faces, 5 quads
  expectMatchesFar(m, {}, "catmull-clark");
}

TEST(SubdivisionMesh, LoopTetrahedronMatchesOpenSubdivsLimitMasks) {
  EXPECT_EQ(build(tetrahedron(), {}, "loop").size(), 4u);
  expectMatchesFar(tetrahedron(), {}, "loop");
}

// Sharpness 1 is used up by the one refinement and 10 is infinite, so the
// limit masks at level 1 are exact there (Far takes what sharpness is left
// at the last level as infinite). Not at the end of an open crease chain:
// a dart's limit mask there is the smooth one, which its sharp edge's rule
// makes approximate.
TEST(SubdivisionMesh, CreasesAndBoundariesMatchOpenSubdivsLimitMasks) {
  expectMatchesFar(cube(), {{"crease", {4, 5, 6, 7, 4}, {1}}, {"corner", {0}, {10}}}, "catmull-clark");
  expectMatchesFar(cube(), {{"crease", {0, 1, 2, 3, 0}, {10}}}, "catmull-clark");
  expectMatchesFar(sheet(), {{"interpolateboundary", {}, {}}}, "catmull-clark");
}

// The limit of a valence-3 corner is (9 v + 4 sum(edge neighbours) + sum(face
// opposites)) / 24: (0.5, 0.5, 0.5) for the cube's (1, 1, 1). Infinitely
// sharp creases on every edge make the limit the cube itself, and the corner
// moves out monotonically as the sharpness grows.
TEST(SubdivisionMesh, CreaseSharpnessSharpensTheCubesCorner) {
  const glm::dvec3 smooth = at(*build(cube())[1], 1, 1);  // face 1 (4 5 6 7), corner (1,1) = vertex 6
  EXPECT_NEAR(smooth.x, 0.5, 1e-6);
  EXPECT_NEAR(smooth.y, 0.5, 1e-6);
  EXPECT_NEAR(smooth.z, 0.5, 1e-6);
  auto allEdges = [](double s) {
    return std::vector<SubdivisionTag>{{"crease", {0, 1, 2, 3, 0}, {s}}, {"crease", {4, 5, 6, 7, 4}, {s}},
                                       {"crease", {0, 4}, {s}},          {"crease", {1, 5}, {s}},
                                       {"crease", {2, 6}, {s}},          {"crease", {3, 7}, {s}}};
  };
  double previous = glm::length(smooth);
  for (double s : {0.5, 1.0, 2.0, 3.0}) {
    const double r = glm::length(at(*build(cube(), allEdges(s))[1], 1, 1));
    EXPECT_GT(r, previous + 1e-3) << "sharpness " << s;
    previous = r;
  }
  const SurfaceList sharp = build(cube(), allEdges(10));
  for (float u : {0.0f, 0.3f, 1.0f})
    for (float v : {0.0f, 0.6f, 1.0f}) {
      const glm::dvec3 p = at(*sharp[1], u, v);  // on the cube's top face exactly
      EXPECT_NEAR(p.z, 1.0, 1e-6);
      EXPECT_NEAR(p.x, -1 + 2 * u, 1e-6);
      EXPECT_NEAR(p.y, -1 + 2 * v, 1e-6);
    }
  // A sharp corner alone keeps its vertex.
  const glm::dvec3 cornered = at(*build(cube(), {{"corner", {6}, {10}}})[1], 1, 1);
  EXPECT_NEAR(glm::length(cornered - glm::dvec3(1, 1, 1)), 0, 1e-6);
}

TEST(SubdivisionMesh, HolesRemoveFacesButStillShapeTheirNeighbours) {
  const SurfaceList whole = build(cube()), holed = build(cube(), {{"hole", {1, 3}, {}}});
  ASSERT_EQ(holed.size(), 4u);
  // Face 0 is surface 0 in both; face 2 is surface 2 and 1.
  for (float u : {0.0f, 0.25f, 0.5f, 1.0f}) {
    EXPECT_EQ(at(*whole[0], u, 0.7f), at(*holed[0], u, 0.7f));
    EXPECT_EQ(at(*whole[2], u, 0.3f), at(*holed[1], u, 0.3f));
  }
}

TEST(SubdivisionMesh, BoundaryFacesRenderOnlyWithInterpolateBoundary) {
  EXPECT_EQ(build(sheet()).size(), 1u);  // only the middle face has a limit surface
  EXPECT_EQ(build(sheet(), {{"interpolateboundary", {0}, {}}}).size(), 1u);
  const SurfaceList edged = build(sheet(), {{"interpolateboundary", {}, {}}});
  ASSERT_EQ(edged.size(), 9u);
  // Edges and corners: the limit passes through the mesh's corners.
  EXPECT_NEAR(glm::length(at(*edged[0], 0, 0) - glm::dvec3(0, 0, 0)), 0, 1e-6);
  EXPECT_NEAR(glm::length(at(*edged[8], 1, 1) - glm::dvec3(3, 3, 9 / 8.0)), 0, 1e-6);
  // Edges only: the corner is rounded off.
  const SurfaceList rounded = build(sheet(), {{"interpolateboundary", {2}, {}}});
  ASSERT_EQ(rounded.size(), 9u);
  EXPECT_GT(glm::length(at(*rounded[0], 0, 0)), 0.1);
}

// Ng points where PointsPolygons' does for the same faces (outward here).
TEST(SubdivisionMesh, NormalsFaceLikePointsPolygons) {
  for (const Mesh& m : {cube(), prism()}) {
    const SurfaceList subdiv = build(m);
    SurfaceList polys;
    makePointsPolygons(makeSetup("PointsPolygons"), m.nvertices, m.vertices, params({positions(m)}), polys);
    glm::dvec3 centre(0.0);
    for (const glm::dvec3& p : m.P) centre += p / double(m.P.size());
    for (const auto& s : subdiv) {
      const ShadingGrid g = dice(*s, UvRect{}, 5, 5);
      expectNormalsWellDefined(g, 60);
      for (size_t k = 0; k < g.size(); ++k) EXPECT_GT(glm::dot(glm::dvec3(g.Ng[k]), glm::dvec3(g.P[k]) - centre), 0);
    }
    for (const auto& s : polys) {
      const ShadingGrid g = dice(*s, UvRect{}, 3, 3);
      for (size_t k = 0; k < g.size(); ++k) EXPECT_GT(glm::dot(glm::dvec3(g.Ng[k]), glm::dvec3(g.P[k]) - centre), 0);
    }
  }
}

TEST(SubdivisionMesh, BoundsContainTheLimitSurfaceAndSplitsShareEdges) {
  std::mt19937 rng(12);
  Mesh m = prism();
  std::uniform_real_distribution<double> U(-0.3, 0.3);
  for (glm::dvec3& p : m.P) p += glm::dvec3(U(rng), U(rng), U(rng));
  for (const auto& tags : {std::vector<SubdivisionTag>{}, std::vector<SubdivisionTag>{{"crease", {5, 6, 7}, {1.7}}}}) {
    const SurfaceList surfaces = build(m, tags, "catmull-clark", {}, randomTransform(rng));
    for (const auto& s : surfaces) {
      expectBoundsContainDicedPoints(*s, rng, 9);
      expectSharedEdgesBitIdentical(*s, rng);
    }
  }
}

TEST(SubdivisionMesh, StorageClassesInterpolate) {
  const Mesh m = prism();
  std::vector<double> uniform, varying, vertex, faceVarying;
  for (size_t f = 0; f < m.nvertices.size(); ++f) uniform.push_back(double(f));
  for (size_t v = 0; v < m.P.size(); ++v) varying.push_back(double(v * v)), vertex.push_back(std::sin(double(v)));
  for (size_t k = 0; k < m.vertices.size(); ++k) faceVarying.push_back(double(k) + 0.5);
  const SurfaceList s = build(m, {}, "catmull-clark",
                              {param("uniform float fu", uniform), param("varying float fv", varying),
                               param("vertex float fx", vertex), param("facevarying float ff", faceVarying),
                               param("constant float fc", {7})});
  ASSERT_EQ(s.size(), 15u);
  auto value = [](const Surface& surface, const char* name, float u, float v) {
    const Primvar* p = surface.primvars().find(name);
    float out = 0;
    p->evaluate(&u, &v, 1, &out);
    return double(out);
  };
  // Surface 2 is the first pentagon's sub-face 2: corner vertex 2 (the
  // pentagon is 4 3 2 1 0), edges to vertices 1 and 3, centre.
  EXPECT_NEAR(value(*s[2], "fu", 0.3f, 0.6f), 0, 0);
  EXPECT_NEAR(value(*s[2], "fc", 0.3f, 0.6f), 7, 0);
  EXPECT_NEAR(value(*s[2], "fv", 0, 0), 4, 1e-6);
  EXPECT_NEAR(value(*s[2], "fv", 1, 0), (4 + 1) / 2.0, 1e-6);
  EXPECT_NEAR(value(*s[2], "fv", 0, 1), (9 + 4) / 2.0, 1e-6);
  EXPECT_NEAR(value(*s[2], "fv", 1, 1), (16 + 9 + 4 + 1 + 0) / 5.0, 1e-6);
  EXPECT_NEAR(value(*s[2], "ff", 0, 0), 2.5, 1e-6);  // linear by default: the corner's own value
  EXPECT_NEAR(value(*s[2], "ff", 1, 1), (0.5 + 1.5 + 2.5 + 3.5 + 4.5) / 5, 1e-6);
  EXPECT_NEAR(value(*s[10], "fu", 0.5f, 0.5f), 2, 0);  // the first quad (face 2)
  // A vertex variable follows the limit surface like P: x of "vertex point"
  // equals P.x everywhere.
  std::vector<double> px;
  for (const glm::dvec3& p : m.P) px.push_back(p.x);
  const SurfaceList t = build(m, {}, "catmull-clark", {param("vertex float px", px)});
  for (const auto& surface : t)
    for (float u : {0.0f, 0.4f, 1.0f})
      for (float v : {0.1f, 1.0f}) EXPECT_NEAR(value(*surface, "px", u, v), at(*surface, u, v).x, 1e-6);
}

// Smooth face-varying values that agree at every vertex are a vertex
// variable; where they differ across an edge, each side keeps its own.
TEST(SubdivisionMesh, SmoothFaceVaryingValuesFollowTheLimitSurface) {
  const Mesh m = cube();
  std::vector<double> perVertex, perCorner, seamed;
  for (size_t v = 0; v < m.P.size(); ++v) perVertex.push_back(double(v % 3) + 0.25 * double(v));
  for (size_t k = 0; k < m.vertices.size(); ++k) {
    perCorner.push_back(perVertex[size_t(m.vertices[k])]);
    seamed.push_back(double(k / 4) * 10 + perVertex[size_t(m.vertices[k])]);  // face f adds 10 f
  }
  for (int mode : {1, 2, 3}) {
    const SurfaceList s = build(m, {{"facevaryinginterpolateboundary", {mode}, {}}}, "catmull-clark",
                                {param("vertex float fx", perVertex), param("facevarying float ff", perCorner),
                                 param("facevarying float fs", seamed)});
    for (size_t f = 0; f < s.size(); ++f)
      for (float u : {0.0f, 0.5f, 0.8f})
        for (float v : {0.2f, 1.0f}) {
          float a, b, c;
          s[f]->primvars().find("fx")->evaluate(&u, &v, 1, &a);
          s[f]->primvars().find("ff")->evaluate(&u, &v, 1, &b);
          s[f]->primvars().find("fs")->evaluate(&u, &v, 1, &c);
          EXPECT_NEAR(a, b, 1e-5) << "mode " << mode << " face " << f;
          // Each face's island is its own: within [10 f, 10 f + max].
          EXPECT_GE(c, 10.0f * float(f) - 1e-4f);
          EXPECT_LE(c, 10.0f * float(f) + 3.75f + 1e-4f);
        }
  }
}

TEST(SubdivisionMesh, BadInputIsRefusedWithAClearMessage) {
  const Mesh m = cube();
  auto run = [&](const std::string& scheme, std::vector<int> nv, std::vector<int> v, std::vector<SubdivisionTag> tags) {
    SurfaceList out;
    makeSubdivisionMesh(makeSetup("SubdivisionMesh"), scheme, nv, v, tags, params({positions(m)}), out);
  };
  expectRibError([&] { run("doo-sabin", m.nvertices, m.vertices, {}); }, {"test.rib:7:1", "unknown subdivision scheme"});
  expectRibError([&] { run("loop", m.nvertices, m.vertices, {}); }, {"needs triangles", "face 0 has 4"});
  expectRibError([&] { run("catmull-clark", {4, 4}, m.vertices, {}); }, {"nvertices adds up to 8", "has 24"});
  expectRibError([&] { run("catmull-clark", {2, 22}, m.vertices, {}); }, {"at least 3 vertices"});
  expectRibError([&] { run("catmull-clark", {4}, {0, 1, 2, 9}, {}); }, {"\"P\"", "expected 30 numbers"});
  expectRibError([&] { run("catmull-clark", m.nvertices, m.vertices, {{"crease", {0, 6}, {1}}}); },
                 {"vertices 0 and 6 are not joined by an edge"});
  expectRibError([&] { run("catmull-clark", m.nvertices, m.vertices, {{"crease", {0, 1}, {}}}); },
                 {"needs 1 sharpness"});
  expectRibError([&] { run("catmull-clark", m.nvertices, m.vertices, {{"crease", {0, 1}, {-2}}}); },
                 {"non-negative"});
  expectRibError([&] { run("catmull-clark", m.nvertices, m.vertices, {{"hole", {6}, {}}}); },
                 {"face 6 is not one of the mesh's 6 faces"});
  expectRibError([&] { run("catmull-clark", m.nvertices, m.vertices, {{"corner", {0, 8}, {1}}}); },
                 {"vertex 8 is not one of the mesh's 8 vertices"});
  expectRibError([&] { run("catmull-clark", m.nvertices, m.vertices, {{"interpolateboundary", {7}, {}}}); },
                 {"expected 0, 1 or 2, got 7"});
}

}  // namespace
}  // namespace reyes
