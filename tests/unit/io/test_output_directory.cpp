// OutputDirectory: checked at once, made on create(), and on failure removed only as far as it
// was made and is still empty.
#include "Files.hpp"

#include "crplan/core/Error.hpp"
#include "crplan/io/OutputDirectory.hpp"

#include <gtest/gtest.h>

namespace fs = std::filesystem;
using crplan::test::TempDir;

TEST(OutputDirectory, IsCheckedBeforeItIsMade)
{
    const TempDir dir;
    const std::string file = dir.write("file", "");
    EXPECT_THROW(crplan::io::OutputDirectory(file, "--out"), crplan::InputError);
    EXPECT_THROW(crplan::io::OutputDirectory(fs::path(file) / "sub", "--out"), crplan::InputError);
    crplan::io::OutputDirectory later(dir.path() / "a" / "b", "--out");
    EXPECT_FALSE(fs::exists(dir.file("a")));
}

TEST(OutputDirectory, AFailedCommandRemovesOnlyWhatItMade)
{
    const TempDir dir;
    {
        crplan::io::OutputDirectory out(dir.path() / "a" / "b", "--out");
        out.create();
        EXPECT_TRUE(fs::is_directory(dir.file("a/b")));
    }
    EXPECT_FALSE(fs::exists(dir.file("a")));

    fs::create_directory(dir.file("mine"));
    {
        crplan::io::OutputDirectory out(dir.path() / "mine" / "new", "--out");
        out.create();
        dir.write("mine/new/journal", "kept for --resume");
    }
    EXPECT_TRUE(fs::exists(dir.file("mine/new/journal"))); // not empty: stays
    {
        crplan::io::OutputDirectory out(dir.path() / "mine" / "other", "--out");
        out.create();
    }
    EXPECT_FALSE(fs::exists(dir.file("mine/other")));
    EXPECT_TRUE(fs::is_directory(dir.file("mine")));
}

TEST(OutputDirectory, KeptAfterSuccess)
{
    const TempDir dir;
    {
        crplan::io::OutputDirectory out(dir.path() / "a", "--out");
        out.create();
        out.keep();
    }
    EXPECT_TRUE(fs::is_directory(dir.file("a")));
}
