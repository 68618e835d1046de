#pragma once

#include <cstddef>
#include <string>

#include <polarscan/common/scan_geometry.h>

namespace polarscan {
namespace io {

/** \brief A file does not have the expected format; what() reads "file:line: what is wrong".
  *
  * Derives from ScanModelError so a caller can catch every bad-input error of polarscan in one place.
  */
class FormatError : public ScanModelError {
 public:
  /** \brief \param file path as given by the caller; \param line 1-based line number, 0 when the error
    * concerns the whole file (then what() reads "file: what"); \param what what was expected and found. */
  FormatError(const std::string& file, std::size_t line, const std::string& what);

  /** \brief The file as given by the caller. */
  const std::string& file() const { return file_; }
  /** \brief 1-based line number, 0 for the whole file. */
  std::size_t line() const { return line_; }

 private:
  std::string file_;
  std::size_t line_;
};

}  // namespace io
}  // namespace polarscan
