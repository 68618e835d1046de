// CARMEN logs through the gzip path: the input (after its first byte) is gzip-compressed here, so every
// mutation of the text reaches the parser through the decompressor, and the first byte cuts the compressed
// stream short (0: whole stream) to exercise truncated downloads. Raw corrupt gzip is fuzz_carmen_log's.
#include <sstream>

#include <boost/iostreams/copy.hpp>
#include <boost/iostreams/filter/gzip.hpp>
#include <boost/iostreams/filtering_stream.hpp>

#include <polarscan/io/carmen_log.h>

#include "fuzz_support.h"

using namespace polarscan;

namespace {

std::string gzip(const std::uint8_t* data, std::size_t size) {
  std::ostringstream compressed;
  {
    boost::iostreams::filtering_ostream out;
    out.push(boost::iostreams::gzip_compressor());
    out.push(compressed);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  return compressed.str();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  std::string bytes = gzip(data + 1, size - 1);
  if (data[0] != 0) bytes.resize(bytes.size() * data[0] / 256);
  const std::string& path =
      fuzz::writeInputFile(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size(), ".clf.gz");
  try {
    io::CarmenLogReader reader(path);
    io::CarmenRecord record;
    std::size_t records = 0, errors = 0;
    for (bool more = true; more;) {
      try {
        more = reader.next(record);
        records += more;
      } catch (const io::FormatError& e) {
        POLARSCAN_FUZZ_CHECK(e.file() == path, "the error names the file");
        POLARSCAN_FUZZ_CHECK(++errors <= size + 1, "the reader moves on after a bad line");
      }
    }
    POLARSCAN_FUZZ_CHECK(records <= size, "no record without a line");
  } catch (const io::FormatError&) {  // empty after truncation
  }
  return 0;
}
