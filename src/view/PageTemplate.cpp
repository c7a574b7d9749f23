#include "crplan/view/detail/PageTemplate.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace crplan::view::detail
{
    std::string assemble(std::string_view page, const std::vector<Fill> &fills)
    {
        std::vector<std::pair<std::size_t, Fill>> at;
        for (const Fill &f : fills)
        {
            const auto where = page.find(f.marker);
            if (where == std::string_view::npos)
                throw std::logic_error("page template has no " + std::string(f.marker));
            at.emplace_back(where, f);
        }
        std::sort(at.begin(), at.end(), [](const auto &x, const auto &y) { return x.first < y.first; });
        std::string out;
        std::size_t copied = 0;
        for (const auto &[where, f] : at)
        {
            out.append(page.substr(copied, where - copied)).append(f.text);
            copied = where + f.marker.size();
        }
        return out.append(page.substr(copied));
    }

    std::string scriptSafe(const std::string &json)
    {
        std::string out;
        out.reserve(json.size());
        for (const char c : json)
            out += c == '<' ? std::string("\\u003c") : std::string(1, c);
        return out;
    }

    std::string pageData(const std::string &json)
    {
        // The error collector comes first, before anything else runs.
        return "<script>\n"
               "  window.addEventListener('error', function (e) {\n"
               "    document.getElementById('crplan-errors').textContent += 'error: ' + e.message + '\\n';\n"
               "  });\n"
               "</script>\n"
               "<script type=\"application/json\" id=\"crplan-data\">" +
               scriptSafe(json) + "</script>";
    }

    std::string htmlEscaped(const std::string &text)
    {
        std::string out;
        for (const char c : text)
        {
            switch (c)
            {
            case '<':
                out += "&lt;";
                break;
            case '>':
                out += "&gt;";
                break;
            case '&':
                out += "&amp;";
                break;
            case '"':
                out += "&quot;";
                break;
            default:
                out += c;
            }
        }
        return out;
    }
} // namespace crplan::view::detail
