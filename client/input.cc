// terrain-client: numbers, reading files, parsing point lists (CSV and JSON).
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "cli.h"

namespace tc {

void AppendNumber(std::string& out, double v) {
  char buf[32];
  auto [p, ec] = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, p);
}

std::string FormatNumber(double v) {
  std::string s;
  AppendNumber(s, v);
  return s;
}

bool ParseNumber(std::string_view s, double& out) {
  if (s.empty()) return false;
  // JSON-like only: no "inf"/"nan"/hex; a leading '+' is accepted (from_chars does not take it).
  if (s[0] == '+') s.remove_prefix(1);
  if (s.empty()) return false;
  const size_t start = s[0] == '-' ? 1 : 0;
  if (start >= s.size() || !(std::isdigit((unsigned char)s[start]) || s[start] == '.')) return false;
  for (char c : s)
    if (!(std::isdigit((unsigned char)c) || c == '-' || c == '+' || c == '.' || c == 'e' || c == 'E')) return false;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out, std::chars_format::general);
  return ec == std::errc() && p == s.data() + s.size() && std::isfinite(out);
}

std::string ReadInput(const std::string& file) {
  FILE* f = file == "-" ? stdin : std::fopen(file.c_str(), "rb");
  if (!f) throw Failure("cannot open " + file + ": " + std::strerror(errno));
  std::string data;
  char buf[1 << 16];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) data.append(buf, n);
  const bool bad = std::ferror(f);
  if (f != stdin) std::fclose(f);
  if (bad) throw Failure("cannot read " + (file == "-" ? std::string("standard input") : file));
  return data;
}

namespace {

std::string_view Trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r' || s.front() == '"'))
    s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r' || s.back() == '"')) s.remove_suffix(1);
  return s;
}

std::string Lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = char(std::tolower((unsigned char)c));
  return out;
}

void SplitFields(std::string_view line, std::vector<std::string_view>& fields) {
  fields.clear();
  size_t start = 0;
  for (;;) {
    const size_t comma = line.find(',', start);
    fields.push_back(Trim(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
}

Points ParseCsv(const std::string& text, const std::string& source, bool lat_lon) {
  Points pts;
  std::vector<std::string_view> fields;
  size_t a = 0, b = 1;  // column indices of x,z or lat,lon
  bool have_header = false, first = true;
  size_t line_no = 0, pos = 0;
  const std::string_view all(text);
  if (all.substr(0, 3) == "\xEF\xBB\xBF") pos = 3;  // a UTF-8 byte order mark (spreadsheet exports)
  pts.pairs.reserve(text.size() / 8);
  while (pos < all.size()) {
    size_t nl = all.find('\n', pos);
    if (nl == std::string_view::npos) nl = all.size();
    std::string_view line = all.substr(pos, nl - pos);
    pos = nl + 1;
    ++line_no;
    if (Trim(line).empty()) continue;
    SplitFields(line, fields);
    if (first) {
      first = false;
      double dummy;
      if (!ParseNumber(fields[0], dummy)) {
        // A header: find the columns by name.
        long ix = -1, iz = -1, ilat = -1, ilon = -1;
        for (size_t i = 0; i < fields.size(); ++i) {
          const std::string n = Lower(fields[i]);
          if (n == "x") ix = long(i);
          else if (n == "z") iz = long(i);
          else if (n == "lat" || n == "latitude") ilat = long(i);
          else if (n == "lon" || n == "lng" || n == "longitude") ilon = long(i);
        }
        if (ix >= 0 && iz >= 0 && !lat_lon) {
          a = size_t(ix), b = size_t(iz);
        } else if (ilat >= 0 && ilon >= 0) {
          a = size_t(ilat), b = size_t(ilon);
          pts.geo = true;
        } else if (lat_lon) {
          throw Failure(source + " line " + std::to_string(line_no) +
                        ": --lat-lon needs a CSV header with columns lat and lon, got \"" + std::string(Trim(line)) +
                        "\"");
        } else {
          throw Failure(source + " line " + std::to_string(line_no) +
                        ": the CSV header must name columns x and z (or lat and lon), got \"" +
                        std::string(Trim(line)) + "\"");
        }
        have_header = true;
        continue;
      }
      pts.geo = lat_lon;  // no header: x,z (or lat,lon with --lat-lon)
    }
    const size_t need = std::max(a, b) + 1;
    if (fields.size() < need) {
      throw Failure(source + " line " + std::to_string(line_no) + ": expected at least " + std::to_string(need) +
                    " comma-separated fields, got " + std::to_string(fields.size()));
    }
    double va, vb;
    for (size_t k : {a, b}) {
      double& v = k == a ? va : vb;
      if (!ParseNumber(fields[k], v)) {
        throw Failure(source + " line " + std::to_string(line_no) + ": \"" + std::string(fields[k]) +
                      "\" is not a finite number");
      }
    }
    pts.pairs.push_back(va);
    pts.pairs.push_back(vb);
  }
  (void)have_header;
  return pts;
}

Points ParseJson(const std::string& text, const std::string& source, bool lat_lon) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    std::string what = e.what();
    if (const size_t p = what.find("parse error"); p != std::string::npos) what = what.substr(p);
    throw Failure(source + " is not valid JSON: " + what);
  }
  const nlohmann::json* list = &j;
  if (j.is_object()) {
    if (!j.contains("points")) throw Failure(source + ": the JSON must be {\"points\": [...]}");
    list = &j["points"];
  }
  if (!list->is_array()) throw Failure(source + ": \"points\" must be an array");
  Points pts;
  pts.pairs.reserve(list->size() * 2);
  size_t i = 0;
  bool any_pair = false, any_geo = false;
  for (const auto& p : *list) {
    const std::string where = source + ": point " + std::to_string(i);
    if (p.is_array()) {
      if (p.size() != 2 || !p[0].is_number() || !p[1].is_number()) throw Failure(where + " must be [x, z] (two numbers)");
      pts.pairs.push_back(p[0].get<double>());
      pts.pairs.push_back(p[1].get<double>());
      any_pair = true;
    } else if (p.is_object()) {
      if (!p.contains("lat") || !p.contains("lon") || !p["lat"].is_number() || !p["lon"].is_number()) {
        throw Failure(where + " must be {\"lat\": number, \"lon\": number}");
      }
      pts.pairs.push_back(p["lat"].get<double>());
      pts.pairs.push_back(p["lon"].get<double>());
      any_geo = true;
    } else {
      throw Failure(where + " must be [x, z] or {\"lat\", \"lon\"}");
    }
    if (any_pair && any_geo) throw Failure(where + " mixes [x, z] and {\"lat\", \"lon\"} forms; use one form");
    ++i;
  }
  pts.geo = any_geo || (lat_lon && !any_pair);
  if (lat_lon && any_pair) {
    // --lat-lon with pairs: read them as [lat, lon].
    pts.geo = true;
  }
  return pts;
}

}  // namespace

Points ParsePoints(const std::string& text, const std::string& source, bool lat_lon) {
  size_t i = text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;  // skip a UTF-8 byte order mark
  while (i < text.size() && std::isspace((unsigned char)text[i])) ++i;
  if (i < text.size() && (text[i] == '{' || text[i] == '[')) return ParseJson(text, source, lat_lon);
  return ParseCsv(text, source, lat_lon);
}

}  // namespace tc
