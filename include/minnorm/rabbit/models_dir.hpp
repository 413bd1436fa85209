// Where the default RABBIT model files (rabbit.urdf, rabbit_gait.txt) are: next to an installed app
// (<prefix>/bin/app -> <prefix>/share/minnorm/models, so a moved prefix still works), else MINNORM_MODELS_DIR
// (the source tree's models/ in our build, the install's for a find_package consumer), else the configured install.
#pragma once

#include <filesystem>
#include <string>
#include <system_error>

namespace minnorm::rabbit {

#ifdef MINNORM_MODELS_DIR
// The first candidate that holds `name`; if none does, the MINNORM_MODELS_DIR one, so the error names that path.
inline std::string default_model_file(const std::string& name) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const auto holds = [&](const fs::path& dir) { return fs::is_regular_file(dir / name, ec); };
  // Linux only: elsewhere read_symlink fails and only the compiled-in folders are tried.
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "minnorm" / "models";
    if (holds(installed)) return (installed / name).string();
  }
  const fs::path configured = MINNORM_MODELS_DIR;
  if (holds(configured)) return (configured / name).string();
#ifdef MINNORM_INSTALL_MODELS_DIR
  // Our own build's apps run after the source tree is gone, once installed to the configured prefix.
  const fs::path install = MINNORM_INSTALL_MODELS_DIR;
  if (holds(install)) return (install / name).string();
#endif
  return (configured / name).string();
}
#endif

}  // namespace minnorm::rabbit
