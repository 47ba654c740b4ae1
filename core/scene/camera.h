#pragma once
// The camera as RenderMan defines it: camera space is left-handed, looking down
// +z; the projection maps camera space to the screen window, which maps to
// raster pixels (y down). Built from the frame's Options.
#include <glm/glm.hpp>

#include "core/scene/options.h"

namespace reyes {

// A rectangle of pixels [x0, x1) x [y0, y1).
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  int width() const { return x1 - x0; }
  int height() const { return y1 - y0; }
  bool empty() const { return x1 <= x0 || y1 <= y0; }
  bool contains(int x, int y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
  PixelRect intersect(const PixelRect& o) const;
};

class Camera {
 public:
  explicit Camera(const Options& options);

  bool perspective() const { return perspective_; }
  float nearClip() const { return near_; }
  float farClip() const { return far_; }
  int xResolution() const { return xres_; }
  int yResolution() const { return yres_; }
  // The pixels that are rendered and written (CropWindow).
  const PixelRect& cropRect() const { return crop_; }

  // Camera space to raster: x, y in pixels, z unchanged (camera depth). For
  // perspective the point must have z > 0.
  glm::vec3 rasterFromCamera(const glm::vec3& p) const {
    float sx = p.x, sy = p.y;
    if (perspective_) {
      const float invZ = 1.0f / p.z;
      sx *= invZ;
      sy *= invZ;
    }
    return {sx * xScale_ + xOffset_, sy * yScale_ + yOffset_, p.z};
  }

  // Raster pixels per unit of screen x and y (for perspective, per unit of x/z).
  float xScale() const { return xScale_; }
  float yScale() const { return yScale_; }

  // The screen window actually used (left, right, bottom, top).
  const float* screenWindow() const { return screen_; }

 private:
  bool perspective_ = false;
  float near_, far_;
  int xres_, yres_;
  PixelRect crop_;
  float screen_[4];
  // raster = screen * scale + offset, with the perspective divide folded into
  // the screen coordinates (screen = camera.xy * cot(fov/2) / z).
  float xScale_, xOffset_, yScale_, yOffset_;
};

}  // namespace reyes
