// OutputFile, OutputSet and checkOutputTarget: a file appears whole at commit or not at all; special
// files and folders are refused, never replaced; a failed write names the system's reason.
#include "Files.hpp"

#include "crplan/core/Error.hpp"
#include "crplan/io/OutputFile.hpp"
#include "crplan/io/OutputSet.hpp"
#include "crplan/io/OutputTarget.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <ostream>
#include <sys/resource.h>
#include <sys/stat.h>

namespace fs = std::filesystem;
using crplan::InputError;
using crplan::test::TempDir;
using crplan::test::readFile;
using crplan::test::temporaryFilesIn;

namespace
{
    /// The message of the InputError that `f` throws ("" if it throws none).
    template <typename F>
    std::string errorOf(F f)
    {
        try
        {
            f();
        }
        catch (const InputError &e)
        {
            return e.what();
        }
        return "";
    }
} // namespace

TEST(OutputFile, AppearsOnlyAtCommitAndReplacesAFile)
{
    const TempDir dir;
    const std::string target = dir.write("a.txt", "old");
    crplan::io::OutputFile file(target);
    file.write("new ");
    file.stream() << 42;
    EXPECT_EQ(readFile(target), "old");
    EXPECT_EQ(temporaryFilesIn(dir.path()).size(), 1u);
    EXPECT_EQ(file.temporary().parent_path(), dir.path());
    EXPECT_EQ(file.temporary().extension(), ".txt"); // tools derive names from it
    file.commit();
    EXPECT_EQ(readFile(target), "new 42");
    EXPECT_TRUE(temporaryFilesIn(dir.path()).empty());
}

TEST(OutputFile, WithoutCommitLeavesNothing)
{
    const TempDir dir;
    {
        crplan::io::OutputFile file(dir.file("a.json"));
        file.write("{}");
    }
    EXPECT_FALSE(fs::exists(dir.file("a.json")));
    EXPECT_TRUE(fs::is_empty(dir.path()));
}

TEST(OutputFile, KeepsTheModeOfAReplacedFile)
{
    const TempDir dir;
    const std::string target = dir.write("run.sh", "old");
    fs::permissions(target, fs::perms::owner_all | fs::perms::group_read);
    crplan::io::writeWholeFile(target, "new");
    EXPECT_EQ(fs::status(target).permissions(), fs::perms::owner_all | fs::perms::group_read);
}

TEST(OutputFile, TwoWritersOfOneTargetNeverMix)
{
    const TempDir dir;
    const std::string target = dir.file("field.bin");
    crplan::io::OutputFile first(target), second(target);
    EXPECT_NE(first.temporary(), second.temporary());
    first.write(std::string(1000, 'a'));
    second.write(std::string(1000, 'b'));
    second.commit();
    first.commit();
    EXPECT_EQ(readFile(target), std::string(1000, 'a'));
    EXPECT_TRUE(temporaryFilesIn(dir.path()).empty());
}

TEST(OutputFile, WritesThroughASymlinkToAFile)
{
    const TempDir dir;
    fs::create_directory(dir.file("real"));
    const std::string real = dir.write("real/a.txt", "old");
    fs::create_symlink(real, dir.file("link.txt"));
    crplan::io::writeWholeFile(dir.file("link.txt"), "new");
    EXPECT_TRUE(fs::is_symlink(dir.file("link.txt")));
    EXPECT_EQ(readFile(real), "new");
    EXPECT_TRUE(temporaryFilesIn(dir.path()).empty());
    EXPECT_TRUE(temporaryFilesIn(dir.file("real")).empty());
}

TEST(OutputFile, RefusesFoldersDevicesAndLinksToThem)
{
    const TempDir dir;
    fs::create_directory(dir.file("folder"));
    fs::create_symlink("/dev/null", dir.file("null.png"));
    fs::create_symlink(dir.file("folder"), dir.file("folder-link"));
    ::mkfifo(dir.file("fifo").c_str(), 0600);
    const std::pair<std::string, std::string> cases[] = {{dir.file("folder"), "is a directory"},
                                                         {"/dev/null", "is a character device"},
                                                         {dir.file("null.png"), "links to /dev/null, which is a character device"},
                                                         {dir.file("folder-link"), "which is a directory"},
                                                         {dir.file("fifo"), "is a FIFO"},
                                                         {dir.file("missing/a.txt"), "no such folder"},
                                                         {dir.file("folder/"), "expected a file name"}};
    for (const auto &[path, why] : cases)
    {
        const std::string message = errorOf([&] { crplan::io::OutputFile file(path, "--out"); });
        EXPECT_NE(message.find("--out " + path), std::string::npos) << message;
        EXPECT_NE(message.find(why), std::string::npos) << message;
        EXPECT_FALSE(errorOf([&] { crplan::io::checkOutputTarget(path, "--out"); }).empty()) << path;
    }
    EXPECT_TRUE(fs::is_character_file("/dev/null"));
    EXPECT_TRUE(fs::is_symlink(dir.file("null.png")));
    EXPECT_TRUE(fs::is_directory(dir.file("folder")));
    EXPECT_TRUE(temporaryFilesIn(dir.path()).empty());
}

TEST(OutputTarget, MissingFoldersOnlyWhenAllowed)
{
    const TempDir dir;
    const fs::path inNew = dir.path() / "new" / "deeper" / "a.csv";
    EXPECT_EQ(crplan::io::checkOutputTarget(inNew, "--out", true), inNew);
    EXPECT_NE(errorOf([&] { crplan::io::checkOutputTarget(inNew, "--out"); }).find("no such folder"), std::string::npos);
    const std::string file = dir.write("plain", "");
    EXPECT_NE(errorOf([&] { crplan::io::checkOutputTarget(fs::path(file) / "a.csv", "--out", true); })
                  .find("is a regular file, not a folder"),
              std::string::npos);
    EXPECT_FALSE(fs::exists(dir.file("new")));
}

TEST(OutputFile, AFullDiskIsAnErrorNamingTheReasonAndLeavesNothing)
{
    const TempDir dir;
    // A file-size limit makes write() fail with EFBIG, as a full disk fails it with ENOSPC.
    std::signal(SIGXFSZ, SIG_IGN);
    rlimit saved{};
    ::getrlimit(RLIMIT_FSIZE, &saved);
    rlimit small = saved;
    small.rlim_cur = 4096;
    ::setrlimit(RLIMIT_FSIZE, &small);
    const std::string message = errorOf(
        [&]
        {
            crplan::io::OutputFile file(dir.file("big.bin"), "-o");
            file.stream() << std::string(100000, 'x');
            file.commit();
        });
    ::setrlimit(RLIMIT_FSIZE, &saved);
    std::signal(SIGXFSZ, SIG_DFL);
    EXPECT_NE(message.find("-o " + dir.file("big.bin") + ": cannot write (File too large)"), std::string::npos)
        << message;
    EXPECT_TRUE(fs::is_empty(dir.path()));
}

TEST(OutputFile, AdoptsAFileAToolWrote)
{
    const TempDir dir;
    const std::string written = dir.write("tool-output", "by the tool");
    crplan::io::OutputFile file(dir.file("result.db"));
    file.adopt(written);
    file.commit();
    EXPECT_EQ(readFile(dir.file("result.db")), "by the tool");
    EXPECT_FALSE(fs::exists(written));
    EXPECT_TRUE(temporaryFilesIn(dir.path()).empty());
}

TEST(OutputSet, ANewFileFailingLeavesNoneOfTheOthers)
{
    const TempDir dir;
    const std::string kept = dir.write("kept.json", "old");
    EXPECT_FALSE(errorOf(
                     [&]
                     {
                         crplan::io::OutputSet set;
                         set.addBytes(kept, "new");
                         set.addBytes(dir.file("b.csv"), "b");
                         set.addBytes(dir.file("missing/c.png"), "c");
                         set.commit();
                     })
                     .empty());
    EXPECT_EQ(readFile(kept), "old");
    EXPECT_FALSE(fs::exists(dir.file("b.csv")));
    EXPECT_TRUE(temporaryFilesIn(dir.path()).empty());

    crplan::io::OutputSet set;
    set.addBytes(kept, "new");
    set.addBytes(dir.file("b.csv"), "b");
    set.commit();
    EXPECT_EQ(readFile(kept), "new");
    EXPECT_EQ(readFile(dir.file("b.csv")), "b");
}
