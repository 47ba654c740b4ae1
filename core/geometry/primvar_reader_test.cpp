// Reading primitive variables: standard declarations, storage counts, camera
// space for points / vectors / normals, unused parameters left unmarked.
#include "core/geometry/primvar_reader.h"

#include "core/geometry/geometry_test_util.h"

namespace reyes {
namespace {

using namespace reyes::test;

PrimvarCounts counts(size_t uniform, size_t varying, size_t vertex, size_t faceVarying) {
  PrimvarCounts c;
  c.uniform = uniform;
  c.varying = varying;
  c.vertex = vertex;
  c.faceVarying = faceVarying;
  return c;
}

const PrimvarArray* find(const PrimitiveData& d, const std::string& name) {
  for (const PrimvarArray& a : d.vars)
    if (a.name == name) return &a;
  return nullptr;
}

TEST(PrimvarReader, StandardNamesGetTheirDeclarations) {
  const ParamList pl = params({param("P", std::vector<double>(12, 0.0)), param("Cs", std::vector<double>(12, 1.0)),
                               param("st", std::vector<double>(8, 0.0)), param("s", {1, 2, 3, 4}), param("t", {9}),
                               param("uniform color Os", {1, 1, 1})});
  const PrimitiveData d = readPrimitiveData(makeSetup("Patch"), pl, counts(1, 4, 4, 4), Positions::Required);
  EXPECT_EQ(find(d, "Cs")->decl.storage, StorageClass::Varying);
  EXPECT_EQ(find(d, "Cs")->components, 3);
  EXPECT_EQ(find(d, "st")->components, 2);
  EXPECT_EQ(find(d, "s")->decl.storage, StorageClass::Varying);   // undeclared, 4 values: varying
  EXPECT_EQ(find(d, "t")->decl.storage, StorageClass::Uniform);   // undeclared, 1 value: uniform
  EXPECT_EQ(find(d, "Os")->decl.storage, StorageClass::Uniform);  // declared: kept
  EXPECT_EQ(d.P.size(), 4u);
}

TEST(PrimvarReader, PointsVectorsNormalsGoToCameraSpace) {
  const glm::dmat4 M = glm::scale(glm::translate(glm::dmat4(1.0), glm::dvec3(1, 2, 3)), glm::dvec3(2, 1, 1));
  const ParamList pl =
      params({param("P", {1, 1, 1}), param("vertex point p", {1, 1, 1}), param("vertex vector dir", {1, 1, 1}),
              param("vertex normal nn", {1, 1, 1}), param("vertex color c", {1, 1, 1})});
  const PrimitiveData d = readPrimitiveData(makeSetup("Points", M), pl, counts(1, 1, 1, 1), Positions::Required);
  EXPECT_EQ(glm::dvec3(d.P[0]), glm::dvec3(3, 3, 4));
  EXPECT_EQ(d.objectP(0), glm::dvec3(1, 1, 1));
  EXPECT_EQ(find(d, "p")->values, (std::vector<double>{3, 3, 4}));
  EXPECT_EQ(find(d, "dir")->values, (std::vector<double>{2, 1, 1}));
  EXPECT_EQ(find(d, "nn")->values, (std::vector<double>{0.5, 1, 1}));
  EXPECT_EQ(find(d, "c")->values, (std::vector<double>{1, 1, 1}));
}

TEST(PrimvarReader, CountsPerStorageClass) {
  const PrimitiveSetup setup = makeSetup("PointsPolygons");
  const PrimvarCounts c = counts(2, 5, 5, 8);
  for (const auto& [decl, n] : std::vector<std::pair<std::string, size_t>>{{"constant float a", 1},
                                                                           {"uniform float a", 2},
                                                                           {"varying float a", 5},
                                                                           {"vertex float a", 5},
                                                                           {"facevarying float a", 8},
                                                                           {"facevertex float a", 8},
                                                                           {"varying float[3] a", 15},
                                                                           {"uniform matrix a", 32},
                                                                           {"vertex hpoint a", 20}}) {
    SCOPED_TRACE(decl);
    const ParamList ok = params({param("P", std::vector<double>(15, 0.0)), param(decl, std::vector<double>(n, 0.0))});
    EXPECT_NO_THROW(readPrimitiveData(setup, ok, c, Positions::Required));
    const ParamList bad =
        params({param("P", std::vector<double>(15, 0.0)), param(decl, std::vector<double>(n + 1, 0.0))});
    expectRibError([&] { readPrimitiveData(setup, bad, c, Positions::Required); },
                   {"\"a\"", "expected " + std::to_string(n), "got " + std::to_string(n + 1)}, "PointsPolygons");
  }
}

TEST(PrimvarReader, UnusedParametersStayUnmarked) {
  const ParamList pl = params({param("P", std::vector<double>(3, 0.0)), param("varying float a", {1}),
                               param("varying float a", {2}), param("uniform string tex", {})});
  ASSERT_EQ(pl.params()[3].decl.type, ParamType::String);
  const PrimitiveData d = readPrimitiveData(makeSetup("Polygon"), pl, counts(1, 1, 1, 1), Positions::Required);
  EXPECT_EQ(find(d, "a")->values, std::vector<double>{1});  // the first of two
  EXPECT_TRUE(pl.params()[0].used);
  EXPECT_TRUE(pl.params()[1].used);
  EXPECT_FALSE(pl.params()[2].used);
  EXPECT_FALSE(pl.params()[3].used);
  // A quadric has no "P": it is left for the caller to report.
  const ParamList q = params({param("P", std::vector<double>(3, 0.0))});
  SurfaceList out;
  makeSphere(makeSetup("Sphere"), 1, -1, 1, 360, q, out);
  EXPECT_FALSE(q.params()[0].used);
}

TEST(PrimvarReader, RationalPositions) {
  const ParamList pl = params({param("Pw", {2, 4, 6, 2})});
  const PrimitiveData d = readPrimitiveData(makeSetup("Patch"), pl, counts(1, 1, 1, 1), Positions::Required);
  EXPECT_TRUE(d.rational);
  EXPECT_EQ(d.objectP(0), glm::dvec3(1, 2, 3));
  EXPECT_EQ(d.P[0], glm::dvec4(2, 4, 6, 2));
}

}  // namespace
}  // namespace reyes
