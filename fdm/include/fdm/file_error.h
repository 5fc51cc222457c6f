#pragma once
// The error every file reader throws: it names the file, the line, the element, what was
// expected and what was found.
#include <filesystem>
#include <stdexcept>
#include <string>

namespace fdm {

class FileError : public std::runtime_error {
 public:
  FileError(std::filesystem::path file, int line, std::string element, std::string expected, std::string found);

  const std::filesystem::path& file() const { return file_; }
  int line() const { return line_; }
  const std::string& element() const { return element_; }

 private:
  std::filesystem::path file_;
  int line_;
  std::string element_;
};

}  // namespace fdm
