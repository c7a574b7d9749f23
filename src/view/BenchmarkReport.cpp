#include "crplan/view/BenchmarkReport.hpp"

#include "crplan/view/detail/PageTemplate.hpp"

#include <nlohmann/json.hpp>

#include <string_view>

namespace crplan::view::detail
{
    // The report's resource files, compiled in by cmake/EmbedText.cmake (src/view/CMakeLists.txt).
    extern const std::string_view reportHtml;
    extern const std::string_view reportJs;
    extern const std::string_view chartJs;
} // namespace crplan::view::detail

namespace crplan
{
    namespace
    {
        nlohmann::json outcomeData(const PlannerOutcome &o)
        {
            nlohmann::json measures = nlohmann::json::object();
            for (const auto &[name, values] : o.measures)
                measures[name] = values;
            return {{"planner", o.planner},       {"runs", o.runs},      {"solved", o.solved}, {"crashed", o.crashed},
                    {"solveTimes", o.solveTimes}, {"measures", measures}};
        }
    } // namespace

    std::string benchmarkReport(const std::vector<PlannerOutcome> &outcomes, const std::string &title,
                                const std::vector<FamilyOutcome> &families)
    {
        namespace page = view::detail;
        nlohmann::json planners = nlohmann::json::array();
        std::size_t runs = 0;
        for (const PlannerOutcome &o : outcomes)
        {
            planners.push_back(outcomeData(o));
            runs += o.runs;
        }
        const std::string heading =
            title + ": " + std::to_string(outcomes.size()) + " planners, " + std::to_string(runs) + " runs";
        nlohmann::json familyData = nlohmann::json::array();
        for (const FamilyOutcome &f : families)
        {
            nlohmann::json rows = nlohmann::json::array();
            for (const PlannerOutcome &o : f.planners)
                rows.push_back(outcomeData(o));
            familyData.push_back({{"family", f.family}, {"problems", f.problems}, {"planners", rows}});
        }
        const std::string data = page::pageData(
            nlohmann::json{{"title", heading}, {"planners", planners}, {"families", familyData}}.dump());
        return page::assemble(page::reportHtml, {{"@CRPLAN_TITLE@", page::htmlEscaped(heading)},
                                                 {"@CRPLAN_CHART_JS@", page::chartJs},
                                                 {"@CRPLAN_REPORT_JS@", page::reportJs},
                                                 {"@CRPLAN_PAGE_DATA@", data}});
    }
} // namespace crplan
