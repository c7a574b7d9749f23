#include "crplan/core/InputBounds.hpp"

#include <cstdio>

namespace crplan::bounds
{
    std::string quoted(std::string_view text)
    {
        const bool cut = text.size() > quotedCharacters;
        std::size_t end = cut ? quotedCharacters : text.size();
        // Not inside a UTF-8 character: back to its first byte.
        while (cut && end > 0 && (static_cast<unsigned char>(text[end]) & 0xc0) == 0x80)
            --end;
        std::string out = "'";
        for (const char c : text.substr(0, end))
        {
            const auto byte = static_cast<unsigned char>(c);
            if (byte < 0x20 || byte == 0x7f)
            {
                char escaped[5];
                std::snprintf(escaped, sizeof escaped, "\\x%02x", byte);
                out += escaped;
            }
            else
                out += c;
        }
        return out + (cut ? "…'" : "'");
    }
} // namespace crplan::bounds
