#include <polarscan/io/atomic_file.h>

#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <filesystem>

#include <polarscan/io/format_error.h>

namespace polarscan {
namespace io {

std::string temporaryPathFor(const std::string& path) {
  static std::atomic<unsigned long> counter{0};
  const std::filesystem::path p(path);
  const std::string name =
      "." + p.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  return (p.parent_path() / name).string();
}

void commitTemporaryFile(const std::string& temporary, const std::string& path) {
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) {
    std::filesystem::remove(temporary, error);
    throw FormatError(path, 0, "cannot write file (rename of its temporary file failed)");
  }
}

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)), temporary_(temporaryPathFor(path_)) {
  out_.open(temporary_, std::ios::binary | std::ios::trunc);
  if (!out_) throw FormatError(path_, 0, "cannot create file");
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  out_.close();
  std::remove(temporary_.c_str());
}

void AtomicFile::commit() {
  out_.flush();
  const bool written = static_cast<bool>(out_);
  out_.close();
  if (!written || out_.fail()) throw FormatError(path_, 0, "cannot write file");
  commitTemporaryFile(temporary_, path_);
  committed_ = true;
}

}  // namespace io
}  // namespace polarscan
