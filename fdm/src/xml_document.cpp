#include "xml_document.h"

#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

namespace fdm {
namespace {

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r\n");
  return s.substr(first, last - first + 1);
}

std::string excerpt(std::string_view s) {
  constexpr std::size_t kMax = 40;
  std::string q = "'" + std::string(s.substr(0, kMax)) + (s.size() > kMax ? "...'" : "'");
  return q;
}

std::string join(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : ", ") + s;
  return out;
}

}  // namespace

std::string format_number(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

XmlDocument::XmlDocument(std::filesystem::path file) : path_(std::move(file)) {
  std::ifstream in(path_, std::ios::binary);
  if (!in) throw FileError(path_, 0, "", "a readable file", "none (" + std::string(std::strerror(errno)) + ")");
  std::ostringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  doc_.Parse(s.data(), s.size());
  check_parse();
}

XmlDocument::XmlDocument(std::string_view text, std::filesystem::path name) : path_(std::move(name)) {
  doc_.Parse(text.data(), text.size());
  check_parse();
}

void XmlDocument::check_parse() const {
  if (doc_.Error())
    throw FileError(path_, doc_.ErrorLineNum(), "", "well-formed XML",
                    std::string(doc_.ErrorName()) + (doc_.ErrorStr() ? std::string(": ") + doc_.ErrorStr() : ""));
}

const XmlElement& XmlDocument::root(const char* name) const {
  const XmlElement* r = doc_.RootElement();
  if (!r) throw FileError(path_, 1, "", "a root element <" + std::string(name) + ">", "no element");
  if (std::strcmp(r->Name(), name) != 0)
    throw FileError(path_, r->GetLineNum(), r->Name(), "the root element <" + std::string(name) + ">",
                    "<" + std::string(r->Name()) + ">");
  return *r;
}

void XmlDocument::fail(const XmlElement& e, const std::string& expected, const std::string& found) const {
  throw FileError(path_, e.GetLineNum(), e.Name(), expected, found);
}

void XmlDocument::allow_only(const XmlElement& e, std::initializer_list<const char*> allowed) const {
  for (const XmlElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement()) {
    bool ok = false;
    std::string names;
    for (const char* a : allowed) {
      ok = ok || std::strcmp(c->Name(), a) == 0;
      names += (names.empty() ? "<" : ", <") + std::string(a) + ">";
    }
    if (!ok) fail(*c, "one of " + names + " inside <" + e.Name() + ">", "<" + std::string(c->Name()) + ">");
  }
}

const XmlElement* XmlDocument::optional_child(const XmlElement& parent, const char* name) const {
  const XmlElement* c = parent.FirstChildElement(name);
  if (c && c->NextSiblingElement(name))
    fail(*c->NextSiblingElement(name), "at most one <" + std::string(name) + "> in <" + parent.Name() + ">",
         "a second one");
  return c;
}

const XmlElement& XmlDocument::child(const XmlElement& parent, const char* name) const {
  const XmlElement* c = optional_child(parent, name);
  if (!c) fail(parent, "a child element <" + std::string(name) + ">", "none");
  return *c;
}

std::vector<const XmlElement*> XmlDocument::children(const XmlElement& parent, const char* name) const {
  std::vector<const XmlElement*> out;
  for (const XmlElement* c = parent.FirstChildElement(name); c; c = c->NextSiblingElement(name)) out.push_back(c);
  return out;
}

std::string XmlDocument::text(const XmlElement& e) const {
  if (e.FirstChildElement()) fail(e, "a value", "a child element <" + std::string(e.FirstChildElement()->Name()) + ">");
  return std::string(trim(e.GetText() ? e.GetText() : ""));
}

std::string XmlDocument::attribute(const XmlElement& e, const char* name) const {
  const auto a = optional_attribute(e, name);
  if (!a || a->empty()) fail(e, "a non-empty attribute " + std::string(name) + "=\"...\"", "none");
  return *a;
}

std::optional<std::string> XmlDocument::optional_attribute(const XmlElement& e, const char* name) const {
  const char* a = e.Attribute(name);
  if (!a) return std::nullopt;
  return std::string(trim(a));
}

UnitConversion XmlDocument::unit_of(const XmlElement& e, Quantity q) const {
  const XmlElement* holder = &e;
  while (holder && !holder->Attribute("unit")) {
    const tinyxml2::XMLNode* parent = holder->Parent();
    holder = parent ? parent->ToElement() : nullptr;
  }
  const std::string unit = holder ? std::string(trim(holder->Attribute("unit"))) : std::string();
  const auto conv = find_unit(q, unit);
  if (!conv) {
    const std::string where = holder == &e ? "" : " (inherited from <" + std::string(holder->Name()) + ">)";
    fail(e, "a unit of " + std::string(quantity_name(q)) + " (" + join(unit_names(q)) + ")",
         "unit=" + excerpt(unit) + where);
  }
  return *conv;
}

std::vector<double> XmlDocument::parse_numbers(const XmlElement& e, Quantity q) const {
  const std::string t = text(e);
  const UnitConversion conv = unit_of(e, q);
  std::vector<double> out;
  std::string_view rest = t;
  while (!(rest = trim(rest)).empty()) {
    const auto end = rest.find_first_of(" \t\r\n");
    const std::string_view token = rest.substr(0, end);
    double v = 0.0;
    const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
    if (ec != std::errc() || ptr != token.data() + token.size() || !std::isfinite(v))
      fail(e, "a finite number (" + std::string(quantity_name(q)) + ")", excerpt(token));
    // A finite number can still overflow when converted to SI (1e308 km).
    const double si = conv.to_si(v);
    if (!std::isfinite(si))
      fail(e, "a number (" + std::string(quantity_name(q)) + ") that is finite in SI units",
           excerpt(token) + ", which overflows when converted");
    out.push_back(si);
    rest = end == std::string_view::npos ? std::string_view() : rest.substr(end);
  }
  return out;
}

double XmlDocument::number(const XmlElement& e, Quantity q) const {
  const auto v = parse_numbers(e, q);
  if (v.size() != 1) fail(e, "one number (" + std::string(quantity_name(q)) + ")", std::to_string(v.size()) + " numbers");
  return v[0];
}

Eigen::Vector3d XmlDocument::vector3(const XmlElement& e, Quantity q) const {
  const auto v = parse_numbers(e, q);
  if (v.size() != 3) fail(e, "three numbers x y z (" + std::string(quantity_name(q)) + ")", std::to_string(v.size()) + " numbers");
  return {v[0], v[1], v[2]};
}

std::vector<double> XmlDocument::numbers(const XmlElement& e, Quantity q) const { return parse_numbers(e, q); }

double XmlDocument::child_number(const XmlElement& parent, const char* name, Quantity q) const {
  return number(child(parent, name), q);
}

std::optional<double> XmlDocument::optional_child_number(const XmlElement& parent, const char* name,
                                                         Quantity q) const {
  const XmlElement* c = optional_child(parent, name);
  if (!c) return std::nullopt;
  return number(*c, q);
}

}  // namespace fdm
