#include "calibration/rom_header.hpp"

#include <cctype>
#include <cstdio>

#include "common/printf_string.hpp"
#include "fixed/fixed.hpp"

namespace kingpin::host {

const char* const kTableQuantityNames[tables::kQuantities] = {"camber", "toe",   "caster",
                                                              "kpi",    "scrub", "trail"};
const char* const kTableQuantityUnits[tables::kQuantities] = {"deg", "deg", "deg",
                                                              "deg", "mm",  "mm"};

namespace {

// C++17's keywords and alternative tokens, and the names the header itself
// uses in kingpin::rom: none of them can name the tables.
const char* const kTakenNames[] = {"alignas",      "alignof",
                                   "and",          "and_eq",
                                   "asm",          "auto",
                                   "bitand",       "bitor",
                                   "bool",         "break",
                                   "case",         "catch",
                                   "char",         "char16_t",
                                   "char32_t",     "class",
                                   "compl",        "const",
                                   "constexpr",    "const_cast",
                                   "continue",     "decltype",
                                   "default",      "delete",
                                   "do",           "double",
                                   "dynamic_cast", "else",
                                   "enum",         "explicit",
                                   "export",       "extern",
                                   "false",        "float",
                                   "for",          "friend",
                                   "goto",         "if",
                                   "inline",       "int",
                                   "long",         "mutable",
                                   "namespace",    "new",
                                   "noexcept",     "not",
                                   "not_eq",       "nullptr",
                                   "operator",     "or",
                                   "or_eq",        "private",
                                   "protected",    "public",
                                   "register",     "reinterpret_cast",
                                   "return",       "short",
                                   "signed",       "sizeof",
                                   "static",       "static_assert",
                                   "static_cast",  "struct",
                                   "switch",       "template",
                                   "this",         "thread_local",
                                   "throw",        "true",
                                   "try",          "typedef",
                                   "typeid",       "typename",
                                   "union",        "unsigned",
                                   "using",        "virtual",
                                   "void",         "volatile",
                                   "wchar_t",      "while",
                                   "xor",          "xor_eq",
                                   "kingpin",      "rom",
                                   "tables",       "fixed",
                                   "uint16_t"};

}  // namespace

// Why `name` cannot be the header's identifier, or "" when it can.
std::string rom_identifier_problem(const std::string& name) {
  if (name.empty()) return "is empty";
  if (std::isdigit(static_cast<unsigned char>(name[0]))) return "starts with a digit";
  for (char c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_')
      return "may hold only letters, digits and underscores";
  if (name[0] == '_' || name.find("__") != std::string::npos)
    return "is reserved (a leading underscore or a double one)";
  for (const char* taken : kTakenNames)
    if (name == taken) return "is a C++ keyword or a name the header uses";
  return "";
}

// "examples/fs-front.toml" -> "fs_front", and with a wheel's suffix
// ("examples/fs_car.toml", "fr") "fs_car_fr", so that the four wheels of
// a car are four names: a C++ identifier ("corner_" in front of one that
// starts with a digit or is a keyword: class.toml).
std::string rom_identifier_from(const std::string& path, const std::string& suffix) {
  std::string stem = path.substr(path.find_last_of('/') + 1);
  stem = stem.substr(0, stem.find('.'));
  std::string id;
  for (char c : stem) {
    const char k = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
    if (k != '_' || (!id.empty() && id.back() != '_')) id += k;  // no leading or double _
  }
  if (!suffix.empty()) id += (id.empty() || id.back() == '_' ? "" : "_") + suffix;
  if (rom_identifier_problem(id).empty()) return id;
  return "corner_" + id;
}

namespace {

std::string raw(fixed::Fixed v) { return "F::from_raw(" + std::to_string(v.raw()) + ")"; }

// `s` (file names) as text for a // comment: printable ASCII stands for
// itself, except % and the backslash (which could splice the next line
// into the comment); every other byte, a newline above all, is %XX. No
// user string can end the comment and become code.
std::string comment_text(const std::string& s) {
  std::string out;
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (c >= 0x20 && c < 0x7F && c != '%' && c != '\\') {
      out += ch;
      continue;
    }
    out += printf_string("%%%02X", c);
  }
  return out;
}

}  // namespace

// `arguments`: what `kingpin tables` was given for the corner ("FILE" or
// "--car CAR --corner fr"); `source`: the corner, for the comment.
void write_rom_header(std::ostream& out, const std::string& name, const std::string& arguments,
                      const std::string& source, const tables::CornerTables& t, uint16_t id) {
  const tables::Domain& d = t.domain;
  const std::string hex = printf_string("0x%04X", static_cast<unsigned>(id));
  out << "// Generated by `kingpin tables " << comment_text(arguments)
      << " --emit-cpp`. Do not edit: "
      << "regenerate.\n// The real-time tables of " << comment_text(source) << ", GeometryId "
      << hex << ", for ROM.\n#pragma once\n\n#include \"tables/corner_tables.hpp\"\n\n"
      << "namespace kingpin::rom {\n\n"
      << "inline constexpr uint16_t " << name << "_geometry_id = " << hex << ";\n\n"
      << "inline constexpr tables::CornerTables " << name << " = [] {\n"
      << "  using F = fixed::Fixed;\n"
      << "  return tables::CornerTables{\n"
      << "      {" << raw(d.travel_min) << ", " << raw(d.travel_max) << ", " << raw(d.rack_min)
      << ", " << raw(d.rack_max) << ", " << (d.steered ? "true" : "false") << ", "
      << (d.input == tables::TravelInput::damper ? "tables::TravelInput::damper"
                                                 : "tables::TravelInput::wheel_travel")
      << "},\n"
      << "      " << raw(t.travel_step) << ", " << raw(t.rack_step) << ",\n"
      << "      " << raw(t.inv_travel_step) << ", " << raw(t.inv_rack_step) << ",\n"
      << "      {";
  for (int q = 0; q < tables::kQuantities; ++q) {
    out << (q ? ",\n       " : "") << "{  // " << kTableQuantityNames[q]
        << ", B-spline coefficients, Q15.16 " << kTableQuantityUnits[q] << "\n";
    for (int j = 0; j < tables::kRackCoefficients; ++j) {
      out << "        {";
      for (int i = 0; i < tables::kTravelCoefficients; ++i)
        out << (i ? ", " : "") << t.coefficients[q][j][i];
      out << "}" << (j + 1 < tables::kRackCoefficients ? ",\n" : "}");
    }
  }
  out << "},\n      " << t.budget_use_permille << ",\n";
  const tables::DamperTable& dt = t.damper;
  out << "      {" << raw(dt.length_min) << ", " << raw(dt.length_max) << ", "
      << raw(dt.length_step) << ", " << raw(dt.inv_length_step) << ", " << raw(dt.rack_step) << ", "
      << raw(dt.inv_rack_step) << ",  // the damper table: travel, Q15.16 mm\n       {";
  for (int j = 0; j < tables::kDamperRackCoefficients; ++j) {
    out << (j ? ",\n        " : "") << "{";
    for (int i = 0; i < tables::kDamperCoefficients; ++i)
      out << (i ? ", " : "") << dt.coefficients[j][i];
    out << "}";
  }
  out << "}},\n      {{  // the contact point: x, y - travel, z, Q8.7 mm at every other node\n";
  for (int q = 0; q < 3; ++q) {
    out << (q ? ",\n" : "") << "        {";
    for (int j = 0; j < tables::kContactRackNodes; ++j) {
      out << (j ? ",\n         " : "") << "{";
      for (int i = 0; i < tables::kContactNodes; ++i)
        out << (i ? ", " : "") << t.contact.node[q][j][i];
      out << "}";
    }
    out << "}";
  }
  out << "}}};\n}();\n\n}  // namespace kingpin::rom\n";
}

}  // namespace kingpin::host
