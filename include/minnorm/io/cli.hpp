// A small command-line parser for the apps: every flag has a default and a help line, values are
// range-checked, and bad input ends the program with a one-line error and exit code 2.
// run_app() maps errors to exit codes: usage 2, non-finite numbers 3, anything else 1.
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
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "minnorm/core/require.hpp"

namespace minnorm::io {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Cli {
 public:
  Cli(std::string program, std::string description)
      : program_(std::move(program)), description_(std::move(description)) {}

  // Numeric flag; its default is the target's current value. [lo, hi] is inclusive.
  template <class T>
    requires std::is_arithmetic_v<T> && (!std::same_as<T, bool>)
  Cli& add(const std::string& name, T& target, const std::string& help,
           T lo = std::numeric_limits<T>::lowest(), T hi = std::numeric_limits<T>::max()) {
    std::ostringstream def;
    def << target;
    std::string range;
    if (lo != std::numeric_limits<T>::lowest() || hi != std::numeric_limits<T>::max()) {
      std::ostringstream r;
      r << " [" << lo << ", " << hi << "]";
      range = r.str();
    }
    flags_.push_back({name, help + range, def.str(), false, [name, &target, lo, hi](const std::string& v) {
                        T parsed{};
                        const char* end = v.data() + v.size();
                        auto [ptr, ec] = std::from_chars(v.data(), end, parsed);
                        if (ec != std::errc() || ptr != end || v.empty())
                          throw UsageError("--" + name + ": '" + v + "' is not a valid number");
                        if constexpr (std::is_floating_point_v<T>)
                          if (!std::isfinite(parsed)) throw UsageError("--" + name + ": '" + v + "' is not finite");
                        if (parsed < lo || parsed > hi) {
                          std::ostringstream os;
                          os << "--" << name << ": " << v << " is out of range [" << lo << ", " << hi << "]";
                          throw UsageError(os.str());
                        }
                        target = parsed;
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
                        if (!choices.empty() && std::find(choices.begin(), choices.end(), v) == choices.end())
                          throw UsageError("--" + name + ": '" + v + "' is not one of the allowed values");
                        target = v;
                      }});
    return *this;
  }

  // Boolean switch without a value (--name sets it true).
  Cli& add_switch(const std::string& name, bool& target, const std::string& help) {
    flags_.push_back({name, help, target ? "on" : "off", true, [&target](const std::string&) { target = true; }});
    return *this;
  }

  // Returns false when --help was printed (the caller should exit 0). Throws UsageError otherwise.
  bool parse(int argc, char** argv) {
    for (int i = 1; i < argc; ++i) {
      std::string arg = argv[i];
      if (arg == "--help" || arg == "-h") {
        print_help(std::cout);
        return false;
      }
      if (arg.rfind("--", 0) != 0) throw UsageError("unexpected argument '" + arg + "' (see --help)");
      std::string name = arg.substr(2), value;
      bool has_value = false;
      if (auto eq = name.find('='); eq != std::string::npos) {
        value = name.substr(eq + 1);
        name = name.substr(0, eq);
        has_value = true;
      }
      auto it = std::find_if(flags_.begin(), flags_.end(), [&](const Flag& f) { return f.name == name; });
      if (it == flags_.end()) throw UsageError("unknown flag '--" + name + "' (see --help)");
      if (it->is_switch) {
        if (has_value) throw UsageError("--" + name + " takes no value");
      } else if (!has_value) {
        if (i + 1 >= argc) throw UsageError("--" + name + " needs a value");
        value = argv[++i];
      }
      it->set(value);
    }
    return true;
  }

  void print_help(std::ostream& os) const {
    os << "usage: " << program_ << " [flags]\n" << description_ << "\n\nflags:\n";
    for (const auto& f : flags_) {
      std::string lhs = "  --" + f.name + (f.is_switch ? "" : " VALUE");
      os << lhs << std::string(lhs.size() < 28 ? 28 - lhs.size() : 1, ' ') << f.help << " (default: " << f.def
         << ")\n";
    }
    os << "  --help                    print this help and exit\n";
  }

  const std::string& program() const { return program_; }

 private:
  struct Flag {
    std::string name, help, def;
    bool is_switch;
    std::function<void(const std::string&)> set;
  };
  std::string program_, description_;
  std::vector<Flag> flags_;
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

// Runs an app's body and maps failures to one-line errors and exit codes.
inline int run_app(const char* program, const std::function<int()>& body) {
  try {
    return body();
  } catch (const UsageError& e) {
    std::cerr << program << ": error: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << program << ": error: " << e.what() << "\n";
    return 2;
  } catch (const NonFiniteError& e) {
    std::cerr << program << ": stopped: " << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << program << ": failed: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace minnorm::io
