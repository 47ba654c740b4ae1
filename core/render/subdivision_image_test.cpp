// SubdivisionMesh rendered: a cube's limit surface draws a symmetric
// silhouette as wide as its limit points say, a hole shows what is behind it,
// and a mesh of quads beside triangles (whose sub-faces put a corner at the
// quads' edge midpoints) diced at mixed rates leaves no pinhole.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "core/render/render_rib.h"

namespace reyes {
namespace {

FilmImage render(const std::string& rib) {
  DiagnosticSink sink;
  RibRenderResult r = renderRibText(rib, sink, 2);
  EXPECT_TRUE(r.readable);
  EXPECT_EQ(sink.errorCount(), 0) << (sink.all().empty() ? "" : sink.all()[0].format());
  EXPECT_EQ(sink.warningCount(), 0) << (sink.all().empty() ? "" : sink.all()[0].format());
  EXPECT_EQ(r.frames.size(), 1u);
  return r.frames.empty() ? FilmImage{} : r.frames[0].image;
}

float alpha(const FilmImage& im, int x, int y) { return im.rgba[(size_t(y) * size_t(im.crop.width()) + size_t(x)) * 4 + 3]; }

// One world unit is `scale` pixels; the image centre is the origin.
std::string orthoCamera(int w, int h, double scale, const std::string& samples) {
  std::ostringstream s;
  s << "Format " << w << " " << h << " 1\nPixelSamples " << samples << "\nPixelFilter \"box\" 1 1\n"
    << "Projection \"orthographic\"\nScreenWindow " << -w / (2 * scale) << " " << w / (2 * scale) << " "
    << -h / (2 * scale) << " " << h / (2 * scale) << "\n";
  return s.str();
}

// The cube of the geometry tests: its faces wind counter-clockwise seen from
// outside by the right-hand rule, so cross(dPdu, dPdv) points out, which the
// default Orientation takes as the outside (as for PointsPolygons).
const char* kCube =
    "SubdivisionMesh \"catmull-clark\" [4 4 4 4 4 4] [0 3 2 1 4 5 6 7 0 1 5 4 2 3 7 6 0 4 7 3 1 2 6 5] ";
const char* kCubeP =
    " \"P\" [-1 -1 -1  1 -1 -1  1 1 -1  -1 1 -1  -1 -1 1  1 -1 1  1 1 1  -1 1 1]\n";

// The limit of the cube's face centre, x of the face x = 1: by symmetry the
// widest point of the silhouette seen along z. After one Catmull-Clark step
// the centre (1, 0, 0) is a regular vertex; its edge neighbours are the edge
// points of the face's edges, x = (1 + 1 + 1 + 0) / 4 (the edge's ends and
// the two face points), and its diagonal neighbours the corners' vertex
// points, x = (Q + 2 R) / 3 = (1/3 + 2 * 2/3) / 3 = 5/9. The regular limit
// mask weighs them 16, 4 and 1 over 36.
double cubeFaceCentreLimitX() { return (16.0 + 4 * 4 * 0.75 + 4 * 5.0 / 9.0) / 36.0; }

TEST(SubdivisionImage, ACubesSilhouetteIsSymmetricAndAsWideAsItsLimit) {
  const int w = 64, h = 64;
  const double scale = 20;  // the limit's width, 2 * 0.84 units, is 34 pixels
  const FilmImage im = render(orthoCamera(w, h, scale, "8 8") +
                              "WorldBegin\nSurface \"constant\"\nTranslate 0 0 5\nRotate 0 0 1 0\n" + kCube + kCubeP +
                              "WorldEnd\n");
  ASSERT_EQ(im.rgba.size(), size_t(w * h * 4));
  double asym = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      asym = std::max(asym, double(std::abs(alpha(im, x, y) - alpha(im, w - 1 - x, y))));
      asym = std::max(asym, double(std::abs(alpha(im, x, y) - alpha(im, x, h - 1 - y))));
      asym = std::max(asym, double(std::abs(alpha(im, x, y) - alpha(im, y, x))));
    }
  // 64 stratified samples a pixel: an edge pixel's coverage is off by at
  // most a few samples.
  EXPECT_LT(asym, 6.0 / 64);
  // The middle rows are as wide as the limit surface at the face centres.
  double row = 0;
  for (int x = 0; x < w; ++x) row += 0.5 * (alpha(im, x, h / 2 - 1) + alpha(im, x, h / 2));
  EXPECT_NEAR(row, 2 * cubeFaceCentreLimitX() * scale, 0.25);
}

TEST(SubdivisionImage, AHoleShowsWhatIsBehindIt) {
  const int w = 32, h = 32;
  // The camera looks down +z at the face z = -1 (face 0).
  const std::string scene = orthoCamera(w, h, 10, "4 4") + "WorldBegin\nSides 1\nTranslate 0 0 5\n";
  const FilmImage solid = render(scene + kCube + kCubeP + "WorldEnd\n");
  const FilmImage holed = render(scene + kCube + "[\"hole\"] [1 0] [0] [] " + kCubeP + "WorldEnd\n");
  EXPECT_EQ(alpha(solid, w / 2, h / 2), 1.0f);
  EXPECT_EQ(alpha(holed, w / 2, h / 2), 0.0f);  // the inside of the far face looks away: culled
  // What is left is the rim: the side faces where they round towards the eye.
  double solidArea = 0, holedArea = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) solidArea += alpha(solid, x, y), holedArea += alpha(holed, x, y);
  EXPECT_GT(holedArea, 0.05 * solidArea);
  EXPECT_LT(holedArea, 0.7 * solidArea);
}

// A sphere-like mesh: rings of quads between two fans of triangles (each a
// Catmull-Clark n-gon of three sub-faces), quads of very different sizes.
std::string ringMesh(int rings, int sectors) {
  std::ostringstream nv, idx, P;
  auto vertex = [&](int ring, int s) { return 2 + (ring - 1) * sectors + (s % sectors); };
  P << "0 0 -1  0 0 1  ";
  for (int ring = 1; ring < rings; ++ring) {
    const double phi = 3.14159265358979 * (double(ring) / rings) * (double(ring) / rings) * (3 - 2.0 * ring / rings);
    for (int s = 0; s < sectors; ++s) {
      const double theta = 2 * 3.14159265358979 * (s + 0.3 * (s % 3)) / sectors;
      P << std::sin(phi) * std::cos(theta) << " " << std::sin(phi) * std::sin(theta) << " " << -std::cos(phi) << "  ";
    }
  }
  for (int s = 0; s < sectors; ++s) {  // the fan around the pole z = -1, outward (right-handed)
    nv << "3 ";
    idx << 0 << " " << vertex(1, s + 1) << " " << vertex(1, s) << "  ";
  }
  for (int ring = 1; ring + 1 < rings; ++ring)
    for (int s = 0; s < sectors; ++s) {
      nv << "4 ";
      idx << vertex(ring, s) << " " << vertex(ring, s + 1) << " " << vertex(ring + 1, s + 1) << " " << vertex(ring + 1, s)
          << "  ";
    }
  for (int s = 0; s < sectors; ++s) {
    nv << "3 ";
    idx << 1 << " " << vertex(rings - 1, s) << " " << vertex(rings - 1, s + 1) << "  ";
  }
  return "SubdivisionMesh \"catmull-clark\" [" + nv.str() + "] [" + idx.str() + "] \"P\" [" + P.str() + "]\n";
}

// Pixels with alpha below 1 whose 8 neighbours are all covered.
int pinholes(const FilmImage& im, std::string* where) {
  const int w = im.crop.width(), h = im.crop.height();
  auto full = [&](int x, int y) { return alpha(im, x, y) >= 1 - 1e-6f; };
  int count = 0;
  for (int y = 1; y + 1 < h; ++y)
    for (int x = 1; x + 1 < w; ++x) {
      if (full(x, y)) continue;
      bool ring = true;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) ring = ring && ((dx == 0 && dy == 0) || full(x + dx, y + dy));
      if (ring && count++ < 8) *where += " (" + std::to_string(x) + "," + std::to_string(y) + ")";
    }
  return count;
}

TEST(SubdivisionImage, QuadsBesideTriangleSubFacesLeaveNoPinholes) {
  const std::string mesh = ringMesh(7, 9);
  struct View {
    double distance;
    const char* turn;
    const char* rate;
  };
  for (const View& view : {View{1.4, "Rotate 30 1 0 0", "1"}, View{1.25, "Rotate 80 1 0 0 Rotate 20 0 1 0", "4"},
                           View{3, "Rotate -50 1 1 0", "0.5"}}) {
    const FilmImage im = render(std::string("Format 120 120 1\nPixelSamples 3 3\nShadingRate ") + view.rate +
                                "\nProjection \"perspective\" \"fov\" [70]\nTranslate 0 0 " +
                                std::to_string(view.distance) + "\nWorldBegin\nSides 1\n" +
                                view.turn + "\nSurface \"constant\"\n" + mesh + "WorldEnd\n");
    std::string where;
    EXPECT_EQ(pinholes(im, &where), 0) << "from " << view.distance << ", " << view.turn << ", rate " << view.rate
                                       << ":" << where;
    double covered = 0;
    for (size_t k = 3; k < im.rgba.size(); k += 4) covered += im.rgba[k];
    EXPECT_GT(covered, 1000);  // the mesh is in view
  }
}

}  // namespace
}  // namespace reyes
