#pragma once
// Text <-> value conversion for the scalar and vector property types of model files.
// OpenSim writes numbers separated by whitespace; booleans as true/false.
#include <array>
#include <string>
#include <vector>

namespace kneesim {

using Vec3d = std::array<double, 3>;

namespace property_text {

// Each parse returns "" on success, else what was wrong ("expected a number, got 'abc'").
std::string parse(const std::string& text, double& out);
std::string parse(const std::string& text, int& out);
std::string parse(const std::string& text, bool& out);
std::string parse(const std::string& text, std::string& out);
std::string parse(const std::string& text, Vec3d& out);
std::string parse(const std::string& text, std::vector<double>& out);
std::string parse(const std::string& text, std::vector<std::string>& out);

std::string format(double v);
std::string format(int v);
std::string format(bool v);
std::string format(const std::string& v);
std::string format(const Vec3d& v);
std::string format(const std::vector<double>& v);
std::string format(const std::vector<std::string>& v);

template <class T> const char* typeName();
template <> inline const char* typeName<double>() { return "number"; }
template <> inline const char* typeName<int>() { return "integer"; }
template <> inline const char* typeName<bool>() { return "true/false"; }
template <> inline const char* typeName<std::string>() { return "text"; }
template <> inline const char* typeName<Vec3d>() { return "3 numbers"; }
template <> inline const char* typeName<std::vector<double>>() { return "list of numbers"; }
template <> inline const char* typeName<std::vector<std::string>>() { return "list of names"; }

std::string trim(const std::string& s);
// ASCII case-insensitive equality (choice names: "cvode" is "CVODE").
bool equalsIgnoringCase(const std::string& a, const std::string& b);

}  // namespace property_text
}  // namespace kneesim
