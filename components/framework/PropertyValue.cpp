#include "framework/PropertyValue.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <sstream>

namespace kneesim::property_text {

std::string trim(const std::string& s) {
  const char* ws = " \t\r\n";
  const auto b = s.find_first_not_of(ws);
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(ws) - b + 1);
}

bool equalsIgnoringCase(const std::string& a, const std::string& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i]))) return false;
  return true;
}

namespace {
std::vector<std::string> tokens(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string t; in >> t;) out.push_back(t);
  return out;
}

std::string parseNumber(const std::string& token, double& out) {
  errno = 0;
  char* end = nullptr;
  out = std::strtod(token.c_str(), &end);
  if (end == token.c_str() || *end != '\0' || errno == ERANGE) return "expected a number, got '" + token + "'";
  if (!std::isfinite(out)) return "value '" + token + "' is not finite";
  return "";
}
}  // namespace

std::string parse(const std::string& text, double& out) {
  const auto t = tokens(text);
  if (t.size() != 1) return "expected one number, got " + std::to_string(t.size()) + " values";
  return parseNumber(t[0], out);
}

std::string parse(const std::string& text, int& out) {
  double v = 0;
  if (auto e = parse(text, v); !e.empty()) return e;
  if (v != std::floor(v)) return "expected an integer, got '" + trim(text) + "'";
  out = static_cast<int>(v);
  return "";
}

std::string parse(const std::string& text, bool& out) {
  const auto t = trim(text);
  if (t == "true" || t == "1") { out = true; return ""; }
  if (t == "false" || t == "0") { out = false; return ""; }
  return "expected true or false, got '" + t + "'";
}

std::string parse(const std::string& text, std::string& out) {
  out = trim(text);
  return "";
}

std::string parse(const std::string& text, Vec3d& out) {
  const auto t = tokens(text);
  if (t.size() != 3) return "expected 3 numbers, got " + std::to_string(t.size());
  for (int i = 0; i < 3; ++i)
    if (auto e = parseNumber(t[i], out[i]); !e.empty()) return e;
  return "";
}

std::string parse(const std::string& text, std::vector<double>& out) {
  out.clear();
  for (const auto& tok : tokens(text)) {
    double v = 0;
    if (auto e = parseNumber(tok, v); !e.empty()) return e;
    out.push_back(v);
  }
  return "";
}

std::string parse(const std::string& text, std::vector<std::string>& out) {
  out = tokens(text);
  return "";
}

std::string format(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}
std::string format(int v) { return std::to_string(v); }
std::string format(bool v) { return v ? "true" : "false"; }
std::string format(const std::string& v) { return v; }
std::string format(const Vec3d& v) { return format(v[0]) + " " + format(v[1]) + " " + format(v[2]); }
std::string format(const std::vector<double>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? " " : "") + format(v[i]);
  return s;
}
std::string format(const std::vector<std::string>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? " " : "") + v[i];
  return s;
}

}  // namespace kneesim::property_text
