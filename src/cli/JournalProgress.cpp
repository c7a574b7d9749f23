#include "JournalProgress.hpp"

#include "CliSupport.hpp"

#include <ompl/base/PlannerStatus.h>

#include <nlohmann/json.hpp>

#include <sstream>

namespace crplan::cli
{
    ShardProgress journalProgress(const std::string &path)
    {
        const std::string text = readWholeFile(path);
        const std::string crash = std::to_string(int(ompl::base::PlannerStatus::CRASH));
        ShardProgress progress;
        std::istringstream lines(text.substr(0, text.rfind('\n') + 1));
        std::string line;
        std::getline(lines, line); // the header
        while (std::getline(lines, line))
        {
            const auto run = nlohmann::json::parse(line, nullptr, false);
            if (!run.is_object() || !run.contains("properties") || !run["properties"].is_object())
                continue;
            ++progress.done;
            const auto &properties = run["properties"];
            const auto status = properties.find("status ENUM");
            if (status != properties.end() && status->is_string() && status->get<std::string>() == crash)
                ++progress.crashes;
        }
        return progress;
    }
} // namespace crplan::cli
