#pragma once

#include <fstream>
#include <string>

namespace polarscan {
namespace io {

/** \brief The temporary path an output file is written to before it is renamed into place: a hidden file
  * in the same directory (so the rename is atomic), `<dir>/.<name>.tmp-<pid>-<n>`. */
std::string temporaryPathFor(const std::string& path);

/** \brief Renames the finished temporary file `temporary` to `path` (atomically replacing it).
  * \throws FormatError naming `path` when the rename fails (the temporary file is then removed). */
void commitTemporaryFile(const std::string& temporary, const std::string& path);

/** \brief An output file written atomically: everything goes to a temporary file, and commit() renames it
  * to its final path. Until then nothing exists at that path; a file that is never committed (an error,
  * an exception) is removed by the destructor, so a failed command leaves nothing that looks complete.
  *
  * \code
  * polarscan::io::AtomicFile out("result.tsv");
  * out.stream() << "id\tx\n";
  * out.commit();  // throws FormatError when the data could not be written
  * \endcode
  */
class AtomicFile {
 public:
  /** \throws FormatError naming `path` when the temporary file cannot be created. */
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /** \brief Where to write the content. */
  std::ofstream& stream() { return out_; }
  /** \brief The final path. */
  const std::string& path() const { return path_; }
  /** \brief Flushes, closes and renames the temporary file to path().
    * \throws FormatError naming path() when writing or renaming failed. */
  void commit();

 private:
  std::string path_;
  std::string temporary_;
  std::ofstream out_;
  bool committed_ = false;
};

}  // namespace io
}  // namespace polarscan
