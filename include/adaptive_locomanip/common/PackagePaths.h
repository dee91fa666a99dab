#pragma once
// Where the package's data (config/, mjcf/, urdf/) is at run time, found from the core library's own
// location, so that neither a devel nor an install space has a source path compiled in:
//   <prefix>/lib/libadaptive_locomanip_core.so  ->  <prefix>/share/adaptive_locomanip
// (catkin's layout; the build links config/, mjcf/ and urdf/ into the devel space's share folder and
// installs them into the install space's). ADAPTIVE_LOCOMANIP_SHARE overrides it.
#include <string>

namespace adaptive_locomanip {

// The share folder; throws ConfigError naming ADAPTIVE_LOCOMANIP_SHARE or the searched folder when it
// holds no config/controller.yaml.
std::string packageShareDir();

// packageShareDir() + "/" + relative.
std::string packageFile(const std::string& relative);

}  // namespace adaptive_locomanip
