// Newell's teapot (1975; public domain). The 24 patches of the rim, body,
// lid and bottom revolve profile curves (radius, height) about z in four
// quadrants, each quadrant's arc the classic cubic with handles at 0.56 of
// the radius (as in the original data: 1.4 -> 0.784). The handle and the
// spout are two patches each, given for the -y half and mirrored.
// cross(dPdu, dPdv) points out of the pot everywhere (the default
// Orientation's outside), as for the other patches.
#include "core/geometry/teapot.h"

#include <array>

#include "core/geometry/bicubic_patch.h"
#include "core/geometry/primvar_reader.h"

namespace reyes {

namespace {

struct Profile {
  double r[4], z[4];
};

// Top to bottom (the lid from its knob outwards; the bottom from the foot in).
const Profile kProfiles[] = {
    {{1.4, 1.3375, 1.4375, 1.5}, {2.4, 2.53125, 2.53125, 2.4}},  // rim
    {{1.5, 1.75, 2.0, 2.0}, {2.4, 1.875, 1.35, 0.9}},           // upper body
    {{2.0, 2.0, 1.5, 1.5}, {0.9, 0.45, 0.225, 0.15}},           // lower body
    {{0.0, 0.8, 0.0, 0.2}, {3.15, 3.15, 2.85, 2.7}},            // lid knob
    {{0.2, 0.4, 1.3, 1.3}, {2.7, 2.55, 2.55, 2.4}},             // lid
    {{1.5, 1.5, 1.425, 0.0}, {0.15, 0.075, 0.0, 0.0}},          // bottom
};
constexpr double kArc = 0.56;

// Handle and spout: rows of 4 points (a half cross-section on the -y side),
// row by row along the part.
using Rows = std::array<std::array<glm::dvec3, 4>, 4>;
const Rows kSwept[] = {
    {{// handle, upper
      {{{-1.6, 0, 2.025}, {-1.6, -0.3, 2.025}, {-1.5, -0.3, 2.25}, {-1.5, 0, 2.25}}},
      {{{-2.3, 0, 2.025}, {-2.3, -0.3, 2.025}, {-2.5, -0.3, 2.25}, {-2.5, 0, 2.25}}},
      {{{-2.7, 0, 2.025}, {-2.7, -0.3, 2.025}, {-3.0, -0.3, 2.25}, {-3.0, 0, 2.25}}},
      {{{-2.7, 0, 1.8}, {-2.7, -0.3, 1.8}, {-3.0, -0.3, 1.8}, {-3.0, 0, 1.8}}}}},
    {{// handle, lower
      {{{-2.7, 0, 1.8}, {-2.7, -0.3, 1.8}, {-3.0, -0.3, 1.8}, {-3.0, 0, 1.8}}},
      {{{-2.7, 0, 1.575}, {-2.7, -0.3, 1.575}, {-3.0, -0.3, 1.35}, {-3.0, 0, 1.35}}},
      {{{-2.5, 0, 0.975}, {-2.5, -0.3, 0.975}, {-2.65, -0.3, 0.7875}, {-2.65, 0, 0.7875}}},
      {{{-2.0, 0, 0.9}, {-2.0, -0.3, 0.9}, {-1.9, -0.3, 0.6}, {-1.9, 0, 0.6}}}}},
    {{// spout, lower
      {{{1.7, 0, 1.425}, {1.7, -0.66, 1.425}, {1.7, -0.66, 0.6}, {1.7, 0, 0.6}}},
      {{{2.6, 0, 1.425}, {2.6, -0.66, 1.425}, {3.1, -0.66, 0.825}, {3.1, 0, 0.825}}},
      {{{2.3, 0, 2.1}, {2.3, -0.25, 2.1}, {2.4, -0.25, 2.025}, {2.4, 0, 2.025}}},
      {{{2.7, 0, 2.4}, {2.7, -0.25, 2.4}, {3.3, -0.25, 2.4}, {3.3, 0, 2.4}}}}},
    {{// spout, tip
      {{{2.7, 0, 2.4}, {2.7, -0.25, 2.4}, {3.3, -0.25, 2.4}, {3.3, 0, 2.4}}},
      {{{2.8, 0, 2.475}, {2.8, -0.25, 2.475}, {3.525, -0.25, 2.49375}, {3.525, 0, 2.49375}}},
      {{{2.9, 0, 2.475}, {2.9, -0.15, 2.475}, {3.45, -0.15, 2.5125}, {3.45, 0, 2.5125}}},
      {{{2.8, 0, 2.4}, {2.8, -0.15, 2.4}, {3.2, -0.15, 2.4}, {3.2, 0, 2.4}}}}},
};

}  // namespace

void makeTeapot(const PrimitiveSetup& setup, SurfaceList& out) {
  const CameraTransform xf = checkedTransform(setup);
  const Basis bezier = Basis::bezier();
  auto add = [&](const std::array<glm::dvec4, 16>& G) {
    out.push_back(std::make_unique<BicubicPatch>(setup, xf, G, bezier, bezier));
  };
  // Quadrant q runs from angle -90 q degrees to -90 (q + 1): (x, y) of its
  // arc's four points for radius 1 are (1, 0), (1, -k), (k, -1), (0, -1)
  // turned by -90 q degrees.
  for (const Profile& p : kProfiles)
    for (int q = 0; q < 4; ++q) {
      std::array<glm::dvec4, 16> G;
      const double arc[4][2] = {{1, 0}, {1, -kArc}, {kArc, -1}, {0, -1}};
      for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) {
          double x = arc[i][0], y = arc[i][1];
          for (int turn = 0; turn < q; ++turn) {  // -90 degrees: (x, y) -> (y, -x)
            const double t = x;
            x = y;
            y = -t;
          }
          G[size_t(j * 4 + i)] = glm::dvec4(p.r[j] * x, p.r[j] * y, p.z[j], 1.0);
        }
      add(G);
    }
  for (const Rows& rows : kSwept)
    for (int side = 0; side < 2; ++side) {
      // The +y half: mirrored in y, each row reversed to keep the outside out.
      std::array<glm::dvec4, 16> G;
      for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) {
          const glm::dvec3 c = rows[size_t(j)][size_t(side == 0 ? i : 3 - i)];
          G[size_t(j * 4 + i)] = glm::dvec4(c.x, side == 0 ? c.y : -c.y, c.z, 1.0);
        }
      add(G);
    }
}

}  // namespace reyes
