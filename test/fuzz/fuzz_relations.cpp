// Relation files, strict and skipping: the strict reader returns finite relations or throws a FormatError
// naming the file; the skipping one returns the same relations plus one message per bad line.
#include <cmath>

#include <polarscan/io/relations.h>

#include "fuzz_support.h"

using namespace polarscan;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = fuzz::writeInputFile(data, size, ".relations");
  std::vector<io::Relation> strict;
  bool strict_ok = true;
  try {
    strict = io::readRelations(path);
  } catch (const io::FormatError& e) {
    POLARSCAN_FUZZ_CHECK(e.file() == path, "the error names the file");
    strict_ok = false;
  }
  std::vector<std::string> skipped;
  try {
    const std::vector<io::Relation> relations = io::readRelations(path, &skipped);
    for (const io::Relation& r : relations)
      POLARSCAN_FUZZ_CHECK(std::isfinite(r.t1) && std::isfinite(r.t2) && std::isfinite(r.x) && std::isfinite(r.yaw),
                           "relations are finite");
    POLARSCAN_FUZZ_CHECK(strict_ok == skipped.empty(), "strict fails exactly when a line is skipped");
    if (strict_ok) POLARSCAN_FUZZ_CHECK(strict.size() == relations.size(), "the same relations");
  } catch (const io::FormatError& e) {
    POLARSCAN_FUZZ_CHECK(!strict_ok, "skipping fails only where strict does (no relation at all)");
  }
  return 0;
}
