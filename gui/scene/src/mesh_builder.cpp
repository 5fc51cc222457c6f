#include "scene/mesh_builder.h"

#include <cmath>
#include <numbers>

namespace flightsim::scene {

void MeshBuilder::vertex(const osg::Vec3& p, const osg::Vec3& n, const osg::Vec4& c) {
  const osg::Vec3 wp = p * transform_;
  osg::Vec3 wn = osg::Matrixd::transform3x3(n, transform_);
  wn.normalize();
  vertices_->push_back(wp);
  normals_->push_back(wn);
  colours_->push_back(c);
  texcoords_->push_back(osg::Vec2(wp.x(), wp.y()) * noise_scale_);
}

void MeshBuilder::triangle(const osg::Vec3& a, const osg::Vec3& b, const osg::Vec3& c, const osg::Vec4& colour) {
  osg::Vec3 n = (b - a) ^ (c - a);
  n.normalize();
  vertex(a, n, colour);
  vertex(b, n, colour);
  vertex(c, n, colour);
}

void MeshBuilder::quad(const osg::Vec3& a, const osg::Vec3& b, const osg::Vec3& c, const osg::Vec3& d,
                       const osg::Vec4& colour) {
  triangle(a, b, c, colour);
  triangle(a, c, d, colour);
}

void MeshBuilder::box(const osg::Vec3& lo, const osg::Vec3& hi, const osg::Vec4& colour) {
  const osg::Vec3 p[8] = {{lo.x(), lo.y(), lo.z()}, {hi.x(), lo.y(), lo.z()}, {hi.x(), hi.y(), lo.z()},
                          {lo.x(), hi.y(), lo.z()}, {lo.x(), lo.y(), hi.z()}, {hi.x(), lo.y(), hi.z()},
                          {hi.x(), hi.y(), hi.z()}, {lo.x(), hi.y(), hi.z()}};
  quad(p[0], p[3], p[2], p[1], colour);  // -z
  quad(p[4], p[5], p[6], p[7], colour);  // +z
  quad(p[0], p[1], p[5], p[4], colour);  // -y
  quad(p[2], p[3], p[7], p[6], colour);  // +y
  quad(p[1], p[2], p[6], p[5], colour);  // +x
  quad(p[3], p[0], p[4], p[7], colour);  // -x
}

void MeshBuilder::frustum(float r0, float r1, float z0, float z1, int sides, const osg::Vec4& colour) {
  const float slope = (r0 - r1) / (z1 - z0);
  for (int k = 0; k < sides; ++k) {
    const double a0 = 2.0 * std::numbers::pi * k / sides, a1 = 2.0 * std::numbers::pi * (k + 1) / sides;
    const osg::Vec3 d0(std::cos(a0), std::sin(a0), 0.0f), d1(std::cos(a1), std::sin(a1), 0.0f);
    const osg::Vec3 b0 = d0 * r0 + osg::Vec3(0, 0, z0), b1 = d1 * r0 + osg::Vec3(0, 0, z0);
    const osg::Vec3 t0 = d0 * r1 + osg::Vec3(0, 0, z1), t1 = d1 * r1 + osg::Vec3(0, 0, z1);
    osg::Vec3 n0 = d0 + osg::Vec3(0, 0, slope), n1 = d1 + osg::Vec3(0, 0, slope);
    n0.normalize();
    n1.normalize();
    vertex(b0, n0, colour);
    vertex(b1, n1, colour);
    vertex(t1, n1, colour);
    vertex(b0, n0, colour);
    vertex(t1, n1, colour);
    vertex(t0, n0, colour);
    if (r1 > 0.0f) triangle(osg::Vec3(0, 0, z1), t0, t1, colour);
    if (r0 > 0.0f) triangle(osg::Vec3(0, 0, z0), b1, b0, colour);
  }
}

osg::ref_ptr<osg::Geometry> make_geometry(osg::Vec3Array* vertices, osg::Vec3Array* normals, osg::Vec4Array* colours,
                                          osg::Vec2Array* texcoords, osg::PrimitiveSet* primitives) {
  osg::ref_ptr<osg::Geometry> g = new osg::Geometry;
  g->setUseDisplayList(false);
  g->setUseVertexBufferObjects(true);
  g->setVertexArray(vertices);
  g->setNormalArray(normals, osg::Array::BIND_PER_VERTEX);
  g->setColorArray(colours, osg::Array::BIND_PER_VERTEX);
  g->setTexCoordArray(0, texcoords, osg::Array::BIND_PER_VERTEX);
  g->addPrimitiveSet(primitives);
  return g;
}

osg::ref_ptr<osg::Geometry> MeshBuilder::build() const {
  return make_geometry(vertices_.get(), normals_.get(), colours_.get(), texcoords_.get(),
                       new osg::DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices_->size())));
}

}  // namespace flightsim::scene
