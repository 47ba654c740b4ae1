// Normals a scene supplies ("N") against the normals the renderer derives:
// a planar mesh whose "N" is its true normal renders exactly as without it,
// for every primitive that takes "N", every storage class, and object and
// camera transforms that translate, rotate, scale unevenly, shear and mirror;
// and a lit plane with supplied normals matches Kd cos(theta).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/render/render_rib.h"

namespace reyes {
namespace {

FilmImage render(const std::string& rib) {
  DiagnosticSink sink;
  RibRenderResult r = renderRibText(rib, sink);
  EXPECT_EQ(sink.errorCount(), 0) << rib;
  EXPECT_EQ(sink.warningCount(), 0) << rib;
  EXPECT_EQ(r.frames.size(), 1u);
  return r.frames.empty() ? FilmImage{} : r.frames[0].image;
}

float maxDifference(const FilmImage& a, const FilmImage& b) {
  EXPECT_EQ(a.rgba.size(), b.rgba.size());
  float worst = 0;
  for (size_t k = 0; k < std::min(a.rgba.size(), b.rgba.size()); ++k)
    worst = std::max(worst, std::abs(a.rgba[k] - b.rgba[k]));
  return worst;
}

// The brightest pixel: proof the surface was seen and lit at all.
float brightest(const FilmImage& image) {
  float m = 0;
  for (size_t k = 0; k < image.rgba.size(); k += 4) m = std::max(m, image.rgba[k]);
  return m;
}

std::string numbers(const std::vector<glm::dvec3>& v) {
  std::string s = "[";
  for (const glm::dvec3& p : v)
    for (int c = 0; c < 3; ++c) {
      s += ' ';
      s += std::to_string(p[c]);
    }
  s += " ]";
  return s;
}

std::vector<glm::dvec3> repeated(const glm::dvec3& n, size_t count) { return std::vector<glm::dvec3>(count, n); }

// A planar quad, tilted so that neither its plane nor its normal lines up
// with an axis, written as each primitive that takes "N" writes it. Corners
// in RI patch order (p00 p10 p01 p11); its outside ("outside" orientation in
// the object's own space) is along cross(p10 - p00, p01 - p00).
const glm::dvec3 kCorner[4] = {{-1.0, -0.8, 0.3}, {1.1, -0.9, -0.2}, {-0.9, 1.0, 0.1}, {1.0, 0.9, -0.4}};
// Not exactly planar as written above: flatten onto the plane through the
// first three corners.
std::vector<glm::dvec3> quad() {
  const glm::dvec3 n = glm::normalize(glm::cross(kCorner[1] - kCorner[0], kCorner[2] - kCorner[0]));
  std::vector<glm::dvec3> q(kCorner, kCorner + 4);
  q[3] -= glm::dot(q[3] - q[0], n) * n;
  return q;
}
glm::dvec3 trueNormal() {
  const std::vector<glm::dvec3> q = quad();
  return glm::normalize(glm::cross(q[1] - q[0], q[2] - q[0]));
}

struct Storage {
  const char* name;    // how the test declares "N"
  const char* inLine;  // the parameter's name, with an inline declaration
  bool uniform;        // one normal per face instead of one per vertex
};
const Storage kStorages[] = {
    {"undeclared", "\"N\"", false},          {"varying", "\"varying normal N\"", false},
    {"vertex", "\"vertex normal N\"", false}, {"facevarying", "\"facevarying normal N\"", false},
    {"uniform", "\"uniform normal N\"", true},
};

// Each primitive as RIB, the quad's corners in the primitive's own order, with
// `nParam` (empty: no "N") appended. `n` is the normal each value carries.
struct Primitive {
  const char* name;
  bool takesUniform;  // uniform storage is one value per face (patches: per patch)
  std::string (*rib)(const std::string& nParam, const glm::dvec3& n, bool uniform);
};

// Polygons go round the quad: p00 p10 p11 p01. Their outside follows the same
// cross product as the patch's: cross(p10 - p00, p11 - p10) is along it.
std::vector<glm::dvec3> loop() {
  const std::vector<glm::dvec3> q = quad();
  return {q[0], q[1], q[3], q[2]};
}
std::string withN(const std::string& nParam, const glm::dvec3& n, size_t count) {
  return nParam.empty() ? "" : " " + nParam + " " + numbers(repeated(n, count));
}

const Primitive kPrimitives[] = {
    {"Polygon", false,
     [](const std::string& p, const glm::dvec3& n, bool) {
       return "Polygon \"P\" " + numbers(loop()) + withN(p, n, 4) + "\n";
     }},
    {"GeneralPolygon", false,
     [](const std::string& p, const glm::dvec3& n, bool) {
       return "GeneralPolygon [4] \"P\" " + numbers(loop()) + withN(p, n, 4) + "\n";
     }},
    {"PointsPolygons", true,
     [](const std::string& p, const glm::dvec3& n, bool uniform) {
       return "PointsPolygons [4] [0 1 2 3] \"P\" " + numbers(loop()) + withN(p, n, uniform ? 1 : 4) + "\n";
     }},
    {"PointsGeneralPolygons", true,
     [](const std::string& p, const glm::dvec3& n, bool uniform) {
       return "PointsGeneralPolygons [1] [4] [0 1 2 3] \"P\" " + numbers(loop()) + withN(p, n, uniform ? 1 : 4) +
              "\n";
     }},
    {"Patch bilinear", true,
     [](const std::string& p, const glm::dvec3& n, bool uniform) {
       return "Patch \"bilinear\" \"P\" " + numbers(quad()) + withN(p, n, uniform ? 1 : 4) + "\n";
     }},
    {"Patch bicubic", true,
     [](const std::string& p, const glm::dvec3& n, bool uniform) {
       // The bilinear quad as a bicubic Bezier patch: control points at thirds.
       const std::vector<glm::dvec3> q = quad();
       std::vector<glm::dvec3> cv;
       for (int j = 0; j < 4; ++j)
         for (int i = 0; i < 4; ++i) {
           const double u = i / 3.0, v = j / 3.0;
           cv.push_back((1 - u) * (1 - v) * q[0] + u * (1 - v) * q[1] + (1 - u) * v * q[2] + u * v * q[3]);
         }
       // "vertex" storage has 16 values on a bicubic patch, "varying" 4.
       const bool vertex = p.find("vertex") != std::string::npos;
       return "Patch \"bicubic\" \"P\" " + numbers(cv) + withN(p, n, uniform ? 1 : vertex ? 16 : 4) + "\n";
     }},
    {"PatchMesh bilinear", true,
     [](const std::string& p, const glm::dvec3& n, bool uniform) {
       // 3 x 3 vertices, 2 x 2 patches.
       const std::vector<glm::dvec3> q = quad();
       std::vector<glm::dvec3> cv;
       for (int j = 0; j < 3; ++j)
         for (int i = 0; i < 3; ++i) {
           const double u = i / 2.0, v = j / 2.0;
           cv.push_back((1 - u) * (1 - v) * q[0] + u * (1 - v) * q[1] + (1 - u) * v * q[2] + u * v * q[3]);
         }
       return "PatchMesh \"bilinear\" 3 \"nonperiodic\" 3 \"nonperiodic\" \"P\" " + numbers(cv) +
              withN(p, n, uniform ? 4 : 9) + "\n";
     }},
};

// Camera and object transforms to try. The camera looks at the world origin
// from 6 units away; `zSign` says which world side it is on, so that the
// lights can stand on the camera's side.
struct Setting {
  const char* name;
  const char* camera;  // before WorldBegin
  double zSign;        // the camera is at world z = 6 * zSign
  const char* object;  // inside the primitive's AttributeBegin, before it
  bool inside;         // the surface's outside is the other way ("inside" orientation)
};
const Setting kSettings[] = {
    {"plain", "Translate 0 0 6", -1, "", false},
    {"translated", "Translate 0 0 6", -1, "Translate 0.3 -0.2 0.5", false},
    {"rotated", "Translate 0 0 6", -1, "Rotate 35 1 2 0.5", false},
    {"scaled unevenly", "Translate 0 0 6", -1, "Scale 1.5 0.6 2.5", false},
    {"sheared", "Translate 0 0 6", -1, "Skew 30 1 0 0 0 1 0", false},
    {"mirrored object", "Translate 0 0 6", -1, "Scale -1 1 1", false},
    {"mirrored, sheared, scaled object", "Translate 0 0 6", -1, "Scale 1.2 -0.7 1 Skew 25 0 1 0 1 0 1", false},
    {"mirrored camera", "Scale 1 1 -1 Translate 0 0 -6", 1, "", false},
    {"mirrored camera and object", "Scale 1 1 -1 Translate 0 0 -6", 1, "Scale 1 -1 1 Rotate 20 0 1 0", false},
    {"camera Transform with a mirror", "Transform [1 0 0 0  0 1 0 0  0 0 -1 0  0 0 6 1]", 1, "", false},
    {"Transform in the world", "Translate 0 0 6", -1,
     "Translate 5 5 5 Transform [0.8 0.6 0 0  -0.6 0.8 0 0  0 0 1 0  0.1 0 0 1]", false},
    {"Orientation rh", "Translate 0 0 6", -1, "Orientation \"rh\"", true},
    {"Orientation inside, mirrored", "Translate 0 0 6", -1, "Orientation \"inside\" Scale -1 1 1", true},
    {"ReverseOrientation", "Translate 0 0 6", -1, "ReverseOrientation", true},
};

std::string scene(const Setting& s, const std::string& geometry, const char* sides) {
  auto lightSide = [&](double x, double y, double z) {
    return numbers({glm::dvec3(x, y, z * -s.zSign)});
  };
  return "Format 48 48 1\nPixelSamples 2 2\nProjection \"perspective\" \"fov\" [35]\n" + std::string(s.camera) +
         "\nWorldBegin\n"
         "LightSource \"distantlight\" 1 \"from\" " +
         lightSide(1, 2, -3) + " \"to\" [0 0 0] \"intensity\" [0.8]\n" + "LightSource \"pointlight\" 2 \"from\" " +
         lightSide(-2, 1, -4) + " \"intensity\" [20]\n" + "AttributeBegin\nSides " + sides +
         "\nSurface \"plastic\" \"Ka\" [0] \"Ks\" [0.6] \"roughness\" [0.2]\n" + s.object + "\n" + geometry +
         "AttributeEnd\nWorldEnd\n";
}

TEST(SuppliedNormals, TrueNormalsRenderAsTheDerivedOnes) {
  int compared = 0;
  for (const Setting& setting : kSettings)
    for (const Primitive& prim : kPrimitives)
      for (const char* sides : {"1", "2"}) {
        const glm::dvec3 n = setting.inside ? -trueNormal() : trueNormal();
        const FilmImage derived = render(scene(setting, prim.rib("", n, false), sides));
        // Two-sided, the mesh is seen and lit in every setting; one-sided, it
        // is culled in those where its outside faces away.
        if (std::string(sides) == "2") {
          ASSERT_GT(brightest(derived), 0.05f) << setting.name << ", " << prim.name << ": the mesh is lit";
        }
        for (const Storage& storage : kStorages) {
          if (storage.uniform && !prim.takesUniform) continue;
          SCOPED_TRACE(std::string(setting.name) + ", " + prim.name + ", Sides " + sides + ", N " + storage.name);
          const FilmImage supplied = render(scene(setting, prim.rib(storage.inLine, n, storage.uniform), sides));
          EXPECT_LE(maxDifference(derived, supplied), 1e-4f);
          ++compared;
        }
      }
  EXPECT_GT(compared, 300);
}

// A normal the other way from the true one shows: the supplied normal is
// used, not replaced by the derived one.
TEST(SuppliedNormals, ANormalTurnedAwayDarkensTheMesh) {
  const Setting& plain = kSettings[0];
  const FilmImage derived = render(scene(plain, kPrimitives[0].rib("", trueNormal(), false), "2"));
  const FilmImage turned = render(scene(plain, kPrimitives[0].rib("\"N\"", -trueNormal(), false), "2"));
  EXPECT_GT(brightest(derived), 0.05f);
  EXPECT_LT(brightest(turned), 1e-6f);
}

// An orthographic matte plane facing the camera, one distant light at angle
// theta from its normal: every covered pixel is Kd cos(theta) exactly.
TEST(SuppliedNormals, MattePlaneUnderADistantLightIsKdCosTheta) {
  const double kd = 0.8;
  const char* cameras[] = {"", "Scale 1 1 -1", "Scale -1 1 1 Rotate 180 0 1 0"};
  for (const char* camera : cameras)
    for (double theta : {0.0, 30.0, 60.0, 80.0})
      for (const char* decl : {"\"vertex normal N\"", "\"varying normal N\""}) {
        SCOPED_TRACE(std::string("camera \"") + camera + "\", theta " + std::to_string(theta) + ", " + decl);
        // World: the plane z = 0 facing world -z, the light in the x-z plane.
        // Camera space keeps the plane in front (z = 5) whatever the mirror.
        // Both mirrors map world z to camera -z: the camera then stands on world +z.
        const double zs = std::string(camera).empty() ? 1.0 : -1.0;
        const double t = theta * M_PI / 180;
        const glm::dvec3 toLight(std::sin(t), 0, -std::cos(t) * zs);
        const glm::dvec3 n(0, 0, -zs);
        // Wound so that the outside (cross(p1 - p0, p2 - p1)) is n.
        const std::string corners =
            zs < 0 ? "[-20 -20 0  20 -20 0  20 20 0  -20 20 0]" : "[-20 20 0  20 20 0  20 -20 0  -20 -20 0]";
        const std::string rib =
            "Format 16 16 1\nPixelSamples 2 2\nProjection \"orthographic\"\nScreenWindow -8 8 -8 8\n" +
            std::string(camera) + " Translate 0 0 " + std::to_string(5 * zs) +
            "\nWorldBegin\nLightSource \"distantlight\" 1 \"from\" " + numbers({toLight}) +
            " \"to\" [0 0 0]\nSides 2\nSurface \"matte\" \"Ka\" [0] \"Kd\" [" + std::to_string(kd) + "]\n" +
            "PointsGeneralPolygons [1] [4] [0 1 2 3] \"P\" " + corners + " " + decl + " " +
            numbers(repeated(n, 4)) + "\nWorldEnd\n";
        const FilmImage image = render(rib);
        ASSERT_EQ(image.rgba.size(), 16u * 16u * 4u);
        for (size_t p = 0; p < 16 * 16; ++p) {
          EXPECT_NEAR(image.rgba[p * 4 + 0], kd * std::cos(t), 1e-5);
          EXPECT_NEAR(image.rgba[p * 4 + 3], 1.0, 1e-6);
        }
      }
}

// As modelling tools export a mesh: a camera Transform that mirrors (their
// world is right-handed), an identity Transform inside the world, per-vertex
// normals declared "vertex" or "varying", three point lights, matte, Sides 2.
TEST(SuppliedNormals, AnExportedMeshIsLitAsWithoutItsNormals) {
  auto exported = [](const std::string& normals) {
    return "Format 64 48 1\nPixelSamples 2 2\nProjection \"perspective\" \"fov\" [40]\n"
           "Transform [1 0 0 0  0 0.8 -0.6 0  0 -0.6 -0.8 0  0 0 10 1]\n"
           "WorldBegin\nTransform [1 0 0 0  0 1 0 0  0 0 1 0  0 0 0 1]\n"
           "LightSource \"pointlight\" 1 \"intensity\" [40] \"from\" [0 4 0]\n"
           "LightSource \"pointlight\" 2 \"intensity\" [40] \"from\" [2 4 2]\n"
           "LightSource \"pointlight\" 3 \"intensity\" [40] \"from\" [-2 4 -2]\n"
           "AttributeBegin\nSides 2\nSurface \"matte\"\n"
           "PointsGeneralPolygons [1 1] [4 4] [0 1 4 3  1 2 5 4] "
           "\"P\" [-3 0 3  0 0 3  3 0 3  -3 0 -3  0 0 -3  3 0 -3]" +
           normals + "\nAttributeEnd\nWorldEnd\n";
  };
  const FilmImage derived = render(exported(""));
  float mean = 0;
  for (size_t k = 0; k < derived.rgba.size(); k += 4) mean += derived.rgba[k] / float(derived.rgba.size() / 4);
  EXPECT_GT(mean, 0.5f) << "the plane fills most of the frame, lit towards white";
  const std::string up = numbers(repeated({0, 1, 0}, 6));
  for (const char* decl : {" \"vertex normal N\" ", " \"varying normal N\" ", " \"N\" "}) {
    SCOPED_TRACE(decl);
    EXPECT_LE(maxDifference(derived, render(exported(decl + up))), 1e-4f);
  }
  // Declared once for the whole scene, as exporters also do.
  const FilmImage declared = render("Declare \"N\" \"vertex normal\"\n" + exported(" \"N\" " + up));
  EXPECT_LE(maxDifference(derived, declared), 1e-4f);
}

}  // namespace
}  // namespace reyes
