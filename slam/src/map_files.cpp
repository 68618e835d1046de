#include <polarscan/slam/map_files.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <vector>

#include <zlib.h>

namespace polarscan {
namespace slam {

namespace {
void finish(std::ofstream& out, const std::string& path) {
  out.flush();
  if (!out) throw std::runtime_error("cannot write map '" + path + "'");
}
std::ofstream open(const std::string& path) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write map '" + path + "'");
  return out;
}
void putU32(std::vector<std::uint8_t>& b, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) b.push_back(static_cast<std::uint8_t>(v >> shift));
}
/** \brief A PNG chunk: length, type, data, CRC of type and data. */
void chunk(std::ofstream& out, const char* type, const std::vector<std::uint8_t>& data) {
  std::vector<std::uint8_t> b;
  putU32(b, static_cast<std::uint32_t>(data.size()));
  b.insert(b.end(), type, type + 4);
  b.insert(b.end(), data.begin(), data.end());
  const uLong crc = crc32(0L, b.data() + 4, static_cast<uInt>(b.size() - 4));
  putU32(b, static_cast<std::uint32_t>(crc));
  out.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
}
}  // namespace

void writeMapPgm(const std::string& path, const OccupancyGrid& grid) {
  std::ofstream out = open(path);
  out << "P5\n" << grid.width() << ' ' << grid.height() << "\n255\n";
  const std::vector<std::uint8_t> pixels = grid.image();
  out.write(reinterpret_cast<const char*>(pixels.data()), static_cast<std::streamsize>(pixels.size()));
  finish(out, path);
}

void writeMapYaml(const std::string& path, const std::string& image, const OccupancyGrid& grid) {
  std::ofstream out = open(path);
  char line[256];
  std::snprintf(line, sizeof line, "resolution: %.6f\norigin: [%.6f, %.6f, 0.0]\n", grid.resolution(), grid.origin().x(),
                grid.origin().y());
  out << "image: " << image << '\n' << line << "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
  finish(out, path);
}

void writeMapPng(const std::string& path, const OccupancyGrid& grid) {
  const std::vector<std::uint8_t> pixels = grid.image();
  const std::size_t w = static_cast<std::size_t>(grid.width()), h = static_cast<std::size_t>(grid.height());
  std::vector<std::uint8_t> raw;
  raw.reserve((w + 1) * h);
  for (std::size_t y = 0; y < h; ++y) {
    raw.push_back(0);  // filter type None
    raw.insert(raw.end(), pixels.begin() + static_cast<long>(y * w), pixels.begin() + static_cast<long>((y + 1) * w));
  }
  uLongf size = compressBound(static_cast<uLong>(raw.size()));
  std::vector<std::uint8_t> compressed(size);
  if (compress2(compressed.data(), &size, raw.data(), static_cast<uLong>(raw.size()), 9) != Z_OK)
    throw std::runtime_error("cannot compress map '" + path + "'");
  compressed.resize(size);
  std::ofstream out = open(path);
  const std::uint8_t signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  out.write(reinterpret_cast<const char*>(signature), 8);
  std::vector<std::uint8_t> header;
  putU32(header, static_cast<std::uint32_t>(w));
  putU32(header, static_cast<std::uint32_t>(h));
  header.insert(header.end(), {8, 0, 0, 0, 0});  // 8-bit greyscale, deflate, no filter choice, no interlace
  chunk(out, "IHDR", header);
  chunk(out, "IDAT", compressed);
  chunk(out, "IEND", {});
  finish(out, path);
}

}  // namespace slam
}  // namespace polarscan
