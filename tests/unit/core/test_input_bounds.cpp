// bounds::quoted (core/InputBounds): an input's text in a message, cut to its start and on one line.
#include "crplan/core/InputBounds.hpp"

#include <gtest/gtest.h>

#include <string>

namespace crplan
{
    namespace
    {
        TEST(InputBounds, QuotedTextIsCutToItsStartOnOneReadableLine)
        {
            EXPECT_EQ(bounds::quoted("abc"), "'abc'");
            EXPECT_EQ(bounds::quoted(""), "''");
            EXPECT_EQ(bounds::quoted(std::string("5\0x\ty\n", 6)), "'5\\x00x\\x09y\\x0a'");
            const std::string exact(bounds::quotedCharacters, 'x');
            EXPECT_EQ(bounds::quoted(exact), "'" + exact + "'");
            const std::string quoted = bounds::quoted(std::string(10'000'000, 'y'));
            EXPECT_EQ(quoted, "'" + std::string(bounds::quotedCharacters, 'y') + "…'");
            // A UTF-8 character across the cut is left out whole, never halved.
            const std::string accents = std::string(bounds::quotedCharacters - 1, 'z') + "é and more";
            EXPECT_EQ(bounds::quoted(accents), "'" + std::string(bounds::quotedCharacters - 1, 'z') + "…'");
        }
    } // namespace
} // namespace crplan
