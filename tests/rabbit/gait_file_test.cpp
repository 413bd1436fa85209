// The gait file reader (rabbit/gait_file.hpp): models/rabbit_gait.txt is accepted; values outside the
// physical ranges (angles +-4 pi, hip position +-10 m, velocities +-100) are refused with file:line, key,
// entry, value and range; a 1 MB token is cut in the message; /dev/zero and a directory are refused
// without reading them whole; a degenerate phase range is refused; a UTF-8 byte order mark is skipped.
#include <filesystem>
#include <string>

#include "check.hpp"
#include "minnorm/rabbit/gait_file.hpp"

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
std::string error_of(const std::string& text) {
  try {
    parse_gait(text, "copy_gait.txt");
  } catch (const io::ParseError& e) {
    return e.what();
  }
  return "";
}
int line_of(const std::string& s, const std::string& what) {
  const std::size_t k = s.find(what);
  int line = 1;
  for (std::size_t i = 0; i < k && i < s.size(); ++i) line += s[i] == '\n';
  return line;
}
bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }
}  // namespace

int main() {
  const std::string g = io::read_text_file(default_rabbit_gait_path());
  CHECK(error_of(g).empty());
  const struct {
    std::string from, to, expect;
  } cases[] = {
      {"2.42225522164138 ", "1e300 ",
       "key 'alpha_q1R' value 1 is 1e+300: outside the physical range [-12.57, 12.57] rad"},
      {"2.94002391033518", "13", "key 'alpha_q1R' value 6 is 13: outside the physical range [-12.57, 12.57] rad"},
      {"theta_minus 2.903323878938605", "theta_minus -1e300", "key 'theta_minus' value 1 is -1e+300: outside"},
      {"q0       -0.161463255651884", "q0       -11",
       "key 'q0' value 1 is -11: outside the physical range [-10, 10] m"},
      {"dq0       0.781190436522269", "dq0       1e300",
       "key 'dq0' value 1 is 1e+300: outside the physical range [-100, 100] m/s"},
      {"-4.476488", "-400", "key 'dq_minus' value 7 is -400: outside the physical range [-100, 100] rad/s"},
  };
  for (const auto& c : cases) {
    const std::string t = replace_once(g, c.from, c.to);
    const std::string e = error_of(t);
    std::cout << "  error: " << e << "\n";
    const std::string where = "copy_gait.txt:" + std::to_string(line_of(t, c.to)) + ": ";
    CHECK_MSG(has(e, where + c.expect), "'" << e << "' lacks '" << where + c.expect << "'");
  }
  // A degenerate phase range (theta_plus one ulp above theta_minus, or below the floor) is refused on theta_plus's
  // line; a range at the floor is accepted.
  for (const char* plus : {"2.9033238789386053", "2.9", "2.913"}) {
    const std::string t = replace_once(g, "theta_plus  3.384545423940834", std::string("theta_plus ") + plus);
    const std::string e = error_of(t);
    std::cout << "  error: " << e << "\n";
    const int line = line_of(t, std::string("theta_plus ") + plus);
    const std::string where = "copy_gait.txt:" + std::to_string(line) + ": theta_plus ";
    CHECK_MSG(has(e, where) && has(e, "by at least 0.01 rad"), e);
  }
  CHECK(error_of(replace_once(g, "theta_plus  3.384545423940834", "theta_plus 2.9133238789387")).empty());
  // A UTF-8 byte order mark before the first key is skipped (as the URDF reader does); elsewhere it is a token.
  CHECK(error_of("\xEF\xBB\xBF" + g).empty());
  CHECK(has(error_of("\n\xEF\xBB\xBF" + g), "copy_gait.txt:2: unknown key"));
  // Within range: accepted (two turns of a joint are extreme but not absurd).
  CHECK(error_of(replace_once(g, "2.94002391033518", "12.5")).empty());
  // Long tokens, bounded reads.
  const std::string huge(1'000'000, '9');
  for (const std::string& t : {replace_once(g, "2.94002391033518", huge + "x"), replace_once(g, "dq0 ", huge + "x ")}) {
    const std::string e = error_of(t);
    CHECK_MSG(e.size() < 200 && has(e, std::string(60, '9') + "... (1000001 bytes)"), e.substr(0, 300));
  }
  for (const char* p : {"/dev/zero", "/"}) {
    if (!std::filesystem::exists(p)) continue;
    std::string msg;
    try {
      read_gait_file(p);
    } catch (const io::ParseError& x) {
      msg = x.what();
    }
    std::cout << "  error: " << msg << "\n";
    CHECK_MSG(has(msg, std::string(p) + ": ") && (has(msg, "MB limit") || has(msg, "is a directory")), msg);
  }
  return minnorm_test::report();
}
