#pragma once
// Collects coloured, lit triangles and turns them into one osg::Geometry (one draw call): the
// airfield, the buildings, the trees and the aircraft are all built with it.
#include <osg/Geometry>
#include <osg/Matrixd>
#include <osg/Vec3>
#include <osg/Vec4>

namespace flightsim::scene {

/// A VBO geometry (no display list) of per-vertex positions, normals, colours, texture coordinates.
osg::ref_ptr<osg::Geometry> make_geometry(osg::Vec3Array* vertices, osg::Vec3Array* normals, osg::Vec4Array* colours,
                                          osg::Vec2Array* texcoords, osg::PrimitiveSet* primitives);

class MeshBuilder {
 public:
  /// Every vertex added later goes through `m` (row-vector convention, as OSG).
  void set_transform(const osg::Matrixd& m) { transform_ = m; }
  /// Texture coordinates for the shaders' noise: the world x and y of each vertex times this.
  void set_noise_scale(float s) { noise_scale_ = s; }

  void vertex(const osg::Vec3& p, const osg::Vec3& n, const osg::Vec4& c);
  void triangle(const osg::Vec3& a, const osg::Vec3& b, const osg::Vec3& c, const osg::Vec4& colour);
  /// a, b, c, d counter-clockwise seen from the side the face shows.
  void quad(const osg::Vec3& a, const osg::Vec3& b, const osg::Vec3& c, const osg::Vec3& d, const osg::Vec4& colour);
  /// An axis-aligned box (before the transform) from its minimum to its maximum corner.
  void box(const osg::Vec3& lo, const osg::Vec3& hi, const osg::Vec4& colour);
  /// A cylinder or cone frustum along +z from z0 (radius r0) to z1 (radius r1), closed at both ends.
  void frustum(float r0, float r1, float z0, float z1, int sides, const osg::Vec4& colour);

  bool empty() const { return vertices_->empty(); }
  osg::ref_ptr<osg::Geometry> build() const;

 private:
  osg::Matrixd transform_;
  float noise_scale_ = 0.0f;
  osg::ref_ptr<osg::Vec3Array> vertices_ = new osg::Vec3Array;
  osg::ref_ptr<osg::Vec3Array> normals_ = new osg::Vec3Array;
  osg::ref_ptr<osg::Vec4Array> colours_ = new osg::Vec4Array;
  osg::ref_ptr<osg::Vec2Array> texcoords_ = new osg::Vec2Array;
};

}  // namespace flightsim::scene
