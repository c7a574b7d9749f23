#include "crplan/view/ViewerPage.hpp"

#include "crplan/view/detail/ViewerData.hpp"

#include <algorithm>
#include <stdexcept>
#include <string_view>
#include <utility>
#include <vector>

namespace crplan::view::detail
{
    // The page's resource files, compiled in by cmake/EmbedText.cmake (src/view/CMakeLists.txt).
    extern const std::string_view viewerHtml;
    extern const std::string_view viewerJs;
    extern const std::string_view threeJs;
    extern const std::string_view orbitControlsJs;
} // namespace crplan::view::detail

namespace crplan
{
    namespace
    {
        struct Fill
        {
            std::string_view marker;
            std::string_view text;
        };

        /// viewer.html with each marker (there once) replaced by its text. The markers are found in
        /// the template, never in filled-in text, which may contain anything.
        std::string assemble(std::string_view page, std::vector<Fill> fills)
        {
            std::vector<std::pair<std::size_t, Fill>> at;
            for (const Fill &f : fills)
            {
                const auto where = page.find(f.marker);
                if (where == std::string_view::npos)
                    throw std::logic_error("viewer.html has no " + std::string(f.marker));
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

        /// JSON that can stand inside a <script> element: '<' only occurs in strings there, and as
        /// \u003c it can never close the element.
        std::string scriptSafe(const std::string &json)
        {
            std::string out;
            out.reserve(json.size());
            for (const char c : json)
                out += c == '<' ? std::string("\\u003c") : std::string(1, c);
            return out;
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
    } // namespace

    std::string viewerPage(const Scene &scene, const std::vector<ViewerPath> &paths)
    {
        const std::string data = scriptSafe(view::detail::viewerData(scene, paths).dump());
        const std::string title = htmlEscaped("crplan view: " + scene.path);
        return assemble(view::detail::viewerHtml, {{"@CRPLAN_TITLE@", title},
                                                   {"@CRPLAN_THREE_JS@", view::detail::threeJs},
                                                   {"@CRPLAN_ORBIT_CONTROLS_JS@", view::detail::orbitControlsJs},
                                                   {"@CRPLAN_VIEWER_JS@", view::detail::viewerJs},
                                                   {"@CRPLAN_DATA@", data}});
    }
} // namespace crplan
