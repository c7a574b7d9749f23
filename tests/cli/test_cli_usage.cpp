// The `crplan` command line itself: a word that is no subcommand is named (issue #18 row 20).
#include "CliRunner.hpp"

#include <gtest/gtest.h>

using crplan::test::runCrplan;

TEST(CliUsage, AnUnknownSubcommandOrOptionIsNamedWithTheKnownOnes)
{
    const auto word = runCrplan({"frobnicate"});
    EXPECT_EQ(word.exitCode, 2) << word.describe();
    EXPECT_NE(word.err.find("unknown subcommand 'frobnicate'"), std::string::npos) << word.err;
    EXPECT_NE(word.err.find("plan, planners"), std::string::npos) << word.err;
    const auto option = runCrplan({"--frobnicate"});
    EXPECT_EQ(option.exitCode, 2) << option.describe();
    EXPECT_NE(option.err.find("unknown option '--frobnicate'"), std::string::npos) << option.err;
    // Nothing at all: CLI11's own message.
    const auto nothing = runCrplan({});
    EXPECT_EQ(nothing.exitCode, 2) << nothing.describe();
    EXPECT_NE(nothing.err.find("A subcommand is required"), std::string::npos) << nothing.err;
}
