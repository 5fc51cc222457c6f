#pragma once
// Shapes of the aircraft model: lofted rings (fuselage, airfoils) and rods (struts, gear legs).
#include <vector>

#include <osg/Geode>

#include "scene/mesh_builder.h"

namespace flightsim::scene {

/// Triangles between consecutive closed rings of equal size, with smooth normals, facing away
/// from each ring's centroid. `colour(k, m)` colours the quad from ring k, point m.
template <class Colour>
void loft(MeshBuilder& b, const std::vector<std::vector<osg::Vec3>>& rings, Colour colour);

/// A closed airfoil section (NACA 4-digit symmetric thickness `t`), chord fractions f0..f1, as
/// points place(f, half_thickness_in_chords * chord) supplied by the caller.
template <class Place>
std::vector<osg::Vec3> airfoil(double f0, double f1, double t, Place place, int n = 8);

void rod(MeshBuilder& b, const osg::Vec3& from, const osg::Vec3& to, float radius, const osg::Vec4& colour,
         int sides = 6);
/// A rod whose radius goes from r0 at `from` to r1 at `to` (a tail boom, a mast fairing).
void tapered_rod(MeshBuilder& b, const osg::Vec3& from, const osg::Vec3& to, float r0, float r1,
                 const osg::Vec4& colour, int sides = 6);

/// A closed section at station x: a superellipse of half width hw between top and bottom (z down);
/// exponent 2 is an ellipse, larger is boxier.
std::vector<osg::Vec3> superellipse_ring(float x, float hw, float top, float bottom, double exponent, int n);

/// The group of an aircraft's outside (kMaskExterior: hidden with show_aircraft off),
/// back faces culled.
osg::ref_ptr<osg::Group> exterior_group();
/// The builder's triangles as one geode.
osg::ref_ptr<osg::Geode> to_geode(const MeshBuilder& b);
/// Blended over what is behind, depth-tested but not written, both faces: a turning rotor's disc.
void make_translucent(osg::StateSet* ss);
/// Drawn in its own colour, brighter at night: navigation lights.
void make_light(osg::StateSet* ss);

/// A wheel (cylinder along y) at a centre.
void wheel(MeshBuilder& b, const osg::Vec3& centre, float radius, float width, const osg::Vec4& colour);

// --- implementation of the templates ---

inline osg::Vec3 centroid(const std::vector<osg::Vec3>& ring) {
  osg::Vec3 c;
  for (const osg::Vec3& p : ring) c += p;
  return c / static_cast<float>(ring.size());
}

template <class Colour>
void loft(MeshBuilder& b, const std::vector<std::vector<osg::Vec3>>& rings, Colour colour) {
  const int K = static_cast<int>(rings.size()), M = static_cast<int>(rings[0].size());
  auto normal = [&](int k, int m) {
    const osg::Vec3 along = rings[std::min(k + 1, K - 1)][m] - rings[std::max(k - 1, 0)][m];
    const osg::Vec3 around = rings[k][(m + 1) % M] - rings[k][(m + M - 1) % M];
    osg::Vec3 n = along ^ around;
    if (n * (rings[k][m] - centroid(rings[k])) < 0) n = -n;
    n.normalize();
    return n;
  };
  for (int k = 0; k + 1 < K; ++k)
    for (int m = 0; m < M; ++m) {
      const int m1 = (m + 1) % M;
      const osg::Vec4 c = colour(k, m);
      const osg::Vec3 a = rings[k][m], bb = rings[k + 1][m], cc = rings[k + 1][m1], d = rings[k][m1];
      osg::Vec3 face = (bb - a) ^ (cc - a);
      const bool flip = face * (a - centroid(rings[k])) < 0;
      auto tri = [&](int k0, int n0, int k1, int n1, int k2, int n2) {
        if (flip) {
          std::swap(k1, k2);
          std::swap(n1, n2);
        }
        b.vertex(rings[k0][n0], normal(k0, n0), c);
        b.vertex(rings[k1][n1], normal(k1, n1), c);
        b.vertex(rings[k2][n2], normal(k2, n2), c);
      };
      (void)d;
      tri(k, m, k + 1, m, k + 1, m1);
      tri(k, m, k + 1, m1, k, m1);
    }
}

template <class Place>
std::vector<osg::Vec3> airfoil(double f0, double f1, double t, Place place, int n) {
  auto half = [t](double f) {
    return 5.0 * t * (0.2969 * std::sqrt(f) - 0.126 * f - 0.3516 * f * f + 0.2843 * f * f * f - 0.1036 * f * f * f * f);
  };
  std::vector<osg::Vec3> ring;
  for (int i = 0; i <= n; ++i) {  // upper surface, trailing edge forward (cosine spacing)
    const double f = f1 - (f1 - f0) * (1.0 - std::cos(3.14159265358979 * 0.5 * i / n));
    ring.push_back(place(f, std::max(half(f), 0.002)));
  }
  for (int i = n; i >= 0; --i) {  // lower surface, back to the trailing edge
    const double f = f1 - (f1 - f0) * (1.0 - std::cos(3.14159265358979 * 0.5 * i / n));
    ring.push_back(place(f, -std::max(half(f), 0.002)));
  }
  return ring;
}

}  // namespace flightsim::scene
