#include "fdm/file_error.h"

#include <sstream>

namespace fdm {
namespace {
std::string format(const std::filesystem::path& file, int line, const std::string& element,
                   const std::string& expected, const std::string& found) {
  // A stream rather than string concatenation: GCC 12 gives a false -Wrestrict on the latter.
  std::ostringstream msg;
  msg << file.string();
  if (line > 0) msg << ':' << line;
  msg << ": ";
  if (!element.empty()) msg << '<' << element << ">: ";
  msg << "expected " << expected << ", found " << found;
  return msg.str();
}
}  // namespace

FileError::FileError(std::filesystem::path file, int line, std::string element, std::string expected,
                     std::string found)
    : std::runtime_error(format(file, line, element, expected, found)),
      file_(std::move(file)),
      line_(line),
      element_(std::move(element)) {}

}  // namespace fdm
