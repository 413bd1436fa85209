// Where the default RABBIT model files (rabbit.urdf, rabbit_gait.txt) are: next to an installed app
// (<prefix>/bin/app -> <prefix>/share/minnorm/models, found from the executable, so an install with --prefix or a
// moved prefix works), else MINNORM_MODELS_DIR (the source tree's models/ in our build, the install's for a consumer).
#pragma once

#include <filesystem>
#include <string>
#include <system_error>

namespace minnorm::rabbit {

#ifdef MINNORM_MODELS_DIR
// The installed file next to the executable if there is one, else the MINNORM_MODELS_DIR one (which an error then
// names).
inline std::string default_model_file(const std::string& name) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const auto holds = [&](const fs::path& dir) { return fs::is_regular_file(dir / name, ec); };
  // Linux only: elsewhere read_symlink fails and only the compiled-in folder is used.
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "minnorm" / "models";
    if (holds(installed)) return (installed / name).string();
  }
  return (fs::path(MINNORM_MODELS_DIR) / name).string();
}
#endif

}  // namespace minnorm::rabbit
