#include "crplan/cluster/JournalProgress.hpp"

#include "crplan/core/Error.hpp"
#include "crplan/experiment/RunRecord.hpp"
#include "crplan/io/InputFile.hpp"

#include <sstream>

namespace crplan
{
    ShardProgress journalProgress(const std::string &path)
    {
        const std::string text = io::readWholeFile(path);
        ShardProgress progress;
        std::istringstream lines(text.substr(0, text.rfind('\n') + 1));
        std::string line;
        std::getline(lines, line); // the header
        while (std::getline(lines, line))
            try
            {
                const RunRecord record = parseRunRecord(line, path);
                ++progress.done;
                progress.crashes += record.status() == ompl::base::PlannerStatus::CRASH;
            }
            catch (const InputError &)
            {
                // not a run: counted by nobody (the merge reports a malformed journal)
            }
        return progress;
    }
} // namespace crplan
