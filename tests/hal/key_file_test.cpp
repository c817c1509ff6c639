// load_key_file on real files in a fresh temporary directory: every status, both cases of hex
// digits, both line ends, and the checks on type, owner and mode. Tests that need another
// user (wrong owner; unreadable when run as root) change identity in a forked child only.

#include "hal/linux/key_file.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

// Cross builds run under qemu-user, where a forked child that changes its uid never returns.
#ifdef TELEOP_TESTS_UNDER_EMULATION
constexpr bool kUnderEmulation = true;
#else
constexpr bool kUnderEmulation = false;
#endif

namespace teleop::hal {
namespace {

namespace fs = std::filesystem;

constexpr const char* kKeyHex = "00112233445566778899aabbccddeeff0123456789ABCDEFfedcba9876543210";
constexpr LinkKey kKeyBytes{0x00, 0x11, 0x22, 0x33, 0x44, 0x55, 0x66, 0x77, 0x88, 0x99, 0xAA,
                            0xBB, 0xCC, 0xDD, 0xEE, 0xFF, 0x01, 0x23, 0x45, 0x67, 0x89, 0xAB,
                            0xCD, 0xEF, 0xFE, 0xDC, 0xBA, 0x98, 0x76, 0x54, 0x32, 0x10};
constexpr uid_t kNobody = 65534;

class KeyFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string tmpl = (fs::temp_directory_path() / "key_file_test.XXXXXX").string();
    ASSERT_NE(::mkdtemp(tmpl.data()), nullptr);
    dir_ = tmpl;
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  /// Writes `content` to a new file in the directory with `mode`; returns its path.
  std::string write(const std::string& name, const std::string& content, mode_t mode = 0600) {
    std::string path = (dir_ / name).string();
    {
      std::ofstream f(path, std::ios::binary);
      f << content;
    }
    EXPECT_EQ(::chmod(path.c_str(), mode), 0);
    return path;
  }

  static KeyFileResult load(const std::string& path) { return load_key_file(path.c_str()); }

  fs::path dir_;
};

/// Runs load_key_file(path) as the user `uid` in a child; returns the child's status code.
int status_as_user(const std::string& path, uid_t uid) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const bool dropped = ::setegid(uid) == 0 && ::seteuid(uid) == 0;
    _exit(dropped ? static_cast<int>(load_key_file(path.c_str()).status) : 100);
  }
  int wstatus = 0;
  ::waitpid(pid, &wstatus, 0);
  return WIFEXITED(wstatus) ? WEXITSTATUS(wstatus) : -1;
}

TEST_F(KeyFileTest, LoadsKey_WhenLowerAndUpperCaseHexWithoutLineEnd) {
  const KeyFileResult r = load(write("key", kKeyHex));
  ASSERT_EQ(r.status, KeyFileStatus::kOk) << to_message(r.status);
  EXPECT_TRUE(r.ok());
  EXPECT_EQ(r.key, kKeyBytes);
}

TEST_F(KeyFileTest, LoadsKey_WhenOneLfOrOneCrLf) {
  EXPECT_EQ(load(write("lf", std::string(kKeyHex) + "\n")).key, kKeyBytes);
  const KeyFileResult crlf = load(write("crlf", std::string(kKeyHex) + "\r\n"));
  EXPECT_EQ(crlf.status, KeyFileStatus::kOk);
  EXPECT_EQ(crlf.key, kKeyBytes);
}

TEST_F(KeyFileTest, LoadsKey_WhenReadOnlyForOwner) {
  EXPECT_EQ(load(write("key", kKeyHex, 0400)).status, KeyFileStatus::kOk);
}

TEST_F(KeyFileTest, Missing_WhenNoFileOrParentIsAFile) {
  EXPECT_EQ(load((dir_ / "absent").string()).status, KeyFileStatus::kMissing);
  const std::string file = write("file", kKeyHex);
  EXPECT_EQ(load(file + "/key").status, KeyFileStatus::kMissing);
  EXPECT_EQ(load_key_file(nullptr).status, KeyFileStatus::kMissing);
}

TEST_F(KeyFileTest, NotRegular_WhenSymlinkDirectoryOrFifo) {
  const std::string target = write("target", kKeyHex);
  const std::string link = (dir_ / "link").string();
  ASSERT_EQ(::symlink(target.c_str(), link.c_str()), 0);
  EXPECT_EQ(load(link).status, KeyFileStatus::kNotRegular);

  const std::string sub = (dir_ / "sub").string();
  ASSERT_EQ(::mkdir(sub.c_str(), 0700), 0);
  EXPECT_EQ(load(sub).status, KeyFileStatus::kNotRegular);

  // A FIFO with no writer: the open must not block.
  const std::string fifo = (dir_ / "fifo").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(load(fifo).status, KeyFileStatus::kNotRegular);
}

TEST_F(KeyFileTest, Unreadable_WhenNoReadPermission) {
  const std::string path = write("key", kKeyHex, 0000);
  if (::geteuid() != 0) {
    EXPECT_EQ(load(path).status, KeyFileStatus::kUnreadable);
    return;
  }
  if (kUnderEmulation) {
    GTEST_SKIP() << "a forked child changing its uid hangs under qemu-user";
  }
  // root reads anything: ask as an ordinary user who owns the file and may reach it.
  ASSERT_EQ(::chmod(dir_.c_str(), 0711), 0);
  ASSERT_EQ(::chown(path.c_str(), kNobody, kNobody), 0);
  EXPECT_EQ(status_as_user(path, kNobody), static_cast<int>(KeyFileStatus::kUnreadable));
}

TEST_F(KeyFileTest, WrongOwner_WhenOwnedByAnotherUser) {
  const std::string path = write("key", kKeyHex);
  if (::geteuid() != 0) {
    GTEST_SKIP() << "giving a file to another user needs root";
  }
  ASSERT_EQ(::chown(path.c_str(), kNobody, kNobody), 0);
  EXPECT_EQ(load(path).status, KeyFileStatus::kWrongOwner);
  if (kUnderEmulation) {
    GTEST_SKIP() << "a forked child changing its uid hangs under qemu-user";
  }
  // The owner is compared with the effective uid: as that user the same file loads.
  ASSERT_EQ(::chmod(dir_.c_str(), 0711), 0);
  EXPECT_EQ(status_as_user(path, kNobody), static_cast<int>(KeyFileStatus::kOk));
}

TEST_F(KeyFileTest, TooPermissive_WhenAnyGroupOrOtherBit) {
  for (const mode_t bit : {mode_t{S_IRGRP}, mode_t{S_IWGRP}, mode_t{S_IXGRP}, mode_t{S_IROTH},
                           mode_t{S_IWOTH}, mode_t{S_IXOTH}}) {
    const KeyFileResult r = load(write("key" + std::to_string(bit), kKeyHex, 0600 | bit));
    EXPECT_EQ(r.status, KeyFileStatus::kTooPermissive) << "mode bit " << bit;
    EXPECT_EQ(r.key, LinkKey{});
  }
}

TEST_F(KeyFileTest, BadFormatShort_WhenFewerThan64Digits) {
  for (const std::string& text : {std::string(), std::string("\n"), std::string(kKeyHex, 63),
                                  std::string(kKeyHex, 63) + "\n"}) {
    const KeyFileResult r = load(write("key", text));
    EXPECT_EQ(r.status, KeyFileStatus::kBadFormat) << '"' << text << '"';
    EXPECT_EQ(r.format, KeyFormatError::kShort) << '"' << text << '"';
  }
}

TEST_F(KeyFileTest, BadFormatLong_WhenMoreThan64DigitsEvenPastTheReadLimit) {
  for (const std::string& text :
       {std::string(kKeyHex) + "0", std::string(kKeyHex) + "0\n", std::string(1000, 'a')}) {
    const KeyFileResult r = load(write("key", text));
    EXPECT_EQ(r.status, KeyFileStatus::kBadFormat);
    EXPECT_EQ(r.format, KeyFormatError::kLong) << text.size() << " bytes";
  }
}

TEST_F(KeyFileTest, BadFormatNotHex_WhenOtherCharactersOrTwoLineEnds) {
  std::string with_g(kKeyHex);
  with_g[10] = 'g';
  for (const std::string& text : {with_g, std::string(kKeyHex) + "\n\n", std::string(kKeyHex) + " ",
                                  std::string(kKeyHex) + "\r", " " + std::string(kKeyHex),
                                  std::string(kKeyHex) + std::string(1, '\0')}) {
    const KeyFileResult r = load(write("key", text));
    EXPECT_EQ(r.status, KeyFileStatus::kBadFormat);
    EXPECT_EQ(r.format, KeyFormatError::kNotHex);
    EXPECT_EQ(r.key, LinkKey{});
  }
}

TEST_F(KeyFileTest, AllZero_WhenEveryDigitIsZero) {
  const KeyFileResult r = load(write("key", std::string(64, '0') + "\n"));
  EXPECT_EQ(r.status, KeyFileStatus::kAllZero);
  EXPECT_FALSE(r.ok());
}

TEST(KeyFileMessages, OneDistinctLinePerStatus) {
  std::array<std::string, 8> seen;
  for (std::size_t s = 0; s < seen.size(); ++s) {
    seen[s] = to_message(static_cast<KeyFileStatus>(s));
    EXPECT_EQ(seen[s].find('\n'), std::string::npos);
    EXPECT_NE(seen[s], "unknown key file status");
    for (std::size_t t = 0; t < s; ++t) EXPECT_NE(seen[s], seen[t]);
  }
  EXPECT_NE(std::string(to_message(KeyFormatError::kShort)).find("short"), std::string::npos);
  EXPECT_NE(std::string(to_message(KeyFormatError::kLong)).find("long"), std::string::npos);
}

}  // namespace
}  // namespace teleop::hal
