// Whole-file text helpers for the app suites that build fixture directories
// (binary mode, so the bytes are exactly what the report code reads).
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace nasdqn_app_test {

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
}

}  // namespace nasdqn_app_test
