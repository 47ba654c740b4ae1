// Small primitives keep their area: fields of constant disks and spheres
// 0.1 to 4 pixels across (a star field, particles) cover, summed over the
// image, the analytic total area within sampling noise. The dicing of a tiny
// quadric must not inscribe a polygon much smaller than its circle.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <sstream>

#include "core/render/render_rib.h"

namespace reyes {
namespace {

struct Field {
  double total = 0;     // summed alpha
  double expected = 0;  // analytic area in pixels
  double sigma = 0;     // a bound on the sampling noise of the sum
};

// `count` primitives of diameter d pixels, apart from each other, at random
// sub-pixel positions; one world unit is one pixel (orthographic).
Field field(const char* kind, double d, int count, int samples) {
  const int side = int(std::ceil(std::sqrt(double(count))));
  const int spacing = int(std::ceil(d)) + 2;
  const int size = side * spacing;
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> jitter(0.0, 1.0);
  std::ostringstream rib;
  rib.precision(9);
  rib << "Format " << size << " " << size << " 1\nPixelSamples " << samples << " " << samples
      << "\nPixelFilter \"box\" 1 1\nProjection \"orthographic\"\nScreenWindow 0 " << size << " 0 " << size
      << "\nWorldBegin\nSurface \"constant\"\n";
  for (int k = 0; k < count; ++k) {
    const double x = (k % side) * spacing + 1 + jitter(rng) + d / 2, y = (k / side) * spacing + 1 + jitter(rng) + d / 2;
    rib << "TransformBegin\nTranslate " << x << " " << y << " 10\n";
    if (std::string(kind) == "disk")
      rib << "Disk 0 " << d / 2 << " 360\n";
    else
      rib << "Sphere " << d / 2 << " " << -d / 2 << " " << d / 2 << " 360\n";
    rib << "TransformEnd\n";
  }
  rib << "WorldEnd\n";
  DiagnosticSink sink;
  RibRenderResult r = renderRibText(rib.str(), sink, 2);
  EXPECT_EQ(sink.errorCount(), 0);
  Field f;
  if (r.frames.empty()) return f;
  for (size_t p = 3; p < r.frames[0].image.rgba.size(); p += 4) f.total += r.frames[0].image.rgba[p];
  const double area = std::numbers::pi * d * d / 4;
  f.expected = count * area;
  // Each of the s^2 strata of a pixel holds one jittered sample: a disk's
  // estimate is (samples inside) / s^2, whose variance is at most its area
  // divided by s^2 (a Bernoulli per stratum it touches, each of variance at
  // most p (1 - p), summing to at most area * s^2 over s^4).
  f.sigma = std::sqrt(count * area / (samples * samples));
  return f;
}

// Disabled, a known finding (issue 12): dicing inscribes a polygon in a tiny
// quadric's circle. Measured (8x8 samples): disks 0.1, 0.3, 0.7, 1.4, 2.1
// and 4 pixels across keep 65%, 91%, 90%, 98%, 98% and 100% of their area;
// spheres seen along their axis 0%, 0%, 0%, 64%, 90%, 91% (a sphere under
// about 1 pixel is diced 2 segments around, two meridians seen edge-on).
// The seams' sag rule (core/render/seam.h) bounds the chord's distance, not
// the area lost, and the dicing rate inside a piece follows its length only.
TEST(SmallPrimitivesImage, DISABLED_DisksAndSpheresKeepTheirAreaAtAnySize) {
  for (const char* kind : {"disk", "sphere"})
    for (const auto& [d, count] : {std::pair{0.1, 3000}, std::pair{0.3, 2000}, std::pair{0.7, 1200},
                                   std::pair{1.4, 600}, std::pair{2.1, 400}, std::pair{4.0, 200}}) {
      const Field f = field(kind, d, count, 8);
      // Four standard deviations of the sampling noise.
      EXPECT_NEAR(f.total, f.expected, 4 * f.sigma)
          << count << " " << kind << "s " << d << " pixels across: " << f.total / f.expected << " of their area";
    }
}

}  // namespace
}  // namespace reyes
