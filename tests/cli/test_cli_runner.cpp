// The CLI tests' runner (support/CliRunner.hpp over src/cli/Subprocess.hpp): exit codes, both
// streams apart, stdin, signals, and programs that cannot be started.
#include "CliRunner.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace crplan
{
    TEST(CliRunner, CapturesExitCodeAndBothStreams)
    {
        const test::CliResult r = test::runCommand({"sh", "-c", "echo out; echo err >&2; exit 3"});
        EXPECT_EQ(r.exitCode, 3);
        EXPECT_FALSE(r.signaled);
        EXPECT_EQ(r.out, "out\n");
        EXPECT_EQ(r.err, "err\n");

        const test::CliResult echoed = test::runCommand({"cat"}, "fed on stdin");
        EXPECT_EQ(echoed.exitCode, 0);
        EXPECT_EQ(echoed.out, "fed on stdin");

        const test::CliResult killed = test::runCommand({"sh", "-c", "kill -TERM $$"});
        EXPECT_TRUE(killed.signaled);
        EXPECT_EQ(killed.exitCode, 128 + 15);

        EXPECT_THROW(test::runCommand({"/nonexistent/program"}), std::runtime_error);
    }
} // namespace crplan
