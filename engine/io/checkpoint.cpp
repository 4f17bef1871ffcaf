#include "engine/io/checkpoint.hpp"

#include "engine/io/file_io.hpp"
#include "geometry/errors.hpp"

#include <dirent.h>
#include <elf.h>
#include <fcntl.h>
#include <link.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <stdexcept>

namespace ascat {

namespace {

constexpr char kMagic[8] = {'A', 'S', 'C', 'A', 'T', 'C', 'K', 'P'};
constexpr std::size_t kHeader = 64;
constexpr std::size_t kBuffer = 1 << 20;

std::string error_text() { return std::strerror(errno); }

void put64(char* p, std::uint64_t v) { std::memcpy(p, &v, 8); }
void put32(char* p, std::uint32_t v) { std::memcpy(p, &v, 4); }
std::uint64_t get64(const char* p) {
  std::uint64_t v;
  std::memcpy(&v, p, 8);
  return v;
}
std::uint32_t get32(const char* p) {
  std::uint32_t v;
  std::memcpy(&v, p, 4);
  return v;
}

/// Reads up to `n` bytes; fewer only at the end of the file.
ssize_t read_some(int fd, char* p, std::size_t n) {
  std::size_t got = 0;
  while (got < n) {
    const ssize_t r = ::read(fd, p + got, n - got);
    if (r < 0) {
      if (errno == EINTR) continue;
      return -1;
    }
    if (r == 0) break;
    got += static_cast<std::size_t>(r);
  }
  return static_cast<ssize_t>(got);
}

struct BuildId {
  std::uint64_t hash = 0;
  bool found = false;
};

int find_build_id(struct dl_phdr_info* info, std::size_t, void* data) {
  // The first object is the executable itself.
  auto* out = static_cast<BuildId*>(data);
  for (int i = 0; i < info->dlpi_phnum; ++i) {
    const ElfW(Phdr)& ph = info->dlpi_phdr[i];
    if (ph.p_type != PT_NOTE) continue;
    const char* p = reinterpret_cast<const char*>(info->dlpi_addr + ph.p_vaddr);
    const char* end = p + ph.p_memsz;
    while (p + sizeof(ElfW(Nhdr)) <= end) {
      const auto* note = reinterpret_cast<const ElfW(Nhdr)*>(p);
      const char* name = p + sizeof(ElfW(Nhdr));
      const char* desc = name + ((note->n_namesz + 3) & ~3u);
      if (note->n_type == NT_GNU_BUILD_ID && note->n_namesz == 4 && std::memcmp(name, "GNU", 4) == 0) {
        out->hash = fnv1a(std::string_view(desc, note->n_descsz));
        out->found = true;
        return 1;
      }
      p = desc + ((note->n_descsz + 3) & ~3u);
    }
  }
  return 1;
}

}  // namespace

std::string checkpoint_file(const std::string& dir) { return dir + "/search.ckpt"; }

std::uint64_t fnv1a(std::string_view s) {
  std::uint64_t h = 1469598103934665603ULL;
  for (char c : s) h = (h ^ static_cast<std::uint8_t>(c)) * 1099511628211ULL;
  return h;
}

std::uint64_t build_identity() {
  static const std::uint64_t id = [] {
    BuildId b;
    dl_iterate_phdr(find_build_id, &b);
    if (b.found) return b.hash;
    // No build ID note: the executable's bytes identify the build.
    Checksum c;
    const int fd = ::open("/proc/self/exe", O_RDONLY | O_CLOEXEC);
    if (fd >= 0) {
      std::vector<char> buf(kBuffer);
      ssize_t r;
      while ((r = read_some(fd, buf.data(), buf.size())) > 0) c.update(buf.data(), static_cast<std::size_t>(r));
      ::close(fd);
    }
    return c.value();
  }();
  return id;
}

// --- Checksum: h <- xorshift32((h ^ w) * K) per 8-byte word.  Both steps
// are bijections of h, so two payloads that differ in one word always give
// different values.

void Checksum::word(std::uint64_t w) {
  h_ = (h_ ^ w) * 0x9e3779b97f4a7c15ULL;
  h_ ^= h_ >> 32;
}

void Checksum::update(const void* data, std::size_t n) {
  const char* p = static_cast<const char*>(data);
  length_ += n;
  while (n > 0 && tail_bytes_ != 0) {
    tail_ |= static_cast<std::uint64_t>(static_cast<std::uint8_t>(*p)) << (8 * tail_bytes_);
    ++p;
    --n;
    if (++tail_bytes_ == 8) {
      word(tail_);
      tail_ = 0;
      tail_bytes_ = 0;
    }
  }
  for (; n >= 8; p += 8, n -= 8) word(get64(p));
  for (; n > 0; ++p, --n) {
    tail_ |= static_cast<std::uint64_t>(static_cast<std::uint8_t>(*p)) << (8 * tail_bytes_);
    ++tail_bytes_;
  }
}

std::uint64_t Checksum::value() const {
  Checksum c = *this;
  if (c.tail_bytes_ != 0) c.word(c.tail_);
  c.word(c.length_);
  return c.h_;
}

void remove_stale_temporaries(const std::string& dir) {
  DIR* d = ::opendir(dir.c_str());
  if (d == nullptr) return;
  while (const dirent* e = ::readdir(d)) {
    const std::string name = e->d_name;
    if (name.rfind(".search.ckpt.", 0) == 0) ::unlink((dir + "/" + name).c_str());
  }
  ::closedir(d);
}

void prepare_checkpoint_dir(const std::string& dir, const std::string& option) {
  prepare_output_directory(dir, option);
}

// --- Writer

CheckpointWriter::CheckpointWriter(const std::string& dir, std::uint64_t options_hash)
    : dir_(dir), temp_(dir + "/.search.ckpt.XXXXXX"), options_hash_(options_hash), buffer_(kBuffer) {
  fd_ = ::mkstemp(temp_.data());
  if (fd_ < 0) throw std::runtime_error("cannot create a temporary file in '" + dir + "': " + error_text());
  // The header is written last, once the length and checksum are known.
  std::memset(buffer_.data(), 0, kHeader);
  used_ = kHeader;
}

CheckpointWriter::~CheckpointWriter() {
  if (fd_ >= 0) ::close(fd_);
  if (!committed_) ::unlink(temp_.c_str());
}

void CheckpointWriter::flush() {
  if (used_ == 0) return;
  if (write_fully(fd_, buffer_.data(), used_) != 0) {
    throw std::runtime_error("cannot write '" + temp_ + "': " + error_text());
  }
  used_ = 0;
}

void CheckpointWriter::raw(const void* data, std::size_t n) {
  if (n == 0) return;
  checksum_.update(data, n);
  length_ += n;
  const char* p = static_cast<const char*>(data);
  if (used_ + n > buffer_.size()) {
    flush();
    if (n >= buffer_.size()) {
      // Large blocks (the store's arena) go straight to the file.
      if (write_fully(fd_, p, n) != 0) throw std::runtime_error("cannot write '" + temp_ + "': " + error_text());
      return;
    }
  }
  std::memcpy(buffer_.data() + used_, p, n);
  used_ += n;
}

void CheckpointWriter::bits(const std::vector<bool>& v) {
  u64(v.size());
  std::vector<char> packed;
  packed.reserve(std::min<std::size_t>(kBuffer, (v.size() + 7) / 8));
  for (std::size_t i = 0; i < v.size(); i += 8) {
    unsigned char b = 0;
    for (std::size_t j = 0; j < 8 && i + j < v.size(); ++j) b |= static_cast<unsigned char>(v[i + j]) << j;
    packed.push_back(static_cast<char>(b));
    if (packed.size() == kBuffer) {
      raw(packed.data(), packed.size());
      packed.clear();
    }
  }
  raw(packed.data(), packed.size());
}

void CheckpointWriter::commit() {
  flush();
  char h[kHeader] = {};
  std::memcpy(h, kMagic, 8);
  put32(h + 8, kCheckpointFormat);
  put32(h + 12, kHeader);
  put64(h + 16, build_identity());
  put64(h + 24, options_hash_);
  put64(h + 32, length_);
  put64(h + 40, checksum_.value());
  if (::pwrite(fd_, h, kHeader, 0) != static_cast<ssize_t>(kHeader)) {
    throw std::runtime_error("cannot write '" + temp_ + "': " + error_text());
  }
  // On disk before the rename makes it visible, and the rename itself on
  // disk before we say it is done.
  if (::fchmod(fd_, 0644) != 0 || ::fsync(fd_) != 0) {
    throw std::runtime_error("cannot flush '" + temp_ + "': " + error_text());
  }
  ::close(fd_);
  fd_ = -1;
  if (::rename(temp_.c_str(), checkpoint_file(dir_).c_str()) != 0) {
    throw std::runtime_error("cannot rename '" + temp_ + "': " + error_text());
  }
  committed_ = true;
  const int d = ::open(dir_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (d >= 0) {
    ::fsync(d);
    ::close(d);
  }
}

// --- Reader

CheckpointReader::CheckpointReader(const std::string& dir) : dir_(dir), buffer_(kBuffer) {
  const std::string file = checkpoint_file(dir);
  fd_ = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd_ < 0) throw InputError("--resume '" + dir + "': no checkpoint there (" + file + ": " + error_text() + ")");
  struct stat st {};
  if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) throw InputError("--resume '" + dir + "': " + file + " is not a regular file");
  char h[kHeader];
  if (read_some(fd_, h, kHeader) != static_cast<ssize_t>(kHeader) || std::memcmp(h, kMagic, 8) != 0) {
    throw InputError("--resume '" + dir + "': " + file + " is not an ascat checkpoint");
  }
  const std::uint32_t format = get32(h + 8);
  bool reserved_zero = true;
  for (std::size_t i = 48; i < kHeader; ++i) reserved_zero = reserved_zero && h[i] == 0;
  if (format != kCheckpointFormat || get32(h + 12) != kHeader || !reserved_zero) {
    throw InputError("--resume '" + dir + "': the checkpoint has format " + std::to_string(format) +
                     ", this version of ascat reads format " + std::to_string(kCheckpointFormat));
  }
  if (get64(h + 16) != build_identity()) {
    throw InputError("--resume '" + dir +
                     "': the checkpoint was written by another build of ascat (resume it with the binary that wrote it)");
  }
  options_hash_ = get64(h + 24);
  length_ = get64(h + 32);
  const std::uint64_t expected = get64(h + 40);
  const auto size = static_cast<std::uint64_t>(st.st_size);
  if (size < kHeader + length_) corrupted("truncated: " + std::to_string(size) + " bytes instead of " + std::to_string(kHeader + length_));
  if (size > kHeader + length_) corrupted(std::to_string(size - kHeader - length_) + " bytes after its end");
  // The whole payload is checked before anything is read from it.
  Checksum c;
  std::uint64_t seen = 0;
  while (seen < length_) {
    const ssize_t r = read_some(fd_, buffer_.data(), static_cast<std::size_t>(std::min<std::uint64_t>(kBuffer, length_ - seen)));
    if (r <= 0) corrupted("cannot be read: " + error_text());
    c.update(buffer_.data(), static_cast<std::size_t>(r));
    seen += static_cast<std::uint64_t>(r);
  }
  if (c.value() != expected) corrupted("its checksum does not match its content");
  if (::lseek(fd_, kHeader, SEEK_SET) != static_cast<off_t>(kHeader)) corrupted("cannot be read: " + error_text());
}

CheckpointReader::~CheckpointReader() {
  if (fd_ >= 0) ::close(fd_);
}

void CheckpointReader::corrupted(const std::string& why) const {
  throw InputError("--resume '" + dir_ + "': the checkpoint is corrupted (" + why + ")");
}

void CheckpointReader::fill() {
  const std::size_t want = static_cast<std::size_t>(std::min<std::uint64_t>(kBuffer, length_ - file_pos_));
  if (read_some(fd_, buffer_.data(), want) != static_cast<ssize_t>(want)) corrupted("it changed while being read");
  file_pos_ += want;
  begin_ = 0;
  end_ = want;
}

void CheckpointReader::raw(void* data, std::size_t n) {
  if (n == 0) return;
  if (n > length_ - pos_) corrupted("a value past its end");
  char* out = static_cast<char*>(data);
  pos_ += n;
  while (n > 0) {
    if (begin_ == end_) {
      if (n >= kBuffer) {
        // Large blocks are read straight into place.
        if (read_some(fd_, out, n) != static_cast<ssize_t>(n)) corrupted("it changed while being read");
        file_pos_ += n;
        return;
      }
      fill();
    }
    const std::size_t k = std::min(n, end_ - begin_);
    std::memcpy(out, buffer_.data() + begin_, k);
    begin_ += k;
    out += k;
    n -= k;
  }
}

std::string CheckpointReader::str(std::size_t max) {
  const std::uint64_t n = u64();
  if (n > max || n > length_ - pos_) corrupted("a string longer than the file");
  std::string s(static_cast<std::size_t>(n), '\0');
  raw(s.data(), s.size());
  return s;
}

std::vector<bool> CheckpointReader::bits(std::size_t max) {
  const std::uint64_t n = u64();
  if (n > max || (n + 7) / 8 > length_ - pos_) corrupted("a bit block longer than the file");
  std::vector<bool> v(static_cast<std::size_t>(n));
  char chunk[4096];
  for (std::size_t i = 0; i < n;) {
    const std::size_t bytes = std::min<std::size_t>(sizeof chunk, (n - i + 7) / 8);
    raw(chunk, bytes);
    for (std::size_t b = 0; b < bytes; ++b) {
      for (std::size_t j = 0; j < 8 && i < n; ++j, ++i) v[i] = (static_cast<unsigned char>(chunk[b]) >> j) & 1;
    }
  }
  return v;
}

void CheckpointReader::finish() {
  if (pos_ != length_) corrupted(std::to_string(length_ - pos_) + " bytes left unread");
}

}  // namespace ascat
