// A small command-line parser for the apps: every flag has a default and a help line, values (single or
// comma-separated lists) are parsed strictly and range-checked, each flag may be given once, and bad input
// ends the program with a one-line error and exit code 2 before any work.
// run_app() maps errors to exit codes: usage and bad input files 2, non-finite numbers 3, a file that
// cannot be written 1 (naming it), anything else 1.
#pragma once

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "minnorm/core/require.hpp"
#include "minnorm/io/atomic_file.hpp"
#include "minnorm/io/checkpoint.hpp"
#include "minnorm/io/parse_error.hpp"

namespace minnorm::io {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Runs load() on the file a flag names: a file the library refuses (CheckpointError, ParseError) becomes a
// UsageError naming the flag, so the app exits 2 with one line. (The library itself never throws UsageError.)
template <class Load>
void load_flag_file(const std::string& flag, Load&& load) {
  try {
    load();
  } catch (const CheckpointError& e) {
    throw UsageError(flag + ": " + e.what());
  } catch (const ParseError& e) {
    throw UsageError(flag + ": " + e.what());
  }
}

// The whole of v as a T in [lo, hi] (finite, no leading '+' or space, no hex), or a UsageError naming the flag.
template <class T>
T parse_flag_number(const std::string& name, const std::string& v, T lo, T hi) {
  T parsed{};
  const char* end = v.data() + v.size();
  auto [ptr, ec] = std::from_chars(v.data(), end, parsed);
  if (ec != std::errc() || ptr != end || v.empty())
    throw UsageError("--" + name + ": '" + shorten(v) + "' is not a valid number");
  if constexpr (std::is_floating_point_v<T>)
    if (!std::isfinite(parsed)) throw UsageError("--" + name + ": '" + shorten(v) + "' is not finite");
  if (parsed < lo || parsed > hi) {
    std::ostringstream os;
    os << "--" << name << ": " << shorten(v) << " is out of range [" << lo << ", " << hi << "]";
    throw UsageError(os.str());
  }
  return parsed;
}

// "a,b,c" -> {"a", "b", "c"}; "" -> {}; an empty entry ("a,,b", "a,") is refused.
inline std::vector<std::string> split_flag_list(const std::string& name, const std::string& v) {
  std::vector<std::string> items;
  if (v.empty()) return items;
  std::size_t b = 0;
  while (true) {
    const std::size_t e = std::min(v.find(',', b), v.size());
    if (e == b) throw UsageError("--" + name + ": empty entry in '" + shorten(v) + "'");
    items.push_back(v.substr(b, e - b));
    if (e == v.size()) return items;
    b = e + 1;
  }
}

class Cli {
 public:
  Cli(std::string program, std::string description)
      : program_(std::move(program)), description_(std::move(description)) {}

  // Numeric flag; its default is the target's current value. [lo, hi] is inclusive.
  template <class T>
  requires std::is_arithmetic_v<T> &&
      (!std::same_as<T, bool>)Cli& add(const std::string& name, T& target, const std::string& help,
                                       T lo = std::numeric_limits<T>::lowest(), T hi = std::numeric_limits<T>::max()) {
    std::ostringstream def;
    def << target;
    std::string range;
    if (lo != std::numeric_limits<T>::lowest() || hi != std::numeric_limits<T>::max()) {
      std::ostringstream r;
      r << " [" << lo << ", " << hi << "]";
      range = r.str();
    }
    flags_.push_back({name, help + range, def.str(), false,
                      [name, &target, lo, hi](const std::string& v) { target = parse_flag_number(name, v, lo, hi); }});
    return *this;
  }

  // List flag "x1,x2,...": every entry a number in [lo, hi] (parsed as a single flag's), no entry twice;
  // an empty value is the empty list.
  template <class T>
  requires std::is_arithmetic_v<T> &&
      (!std::same_as<T, bool>)Cli& add_list(const std::string& name, std::vector<T>& target, const std::string& help,
                                            T lo, T hi) {
    std::ostringstream def, r;
    for (std::size_t i = 0; i < target.size(); ++i) def << (i ? "," : "") << target[i];
    r << " [" << lo << ", " << hi << "] each";
    flags_.push_back({name, help + r.str(), def.str(), false, [name, &target, lo, hi](const std::string& v) {
                        std::vector<T> parsed;
                        for (const std::string& item : split_flag_list(name, v)) {
                          const T x = parse_flag_number(name, item, lo, hi);
                          if (std::find(parsed.begin(), parsed.end(), x) != parsed.end())
                            throw UsageError("--" + name + ": " + shorten(item) + " is listed twice");
                          parsed.push_back(x);
                        }
                        target = std::move(parsed);
                      }});
    return *this;
  }

  // List flag "a,b": one or more of `choices` (any entries when there are none, e.g. file names), no entry twice.
  Cli& add_list(const std::string& name, std::vector<std::string>& target, const std::string& help,
                std::vector<std::string> choices = {}) {
    std::string def, h = help;
    for (std::size_t i = 0; i < target.size(); ++i) def += (i ? "," : "") + target[i];
    for (std::size_t i = 0; i < choices.size(); ++i) h += (i ? "|" : " {") + choices[i];
    if (!choices.empty()) h += "}";
    flags_.push_back({name, h, def, false, [name, &target, choices](const std::string& v) {
                        std::vector<std::string> parsed;
                        for (const std::string& item : split_flag_list(name, v)) {
                          if (!choices.empty() && std::find(choices.begin(), choices.end(), item) == choices.end())
                            throw UsageError("--" + name + ": '" + shorten(item) +
                                             "' is not one of the allowed values");
                          if (std::find(parsed.begin(), parsed.end(), item) != parsed.end())
                            throw UsageError("--" + name + ": '" + item + "' is listed twice");
                          parsed.push_back(item);
                        }
                        if (parsed.empty()) throw UsageError("--" + name + ": empty list");
                        target = std::move(parsed);
                      }});
    return *this;
  }

  // String flag; if choices is non-empty the value must be one of them.
  Cli& add(const std::string& name, std::string& target, const std::string& help,
           std::vector<std::string> choices = {}) {
    std::string h = help;
    if (!choices.empty()) {
      h += " {";
      for (size_t i = 0; i < choices.size(); ++i) h += (i ? "|" : "") + choices[i];
      h += "}";
    }
    flags_.push_back({name, h, target, false, [name, &target, choices](const std::string& v) {
                        // "--evaluate=" (an unset shell variable) is a mistake, not "the default".
                        if (v.empty()) throw UsageError("--" + name + ": empty value");
                        if (!choices.empty() && std::find(choices.begin(), choices.end(), v) == choices.end())
                          throw UsageError("--" + name + ": '" + shorten(v) + "' is not one of the allowed values");
                        target = v;
                      }});
    return *this;
  }

  // Boolean switch without a value (--name sets it true).
  Cli& add_switch(const std::string& name, bool& target, const std::string& help) {
    flags_.push_back({name, help, target ? "on" : "off", true, [&target](const std::string&) { target = true; }});
    return *this;
  }

  // Arguments that are not flags (nor a flag's value), in order, e.g. the files of `prog --flag v a b c`; without
  // this, such an argument is refused. `name` and `help` go into --help.
  Cli& add_positional(const std::string& name, std::vector<std::string>& target, const std::string& help) {
    positional_ = &target;
    positional_name_ = name;
    positional_help_ = help;
    return *this;
  }

  // Returns false when --help was printed (the caller should exit 0). Throws UsageError otherwise.
  bool parse(int argc, char** argv) {
    std::set<std::string> seen;
    given_.clear();
    for (int i = 1; i < argc; ++i) {
      std::string arg = argv[i];
      if (arg == "--help" || arg == "-h") {
        print_help(std::cout);
        return false;
      }
      if (arg.rfind("--", 0) != 0) {
        if (!positional_) throw UsageError("unexpected argument '" + shorten(arg) + "' (see --help)");
        if (arg.empty()) throw UsageError("empty " + positional_name_ + " argument");
        positional_->push_back(arg);
        continue;
      }
      std::string name = arg.substr(2), value;
      bool has_value = false;
      if (auto eq = name.find('='); eq != std::string::npos) {
        value = name.substr(eq + 1);
        name = name.substr(0, eq);
        has_value = true;
      }
      auto it = std::find_if(flags_.begin(), flags_.end(), [&](const Flag& f) { return f.name == name; });
      if (it == flags_.end()) throw UsageError("unknown flag '--" + shorten(name) + "' (see --help)");
      // A repeated flag is a mistake (which one was meant?), not "the last wins".
      if (!seen.insert(name).second) throw UsageError("--" + name + " is given more than once");
      given_.push_back(name);
      if (it->is_switch) {
        if (has_value) throw UsageError("--" + name + " takes no value");
      } else if (!has_value) {
        if (i + 1 >= argc) throw UsageError("--" + name + " needs a value");
        value = argv[++i];
        // "--out --quiet": the value is missing, not "--quiet" (write --out=--x for such a value).
        if (value.rfind("--", 0) == 0)
          throw UsageError("--" + name + " needs a value, got the flag '" + shorten(value) + "'");
      }
      it->set(value);
    }
    return true;
  }

  void print_help(std::ostream& os) const {
    os << "usage: " << program_ << " [flags]" << (positional_ ? " " + positional_name_ + "..." : "") << "\n"
       << description_ << "\n\n";
    if (positional_) {
      const std::string lhs = "  " + positional_name_ + "...";
      os << lhs << std::string(lhs.size() < 28 ? 28 - lhs.size() : 1, ' ') << positional_help_ << "\n\n";
    }
    os << "flags:\n";
    for (const auto& f : flags_) {
      std::string lhs = "  --" + f.name + (f.is_switch ? "" : " VALUE");
      os << lhs << std::string(lhs.size() < 28 ? 28 - lhs.size() : 1, ' ') << f.help
         << " (default: " << (f.def.empty() ? "none" : f.def) << ")\n";
    }
    os << "  --help                    print this help and exit\n";
  }

  const std::string& program() const { return program_; }

  // Whether --name was on the command line (after parse()).
  bool given(const std::string& name) const { return std::find(given_.begin(), given_.end(), name) != given_.end(); }

  // A mode flag that fixes the rest (train_pendulum --evaluate FILE): when --mode was given, any other flag given
  // must be one of `allowed`, else a UsageError ("--epochs does not apply with --evaluate").
  void only_with(const std::string& mode, const std::vector<std::string>& allowed) const {
    if (!given(mode)) return;
    for (const std::string& n : given_)
      if (n != mode && std::find(allowed.begin(), allowed.end(), n) == allowed.end()) {
        std::string list;
        for (const std::string& a : allowed) list += (list.empty() ? "--" : ", --") + a;
        throw UsageError("--" + n + " does not apply with --" + mode + " (it takes " + list + ")");
      }
  }

 private:
  struct Flag {
    std::string name, help, def;
    bool is_switch;
    std::function<void(const std::string&)> set;
  };
  std::string program_, description_;
  std::vector<Flag> flags_;
  std::vector<std::string> given_;  // in command-line order
  std::vector<std::string>* positional_ = nullptr;
  std::string positional_name_, positional_help_;
};

// Creates dir (and parents) and checks it is writable; throws UsageError naming the flag if not.
inline std::filesystem::path prepare_out_dir(const std::string& dir, const std::string& flag = "out") {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) throw UsageError("--" + flag + ": cannot create directory '" + dir + "'");
  const fs::path probe = fs::path(dir) / ".minnorm_write_probe";
  {
    std::ofstream f(probe);
    if (!f || !(f << "x") || !f.flush()) throw UsageError("--" + flag + ": directory '" + dir + "' is not writable");
  }
  fs::remove(probe, ec);
  return fs::path(dir);
}

// For an output file flag (--json FILE): creates its folder and checks a file can be written there, so a
// bad path fails before any work. A device or pipe (/dev/stdout, /dev/full) is checked by opening it; its
// write errors come at the end, as WriteError (exit 1).
inline void prepare_out_file(const std::string& path, const std::string& flag) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (path.empty() || fs::is_directory(st)) throw UsageError("--" + flag + ": '" + shorten(path) + "' is a directory");
  if (fs::exists(st) && !fs::is_regular_file(st)) {
    if (!std::ofstream(path, std::ios::app)) throw UsageError("--" + flag + ": cannot write '" + path + "'");
    return;
  }
  const fs::path parent = fs::path(path).parent_path().empty() ? fs::path(".") : fs::path(path).parent_path();
  fs::create_directories(parent, ec);
  if (ec || !fs::is_directory(parent))
    throw UsageError("--" + flag + ": cannot create directory '" + parent.string() + "'");
  const std::string probe = temp_path_for(path);
  const bool ok = static_cast<bool>(std::ofstream(probe) << "x");
  fs::remove(probe, ec);
  if (!ok) throw UsageError("--" + flag + ": cannot write '" + path + "' (folder not writable)");
}

// Runs an app's body and maps failures to one-line errors and exit codes. The message is printed through
// printable() (io/parse_error.hpp): whatever text from a file or flag it quotes, it stays one line, with no
// terminal escapes.
inline int run_app(const char* program_path, const std::function<int()>& body) {
  const std::string program = std::filesystem::path(program_path).filename().string();  // not argv[0]'s folder
  const auto say = [&](const char* kind, const std::exception& e) {
    std::cerr << printable(program) << ": " << kind << ": " << printable(e.what()) << "\n";
  };
  try {
    return body();
  } catch (const UsageError& e) {
    say("error", e);
    return 2;
  } catch (const ParseError& e) {  // a bad input file (--model, --gait): its message names file and line
    say("error", e);
    return 2;
  } catch (const WriteError& e) {
    say("error", e);
    return 1;
  } catch (const std::invalid_argument& e) {
    say("error", e);
    return 2;
  } catch (const NonFiniteError& e) {
    say("stopped", e);
    return 3;
  } catch (const std::exception& e) {
    say("failed", e);
    return 1;
  }
}

}  // namespace minnorm::io
