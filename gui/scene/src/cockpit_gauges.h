#pragma once
// The 3-D cockpit's instruments, drawn in each gauge's own plane: u to the right, v up, w out of
// the face towards the pilot [m], origin at the dial's centre. Angles on a dial are clockwise
// from 12 o'clock, as in the panel.xml scales (gui/instruments/panel_spec.h).
#include <osg/Geode>
#include <osg/MatrixTransform>

#include "flightsim/instruments/panel_spec.h"
#include "scene/mesh_builder.h"

namespace flightsim::scene::gauges {

/// The point of a dial at radius r and angle a (deg clockwise from 12 o'clock), at height w.
osg::Vec3 polar(double r, double angle_deg, double w = 0.0);

/// Bezel, black face, and for a scale its coloured arcs and ticks (radius R of the face).
void dial_face(MeshBuilder& b, double R);
void dial_scale(MeshBuilder& b, const instruments::DialScale& s, double R);
/// Seven-segment digits centred at (u, v), `height` tall, on the face.
void digits(MeshBuilder& b, const std::string& text, double u, double v, double height, const osg::Vec4& colour);
/// The scale's numbers inside its ticks.
void dial_labels(MeshBuilder& b, const instruments::DialScale& s, double R);

/// A needle pointing to 12 o'clock from its hub (length in face radii, width in metres), turned
/// by the transform it is returned in.
osg::ref_ptr<osg::MatrixTransform> needle(double length_m, double width_m, double tail_m, const osg::Vec4& colour,
                                          double w);
/// Turns a needle (or a card) to an angle clockwise from 12 o'clock as the pilot sees it.
void point(osg::MatrixTransform* t, double angle_deg);

/// The attitude indicator's sky and ground, horizon line and pitch marks for a pitch and roll
/// (rebuilt each frame: the horizon is clipped to the face's circle of radius r).
void attitude_ball(MeshBuilder& b, double r, double pitch_deg, double roll_deg);
/// The fixed parts in front of it: the bank scale and the aircraft symbol.
void attitude_symbol(MeshBuilder& b, double R);
/// The heading indicator's compass card, north up (it is turned by the heading).
void compass_card(MeshBuilder& b, double R);
/// The lubber line and the aircraft symbol over the card.
void heading_symbol(MeshBuilder& b, double R);
/// The turn coordinator's fixed marks (level and standard-rate) and the ball's tube.
void turn_face(MeshBuilder& b, double R);
/// The miniature aircraft of the turn coordinator, level (banked by its transform).
void turn_symbol(MeshBuilder& b, double R);

/// One geode of a builder's triangles (to be replaced each frame when the geometry changes).
osg::ref_ptr<osg::Geode> geode(const MeshBuilder& b);

}  // namespace flightsim::scene::gauges
