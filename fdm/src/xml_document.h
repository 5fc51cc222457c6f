#pragma once
// Internal: strict reading of the XML formats of docs/file-formats.md on top of tinyxml2.
// Every accessor either returns a valid value or throws FileError naming file, line and element.
#include <filesystem>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <tinyxml2.h>

#include "fdm/file_error.h"
#include "fdm/units.h"

namespace fdm {

using XmlElement = tinyxml2::XMLElement;

/// A number for an error message: up to 10 significant digits, exponent when needed (1e-300 is
/// not "0.000000" as std::to_string would have it).
std::string format_number(double v);

class XmlDocument {
 public:
  /// Parses a file; throws FileError if it cannot be read or is not well-formed XML.
  explicit XmlDocument(std::filesystem::path file);
  /// Parses text held in memory (for the fuzz targets); `name` stands for the file in errors.
  XmlDocument(std::string_view text, std::filesystem::path name);

  const std::filesystem::path& path() const { return path_; }

  /// The root element, which must be named `name`.
  const XmlElement& root(const char* name) const;

  [[noreturn]] void fail(const XmlElement& e, const std::string& expected, const std::string& found) const;

  /// Throws if `e` has a child element not in `allowed` (catches misspelt elements).
  void allow_only(const XmlElement& e, std::initializer_list<const char*> allowed) const;

  const XmlElement* optional_child(const XmlElement& parent, const char* name) const;  // at most one
  const XmlElement& child(const XmlElement& parent, const char* name) const;           // exactly one
  std::vector<const XmlElement*> children(const XmlElement& parent, const char* name) const;

  std::string text(const XmlElement& e) const;                          // trimmed, may be empty
  std::string attribute(const XmlElement& e, const char* name) const;   // required, non-empty
  std::optional<std::string> optional_attribute(const XmlElement& e, const char* name) const;

  /// The element's text as one number of quantity q, converted to SI with the element's unit
  /// (its own `unit` attribute, else the nearest ancestor's, else SI).
  double number(const XmlElement& e, Quantity q) const;
  Eigen::Vector3d vector3(const XmlElement& e, Quantity q) const;
  std::vector<double> numbers(const XmlElement& e, Quantity q) const;

  double child_number(const XmlElement& parent, const char* name, Quantity q) const;
  std::optional<double> optional_child_number(const XmlElement& parent, const char* name, Quantity q) const;

 private:
  UnitConversion unit_of(const XmlElement& e, Quantity q) const;
  std::vector<double> parse_numbers(const XmlElement& e, Quantity q) const;
  void check_parse() const;

  std::filesystem::path path_;
  tinyxml2::XMLDocument doc_;
};

}  // namespace fdm
