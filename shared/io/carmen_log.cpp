#include "shared/io/carmen_log.hpp"

#include <zlib.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <iterator>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "shared/common/errors.hpp"

namespace fleetmap::io {

namespace {

std::string ReadMaybeGzipped(const std::string& path) {
  gzFile file = gzopen(path.c_str(), "rb");  // reads plain files transparently
  if (file == nullptr) throw InputError(path, "cannot open file");
  std::unique_ptr<gzFile_s, int (*)(gzFile)> guard(file, gzclose);
  std::string text;
  char buffer[1 << 16];
  int n = 0;
  while ((n = gzread(file, buffer, sizeof(buffer))) > 0) text.append(buffer, std::size_t(n));
  if (n < 0) throw InputError(path, "read error (corrupt gzip stream?)");
  return text;
}

double ParseNumber(const std::string& token, const std::string& source, std::size_t line,
                   std::size_t field) {
  double value = 0.0;
  const char* end = token.data() + token.size();
  auto [ptr, ec] = std::from_chars(token.data(), end, value);
  if (ec != std::errc() || ptr != end) {
    throw InputError(source, std::to_string(line),
                     "FLASER field " + std::to_string(field) + ": '" + token + "' is not a number");
  }
  return value;
}

CarmenScan ParseFlaser(const std::vector<std::string>& tok, const std::string& source,
                       std::size_t line, const CarmenReadOptions& options) {
  if (tok.size() < 2) throw InputError(source, std::to_string(line), "FLASER without beam count");
  const double count = ParseNumber(tok[1], source, line, 1);
  if (count < 1 || count > 100000 || count != std::floor(count)) {
    throw InputError(source, std::to_string(line), "FLASER beam count '" + tok[1] + "' invalid");
  }
  const auto n = static_cast<std::size_t>(count);
  if (tok.size() < 2 + n + 7) {
    throw InputError(source, std::to_string(line),
                     "FLASER says " + tok[1] + " beams but the line has only " +
                         std::to_string(tok.size()) + " fields");
  }
  CarmenScan out;
  out.line_number = line;
  out.scan.ranges.reserve(n);
  for (std::size_t i = 0; i < n; ++i) out.scan.ranges.push_back(ParseNumber(tok[2 + i], source, line, 2 + i));
  auto num = [&](std::size_t k) { return ParseNumber(tok[2 + n + k], source, line, 2 + n + k); };
  out.pose = {num(0), num(1), num(2)};
  out.odometry = {num(3), num(4), num(5)};
  out.scan.stamp = num(6);
  out.scan.angle_increment = CarmenAngleIncrement(n, options);
  out.scan.angle_min = -options.field_of_view_rad / 2.0;
  return out;
}

void CheckFieldOfView(const CarmenReadOptions& options) {
  if (!(options.field_of_view_rad > 0.0 && options.field_of_view_rad <= 2.0 * 3.14159265358979323846))
    throw std::invalid_argument("CarmenReadOptions: field_of_view_rad must be in (0, 2 pi]");
}

// The sensor maximum: the largest reading, when it occurs often (it marks "no return").
double GuessRangeMax(const std::vector<CarmenScan>& scans) {
  std::map<double, std::size_t> counts;
  double largest = 0.0;
  for (const auto& s : scans)
    for (double r : s.scan.ranges) largest = std::max(largest, r);
  for (const auto& s : scans)
    for (double r : s.scan.ranges)
      if (r >= largest - 1e-9) ++counts[largest];
  return counts[largest] >= 10 ? largest - 1e-3 : 80.0;
}

}  // namespace

double CarmenAngleIncrement(std::size_t beams, const CarmenReadOptions& options) {
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  CheckFieldOfView(options);
  if (options.beam_layout == CarmenBeamLayout::kCarmen) {
    if (beams == 180) return kDeg;        // a 181-beam sweep without its last beam
    if (beams == 360) return 0.5 * kDeg;  // a 361-beam sweep without its last beam
  }
  return beams > 1 ? options.field_of_view_rad / double(beams - 1) : 0.0;
}

std::vector<CarmenScan> ParseCarmenLog(const std::string& text, const std::string& source,
                                       const CarmenReadOptions& options) {
  CheckFieldOfView(options);
  std::vector<CarmenScan> scans;
  std::istringstream in(text);
  std::string line;
  std::size_t line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.rfind("FLASER", 0) != 0) continue;
    std::istringstream fields(line);
    std::vector<std::string> tok{std::istream_iterator<std::string>(fields), {}};
    scans.push_back(ParseFlaser(tok, source, line_number, options));
    if (options.max_scans > 0 && scans.size() >= options.max_scans) break;
  }
  if (scans.empty()) throw InputError(source, "no FLASER line found (is this a CARMEN log?)");
  const double range_max = options.range_max > 0 ? options.range_max : GuessRangeMax(scans);
  for (auto& s : scans) s.scan.range_max = range_max;
  return scans;
}

std::vector<CarmenScan> ReadCarmenLog(const std::string& path, const CarmenReadOptions& options) {
  return ParseCarmenLog(ReadMaybeGzipped(path), path, options);
}

}  // namespace fleetmap::io
