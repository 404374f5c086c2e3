#include "shared/world/pgm_image.hpp"

#include <cctype>
#include <fstream>
#include <iterator>

#include "shared/common/errors.hpp"
#include "shared/world/loader_util.hpp"

namespace fleetmap::world::detail {

namespace {

constexpr std::size_t kMaxPixels = std::size_t{1} << 28;

class PgmParser {
 public:
  PgmParser(std::string path, std::string data) : path_(std::move(path)), data_(std::move(data)) {}

  GrayImage Parse() {
    if (data_.size() < 2 || data_[0] != 'P' || (data_[1] != '5' && data_[1] != '2'))
      throw InputError(path_, "header",
                       "not a PGM file: magic '" + data_.substr(0, 2) + "' (expected P5 or P2)");
    const bool binary = data_[1] == '5';
    pos_ = 2;
    GrayImage image;
    image.width = static_cast<int>(Integer("width", 1, 1 << 20));
    image.height = static_cast<int>(Integer("height", 1, 1 << 20));
    image.max_value = static_cast<int>(Integer("maxval", 1, 65535));
    const std::size_t count =
        static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
    if (count > kMaxPixels) throw InputError(path_, "header", "image too large");
    image.pixels.resize(count);
    if (binary)
      ReadBinary(image);
    else
      ReadPlain(image);
    return image;
  }

 private:
  void SkipSpaceAndComments() {
    while (pos_ < data_.size()) {
      if (data_[pos_] == '#') {
        while (pos_ < data_.size() && data_[pos_] != '\n') ++pos_;
      } else if (std::isspace(static_cast<unsigned char>(data_[pos_]))) {
        ++pos_;
      } else {
        return;
      }
    }
  }

  long Integer(const char* what, long min, long max, const char* location = "header") {
    SkipSpaceAndComments();
    long value = 0;
    std::size_t digits = 0;
    while (pos_ < data_.size() && std::isdigit(static_cast<unsigned char>(data_[pos_]))) {
      value = value * 10 + (data_[pos_++] - '0');
      if (value > max) break;
      ++digits;
    }
    if (digits == 0 || value < min || value > max)
      throw InputError(path_, location,
                       std::string("bad or missing ") + what + " (expected " + std::to_string(min) +
                           ".." + std::to_string(max) + ")");
    return value;
  }

  void ReadBinary(GrayImage& image) {
    // Exactly one white-space character separates maxval from the raster.
    if (pos_ >= data_.size() || !std::isspace(static_cast<unsigned char>(data_[pos_])))
      throw InputError(path_, "header", "truncated: no pixel data after maxval");
    ++pos_;
    const std::size_t bytes_per = image.max_value > 255 ? 2 : 1;
    const std::size_t need = image.pixels.size() * bytes_per;
    if (data_.size() - pos_ < need)
      throw InputError(path_, "pixel data",
                       "truncated: expected " + std::to_string(need) + " bytes, found " +
                           std::to_string(data_.size() - pos_));
    const auto* raw = reinterpret_cast<const unsigned char*>(data_.data() + pos_);
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
      const std::uint16_t v =
          bytes_per == 2 ? static_cast<std::uint16_t>(raw[2 * i] << 8 | raw[2 * i + 1]) : raw[i];
      if (v > image.max_value)
        throw InputError(path_, "pixel data", "pixel " + std::to_string(i) + " exceeds maxval");
      image.pixels[i] = v;
    }
  }

  void ReadPlain(GrayImage& image) {
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
      SkipSpaceAndComments();
      if (pos_ >= data_.size())
        throw InputError(path_, "pixel data",
                         "truncated: expected " + std::to_string(image.pixels.size()) +
                             " values, found " + std::to_string(i));
      image.pixels[i] =
          static_cast<std::uint16_t>(Integer("pixel value", 0, image.max_value, "pixel data"));
    }
  }

  std::string path_;
  std::string data_;
  std::size_t pos_ = 0;
};

}  // namespace

GrayImage ReadPgm(const std::string& path) {
  RequireReadableFile(path);
  std::ifstream in(path, std::ios::binary);
  std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return PgmParser(path, std::move(data)).Parse();
}

}  // namespace fleetmap::world::detail
