#include "crplan/io/ExactDecimal.hpp"

#include <charconv>

namespace crplan::io
{
    void appendExactDecimal(std::string &out, double value)
    {
        // std::to_chars without a precision is the shortest round-trip form (C++17 [charconv]); 32
        // characters hold the longest (sign, 17 digits, point, exponent "e-308").
        char text[32];
        const std::to_chars_result written = std::to_chars(text, text + sizeof text, value);
        out.append(text, written.ptr);
    }

    std::string exactDecimal(double value)
    {
        std::string out;
        appendExactDecimal(out, value);
        return out;
    }
} // namespace crplan::io
