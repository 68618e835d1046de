// Private to the io_rosbag library.
#pragma once

#include <string>

namespace polarscan {
namespace io {

/** \brief Largest chunk a bag may state uncompressed [bytes]: 256 MiB. rosbag_storage allocates what a chunk
  * header says before reading it; its writer closes a chunk once it passes 768 KiB, so a real chunk
  * reaches this only with a single message of hundreds of megabytes, which is no laser scan. */
constexpr unsigned long long kMaxBagChunkBytes = 256ull << 20;

/** \brief Checks the record layout of a ROS 1 bag (format 2.0) against the file before rosbag_storage
  * opens it, since rosbag trusts every size it reads (a fuzz finding: a record header stating 539 MB made
  * it allocate that much for a 1 KB file).
  *
  * Walks the top-level records from the version line to the end of the file and requires: every header
  * and data length, and every header field, within the file; the bag header's index position, and the
  * position of every chunk its chunk-info records name, at the start of a record of the right kind; at
  * least as many connection and chunk-info records after the index position as the bag header counts;
  * an uncompressed ("none") chunk's stated size equal to its data; a compressed one (bz2, lz4) at most
  * kMaxBagChunkBytes, decompressing to exactly that size (so each compressed chunk is decompressed twice,
  * here and by rosbag); inside every chunk, only message and connection records, each within the chunk;
  * index and chunk-info data of the length their counts say, of connections the index declares; every
  * index entry pointing at the start of a message record of the chunk before it.
  * \throws FormatError naming `path` and the byte offset of the first violation. */
void requireBagRecordLayout(const std::string& path);

}  // namespace io
}  // namespace polarscan
