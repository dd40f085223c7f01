#include "fuzz_support.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <unistd.h>

namespace stride::fuzz {

std::string text(const std::uint8_t* data, std::size_t size) {
  return size == 0 ? std::string() : std::string(reinterpret_cast<const char*>(data), size);
}

namespace {
/// The folder, removed when the process ends (the object's own destructor: no exit handler that could
/// outlive the path).
struct ScratchDir {
  std::string path;
  ScratchDir() : path((std::filesystem::temp_directory_path() / ("stride-fuzz-" + std::to_string(::getpid()))).string()) {
    std::filesystem::create_directories(path);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};
}  // namespace

const std::string& scratchDir() {
  static const ScratchDir dir;
  return dir.path;
}

std::string writeScratch(const std::string& name, std::string_view bytes) {
  const std::string path = scratchDir() + "/" + name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  require(static_cast<bool>(out), "cannot write the scratch file", path);
  return path;
}

std::vector<std::string> splitParts(std::string_view text, std::string_view separator) {
  std::vector<std::string> parts(1);
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    const bool last = end == std::string_view::npos;
    if (last) end = text.size();
    const std::string_view line = text.substr(start, end - start);
    if (line == separator) {
      parts.emplace_back();
    } else {
      parts.back().append(line);
      if (!last) parts.back().push_back('\n');
    }
    if (last) break;
    start = end + 1;
  }
  return parts;
}

void require(bool ok, std::string_view what, std::string_view detail) {
  if (ok) return;
  std::cerr << "fuzz check failed: " << what << "\n  " << detail << std::endl;
  std::abort();
}

bool startsWith(std::string_view message, std::string_view prefix) {
  return message.substr(0, prefix.size()) == prefix;
}

}  // namespace stride::fuzz
