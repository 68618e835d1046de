#include "bag_record_layout.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <utility>
#include <vector>

#include <bzlib.h>
#include <roslz4/lz4s.h>

#include <polarscan/io/format_error.h>

namespace polarscan {
namespace io {

namespace {

// Record kinds of the ROS bag format 2.0 (wiki.ros.org/Bags/Format/2.0): the header field "op".
constexpr std::uint8_t kMessageData = 0x02, kBagHeader = 0x03, kIndexData = 0x04, kChunk = 0x05,
                       kChunkInfo = 0x06, kConnection = 0x07;
const char kVersionLine[] = "#ROSBAG V2.0\n";
/** A record header holds a few short fields (op, conn, topic, time...): 16 MiB is far beyond any. */
constexpr std::uint64_t kMaxHeaderBytes = 16u << 20;

struct Record {
  std::uint64_t offset = 0;       ///< first byte of the record (its header length)
  std::uint8_t op = 0;
  std::map<std::string, std::string> fields;
  std::uint64_t data_offset = 0;  ///< first byte of the data
  std::uint64_t data_length = 0;
};

/** \brief Reads the records of a bag file, or of a block of it in memory (a decompressed chunk). */
class BagWalker {
 public:
  explicit BagWalker(const std::string& path) : path_(path), in_(path, std::ios::binary) {
    if (!in_) throw FormatError(path, 0, "cannot open file");
    in_.seekg(0, std::ios::end);
    file_size_ = static_cast<std::uint64_t>(in_.tellg());
  }
  /** \brief The block `bytes` of the bag at `path`; `where` names it in the messages. */
  BagWalker(const std::string& path, std::string bytes, std::string where)
      : path_(path), where_(std::move(where)), block_(std::move(bytes)), in_memory_(true), file_size_(block_.size()) {}

  std::uint64_t fileSize() const { return file_size_; }

  [[noreturn]] void fail(std::uint64_t offset, const std::string& what) const {
    throw FormatError(path_, 0, "not a readable ROS 1 bag: " + where_ + "at byte " + std::to_string(offset) + ", " + what);
  }

  std::string read(std::uint64_t at, std::uint64_t length) {
    if (in_memory_) {
      if (at > block_.size() || length > block_.size() - at) fail(at, "the chunk ends inside a record");
      return block_.substr(at, length);
    }
    std::string bytes(length, '\0');
    in_.clear();
    in_.seekg(static_cast<std::streamoff>(at));
    if (!in_.read(&bytes[0], static_cast<std::streamsize>(length))) fail(at, "the file ends inside a record");
    return bytes;
  }

  std::uint32_t readLength(std::uint64_t at, std::uint64_t end, const char* what) {
    if (end < at || end - at < 4) fail(at, std::string("the ") + what + " length lies past the end of its record");
    std::uint32_t n = 0;
    std::memcpy(&n, read(at, 4).data(), 4);  // little endian, as the format says and x86 stores
    if (n > end - at - 4)
      fail(at, std::string("the ") + what + " states " + std::to_string(n) + " bytes, only " +
                   std::to_string(end - at - 4) + " follow (corrupt or truncated bag)");
    return n;
  }

  /** \brief The `name=value` fields of a header-format block (a record header, or a connection record's
    * data, which rosbag parses the same way), each a 4-byte length then its bytes; `at` is its place in the
    * file. ROS's header parser checks no length against the block (a fuzz finding: ASan overflow). */
  std::map<std::string, std::string> fields(std::uint64_t at, const std::string& block) const {
    std::map<std::string, std::string> out;
    for (std::size_t pos = 0; pos < block.size();) {
      std::uint32_t field_length = 0;
      if (block.size() - pos < 4) fail(at + pos, "a header field length cut short");
      std::memcpy(&field_length, block.data() + pos, 4);
      pos += 4;
      if (field_length > block.size() - pos)
        fail(at + pos, "a header field of " + std::to_string(field_length) + " bytes in a block of " +
                           std::to_string(block.size()));
      const std::string field = block.substr(pos, field_length);
      pos += field_length;
      const std::size_t eq = field.find('=');
      if (eq == std::string::npos) fail(at + pos - field_length, "a header field without '='");
      out[field.substr(0, eq)] = field.substr(eq + 1);
    }
    return out;
  }

  /** \brief The record at `at`, which must end by `end`. */
  Record readRecord(std::uint64_t at, std::uint64_t end) {
    Record r;
    r.offset = at;
    const std::uint32_t header_length = readLength(at, end, "record header");
    if (header_length > kMaxHeaderBytes) fail(at, "a record header of " + std::to_string(header_length) + " bytes");
    r.fields = fields(at + 4, read(at + 4, header_length));
    const auto op = r.fields.find("op");
    if (op == r.fields.end() || op->second.size() != 1) fail(at, "a record without its one-byte 'op' field");
    r.op = static_cast<std::uint8_t>(op->second[0]);
    const std::uint64_t data_at = at + 4 + header_length;
    r.data_length = readLength(data_at, end, "record data");
    r.data_offset = data_at + 4;
    return r;
  }

  /** \brief Every record of [begin, end), in order; they must fill it exactly. */
  std::vector<Record> records(std::uint64_t begin, std::uint64_t end) {
    std::vector<Record> out;
    for (std::uint64_t at = begin; at < end;) {
      out.push_back(readRecord(at, end));
      at = out.back().data_offset + out.back().data_length;
    }
    return out;
  }

 private:
  std::string path_;
  std::string where_;  ///< empty for the file itself
  std::string block_;
  bool in_memory_ = false;
  std::ifstream in_;
  std::uint64_t file_size_ = 0;
};

/** \brief A fixed-size little-endian integer field of `r`. */
template <typename Unsigned>
Unsigned field(const BagWalker& bag, const Record& r, const char* name) {
  const auto f = r.fields.find(name);
  if (f == r.fields.end() || f->second.size() != sizeof(Unsigned))
    bag.fail(r.offset, "a record of op " + std::to_string(r.op) + " without its " + std::to_string(sizeof(Unsigned)) +
                           "-byte '" + name + "' field");
  Unsigned value = 0;
  std::memcpy(&value, f->second.data(), sizeof(Unsigned));
  return value;
}

/** \brief The data of the compressed chunk `r` (bz2 or lz4, as rosbag writes them), decompressed: exactly the
  * `size` bytes it states. */
std::string decompressedChunk(BagWalker& bag, const Record& r, const std::string& compression, std::uint32_t size) {
  std::string in = bag.read(r.data_offset, r.data_length);
  std::string out(size, '\0');
  unsigned int length = size;
  bool ok = false;
  if (compression == "bz2")
    ok = BZ2_bzBuffToBuffDecompress(&out[0], &length, &in[0], static_cast<unsigned int>(in.size()), 0, 0) == BZ_OK;
  else if (compression == "lz4")
    ok = roslz4_buffToBuffDecompress(&in[0], static_cast<unsigned int>(in.size()), &out[0], &length) == ROSLZ4_OK;
  else
    bag.fail(r.offset, "a chunk of unknown compression '" + compression + "'");
  if (!ok || length != size)
    bag.fail(r.data_offset, "a " + compression + " chunk that does not decompress to the " + std::to_string(size) +
                                " bytes it states");
  return out;
}

}  // namespace

void requireBagRecordLayout(const std::string& path) {
  BagWalker bag(path);
  const std::uint64_t version_length = sizeof(kVersionLine) - 1;
  if (bag.fileSize() < version_length || bag.read(0, version_length) != kVersionLine)
    throw FormatError(path, 0, "not a ROS 1 bag of format 2.0: it does not begin with '#ROSBAG V2.0'");

  const std::vector<Record> records = bag.records(version_length, bag.fileSize());
  if (records.empty() || records.front().op != kBagHeader) bag.fail(version_length, "the first record is no bag header");
  std::map<std::uint64_t, std::uint8_t> op_at;  // record start -> its kind
  for (const Record& r : records) op_at[r.offset] = r.op;
  const auto requireConnectionData = [](BagWalker& walker, const Record& r) {
    if (r.op == kConnection) walker.fields(r.data_offset, walker.read(r.data_offset, r.data_length));
  };

  // rosbag knows the connections the index (from index_pos on) declares; an index data record of another
  // connection made it dereference a null connection (a fuzz finding: SEGV logging an entry's invalid time).
  const Record& header = records.front();
  const std::uint64_t index_at = field<std::uint64_t>(bag, header, "index_pos");
  const auto index = op_at.find(index_at);
  if (index_at != 0 && index == op_at.end())
    bag.fail(header.offset, "the index position " + std::to_string(index_at) + " is not the start of a record");
  std::set<std::uint32_t> declared;
  for (const Record& r : records)
    if (r.op == kConnection && r.offset >= index_at) declared.insert(field<std::uint32_t>(bag, r, "conn"));
  const auto requireDeclared = [&](std::uint32_t connection, std::uint64_t at, const char* what) {
    if (index_at != 0 && !declared.count(connection))
      bag.fail(at, std::string(what) + " of connection " + std::to_string(connection) +
                       ", which the bag's index does not declare");
  };

  // The chunk an index data record refers to is the last one before it: its stated size, and the offsets
  // (within its data, decompressed) where message records start.
  std::uint64_t chunk_size = 0;
  bool chunk_seen = false;
  std::set<std::uint64_t> message_offsets;
  // Inside a chunk, [begin, end) of `walker`: only messages and connections, each within the chunk.
  const auto requireChunkRecords = [&](BagWalker& walker, std::uint64_t begin, std::uint64_t end) {
    for (const Record& inner : walker.records(begin, end)) {
      if (inner.op != kMessageData && inner.op != kConnection)
        walker.fail(inner.offset, "a record of op " + std::to_string(inner.op) + " inside a chunk");
      if (inner.op == kMessageData) message_offsets.insert(inner.offset - begin);
      requireConnectionData(walker, inner);
    }
  };
  for (const Record& r : records) {
    requireConnectionData(bag, r);
    if (r.op == kChunk) {
      const auto compression = r.fields.find("compression");
      if (compression == r.fields.end()) bag.fail(r.offset, "a chunk without its 'compression' field");
      const std::uint32_t size = field<std::uint32_t>(bag, r, "size");
      chunk_seen = true;
      chunk_size = size;
      message_offsets.clear();
      if (compression->second == "none") {
        if (size != r.data_length)
          bag.fail(r.offset, "an uncompressed chunk states " + std::to_string(size) + " bytes and holds " +
                                 std::to_string(r.data_length));
        requireChunkRecords(bag, r.data_offset, r.data_offset + r.data_length);
      } else {
        // rosbag reads the records of a decompressed chunk as unchecked as those of the file.
        if (size > kMaxBagChunkBytes)
          bag.fail(r.offset, "a chunk states " + std::to_string(size) + " bytes uncompressed, more than the " +
                                 std::to_string(kMaxBagChunkBytes) + " polarscan reads");
        BagWalker chunk(path, decompressedChunk(bag, r, compression->second, size),
                        "in the " + compression->second + " chunk at byte " + std::to_string(r.offset) +
                            ", decompressed, ");
        requireChunkRecords(chunk, 0, size);
      }
    } else if (r.op == kIndexData) {
      // rosbag reads each message where its index entry (time, then offset in the chunk) says, unchecked
      // (a fuzz finding: an entry past its chunk made rosbag read far outside its buffer, SEGV).
      const std::uint32_t count = field<std::uint32_t>(bag, r, "count");
      requireDeclared(field<std::uint32_t>(bag, r, "conn"), r.offset, "index data");
      if (r.data_length != 12ull * count)
        bag.fail(r.offset, "index data whose length is not 12 bytes per entry of its count");
      if (!chunk_seen) bag.fail(r.offset, "index data before any chunk");
      const std::string entries = bag.read(r.data_offset, r.data_length);
      for (std::uint32_t k = 0; k < count; ++k) {
        std::uint32_t offset = 0;
        std::memcpy(&offset, entries.data() + 12 * k + 8, 4);
        if (offset >= chunk_size || !message_offsets.count(offset))
          bag.fail(r.data_offset + 12 * k, "an index entry pointing at byte " + std::to_string(offset) +
                                               " of its chunk, where no message starts");
      }
    } else if (r.op == kChunkInfo) {
      const std::uint32_t count = field<std::uint32_t>(bag, r, "count");
      if (r.data_length != 8ull * count)
        bag.fail(r.offset, "chunk info whose length is not 8 bytes per connection of its count");
      const std::string counts = bag.read(r.data_offset, r.data_length);
      for (std::uint32_t k = 0; k < count; ++k) {
        std::uint32_t connection = 0;
        std::memcpy(&connection, counts.data() + 8 * k, 4);
        requireDeclared(connection, r.data_offset + 8 * k, "chunk info counting messages");
      }
      const std::uint64_t chunk_at = field<std::uint64_t>(bag, r, "chunk_pos");
      const auto chunk = op_at.find(chunk_at);
      if (chunk == op_at.end() || chunk->second != kChunk)
        bag.fail(r.offset, "chunk info pointing at byte " + std::to_string(chunk_at) + ", where no chunk starts");
    }
  }

  if (index_at == 0) return;  // an unindexed bag: rosbag says so itself
  std::uint64_t connections = 0, chunk_infos = 0;
  for (auto it = index; it != op_at.end(); ++it) {
    connections += it->second == kConnection;
    chunk_infos += it->second == kChunkInfo;
  }
  if (connections < field<std::uint32_t>(bag, header, "conn_count") ||
      chunk_infos < field<std::uint32_t>(bag, header, "chunk_count"))
    bag.fail(header.offset, "the bag header counts more connections or chunks than its index holds");
}

}  // namespace io
}  // namespace polarscan
