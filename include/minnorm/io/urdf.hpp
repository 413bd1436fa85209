// Reader for the subset of URDF (ROS Unified Robot Description Format) our models use: links with
// <inertial>, <visual>/<collision> (cylinder, sphere, box), revolute/continuous joints with <origin>,
// <axis>, <limit>, and <transmission> with <mechanicalReduction> plus our <rotorInertia>. Anything else
// is refused, not ignored; errors read "file:line: joint 'q1_right': missing <axis>" (names and values cut to 60
// characters). Linear in the input: names are looked up by hash.
// rabbit_from_urdf() then checks the planar RABBIT layout and produces a rabbit::Model.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "minnorm/io/xml.hpp"

namespace minnorm::io {

using Vec3 = std::array<double, 3>;

struct UrdfOrigin {
  Vec3 xyz{0, 0, 0}, rpy{0, 0, 0};
};
struct UrdfGeometry {
  enum class Kind { cylinder, sphere, box } kind = Kind::sphere;
  double radius = 0.0, length = 0.0;
  Vec3 size{0, 0, 0};
};
struct UrdfShape {  // a <visual> or <collision>
  std::string name;
  int line = 0;
  UrdfOrigin origin;
  UrdfGeometry geometry;
};
struct UrdfInertial {
  int line = 0;
  UrdfOrigin origin;
  double mass = 0.0;
  double ixx = 0, ixy = 0, ixz = 0, iyy = 0, iyz = 0, izz = 0;
};
struct UrdfLink {
  std::string name;
  int line = 0;
  std::optional<UrdfInertial> inertial;
  std::vector<UrdfShape> visuals, collisions;
};
struct UrdfJoint {
  std::string name, type, parent, child;
  int line = 0;
  UrdfOrigin origin;
  Vec3 axis{1, 0, 0};
  bool has_limit = false;
  double lower = 0, upper = 0, effort = 0, velocity = 0;
};
struct UrdfTransmission {
  std::string name, type, joint, actuator;
  int line = 0;
  double mechanical_reduction = 1.0;
  double rotor_inertia = 0.0;
};
struct UrdfRobot {
  std::string source, name;
  std::vector<UrdfLink> links;
  std::vector<UrdfJoint> joints;
  std::vector<UrdfTransmission> transmissions;
  // Name -> position in links / joints, filled by parse_urdf: a scan per look-up made parsing quadratic
  // (100,000 links: 27 s). A robot built by hand without them (sizes differ) is searched linearly.
  std::unordered_map<std::string, std::size_t> link_index, joint_index;
  const UrdfLink* link(std::string_view n) const { return find(links, link_index, n); }
  const UrdfJoint* joint(std::string_view n) const { return find(joints, joint_index, n); }

 private:
  template <class T>
  static const T* find(const std::vector<T>& v, const std::unordered_map<std::string, std::size_t>& index,
                       std::string_view n) {
    if (index.size() == v.size()) {
      const auto it = index.find(std::string(n));
      return it == index.end() ? nullptr : &v[it->second];
    }
    for (const T& x : v)
      if (x.name == n) return &x;
    return nullptr;
  }
};

namespace detail {
// Context for messages: "link 'torso'", "joint 'q1_right'".
struct UrdfCtx {
  std::string_view source;
  std::string what;
  [[noreturn]] void fail(int line, const std::string& msg) const { parse_fail(source, line, what + ": " + msg); }
};

inline void only_attributes(const UrdfCtx& c, const XmlElement& e, std::initializer_list<std::string_view> allowed) {
  for (const XmlAttribute& a : e.attributes) {
    bool ok = false;
    for (auto n : allowed) ok = ok || a.name == n;
    if (!ok) c.fail(e.line, "<" + shorten(e.name) + ">: unsupported attribute '" + shorten(a.name) + "'");
  }
}
inline void no_children(const UrdfCtx& c, const XmlElement& e) {
  if (!e.children.empty())
    c.fail(e.children[0]->line, "<" + shorten(e.name) + ">: unexpected child <" + shorten(e.children[0]->name) + ">");
}
inline bool blank(const std::string& s) {
  for (char ch : s)
    if (!xml_space(ch)) return false;
  return true;
}
inline void no_text(const UrdfCtx& c, const XmlElement& e) {
  if (!blank(e.text)) c.fail(e.line, "<" + shorten(e.name) + ">: unexpected text");
}
inline const std::string& required(const UrdfCtx& c, const XmlElement& e, std::string_view attr) {
  const std::string* v = e.attribute(attr);
  if (!v) c.fail(e.line, "<" + shorten(e.name) + ">: missing attribute '" + std::string(attr) + "'");
  return *v;
}
inline double number(const UrdfCtx& c, const XmlElement& e, std::string_view attr, const std::string& s) {
  double v = 0.0;
  std::string t = s;
  while (!t.empty() && xml_space(t.back())) t.pop_back();
  std::size_t b = 0;
  while (b < t.size() && xml_space(t[b])) ++b;
  if (!parse_double(std::string_view(t).substr(b), v))
    c.fail(e.line, "<" + shorten(e.name) + "> " + std::string(attr) + ": bad number '" + shorten(s) + "'");
  return v;
}
inline double number_attr(const UrdfCtx& c, const XmlElement& e, std::string_view attr) {
  return number(c, e, attr, required(c, e, attr));
}
inline Vec3 vec3_attr(const UrdfCtx& c, const XmlElement& e, std::string_view attr, Vec3 dflt) {
  const std::string* s = e.attribute(attr);
  if (!s) return dflt;
  Vec3 v{};
  int n = 0;
  std::size_t i = 0;
  while (i < s->size()) {
    while (i < s->size() && xml_space((*s)[i])) ++i;
    const std::size_t j = i;
    while (i < s->size() && !xml_space((*s)[i])) ++i;
    if (i == j) break;
    if (n == 3)
      c.fail(e.line, "<" + shorten(e.name) + "> " + std::string(attr) + ": expected 3 numbers, got more: '" +
                         shorten(*s) + "'");
    if (!parse_double(std::string_view(*s).substr(j, i - j), v[static_cast<std::size_t>(n)]))
      c.fail(e.line, "<" + shorten(e.name) + "> " + std::string(attr) + ": bad number in '" + shorten(*s) + "'");
    ++n;
  }
  if (n != 3)
    c.fail(e.line, "<" + shorten(e.name) + "> " + std::string(attr) + ": expected 3 numbers, got " + std::to_string(n));
  return v;
}
inline UrdfOrigin origin(const UrdfCtx& c, const XmlElement& e) {
  only_attributes(c, e, {"xyz", "rpy"});
  no_children(c, e);
  no_text(c, e);
  return {vec3_attr(c, e, "xyz", {0, 0, 0}), vec3_attr(c, e, "rpy", {0, 0, 0})};
}
// At most one child of each name in `once`; returns it or nullptr.
inline const XmlElement* single(const UrdfCtx& c, const XmlElement& parent, std::string_view n) {
  const XmlElement* found = nullptr;
  for (const auto& ch : parent.children)
    if (ch->name == n) {
      if (found)
        c.fail(ch->line, "<" + shorten(parent.name) + ">: more than one <" + std::string(n) + "> (first on line " +
                             std::to_string(found->line) + ")");
      found = ch.get();
    }
  return found;
}
inline void only_children(const UrdfCtx& c, const XmlElement& e, std::initializer_list<std::string_view> allowed) {
  for (const auto& ch : e.children) {
    bool ok = false;
    for (auto n : allowed) ok = ok || ch->name == n;
    if (!ok) c.fail(ch->line, "<" + shorten(e.name) + ">: unsupported element <" + shorten(ch->name) + ">");
  }
  no_text(c, e);
}
inline double text_number(const UrdfCtx& c, const XmlElement& e) {
  only_attributes(c, e, {});
  no_children(c, e);
  return number(c, e, "value", e.text);
}

inline UrdfShape shape(const UrdfCtx& c, const XmlElement& e) {
  only_attributes(c, e, {"name"});
  only_children(c, e, {"origin", "geometry"});
  UrdfShape s;
  s.line = e.line;
  if (const std::string* n = e.attribute("name")) s.name = *n;
  if (const XmlElement* o = single(c, e, "origin")) s.origin = origin(c, *o);
  const XmlElement* g = single(c, e, "geometry");
  if (!g) c.fail(e.line, "<" + shorten(e.name) + ">: missing <geometry>");
  only_attributes(c, *g, {});
  only_children(c, *g, {"cylinder", "sphere", "box"});
  if (g->children.size() != 1)
    c.fail(g->line, "<geometry>: expected exactly one shape, got " + std::to_string(g->children.size()));
  const XmlElement& k = *g->children[0];
  no_children(c, k);
  no_text(c, k);
  if (k.name == "cylinder") {
    only_attributes(c, k, {"radius", "length"});
    s.geometry.kind = UrdfGeometry::Kind::cylinder;
    s.geometry.radius = number_attr(c, k, "radius");
    s.geometry.length = number_attr(c, k, "length");
  } else if (k.name == "sphere") {
    only_attributes(c, k, {"radius"});
    s.geometry.kind = UrdfGeometry::Kind::sphere;
    s.geometry.radius = number_attr(c, k, "radius");
  } else {
    only_attributes(c, k, {"size"});
    s.geometry.kind = UrdfGeometry::Kind::box;
    if (!k.attribute("size")) c.fail(k.line, "<box>: missing attribute 'size'");
    s.geometry.size = vec3_attr(c, k, "size", {0, 0, 0});
  }
  if (s.geometry.radius < 0 || s.geometry.length < 0 || s.geometry.size[0] < 0 || s.geometry.size[1] < 0 ||
      s.geometry.size[2] < 0)
    c.fail(k.line, "<" + shorten(k.name) + ">: negative size");
  return s;
}

inline UrdfLink link(std::string_view source, const XmlElement& e) {
  UrdfCtx c{source, "link"};
  UrdfLink l;
  l.line = e.line;
  l.name = required(c, e, "name");
  c.what = "link '" + shorten(l.name) + "'";
  only_attributes(c, e, {"name"});
  only_children(c, e, {"inertial", "visual", "collision"});
  if (const XmlElement* in = single(c, e, "inertial")) {
    only_attributes(c, *in, {});
    only_children(c, *in, {"origin", "mass", "inertia"});
    UrdfInertial I;
    I.line = in->line;
    if (const XmlElement* o = single(c, *in, "origin")) I.origin = origin(c, *o);
    const XmlElement* m = single(c, *in, "mass");
    if (!m) c.fail(in->line, "<inertial>: missing <mass>");
    only_attributes(c, *m, {"value"});
    no_children(c, *m);
    I.mass = number_attr(c, *m, "value");
    const XmlElement* t = single(c, *in, "inertia");
    if (!t) c.fail(in->line, "<inertial>: missing <inertia>");
    only_attributes(c, *t, {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"});
    no_children(c, *t);
    I.ixx = number_attr(c, *t, "ixx");
    I.ixy = number_attr(c, *t, "ixy");
    I.ixz = number_attr(c, *t, "ixz");
    I.iyy = number_attr(c, *t, "iyy");
    I.iyz = number_attr(c, *t, "iyz");
    I.izz = number_attr(c, *t, "izz");
    l.inertial = I;
  }
  for (const auto& ch : e.children) {
    if (ch->name == "visual") l.visuals.push_back(shape(c, *ch));
    if (ch->name == "collision") l.collisions.push_back(shape(c, *ch));
  }
  return l;
}

inline UrdfJoint joint(std::string_view source, const XmlElement& e) {
  UrdfCtx c{source, "joint"};
  UrdfJoint j;
  j.line = e.line;
  j.name = required(c, e, "name");
  c.what = "joint '" + shorten(j.name) + "'";
  only_attributes(c, e, {"name", "type"});
  j.type = required(c, e, "type");
  if (j.type != "revolute" && j.type != "continuous")
    c.fail(e.line, "type '" + shorten(j.type) + "' not supported (only revolute, continuous)");
  only_children(c, e, {"parent", "child", "origin", "axis", "limit"});
  for (const char* pc : {"parent", "child"}) {
    const XmlElement* p = single(c, e, pc);
    if (!p) c.fail(e.line, std::string("missing <") + pc + ">");
    only_attributes(c, *p, {"link"});
    no_children(c, *p);
    (std::string_view(pc) == "parent" ? j.parent : j.child) = required(c, *p, "link");
  }
  if (const XmlElement* o = single(c, e, "origin")) j.origin = origin(c, *o);
  const XmlElement* a = single(c, e, "axis");
  if (!a) c.fail(e.line, "missing <axis>");  // URDF defaults to x; our planar models must say y
  only_attributes(c, *a, {"xyz"});
  no_children(c, *a);
  if (!a->attribute("xyz")) c.fail(a->line, "<axis>: missing attribute 'xyz'");
  j.axis = vec3_attr(c, *a, "xyz", {1, 0, 0});
  if (const XmlElement* l = single(c, e, "limit")) {
    only_attributes(c, *l, {"lower", "upper", "effort", "velocity"});
    no_children(c, *l);
    j.has_limit = true;
    j.effort = number_attr(c, *l, "effort");
    j.velocity = number_attr(c, *l, "velocity");
    j.lower = l->attribute("lower") ? number_attr(c, *l, "lower") : 0.0;
    j.upper = l->attribute("upper") ? number_attr(c, *l, "upper") : 0.0;
  } else if (j.type == "revolute") {
    c.fail(e.line, "revolute joint needs <limit>");
  }
  return j;
}

inline UrdfTransmission transmission(std::string_view source, const XmlElement& e) {
  UrdfCtx c{source, "transmission"};
  UrdfTransmission t;
  t.line = e.line;
  t.name = required(c, e, "name");
  c.what = "transmission '" + shorten(t.name) + "'";
  only_attributes(c, e, {"name"});
  only_children(c, e, {"type", "joint", "actuator"});
  const XmlElement* ty = single(c, e, "type");
  if (!ty) c.fail(e.line, "missing <type>");
  only_attributes(c, *ty, {});
  no_children(c, *ty);
  t.type = ty->text;
  if (t.type != "transmission_interface/SimpleTransmission")
    c.fail(ty->line, "<type> '" + shorten(t.type) + "' not supported (only transmission_interface/SimpleTransmission)");
  const XmlElement* j = single(c, e, "joint");
  if (!j) c.fail(e.line, "missing <joint>");
  only_attributes(c, *j, {"name"});
  only_children(c, *j, {"hardwareInterface"});
  t.joint = required(c, *j, "name");
  if (const XmlElement* hw = single(c, *j, "hardwareInterface"))
    if (hw->text != "EffortJointInterface" && hw->text != "hardware_interface/EffortJointInterface")
      c.fail(hw->line, "<hardwareInterface> '" + shorten(hw->text) + "' not supported (only EffortJointInterface)");
  const XmlElement* a = single(c, e, "actuator");
  if (!a) c.fail(e.line, "missing <actuator>");
  only_attributes(c, *a, {"name"});
  only_children(c, *a, {"mechanicalReduction", "rotorInertia"});
  t.actuator = required(c, *a, "name");
  if (const XmlElement* r = single(c, *a, "mechanicalReduction")) t.mechanical_reduction = text_number(c, *r);
  if (const XmlElement* r = single(c, *a, "rotorInertia")) t.rotor_inertia = text_number(c, *r);
  return t;
}
}  // namespace detail

// Parses the URDF subset; every name unique; joints refer to existing links.
inline UrdfRobot parse_urdf(std::string_view text, std::string_view source = "<urdf>") {
  const XmlDocument doc = parse_xml(text, source);
  const XmlElement& root = *doc.root;
  detail::UrdfCtx c{source, "robot"};
  if (root.name != "robot") c.fail(root.line, "root element is <" + shorten(root.name) + ">, expected <robot>");
  detail::only_attributes(c, root, {"name"});
  detail::only_children(c, root, {"link", "joint", "transmission"});
  UrdfRobot r;
  r.source = std::string(source);
  r.name = detail::required(c, root, "name");
  std::size_t n_links = 0, n_joints = 0;
  for (const auto& ch : root.children) n_links += ch->name == "link", n_joints += ch->name == "joint";
  r.links.reserve(n_links), r.link_index.reserve(n_links);
  r.joints.reserve(n_joints), r.joint_index.reserve(n_joints);
  for (const auto& ch : root.children) {
    if (ch->name == "link") {
      UrdfLink l = detail::link(source, *ch);
      if (const UrdfLink* o = r.link(l.name))
        parse_fail(source, l.line,
                   "link '" + shorten(l.name) + "': defined twice (first on line " + std::to_string(o->line) + ")");
      r.link_index.emplace(l.name, r.links.size());
      r.links.push_back(std::move(l));
    } else if (ch->name == "joint") {
      UrdfJoint j = detail::joint(source, *ch);
      if (const UrdfJoint* o = r.joint(j.name))
        parse_fail(source, j.line,
                   "joint '" + shorten(j.name) + "': defined twice (first on line " + std::to_string(o->line) + ")");
      r.joint_index.emplace(j.name, r.joints.size());
      r.joints.push_back(std::move(j));
    } else {
      r.transmissions.push_back(detail::transmission(source, *ch));
    }
  }
  for (const UrdfJoint& j : r.joints)
    for (const std::string* n : {&j.parent, &j.child})
      if (!r.link(*n))
        parse_fail(source, j.line, "joint '" + shorten(j.name) + "': unknown link '" + shorten(*n) + "'");
  for (const UrdfTransmission& t : r.transmissions)
    if (!r.joint(t.joint))
      parse_fail(source, t.line, "transmission '" + shorten(t.name) + "': unknown joint '" + shorten(t.joint) + "'");
  return r;
}

inline UrdfRobot read_urdf_file(const std::string& path) { return parse_urdf(read_text_file(path), path); }

}  // namespace minnorm::io
