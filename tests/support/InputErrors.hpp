#pragma once
// Checks of InputError messages (bad files, settings and arguments name what is wrong).
#include "crplan/core/Error.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <initializer_list>
#include <string>

namespace crplan::test
{
    /// Runs `load` and expects an InputError whose message contains every one of `parts`.
    inline void expectInputError(const std::function<void()> &load, std::initializer_list<std::string> parts)
    {
        try
        {
            load();
            ADD_FAILURE() << "no InputError thrown";
        }
        catch (const InputError &e)
        {
            const std::string message = e.what();
            for (const std::string &part : parts)
                EXPECT_NE(message.find(part), std::string::npos) << "'" << part << "' missing in: " << message;
        }
    }
} // namespace crplan::test
