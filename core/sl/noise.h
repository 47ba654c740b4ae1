#pragma once
// Gradient (Perlin) noise and cell noise for the Shading Language's noise(),
// pnoise() and cellnoise(): values in [0, 1], 0.5 on the integer lattice.
// A period of 0 means none; otherwise the lattice wraps with that period.
namespace reyes::sl {

float perlinNoise(float x, float y, float z, int px = 0, int py = 0, int pz = 0);
float cellNoise(float x, float y, float z);

}  // namespace reyes::sl
