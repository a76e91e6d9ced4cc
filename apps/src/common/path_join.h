// dir + "/" + file, as std::filesystem's operator/ would join them (no
// doubled separator when dir ends in one, file alone when dir is empty).
#pragma once

#include <string>

namespace nasdqn_app {

inline std::string joined_path(const std::string& dir, const char* file) {
  return dir.empty() || dir.back() == '/' ? dir + file : dir + "/" + file;
}

}  // namespace nasdqn_app
