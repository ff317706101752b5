// Every file under a folder with its bytes, for tests that compare whole data-set folders.
#pragma once

#include <filesystem>
#include <map>
#include <string>

#include "glassbot/file_io.hpp"

namespace glassbot::testing {

// relative path -> bytes
inline std::map<std::string, std::string> FileTree(const std::filesystem::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    if (e.is_regular_file())
      files[std::filesystem::relative(e.path(), dir).string()] = ReadFile(e.path());
  return files;
}

}  // namespace glassbot::testing
