#pragma once
/// \file checkpoint.hpp
/// Checkpoint files of a search (`ascat search --checkpoint DIR`, resumed
/// by `--resume DIR`): one file, DIR/search.ckpt, replaced atomically.
///
/// Layout (little-endian): a 64-byte header -- the magic "ASCATCKP", the
/// format version, the header size, the identity of the ascat build that
/// wrote it (its GNU build ID), a hash of the search's options, the payload
/// length and a checksum of the payload -- then the payload, a sequence of
/// 64-bit integers, doubles and length-prefixed byte blocks that only the
/// code that wrote it knows how to read (the search's options and strategy,
/// then Explorer::save()).  The checksum is a multiply-xorshift hash over
/// the payload's 8-byte words: any change of one word is detected, others
/// with probability 1 - 2^-64.
///
/// The writer streams the payload through a 1 MiB buffer into a temporary
/// file with a unique name created exclusively in DIR, computes the
/// checksum on the way, writes the header last, flushes the file to disk
/// and renames it over DIR/search.ckpt, then flushes DIR: a checkpoint is
/// never visible half-written, and a crash at any point leaves the previous
/// one.  The reader checks the whole file -- magic, version, build,
/// length, checksum -- before the first payload value is returned, and
/// bounds every read: a damaged file is refused, never half-read.

#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

namespace ascat {

/// Bumped whenever the payload's layout changes.
inline constexpr std::uint32_t kCheckpointFormat = 3;

/// The file a checkpoint directory holds.
std::string checkpoint_file(const std::string& dir);

/// An identity of the running build: a hash of the executable's GNU build
/// ID (of its bytes when it has none).  A checkpoint is read only by the
/// build that wrote it, since another build may explore differently.
/// Cost: computed once.
std::uint64_t build_identity();

/// The checksum of the payload (see the file comment), incrementally.
class Checksum {
public:
  void update(const void* data, std::size_t n);
  std::uint64_t value() const;

private:
  void word(std::uint64_t w);
  std::uint64_t h_ = 0x243f6a8885a308d3ULL;
  std::uint64_t tail_ = 0;
  unsigned tail_bytes_ = 0;
  std::uint64_t length_ = 0;
};

/// FNV-1a of a string (the options hash).
std::uint64_t fnv1a(std::string_view s);

/// Makes `dir` a usable checkpoint directory before any work: creates it
/// when missing (its parent must exist) and checks that a file can be
/// created in it.  Throws InputError naming `option`.
void prepare_checkpoint_dir(const std::string& dir, const std::string& option);

/// Removes the temporary files that a run killed while writing a
/// checkpoint left in `dir` (never the checkpoint itself).  Call it only
/// when no other run writes into `dir`.
void remove_stale_temporaries(const std::string& dir);

class CheckpointWriter {
public:
  /// Creates the temporary file in `dir`.  Throws std::runtime_error when
  /// it cannot (the search reports it and goes on).
  CheckpointWriter(const std::string& dir, std::uint64_t options_hash);
  /// Removes the temporary file unless commit() succeeded.
  ~CheckpointWriter();
  CheckpointWriter(const CheckpointWriter&) = delete;
  CheckpointWriter& operator=(const CheckpointWriter&) = delete;

  void u64(std::uint64_t v) { raw(&v, sizeof v); }
  void f64(double v) {
    std::uint64_t b;
    std::memcpy(&b, &v, sizeof b);
    u64(b);
  }
  void str(std::string_view s) {
    u64(s.size());
    raw(s.data(), s.size());
  }
  void raw(const void* data, std::size_t n);
  /// Element count, then the elements' bytes.  T: a trivially copyable type.
  template <class T>
  void raw_vector(const std::vector<T>& v) {
    u64(v.size());
    raw(v.data(), v.size() * sizeof(T));
  }
  void bits(const std::vector<bool>& v);

  /// Writes the header, flushes to disk and renames over the checkpoint
  /// file.  Throws std::runtime_error on failure (the previous checkpoint
  /// is then intact).
  void commit();
  /// Bytes written so far (header included).
  std::uint64_t bytes() const { return 64 + length_; }

private:
  void flush();
  std::string dir_, temp_;
  int fd_ = -1;
  std::uint64_t options_hash_;
  std::vector<char> buffer_;
  std::size_t used_ = 0;
  std::uint64_t length_ = 0;
  Checksum checksum_;
  bool committed_ = false;
};

class CheckpointReader {
public:
  /// Opens the checkpoint of `dir` and verifies it whole.  Throws
  /// InputError ("--resume DIR: ...") when it is missing, of another
  /// format or build, truncated or corrupted.
  explicit CheckpointReader(const std::string& dir);
  ~CheckpointReader();
  CheckpointReader(const CheckpointReader&) = delete;
  CheckpointReader& operator=(const CheckpointReader&) = delete;

  std::uint64_t options_hash() const { return options_hash_; }
  std::uint64_t payload_bytes() const { return length_; }

  std::uint64_t u64() {
    std::uint64_t v;
    raw(&v, sizeof v);
    return v;
  }
  double f64() {
    const std::uint64_t b = u64();
    double v;
    std::memcpy(&v, &b, sizeof v);
    return v;
  }
  std::string str(std::size_t max = 1 << 20);
  void raw(void* data, std::size_t n);
  /// What CheckpointWriter::raw_vector() wrote, at most `max` elements.
  template <class T>
  std::vector<T> raw_vector(std::size_t max) {
    const std::uint64_t n = u64();
    if (n > max || n > (length_ - pos_) / sizeof(T)) corrupted("a block longer than the file");
    return raw_block<T>(static_cast<std::size_t>(n));
  }
  /// `n` elements written by raw() (no count).
  template <class T>
  std::vector<T> raw_block(std::size_t n) {
    if (n > (length_ - pos_) / sizeof(T)) corrupted("a block longer than the file");
    std::vector<T> v(n);
    raw(v.data(), n * sizeof(T));
    return v;
  }
  std::vector<bool> bits(std::size_t max);
  /// Throws unless the whole payload has been read.
  void finish();

  [[noreturn]] void corrupted(const std::string& why) const;

private:
  void fill();
  std::string dir_;
  int fd_ = -1;
  std::uint64_t options_hash_ = 0;
  std::uint64_t length_ = 0;  ///< payload bytes
  std::uint64_t pos_ = 0;       ///< payload bytes returned
  std::uint64_t file_pos_ = 0;  ///< payload bytes read from the file
  std::vector<char> buffer_;
  std::size_t begin_ = 0, end_ = 0;
};

}  // namespace ascat
