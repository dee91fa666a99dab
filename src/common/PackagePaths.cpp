#include "adaptive_locomanip/common/PackagePaths.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>

#include "adaptive_locomanip/common/ConfigError.h"

namespace adaptive_locomanip {

namespace fs = std::filesystem;

namespace {
constexpr const char* kShareEnv = "ADAPTIVE_LOCOMANIP_SHARE";
constexpr const char* kPackage = "adaptive_locomanip";
constexpr const char* kMarker = "config/controller.yaml";  // a share folder without it is not ours

std::string locate() {
  if (const char* env = std::getenv(kShareEnv); env != nullptr && *env != '\0') {
    if (!fs::exists(fs::path(env) / kMarker)) {
      throw ConfigError(kShareEnv, std::string("'") + env + "' has no " + kMarker);
    }
    return fs::weakly_canonical(env).string();
  }
  Dl_info info;
  if (dladdr(reinterpret_cast<void*>(&locate), &info) == 0 || info.dli_fname == nullptr) {
    throw ConfigError(kShareEnv, "cannot locate the core library to find the package's share folder: set it");
  }
  const fs::path lib = fs::weakly_canonical(fs::absolute(info.dli_fname));
  const fs::path share = lib.parent_path().parent_path() / "share" / kPackage;
  if (!fs::exists(share / kMarker)) {
    throw ConfigError(kShareEnv, "no " + std::string(kMarker) + " in " + share.string() +
                                     " (next to " + lib.string() + "): set it to the package's share folder");
  }
  return share.string();
}
}  // namespace

std::string packageShareDir() {
  static const std::string dir = locate();  // immutable once found
  return dir;
}

std::string packageFile(const std::string& relative) { return packageShareDir() + "/" + relative; }

}  // namespace adaptive_locomanip
