// Checkpoint files: what is written is read back, and a file that is
// damaged, cut or from another version or build is refused with an
// InputError before anything is read from it.
#include "engine/io/checkpoint.hpp"

#include "geometry/errors.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace ascat {
namespace {

namespace fs = std::filesystem;

struct TempDir {
  fs::path path;
  explicit TempDir(const std::string& name)
      : path(fs::path(::testing::TempDir()) / ("ascat_ckpt_" + name + "_" + std::to_string(::getpid()))) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  std::string str() const { return path.string(); }
};

std::string slurp(const std::string& f) {
  std::ifstream in(f, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void spill(const std::string& f, const std::string& bytes) { std::ofstream(f, std::ios::binary | std::ios::trunc) << bytes; }

/// Writes a small checkpoint with every kind of value.
void write_sample(const std::string& dir) {
  CheckpointWriter out(dir, fnv1a("options"));
  out.u64(42);
  out.f64(-1.5);
  out.str("hello");
  out.raw_vector(std::vector<std::uint32_t>{1, 2, 3});
  out.bits({true, false, true, true, false, false, false, false, true});
  std::vector<std::uint8_t> big(3u << 20);  // larger than the writer's buffer
  for (std::size_t i = 0; i < big.size(); ++i) big[i] = static_cast<std::uint8_t>(i * 7);
  out.raw_vector(big);
  out.commit();
}

void read_sample(const std::string& dir) {
  CheckpointReader in(dir);
  EXPECT_EQ(in.options_hash(), fnv1a("options"));
  EXPECT_EQ(in.u64(), 42u);
  EXPECT_EQ(in.f64(), -1.5);
  EXPECT_EQ(in.str(), "hello");
  EXPECT_EQ(in.raw_vector<std::uint32_t>(10), (std::vector<std::uint32_t>{1, 2, 3}));
  EXPECT_EQ(in.bits(100), (std::vector<bool>{true, false, true, true, false, false, false, false, true}));
  const std::vector<std::uint8_t> big = in.raw_vector<std::uint8_t>(std::size_t{1} << 30);
  ASSERT_EQ(big.size(), 3u << 20);
  for (std::size_t i = 0; i < big.size(); i += 4099) ASSERT_EQ(big[i], static_cast<std::uint8_t>(i * 7));
  in.finish();
}

/// The message of the InputError that reading `dir` throws ("" if none).
std::string refusal(const std::string& dir) {
  try {
    read_sample(dir);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Checkpoint, RoundTrip) {
  TempDir d("roundtrip");
  write_sample(d.str());
  read_sample(d.str());
  // Nothing but the checkpoint is left in the directory.
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(d.path)) {
    ++files;
    EXPECT_EQ(e.path().filename(), "search.ckpt");
  }
  EXPECT_EQ(files, 1u);
}

TEST(Checkpoint, AnUncommittedWriterLeavesThePreviousCheckpoint) {
  TempDir d("uncommitted");
  write_sample(d.str());
  const std::string before = slurp(checkpoint_file(d.str()));
  {
    CheckpointWriter out(d.str(), 1);
    out.u64(7);
    // Destroyed without commit(): a crash or a failure half-way.
  }
  EXPECT_EQ(slurp(checkpoint_file(d.str())), before);
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(d.path)) ++files;
  EXPECT_EQ(files, 1u);
}

TEST(Checkpoint, EveryFlippedByteIsRefused) {
  TempDir d("flip");
  write_sample(d.str());
  const std::string file = checkpoint_file(d.str());
  const std::string good = slurp(file);
  // Header fields, the first payload words and bytes across the file.
  std::vector<std::size_t> at{0, 7, 8, 12, 16, 23, 24, 32, 40, 47, 64, 70, 80, 100};
  for (std::size_t i = 200; i < good.size(); i += good.size() / 37) at.push_back(i);
  at.push_back(good.size() - 1);
  for (std::size_t i : at) {
    std::string bad = good;
    // The options hash is checked by the search, against the options.
    if (i >= 24 && i < 32) continue;
    bad[i] = static_cast<char>(bad[i] ^ 0x10);
    spill(file, bad);
    const std::string why = refusal(d.str());
    EXPECT_FALSE(why.empty()) << "byte " << i;
    EXPECT_NE(why.find("--resume"), std::string::npos) << why;
  }
  spill(file, good);
  EXPECT_EQ(refusal(d.str()), "");
}

TEST(Checkpoint, TruncatedOrExtendedFilesAreRefused) {
  TempDir d("cut");
  write_sample(d.str());
  const std::string file = checkpoint_file(d.str());
  const std::string good = slurp(file);
  for (std::size_t n : {std::size_t{0}, std::size_t{10}, std::size_t{63}, std::size_t{64}, good.size() / 2, good.size() - 1}) {
    spill(file, good.substr(0, n));
    const std::string why = refusal(d.str());
    EXPECT_FALSE(why.empty()) << n;
  }
  spill(file, good + "x");
  EXPECT_NE(refusal(d.str()).find("corrupted"), std::string::npos);
}

TEST(Checkpoint, OtherFormatsAndBuildsAreRefused) {
  TempDir d("version");
  write_sample(d.str());
  const std::string file = checkpoint_file(d.str());
  const std::string good = slurp(file);
  std::string other = good;
  const std::uint32_t format = kCheckpointFormat + 1;
  std::memcpy(other.data() + 8, &format, 4);
  spill(file, other);
  EXPECT_NE(refusal(d.str()).find("format"), std::string::npos) << refusal(d.str());
  other = good;
  const std::uint64_t build = build_identity() ^ 1;
  std::memcpy(other.data() + 16, &build, 8);
  spill(file, other);
  EXPECT_NE(refusal(d.str()).find("another build"), std::string::npos) << refusal(d.str());
  spill(file, "not a checkpoint at all, but long enough to have a header of sixty-four bytes.....");
  EXPECT_NE(refusal(d.str()).find("not an ascat checkpoint"), std::string::npos);
  fs::remove(file);
  EXPECT_NE(refusal(d.str()).find("no checkpoint"), std::string::npos);
}

TEST(Checkpoint, ReadsAreBounded) {
  TempDir d("bounds");
  {
    CheckpointWriter out(d.str(), 0);
    out.u64(1000);  // read back as the length of a vector: longer than the file
    out.commit();
  }
  CheckpointReader in(d.str());
  EXPECT_THROW(in.raw_vector<std::uint64_t>(1u << 30), InputError);
  CheckpointReader again(d.str());
  EXPECT_THROW(again.raw_vector<std::uint64_t>(10), InputError);  // more than `max`
  CheckpointReader third(d.str());
  third.u64();
  EXPECT_THROW(third.u64(), InputError);  // past the end
  CheckpointReader fourth(d.str());
  EXPECT_THROW(fourth.finish(), InputError);  // a value left unread
}

TEST(Checkpoint, ChecksumSeesEveryWordAndTheLength) {
  Checksum a, b, c;
  const std::string s(1000, 'a');
  a.update(s.data(), s.size());
  // Fed in pieces of any size, the same bytes give the same value.
  for (std::size_t i = 0; i < s.size(); i += 3) b.update(s.data() + i, std::min<std::size_t>(3, s.size() - i));
  EXPECT_EQ(a.value(), b.value());
  c.update(s.data(), s.size() - 1);
  EXPECT_NE(a.value(), c.value());
  std::string t = s;
  t[500] = 'b';
  Checksum d;
  d.update(t.data(), t.size());
  EXPECT_NE(a.value(), d.value());
}

TEST(Checkpoint, PrepareDirectory) {
  TempDir d("prepare");
  const std::string sub = d.str() + "/new";
  prepare_checkpoint_dir(sub, "--checkpoint");
  EXPECT_TRUE(fs::is_directory(sub));
  EXPECT_THROW(prepare_checkpoint_dir(d.str() + "/missing/deeper", "--checkpoint"), InputError);
  spill(d.str() + "/file", "x");
  EXPECT_THROW(prepare_checkpoint_dir(d.str() + "/file", "--checkpoint"), InputError);
}

}  // namespace
}  // namespace ascat
