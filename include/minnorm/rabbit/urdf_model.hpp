// From a parsed URDF (io/urdf.hpp) to the RABBIT model: checks the planar five-link layout of
// models/rabbit.urdf (link and joint names, every axis +y, no rotations, COMs on the link axes, left
// and right legs equal, one SimpleTransmission per joint with the same gear and rotor inertia) and
// refuses anything else with "file:line: element: what is wrong (values)".
// Every value must also be physical for a legged robot, here meaning (a value outside is a typo or a
// unit error, such as 1e300 or grams for kilograms):
//   link mass                                        [1e-6, 1e6] kg
//   link length, knee and toe offset, toe radius     [1e-6, 1e3] m   (COM offset [0, length])
//   inertias ixx, iyy, izz                           [1e-12, 1e6] kg m^2
//   gear ratio (mechanicalReduction)                 [1e-3, 1e4]
//   rotor inertia                                    [0, 1] kg m^2
//   effort limit                                     [1e-3, 1e6] N m
#pragma once

#include <cmath>
#include <string>

#include "minnorm/io/urdf.hpp"
#include "minnorm/rabbit/model.hpp"
#include "minnorm/rabbit/models_dir.hpp"

namespace minnorm::rabbit {

struct RabbitDescription {
  Model model;
  double toe_radius = 0.0;  // contact sphere radius at each tibia end, m
  // ixx (= izz) of torso, femur, tibia: the out-of-plane inertias a 3D simulator needs (kg m^2).
  double torso_ixx = 0.0, femur_ixx = 0.0, tibia_ixx = 0.0;
};

namespace detail {
inline std::string num(double v) {
  std::ostringstream os;
  os.precision(10);
  os << v;
  return os.str();
}
inline void need(bool ok, const std::string& source, int line, const std::string& what) {
  if (!ok) io::parse_fail(source, line, what);
}
// lo <= v <= hi, else "what v unit is outside the physical range [lo, hi] unit".
inline void physical(double v, double lo, double hi, const char* unit, const std::string& source, int line,
                     const std::string& what) {
  const std::string u = *unit ? std::string(" ") + unit : "";
  need(v >= lo && v <= hi, source, line,
       what + " " + num(v) + u + " is outside the physical range [" + num(lo) + ", " + num(hi) + "]" + u);
}
inline constexpr double kMinMass = 1e-6, kMaxMass = 1e6, kMinLength = 1e-6, kMaxLength = 1e3, kMinInertia = 1e-12,
                        kMaxInertia = 1e6;
inline bool zero3(const io::Vec3& v) { return v[0] == 0.0 && v[1] == 0.0 && v[2] == 0.0; }
inline bool same(double a, double b) { return std::abs(a - b) <= 1e-12 * (1.0 + std::abs(a)); }

// Link parameters from a URDF link; `length` from the caller (a visual, joint or toe offset, on length_line).
inline Link link_from(const io::UrdfRobot& r, const io::UrdfLink& l, double length, int length_line, double& ixx) {
  const std::string w = "link '" + io::shorten(l.name) + "'";
  need(l.inertial.has_value(), r.source, l.line, w + ": missing <inertial>");
  const io::UrdfInertial& I = *l.inertial;
  physical(I.mass, kMinMass, kMaxMass, "kg", r.source, I.line, w + ": mass");
  physical(length, kMinLength, kMaxLength, "m", r.source, length_line, w + ": length");
  need(zero3(I.origin.rpy), r.source, I.line, w + ": rotated <inertial> frame (rpy) not supported");
  need(I.origin.xyz[0] == 0.0 && I.origin.xyz[1] == 0.0 && I.origin.xyz[2] >= 0.0, r.source, I.line,
       w + ": COM must lie on the link's +z axis, got xyz " + num(I.origin.xyz[0]) + " " + num(I.origin.xyz[1]) + " " +
           num(I.origin.xyz[2]));
  need(I.ixy == 0.0 && I.ixz == 0.0 && I.iyz == 0.0, r.source, I.line,
       w + ": products of inertia must be 0 (planar model)");
  physical(I.ixx, kMinInertia, kMaxInertia, "kg m^2", r.source, I.line, w + ": ixx");
  physical(I.iyy, kMinInertia, kMaxInertia, "kg m^2", r.source, I.line, w + ": iyy");
  physical(I.izz, kMinInertia, kMaxInertia, "kg m^2", r.source, I.line, w + ": izz");
  need(I.origin.xyz[2] <= length, r.source, I.line,
       w + ": COM at " + num(I.origin.xyz[2]) + " beyond the link length " + num(length));
  ixx = I.ixx;
  return {I.mass, length, I.origin.xyz[2], I.iyy};
}

inline const io::UrdfJoint& rabbit_joint(const io::UrdfRobot& r, const std::string& name, const std::string& parent,
                                         const std::string& child) {
  const io::UrdfJoint* j = r.joint(name);
  need(j != nullptr, r.source, 1, "robot '" + io::shorten(r.name) + "': missing joint '" + name + "'");
  const std::string w = "joint '" + name + "'";
  need(j->parent == parent && j->child == child, r.source, j->line,
       w + ": expected parent '" + parent + "' and child '" + child + "', got '" + io::shorten(j->parent) + "' and '" +
           io::shorten(j->child) + "'");
  need(j->axis[0] == 0.0 && j->axis[1] == 1.0 && j->axis[2] == 0.0, r.source, j->line,
       w + ": axis must be 0 1 0 (planar, rotations about +y)");
  need(zero3(j->origin.rpy), r.source, j->line, w + ": rotated joint frame (rpy) not supported");
  need(j->origin.xyz[0] == 0.0 && j->origin.xyz[1] == 0.0, r.source, j->line,
       w + ": joint must lie on the parent's z axis");
  return *j;
}

inline double toe_offset(const io::UrdfRobot& r, const io::UrdfLink& tibia, double& radius) {
  const std::string w = "link '" + io::shorten(tibia.name) + "'";
  need(tibia.collisions.size() == 1, r.source, tibia.line,
       w + ": expected exactly one <collision> (the toe sphere), got " + std::to_string(tibia.collisions.size()));
  const io::UrdfShape& s = tibia.collisions[0];
  need(s.geometry.kind == io::UrdfGeometry::Kind::sphere && s.geometry.radius > 0.0, r.source, s.line,
       w + ": the toe <collision> must be a sphere of positive radius");
  need(s.origin.xyz[0] == 0.0 && s.origin.xyz[1] == 0.0 && s.origin.xyz[2] > 0.0, r.source, s.line,
       w + ": toe sphere must sit on the tibia's +z axis");
  physical(s.geometry.radius, kMinLength, kMaxLength, "m", r.source, s.line, w + ": toe radius");
  radius = s.geometry.radius;
  return s.origin.xyz[2];
}
}  // namespace detail

inline RabbitDescription rabbit_from_urdf(const io::UrdfRobot& r) {
  using detail::need;
  using detail::num;
  for (const io::UrdfLink& l : r.links)
    need(l.name == "torso" || l.name == "femur_right" || l.name == "tibia_right" || l.name == "femur_left" ||
             l.name == "tibia_left",
         r.source, l.line, "link '" + io::shorten(l.name) + "': not part of the RABBIT model");
  for (const io::UrdfJoint& j : r.joints)
    need(j.name == "q1_right" || j.name == "q2_right" || j.name == "q1_left" || j.name == "q2_left", r.source, j.line,
         "joint '" + io::shorten(j.name) + "': not part of the RABBIT model");
  for (const char* n : {"torso", "femur_right", "tibia_right", "femur_left", "tibia_left"})
    need(r.link(n) != nullptr, r.source, 1, "robot '" + io::shorten(r.name) + "': missing link '" + n + "'");

  RabbitDescription d;
  Model& m = d.model;
  // Torso: length from its visual cylinder.
  const io::UrdfLink& torso = *r.link("torso");
  need(torso.visuals.size() == 1 && torso.visuals[0].geometry.kind == io::UrdfGeometry::Kind::cylinder, r.source,
       torso.line, "link 'torso': expected one <visual> cylinder (its length is the torso length)");
  m.torso = detail::link_from(r, torso, torso.visuals[0].geometry.length, torso.visuals[0].line, d.torso_ixx);

  Link femur[2], tibia[2];
  double fixx[2], tixx[2], radius[2];
  const char* side[2] = {"right", "left"};
  for (int s = 0; s < 2; ++s) {
    const std::string S = side[s];
    const io::UrdfJoint& hip = detail::rabbit_joint(r, "q1_" + S, "torso", "femur_" + S);
    need(detail::zero3(hip.origin.xyz), r.source, hip.line,
         "joint 'q1_" + S + "': the hip must be at the torso origin");
    const io::UrdfJoint& knee = detail::rabbit_joint(r, "q2_" + S, "femur_" + S, "tibia_" + S);
    need(knee.origin.xyz[2] > 0.0, r.source, knee.line, "joint 'q2_" + S + "': knee offset must be positive");
    femur[s] = detail::link_from(r, *r.link("femur_" + S), knee.origin.xyz[2], knee.line, fixx[s]);
    const io::UrdfLink& tl = *r.link("tibia_" + S);
    const double toe = detail::toe_offset(r, tl, radius[s]);
    tibia[s] = detail::link_from(r, tl, toe, tl.collisions[0].line, tixx[s]);
  }
  const auto equal = [](const Link& a, const Link& b) {
    return detail::same(a.mass, b.mass) && detail::same(a.length, b.length) && detail::same(a.com, b.com) &&
           detail::same(a.inertia, b.inertia);
  };
  need(equal(femur[0], femur[1]) && fixx[0] == fixx[1], r.source, r.link("femur_left")->line,
       "link 'femur_left': differs from 'femur_right' (the model has one femur)");
  need(equal(tibia[0], tibia[1]) && tixx[0] == tixx[1] && radius[0] == radius[1], r.source, r.link("tibia_left")->line,
       "link 'tibia_left': differs from 'tibia_right' (the model has one tibia)");
  m.femur = femur[0];
  m.tibia = tibia[0];
  d.femur_ixx = fixx[0];
  d.tibia_ixx = tixx[0];
  d.toe_radius = radius[0];

  // Transmissions: exactly one per joint, all equal; effort limits equal.
  double gear = -1.0, rotor = -1.0, effort = -1.0;
  for (const char* jn : {"q1_right", "q2_right", "q1_left", "q2_left"}) {
    const io::UrdfTransmission* t = nullptr;
    for (const io::UrdfTransmission& x : r.transmissions)
      if (x.joint == jn) {
        need(t == nullptr, r.source, x.line,
             "transmission '" + io::shorten(x.name) + "': second transmission for joint '" + jn + "'");
        t = &x;
      }
    const io::UrdfJoint& j = *r.joint(jn);
    need(t != nullptr, r.source, j.line, "joint '" + std::string(jn) + "': no <transmission>");
    const std::string tw = "transmission '" + io::shorten(t->name) + "': ";
    detail::physical(t->mechanical_reduction, 1e-3, 1e4, "", r.source, t->line, tw + "mechanicalReduction");
    detail::physical(t->rotor_inertia, 0.0, 1.0, "kg m^2", r.source, t->line, tw + "rotorInertia");
    need(gear < 0.0 || (gear == t->mechanical_reduction && rotor == t->rotor_inertia), r.source, t->line,
         tw + "differs from the others (the model has one motor type)");
    gear = t->mechanical_reduction;
    rotor = t->rotor_inertia;
    need(j.has_limit, r.source, j.line, "joint '" + std::string(jn) + "': needs <limit effort>");
    detail::physical(j.effort, 1e-3, 1e6, "N m", r.source, j.line, "joint '" + std::string(jn) + "': effort limit");
    need(effort < 0.0 || effort == j.effort, r.source, j.line,
         "joint '" + std::string(jn) + "': effort limit " + num(j.effort) + " differs from " + num(effort));
    effort = j.effort;
  }
  need(r.transmissions.size() == 4, r.source, 1,
       "robot '" + io::shorten(r.name) + "': expected 4 transmissions, got " + std::to_string(r.transmissions.size()));
  m.gear_ratio = gear;
  m.rotor_inertia = rotor;
  m.torque_limit = effort;
  return d;
}

inline RabbitDescription read_rabbit_urdf(const std::string& path) {
  return rabbit_from_urdf(io::read_urdf_file(path));
}

#ifdef MINNORM_MODELS_DIR
// The default model file, models/rabbit.urdf, where rabbit/models_dir.hpp finds it (installed or in the source tree).
inline std::string default_rabbit_urdf_path() { return default_model_file("rabbit.urdf"); }
#endif

}  // namespace minnorm::rabbit
