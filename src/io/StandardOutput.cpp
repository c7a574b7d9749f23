#include "crplan/io/StandardOutput.hpp"

#include "crplan/core/Error.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>

namespace crplan::io
{
    namespace
    {
        [[noreturn]] void fail(int error)
        {
            throw InputError(std::string("cannot write standard output: ") + std::strerror(error != 0 ? error : EIO));
        }
    } // namespace

    void writeStandardOutput(std::string_view text)
    {
        errno = 0;
        // std::cout writes through stdout (synchronised with stdio): what it lost shows here too.
        // An empty view may hold a null pointer, which fwrite must not be given.
        if (!std::cout.flush() || (!text.empty() && std::fwrite(text.data(), 1, text.size(), stdout) != text.size()) ||
            std::fflush(stdout) != 0 || std::ferror(stdout))
            fail(errno);
    }

    void closeStandardOutput()
    {
        errno = 0;
        // std::cout writes through stdout (synchronised with stdio), so a loss there sets stdout's error too.
        const bool coutFailed = !std::cout.flush();
        const bool flushed = std::fflush(stdout) == 0 && !std::ferror(stdout);
        const int error = errno;
        const bool closed = std::fclose(stdout) == 0;
        if (coutFailed || !flushed || !closed)
            fail(error != 0 ? error : errno);
    }
} // namespace crplan::io
