// A benchmark's run journal (`--resume`, `--merge`) through the production reader, readJournal on a
// scratch file, for a benchmark "fuzz" of planners RRT and PRM, runs 2 … 5 (the seeds' header). An
// accepted journal must hold only what the header allows: those planners and runs, each once, with
// the properties the statistics tool needs.
#include "FuzzInput.hpp"

#include "crplan/experiment/RunJournal.hpp"

#include <cmath>
#include <cstdlib>
#include <set>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    static const crplan::fuzz::ScratchFile file(".journal");
    static const crplan::JournalPlan plan{"fuzz", {"RRT", "PRM"}, 2, 4};
    crplan::JournalContents contents;
    if (!crplan::fuzz::accepts([&] { contents = crplan::readJournal(file.write(data, size), plan); }))
        return 0;
    std::set<std::pair<std::string, unsigned>> seen;
    for (const crplan::RunRecord &record : contents.records)
    {
        const bool known = record.planner == "RRT" || record.planner == "PRM";
        const bool inRange = record.run >= 2 && record.run < 6;
        const bool once = seen.emplace(record.planner, record.run).second;
        const double time = std::strtod(record.properties.at("time REAL").c_str(), nullptr);
        if (!known || !inRange || !once || !std::isfinite(time) || time < 0.0 || !std::isfinite(record.wallTime) ||
            int(record.status()) != std::atoi(record.properties.at("status ENUM").c_str()))
            std::abort(); // accepted what the header does not allow
        for (const auto &[key, value] : record.properties)
            if (value.find_first_of(";\n\r") != std::string::npos)
                std::abort(); // would break OMPL's log
    }
    return 0;
}
