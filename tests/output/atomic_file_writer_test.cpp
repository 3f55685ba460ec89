// AtomicFileWriter: permissions kept, short unique temporary names, nothing left behind on failure,
// the free-space check, the bound on files written at once.

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cctype>
#include <memory>
#include <vector>

#include "common/error.h"
#include "common/file_io.h"
#include "scenario/scenario_file.h"
#include "support/error_of.h"
#include "support/test_folder.h"
#include "scenario/scenario.h"

namespace trajlab {
namespace {

mode_t permissionsOf(const std::string& file) {
  struct stat st {};
  EXPECT_EQ(::stat(file.c_str(), &st), 0) << file;
  return st.st_mode & 07777;
}

// Saving (the CLI, and the GUI's Ctrl+S through saveScenario) turned an existing 0600 file 0644.
TEST(AtomicFileWriter, SaveKeepsPermissionsOf0600File) {
  const TestFolder folder;
  const std::string file = folder.file("private.json");
  writeFileAtomically(file, "{}");
  ASSERT_EQ(::chmod(file.c_str(), 0600), 0);
  saveScenario(file, paperExample());
  EXPECT_EQ(permissionsOf(file), 0600u);
  ASSERT_EQ(::chmod(file.c_str(), 0640), 0);
  writeFileAtomically(file, "text");
  EXPECT_EQ(permissionsOf(file), 0640u);
  EXPECT_EQ(readFile(file), "text");
}

// A new file gets what any program gives it: 0666 less the umask (it was always 0644).
TEST(AtomicFileWriter, NewFileGetsTheUmaskPermissions) {
  const TestFolder folder;
  const mode_t old = ::umask(027);
  writeFileAtomically(folder.file("new.txt"), "x");
  ::umask(002);
  writeFileAtomically(folder.file("shared.txt"), "x");
  ::umask(old);
  EXPECT_EQ(permissionsOf(folder.file("new.txt")), 0640u);
  EXPECT_EQ(permissionsOf(folder.file("shared.txt")), 0664u);
}

// A legal 250-byte name failed with "File name too long": the temporary name was longer.
TEST(AtomicFileWriter, A250ByteFileNameIsWritten) {
  const TestFolder folder;
  const std::string name = std::string(245, 'n') + ".json";
  ASSERT_EQ(name.size(), 250u);
  writeFileAtomically(folder.file(name), "{}");
  EXPECT_EQ(readFile(folder.file(name)), "{}");
  EXPECT_EQ(folder.names(), std::set<std::string>{name});
}

// The temporary: beside the file, "." + at most 16 bytes of its name (cut between UTF-8
// characters) + ".tmp-" + 6 letters or digits; unique for writers of the same file.
TEST(AtomicFileWriter, TemporaryNameIsShortUniqueAndBesideTheFile) {
  const TestFolder folder;
  const std::string name = "a\u00e9\u00e9\u00e9\u00e9\u00e9\u00e9\u00e9\u00e9.csv";  // 'a', 8 × é
  const AtomicFileWriter first(folder.file(name));
  const AtomicFileWriter second(folder.file(name));
  const std::set<std::string> names = folder.names();
  ASSERT_EQ(names.size(), 2u);
  for (const std::string& temporary : names) {
    const std::string stem = ".a\u00e9\u00e9\u00e9\u00e9\u00e9\u00e9\u00e9.tmp-";  // 15 bytes kept
    EXPECT_EQ(temporary.rfind(stem, 0), 0u) << temporary;
    ASSERT_EQ(temporary.size(), stem.size() + 6) << temporary;
    for (char c : temporary.substr(stem.size())) EXPECT_TRUE(std::isalnum(c)) << temporary;
  }
}

// Until commit the old file is untouched; an uncommitted writer leaves nothing behind.
TEST(AtomicFileWriter, UncommittedWriteLeavesTheOldFileAndNoTemporary) {
  const TestFolder folder;
  const std::string file = folder.file("kept.csv");
  writeFileAtomically(file, "old");
  {
    AtomicFileWriter writer(file);
    writer.stream() << "new";
  }
  EXPECT_EQ(readFile(file), "old");
  EXPECT_EQ(folder.names(), std::set<std::string>{"kept.csv"});
}

TEST(AtomicFileWriter, RequireSpaceRefusesMoreThanTheFreeSpace) {
  const TestFolder folder;
  const std::string file = folder.file("huge.csv");
  const std::string message = errorOf([&] {
    AtomicFileWriter writer(file);
    writer.requireSpace(5e20, "5e20 test bytes");
  });
  const std::string head =
      "cannot write " + file + ": 5e20 test bytes need up to 500 EB, more than the ";
  EXPECT_EQ(message.rfind(head, 0), 0u) << message;
  const std::string tail = " free on its file system";
  ASSERT_GT(message.size(), tail.size());
  EXPECT_EQ(message.substr(message.size() - tail.size()), tail) << message;
  EXPECT_TRUE(folder.names().empty());
  AtomicFileWriter writer(file);
  writer.requireSpace(1, "one byte");  // fits
}

TEST(AtomicFileWriter, RefusesMoreThan32FilesAtOnce) {
  const TestFolder folder;
  std::vector<std::unique_ptr<AtomicFileWriter>> writers;
  for (int i = 0; i < kMaxLiveTemporaries; ++i)
    writers.push_back(std::make_unique<AtomicFileWriter>(folder.file(std::to_string(i))));
  const std::string file = folder.file("one-too-many");
  EXPECT_EQ(errorOf([&] { AtomicFileWriter writer(file); }),
            "cannot write " + file + ": more than 32 files are being written at once");
  EXPECT_EQ(folder.names().size(), 32u);  // its temporary is gone
  writers.clear();
  EXPECT_TRUE(folder.names().empty());
  writeFileAtomically(file, "x");  // a slot is free again
}

TEST(AtomicFileWriter, MissingFolderIsNamed) {
  const TestFolder folder;
  const std::string file = folder.file("no-such-folder/x.csv");
  EXPECT_EQ(errorOf([&] { writeFileAtomically(file, "x"); }),
            "cannot write " + file + ": No such file or directory");
}

}  // namespace
}  // namespace trajlab
