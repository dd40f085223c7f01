// Fuzz target: the hierarchy XML reader (stride::core::parseConfigFile), includes and overrides included.
// The input is a top file and, after a line `<!--next-file-->`, the files it can include as `part1.xml`,
// `part2.xml`, ... (next to it), so that the fuzzer reaches includes, include cycles and overrides of
// included names. Contract (docs/hierarchy-xml.md, "Error messages"): a document, or a stride::core::Error
// whose location names the file and, for anything found inside a file, the line.
#include "fuzz_support.hpp"

#include <stride/core/config.hpp>
#include <stride/core/errors.hpp>

#include <set>

namespace {

using stride::fuzz::require;

/// The top file and at most three parts (more files add nothing an include of an include does not).
constexpr std::size_t kFiles = 4;

/// Writes the top file `main.xml` and the parts it may include; returns the top file's path.
std::string writeFiles(const std::string& input) {
  const auto parts = stride::fuzz::splitParts(input, "<!--next-file-->");
  const auto name = [](std::size_t i) { return i == 0 ? std::string("main.xml") : "part" + std::to_string(i) + ".xml"; };
  // A part the last input had and this one lacks is written empty: it must not be read in its place.
  for (std::size_t i = 0; i < kFiles; ++i) stride::fuzz::writeScratch(name(i), i < parts.size() ? parts[i] : "");
  return stride::fuzz::scratchDir() + "/" + name(0);
}

void checkDocument(const stride::core::ConfigDocument& doc) {
  require(!doc.levels.empty(), "a document without levels was accepted", doc.file);
  std::set<std::string> names;
  for (const auto& level : doc.levels) {
    require(!level.terms.empty(), "an empty level was accepted", level.name);
    require(level.weight > 0, "a level weight <= 0 was accepted", level.name);
    for (const auto& t : level.terms) {
      require(names.insert(t.name).second, "a term name is used twice", t.name);
      require(t.weight > 0, "a term weight <= 0 was accepted", t.name);
    }
  }
}

void checkError(const stride::core::Error& e) {
  const auto& where = e.where();
  const std::string message = e.what();
  // One of the input's files, or a file one of them includes by another name.
  require(!where.file.empty(), "the error names no file", message);
  require(stride::fuzz::startsWith(message, where.str()), "the message does not start with its location", message);
  // Line 0 only where the error is about the whole document, not about something written at a place.
  const auto* config = dynamic_cast<const stride::core::ConfigError*>(&e);
  const bool whole_file = where.path == "/stride" || where.path == "/" || where.path.empty() ||
                          (config && config->kind() == stride::core::ConfigErrorKind::Syntax);
  require(where.line > 0 || whole_file, "the error names no line", message);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = writeFiles(stride::fuzz::text(data, size));
  try {
    checkDocument(stride::core::parseConfigFile(path));
  } catch (const stride::core::Error& e) {
    checkError(e);
  } catch (const std::exception& e) {
    require(false, "an exception that is not a stride::core::Error", e.what());
  }
  return 0;
}
