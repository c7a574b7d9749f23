#include "crplan/view/ViewerPage.hpp"

#include "crplan/view/detail/PageTemplate.hpp"
#include "crplan/view/detail/ViewerData.hpp"

#include <string_view>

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
    std::string viewerPage(const Scene &scene, const std::vector<ViewerPath> &paths)
    {
        namespace page = view::detail;
        const std::string data = page::pageData(page::viewerData(scene, paths).dump());
        const std::string title = page::htmlEscaped("crplan view: " + scene.path);
        return page::assemble(page::viewerHtml, {{"@CRPLAN_TITLE@", title},
                                                 {"@CRPLAN_THREE_JS@", page::threeJs},
                                                 {"@CRPLAN_ORBIT_CONTROLS_JS@", page::orbitControlsJs},
                                                 {"@CRPLAN_VIEWER_JS@", page::viewerJs},
                                                 {"@CRPLAN_PAGE_DATA@", data}});
    }
} // namespace crplan
