// Output transactions (output_transaction.h): all outputs or none, temporaries created
// exclusively and never through a symlink, every temporary removed when the run fails.
#include "vamir/output_transaction.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "vamir/atomic_file.h"
#include "vamir/error.h"

namespace {

namespace fs = std::filesystem;
using vamir::OutputTransaction;

class OutputTransactionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("vamir_output_transaction_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  /// The names in the directory (not recursive).
  std::set<std::string> names(const fs::path& directory) const {
    std::set<std::string> out;
    for (const auto& e : fs::directory_iterator(directory))
      out.insert(e.path().filename().string());
    return out;
  }
  std::set<std::string> names() const { return names(dir_); }

  fs::path dir_;
};

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void put(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

auto text(const std::string& t) {
  return [t](std::ostream& out) { out << t; };
}

TEST_F(OutputTransactionTest, CommitPutsEveryOutputInPlaceAndLeavesNothingElse) {
  put(path("mesh.vtp"), "earlier");
  {
    OutputTransaction t;
    t.write(path("mesh.vtp"), text("mesh"));
    t.write(path("report.json"), text("{}"));
    // Nothing is in place before the commit.
    EXPECT_EQ(read(path("mesh.vtp")), "earlier");
    EXPECT_FALSE(fs::exists(path("report.json")));
    t.commit();
  }
  EXPECT_EQ(read(path("mesh.vtp")), "mesh");
  EXPECT_EQ(read(path("report.json")), "{}");
  EXPECT_EQ(names(), (std::set<std::string>{"mesh.vtp", "report.json"}));
}

TEST_F(OutputTransactionTest, WithoutCommitNothingIsRenamedAndNoTemporaryIsLeft) {
  put(path("mesh.vtp"), "earlier");
  {
    OutputTransaction t;
    t.write(path("mesh.vtp"), text("mesh"));
    t.write(path("report.json"), text("{}"));
    const std::string staged = t.directory(path("regions"));
    put((fs::path(staged) / "a.ply").string(), "region");
    EXPECT_EQ(names().size(), 4u);  // the earlier mesh and three temporaries
  }
  EXPECT_EQ(names(), (std::set<std::string>{"mesh.vtp"}));
  EXPECT_EQ(read(path("mesh.vtp")), "earlier");
}

TEST_F(OutputTransactionTest, AWriterThatThrowsLeavesNoTemporary) {
  OutputTransaction t;
  EXPECT_THROW(t.write(path("mesh.vtp"), [](std::ostream&) { throw std::runtime_error("x"); }),
               std::runtime_error);
  EXPECT_THROW(vamir::write_atomically(path("one.vtp"),
                                       [](std::ostream&) { throw std::runtime_error("x"); }),
               std::runtime_error);
  EXPECT_EQ(names().size(), 1u);  // the first one's temporary, until t is destroyed
}

TEST_F(OutputTransactionTest, TemporariesAreNewShortUnpredictableNamesWithTheTargetsExtension) {
  OutputTransaction t;
  const std::string a = t.file(path("mesh.vtp"));
  const std::string b = t.file(path("mesh.vtp"));
  EXPECT_NE(a, b);
  for (const std::string& p : {a, b}) {
    const std::string name = fs::path(p).filename().string();
    EXPECT_EQ(name.rfind(".vamir-", 0), 0u) << name;
    EXPECT_EQ(fs::path(p).extension(), ".vtp");
    EXPECT_EQ(name.size(), std::string(".vamir-").size() + 12 + 4);
    EXPECT_EQ(fs::path(p).parent_path(), dir_);
    EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(p)));
    EXPECT_EQ(fs::file_size(p), 0u);
  }
}

TEST_F(OutputTransactionTest, TemporariesHaveTheModeOfANewFileUnderTheUmask) {
  for (const mode_t mask : {mode_t(022), mode_t(077)}) {
    const mode_t before = ::umask(mask);
    OutputTransaction t;
    const std::string file = t.file(path("a.txt"));
    const std::string directory = t.directory(path("d"));
    ::umask(before);
    struct stat st {};
    ASSERT_EQ(::stat(file.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0666 & ~mask);
    ASSERT_EQ(::stat(directory.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0777 & ~mask);
  }
}

TEST_F(OutputTransactionTest, ASymlinkAtTheOutputIsReplacedAndItsTargetUntouched) {
  put(path("precious"), "keep me");
  fs::create_symlink(path("precious"), path("mesh.vtp"));
  vamir::write_atomically(path("mesh.vtp"), text("mesh"));
  EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(path("mesh.vtp"))));
  EXPECT_EQ(read(path("mesh.vtp")), "mesh");
  EXPECT_EQ(read(path("precious")), "keep me");
  EXPECT_EQ(names(), (std::set<std::string>{"mesh.vtp", "precious"}));
}

TEST_F(OutputTransactionTest, APlantedSymlinkAtTheOldTemporaryNameIsNotFollowed) {
  put(path("precious"), "keep me");
  const std::string old_style = path("mesh.vtp.tmp" + std::to_string(::getpid()));
  fs::create_symlink(path("precious"), old_style);
  vamir::write_atomically(path("mesh.vtp"), text("mesh"));
  EXPECT_EQ(read(path("precious")), "keep me");
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(old_style)));
  EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(path("mesh.vtp"))));
  EXPECT_EQ(read(path("mesh.vtp")), "mesh");
}

TEST_F(OutputTransactionTest, ANameNearTheLengthLimitWorks) {
  const std::string name = std::string(246, 'n') + ".vtp";  // 250 bytes
  vamir::write_atomically(path(name), text("mesh"));
  EXPECT_EQ(read(path(name)), "mesh");
  EXPECT_EQ(names(), (std::set<std::string>{name}));
}

TEST_F(OutputTransactionTest, ANameOverTheLimitIsAnInputErrorNamingIt) {
  const std::string name = std::string(300, 'n') + ".vtp";
  try {
    vamir::write_atomically(path(name), text("mesh"));
    FAIL() << "no error";
  } catch (const vamir::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(name), std::string::npos);
    EXPECT_NE(what.find("File name too long"), std::string::npos);
    EXPECT_EQ(what.find("filesystem error"), std::string::npos);
  }
  EXPECT_TRUE(names().empty());
}

TEST_F(OutputTransactionTest, AFailedRenameUndoesTheEarlierOnesAndRestoresReplacedFiles) {
  put(path("mesh.vtp"), "earlier mesh");
  {
    OutputTransaction t;
    t.write(path("mesh.vtp"), text("mesh"));
    t.write(path("new.csv"), text("trace"));
    t.write(path("report.json"), text("{}"));
    // The report's name becomes a non-empty directory after it was staged: rename fails.
    fs::create_directories(path("report.json/inside"));
    try {
      t.commit();
      FAIL() << "no error";
    } catch (const vamir::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("report.json"), std::string::npos);
    }
  }
  EXPECT_EQ(read(path("mesh.vtp")), "earlier mesh");
  EXPECT_EQ(names(), (std::set<std::string>{"mesh.vtp", "report.json"}));
  EXPECT_EQ(names(path("report.json")), (std::set<std::string>{"inside"}));
}

TEST_F(OutputTransactionTest, ASetCancelFlagRenamesNothing) {
  std::atomic<bool> cancel{true};
  {
    OutputTransaction t;
    t.write(path("mesh.vtp"), text("mesh"));
    EXPECT_THROW(t.commit(&cancel), vamir::Cancelled);
  }
  EXPECT_TRUE(names().empty());
}

TEST_F(OutputTransactionTest, ANewDirectoryAppearsOnlyAtCommit) {
  OutputTransaction t;
  const fs::path staged = t.directory(path("regions"));
  EXPECT_EQ(staged.parent_path(), dir_);
  vamir::write_atomically((staged / "a.ply").string(), text("a"));
  vamir::write_atomically((staged / "b.ply").string(), text("b"));
  EXPECT_FALSE(fs::exists(path("regions")));
  t.commit();
  EXPECT_EQ(names(), (std::set<std::string>{"regions"}));
  EXPECT_EQ(names(path("regions")), (std::set<std::string>{"a.ply", "b.ply"}));
  EXPECT_EQ(read(path("regions/b.ply")), "b");
}

TEST_F(OutputTransactionTest, FilesForAnExistingDirectoryReplaceTheirNamesAndKeepTheOthers) {
  fs::create_directories(path("regions"));
  put(path("regions/a.ply"), "old a");
  put(path("regions/other.txt"), "other");
  OutputTransaction t;
  const fs::path staged = t.directory(path("regions"));
  EXPECT_EQ(staged.parent_path(), fs::path(path("regions")));
  vamir::write_atomically((staged / "a.ply").string(), text("a"));
  t.commit();
  EXPECT_EQ(names(path("regions")), (std::set<std::string>{"a.ply", "other.txt"}));
  EXPECT_EQ(read(path("regions/a.ply")), "a");
}

TEST_F(OutputTransactionTest, ADirectoryOverAFileIsRefused) {
  put(path("regions"), "a file");
  OutputTransaction t;
  EXPECT_THROW(t.directory(path("regions")), vamir::InputError);
  EXPECT_EQ(read(path("regions")), "a file");
}

TEST_F(OutputTransactionTest, AMissingDirectoryIsAnInputErrorNamingTheOutput) {
  try {
    vamir::write_atomically(path("missing/mesh.vtp"), text("mesh"));
    FAIL() << "no error";
  } catch (const vamir::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("mesh.vtp"), std::string::npos);
    EXPECT_NE(what.find("No such file or directory"), std::string::npos);
  }
}

TEST_F(OutputTransactionTest, CommitTwiceIsALogicError) {
  OutputTransaction t;
  t.write(path("a.txt"), text("a"));
  t.commit();
  EXPECT_THROW(t.commit(), std::logic_error);
}

}  // namespace
