#include <polarscan/io/format_error.h>

namespace polarscan {
namespace io {

namespace {
std::string where(const std::string& file, std::size_t line) {
  return line == 0 ? file + ": " : file + ":" + std::to_string(line) + ": ";
}
}  // namespace

FormatError::FormatError(const std::string& file, std::size_t line, const std::string& what)
    : ScanModelError(where(file, line) + what), file_(file), line_(line) {}

}  // namespace io
}  // namespace polarscan
