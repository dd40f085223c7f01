#include "cells.hpp"

#include <stride/core/number_text.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace stride::walking::tools {

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream s(line);
  std::string f;
  while (std::getline(s, f, ',')) out.push_back(f);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

std::string trim(std::string s) {
  const auto b = s.find_first_not_of(" \t\r"), e = s.find_last_not_of(" \t\r");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

[[noreturn]] void fail(const std::string& file, int line, const std::string& what) {
  throw std::runtime_error(file + ":" + std::to_string(line) + ": " + what);
}

double field(const std::string& file, int line, const std::vector<std::string>& f, int column, const char* name) {
  const std::string text = trim(f[static_cast<std::size_t>(column)]);
  const auto v = core::finiteNumber(text);
  if (!v) fail(file, line, std::string(name) + " is not a number: '" + text + "'");
  return *v;
}

}  // namespace

CellTable readCells(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file + ": cannot be read");
  CellTable t;
  std::string line;
  int number = 0;
  while (std::getline(in, line) && trim(line).empty()) ++number;
  ++number;
  if (trim(line).empty()) fail(file, number, "no header (expected time_s,direction_deg,pulse_s)");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  t.header = line;
  const std::vector<std::string> names = split(line);
  int time = -1, direction = -1, pulse = -1;
  for (int i = 0; i < static_cast<int>(names.size()); ++i) {
    const std::string n = trim(names[static_cast<std::size_t>(i)]);
    if (n == "time_s") time = i;
    if (n == "direction_deg") direction = i;
    if (n == "pulse_s") pulse = i;
    if (n == "jstar_Ns") fail(file, number, "the input already has a jstar_Ns column");
  }
  if (time < 0 || direction < 0 || pulse < 0)
    fail(file, number, "the header must name time_s, direction_deg and pulse_s, got '" + line + "'");
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (trim(line).empty()) continue;
    Cell c;
    c.fields = split(line);
    c.line = number;
    if (c.fields.size() != names.size())
      fail(file, number, std::to_string(c.fields.size()) + " fields, the header has " + std::to_string(names.size()));
    c.time_s = field(file, number, c.fields, time, "time_s");
    c.direction_deg = field(file, number, c.fields, direction, "direction_deg");
    c.pulse_s = field(file, number, c.fields, pulse, "pulse_s");
    t.cells.push_back(std::move(c));
  }
  return t;
}

void writeCells(const std::string& file, const CellTable& table, const std::vector<double>& jstar) {
  std::ofstream out(file);
  if (!out) throw std::runtime_error(file + ": cannot be written");
  out << table.header << ",jstar_Ns\n";
  char value[64];
  for (std::size_t i = 0; i < table.cells.size(); ++i) {
    const auto& f = table.cells[i].fields;
    for (std::size_t k = 0; k < f.size(); ++k) out << (k ? "," : "") << f[k];
    std::snprintf(value, sizeof value, ",%.6f\n", jstar[i]);
    out << value;
  }
  if (!out) throw std::runtime_error(file + ": write failed");
}

std::string jsonEscape(const std::string& text) {
  std::string out;
  for (char ch : text) {
    if (ch == '"' || ch == '\\') out += '\\';
    out += ch;
  }
  return out;
}

}  // namespace stride::walking::tools
