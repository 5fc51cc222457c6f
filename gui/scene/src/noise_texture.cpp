#include "scene/noise_texture.h"

#include <cmath>
#include <cstdint>

#include <osg/Image>

namespace flightsim::scene {
namespace {

constexpr int kSize = 256;

float lattice(int x, int y, int period, std::uint32_t seed) {
  std::uint32_t h = static_cast<std::uint32_t>((x % period + period) % period) * 0x8da6b343u ^
                    static_cast<std::uint32_t>((y % period + period) % period) * 0xd8163841u ^ seed * 0xcb1ab31fu;
  h ^= h >> 16;
  h *= 0x7feb352du;
  h ^= h >> 15;
  h *= 0x846ca68bu;
  h ^= h >> 16;
  return static_cast<float>(h & 0xffffffu) / 16777216.0f;
}

// Value noise with `period` cells across the texture, wrapping at its edges.
float tile_noise(int px, int py, int period, std::uint32_t seed) {
  const float x = static_cast<float>(px) * period / kSize, y = static_cast<float>(py) * period / kSize;
  const int ix = static_cast<int>(std::floor(x)), iy = static_cast<int>(std::floor(y));
  float u = x - ix, v = y - iy;
  u = u * u * (3 - 2 * u);
  v = v * v * (3 - 2 * v);
  const float a = lattice(ix, iy, period, seed), b = lattice(ix + 1, iy, period, seed);
  const float c = lattice(ix, iy + 1, period, seed), d = lattice(ix + 1, iy + 1, period, seed);
  return (a + (b - a) * u) * (1 - v) + (c + (d - c) * u) * v;
}

// Two octaves per channel, so no channel shows its lattice.
unsigned char channel(int x, int y, int period, std::uint32_t seed) {
  const float n = 0.65f * tile_noise(x, y, period, seed) + 0.35f * tile_noise(x, y, period * 2, seed + 9u);
  return static_cast<unsigned char>(std::lround(255.0f * n));
}

}  // namespace

osg::ref_ptr<osg::Texture2D> make_noise_texture() {
  osg::ref_ptr<osg::Image> img = new osg::Image;
  img->allocateImage(kSize, kSize, 1, GL_RGBA, GL_UNSIGNED_BYTE);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      unsigned char* p = img->data(x, y);
      p[0] = channel(x, y, 4, 1u);
      p[1] = channel(x, y, 16, 2u);
      p[2] = channel(x, y, 64, 3u);
      p[3] = channel(x, y, 128, 4u);
    }
  osg::ref_ptr<osg::Texture2D> t = new osg::Texture2D(img.get());
  t->setWrap(osg::Texture::WRAP_S, osg::Texture::REPEAT);
  t->setWrap(osg::Texture::WRAP_T, osg::Texture::REPEAT);
  t->setFilter(osg::Texture::MIN_FILTER, osg::Texture::LINEAR_MIPMAP_NEAREST);
  t->setFilter(osg::Texture::MAG_FILTER, osg::Texture::LINEAR);
  return t;
}

}  // namespace flightsim::scene
