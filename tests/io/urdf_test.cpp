// URDF subset reader: models/rabbit.urdf gives exactly rabbit::Model's values (and the toe radius);
// broken files are refused with "file:line:" and the element in the message: missing attribute,
// unknown element, bad number, unterminated tag, missing <axis>, mismatched tags, unsupported joint
// type, asymmetric legs; the gait reader refuses bad gait files the same way. Parsing is linear: files of
// 100,000 links or 100,000 attributes are refused in well under a second (they took 27 s and 13 s), and a
// 1 MB token is cut to 60 characters in the message.
#include <chrono>
#include <string>

#include "check.hpp"
#include "minnorm/io/urdf.hpp"
#include "minnorm/rabbit/gait_file.hpp"
#include "minnorm/rabbit/urdf_model.hpp"

using namespace minnorm;
using namespace minnorm::rabbit;

namespace {
std::string replace_once(std::string s, const std::string& from, const std::string& to) {
  const std::size_t k = s.find(from);
  if (k == std::string::npos) {
    std::cerr << "test setup: '" << from << "' not in the file\n";
    return s;
  }
  return s.replace(k, from.size(), to);
}
int line_of(const std::string& s, const std::string& what) {
  const std::size_t k = s.find(what);
  int line = 1;
  for (std::size_t i = 0; i < k && i < s.size(); ++i) line += s[i] == '\n';
  return line;
}
// Parses `text` as a RABBIT URDF; returns the error message ("" if none).
std::string urdf_error(const std::string& text) {
  try {
    rabbit_from_urdf(io::parse_urdf(text, "broken.urdf"));
  } catch (const io::ParseError& e) {
    return e.what();
  }
  return "";
}
std::string gait_error(const std::string& text) {
  try {
    parse_gait(text, "broken_gait.txt");
  } catch (const io::ParseError& e) {
    return e.what();
  }
  return "";
}
bool has(const std::string& msg, const std::string& part) { return msg.find(part) != std::string::npos; }
}  // namespace

#define CHECK_ERROR(msg, ...)                                                     \
  do {                                                                            \
    const std::string m_ = (msg);                                                 \
    std::cout << "  error: " << m_ << "\n";                                       \
    for (const std::string& p_ : std::initializer_list<std::string>{__VA_ARGS__}) \
      CHECK_MSG(has(m_, p_), "'" << m_ << "' lacks '" << p_ << "'");              \
  } while (false)

int main() {
  const std::string path = default_rabbit_urdf_path();
  const RabbitDescription d = read_rabbit_urdf(path);
  const Model ref = default_model();
  for (auto [a, b] : {std::pair{d.model.torso, ref.torso}, {d.model.femur, ref.femur}, {d.model.tibia, ref.tibia}}) {
    CHECK_NEAR(a.mass, b.mass, 0.0);
    CHECK_NEAR(a.length, b.length, 0.0);
    CHECK_NEAR(a.com, b.com, 0.0);
    CHECK_NEAR(a.inertia, b.inertia, 0.0);
  }
  CHECK_NEAR(d.model.gear_ratio, 50.0, 0.0);
  CHECK_NEAR(d.model.rotor_inertia, 3.32e-4, 0.0);
  CHECK_NEAR(d.model.reflected_inertia(), 0.83, 1e-12);
  CHECK_NEAR(d.model.torque_limit, 150.0, 0.0);
  CHECK_NEAR(d.toe_radius, 0.015, 0.0);
  CHECK(d.torso_ixx > 0.0 && d.femur_ixx > 0.0 && d.tibia_ixx > 0.0);

  const std::string good = io::read_text_file(path);
  const std::string L = "broken.urdf:";
  // Missing attribute (line of <mass> in the torso).
  CHECK_ERROR(urdf_error(replace_once(good, "<mass value=\"12.0\"/>", "<mass/>")),
              L + std::to_string(line_of(good, "<mass value=\"12.0\"/>")) + ":", "link 'torso'",
              "missing attribute 'value'");
  // Unknown element.
  CHECK_ERROR(
      urdf_error(replace_once(good, "<axis xyz=\"0 1 0\"/>", "<axis xyz=\"0 1 0\"/><dynamics damping=\"0.1\"/>")),
      L + std::to_string(line_of(good, "<axis xyz=\"0 1 0\"/>")) + ":", "joint 'q1_right'",
      "unsupported element <dynamics>");
  CHECK_ERROR(urdf_error(replace_once(good, "<link name=\"torso\">", "<gazebo/><link name=\"torso\">")),
              "unsupported element <gazebo>");
  // Bad number.
  CHECK_ERROR(urdf_error(replace_once(good, "<mass value=\"6.8\"/>", "<mass value=\"6.8kg\"/>")),
              L + std::to_string(line_of(good, "<mass value=\"6.8\"/>")) + ":", "bad number '6.8kg'");
  CHECK_ERROR(urdf_error(replace_once(good, "xyz=\"0 0 0.24\"", "xyz=\"0 0\"")), "expected 3 numbers, got 2");
  CHECK_ERROR(urdf_error(replace_once(good, "value=\"3.2\"", "value=\"nan\"")), "bad number 'nan'");
  // Unterminated tag (at end of file).
  CHECK_ERROR(urdf_error(good.substr(0, good.find("<transmission name=\"t_q2_left\">") + 14)),
              "unterminated tag <transmission");
  CHECK_ERROR(urdf_error(good.substr(0, good.rfind("</robot>"))), "<robot> opened on line", "is not closed");
  // Missing <axis>.
  CHECK_ERROR(urdf_error(replace_once(good, "<axis xyz=\"0 1 0\"/>", "")),
              L + std::to_string(line_of(good, "<joint name=\"q1_right\"")) + ":", "joint 'q1_right': missing <axis>");
  // Mismatched closing tag.
  CHECK_ERROR(urdf_error(replace_once(good, "</inertial>", "</inertia>")),
              "closing tag </inertia> does not match <inertial>");
  // Unsupported joint type and axis.
  CHECK_ERROR(urdf_error(replace_once(good, "type=\"revolute\"", "type=\"prismatic\"")),
              "type 'prismatic' not supported");
  CHECK_ERROR(urdf_error(replace_once(good, "<axis xyz=\"0 1 0\"/>", "<axis xyz=\"1 0 0\"/>")), "axis must be 0 1 0");
  // Asymmetric legs, unknown link, missing transmission, bad transmission value, DOCTYPE, entities.
  {
    std::string t = good;
    const std::size_t left = t.find("<link name=\"femur_left\">");
    t.replace(t.find("<mass value=\"6.8\"/>", left), 19, "<mass value=\"6.9\"/>");
    CHECK_ERROR(urdf_error(t), "link 'femur_left': differs from 'femur_right'");
  }
  CHECK_ERROR(urdf_error(replace_once(good, "<child link=\"femur_right\"/>", "<child link=\"femur_rite\"/>")),
              "unknown link 'femur_rite'");
  {
    std::string t = good;
    const std::size_t b = t.find("<transmission name=\"t_q2_left\">");
    const std::size_t e = t.find("</transmission>", b) + 15;
    t.erase(b, e - b);
    CHECK_ERROR(urdf_error(t), "joint 'q2_left': no <transmission>");
  }
  CHECK_ERROR(urdf_error(replace_once(good, "<mechanicalReduction>50<", "<mechanicalReduction>fifty<")),
              "transmission 't_q1_right'", "bad number 'fifty'");
  CHECK_ERROR(urdf_error(replace_once(good, "<robot name", "<!DOCTYPE robot><robot name")), "unsupported markup");
  CHECK_ERROR(urdf_error(replace_once(good, "name=\"torso\"", "name=\"&#116;orso\"")), "unsupported entity");
  CHECK_ERROR(urdf_error(""), "no root element");
  CHECK_ERROR(urdf_error("<robot name='r'><link name='a'/><link name='a'/></robot>"), "link 'a': defined twice");
  CHECK(urdf_error(good).empty());
  // A file that does not exist.
  CHECK_THROWS(read_rabbit_urdf("/nonexistent/rabbit.urdf"));

  // Linear time: 100,000 links (2.1 MB) and 100,000 attributes (1.1 MB) are refused quickly, naming line
  // and element. Measured here: 0.3 s and 0.2 s (before: 34 s and 15 s); the bound leaves room for a
  // sanitizer build on a busy machine.
  {
    std::string links = "<robot name='r'>\n", attrs = "<robot name='r'";
    for (int i = 0; i < 100000; ++i) links += "<link name='l" + std::to_string(i) + "'/>\n";
    for (int i = 0; i < 100000; ++i) attrs += " a" + std::to_string(i) + "='1'";
    links += "</robot>\n", attrs += "/>\n";
    for (const auto& [text, part] : {std::pair{links, "broken.urdf:2: link 'l0': not part of the RABBIT model"},
                                     std::pair{attrs, "broken.urdf:1: robot: <robot>: unsupported attribute 'a0'"}}) {
      const auto t0 = std::chrono::steady_clock::now();
      const std::string e = urdf_error(text);
      const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::cout << "  " << text.size() << " bytes refused in " << dt << " s\n";
      CHECK_ERROR(e, part);
      CHECK_MSG(dt < 3.0, dt << " s");
    }
    // Duplicates among many are still found.
    CHECK_ERROR(urdf_error(replace_once(links, "<link name='l99999'/>", "<link name='l5'/>")),
                "link 'l5': defined twice (first on line 7)");
    CHECK_ERROR(urdf_error(replace_once(attrs, " a99999='1'", " a7='2'")), "duplicate attribute 'a7'");
  }
  // A 1 MB token is cut in the message (60 characters and its size).
  {
    const std::string huge(1'000'000, '9');
    for (const std::string& t :
         {replace_once(good, "<mass value=\"12.0\"/>", "<mass value=\"" + huge + "x\"/>"),
          replace_once(good, "<link name=\"torso\">", "<link name=\"torso\"><" + huge + "/>"),
          replace_once(good, "<child link=\"femur_right\"/>", "<child link=\"" + huge + "\"/>"),
          replace_once(good, "<mass value=\"12.0\"/>", "<mass value=\"12.0\" " + huge + "=\"1\"/>")}) {
      const std::string e = urdf_error(t);
      CHECK_MSG(e.size() < 200 && has(e, std::string(60, '9') + "... (100000"), e.substr(0, 300));
    }
  }

  // The gait reader.
  const std::string gpath = std::string(MINNORM_MODELS_DIR) + "/rabbit_gait.txt";
  const std::string g = io::read_text_file(gpath);
  CHECK(gait_error(g).empty());
  const std::string G = "broken_gait.txt:";
  CHECK_ERROR(gait_error(replace_once(g, "theta_plus  3.384545423940834", "theta_plus  3.38x")),
              G + std::to_string(line_of(g, "theta_plus  3.38")) + ":", "bad number '3.38x'");
  CHECK_ERROR(gait_error(replace_once(g, "q0       -0.161463255651884 ", "q0 ")), "key 'q0' has 6 values, expected 7");
  CHECK_ERROR(gait_error(replace_once(g, "dq0 ", "dq9 ")), "unknown key 'dq9'");
  CHECK_ERROR(gait_error(replace_once(g, "theta_minus 2.903", "# theta_minus 2.903")), "missing key 'theta_minus'");
  CHECK_ERROR(gait_error(g + "q0 1 2 3 4 5 6 7\n"), "key 'q0' repeated");
  CHECK_ERROR(gait_error(replace_once(g, "theta_plus  3.384545423940834", "theta_plus  2.0")),
              "must exceed theta_minus");
  return minnorm_test::report();
}
