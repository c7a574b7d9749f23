#include "crplan/experiment/RunRecord.hpp"

#include "crplan/core/Error.hpp"

#include <nlohmann/json.hpp>

namespace crplan
{
    namespace
    {
        using Json = nlohmann::ordered_json;

        Json progressJson(const ompl::tools::Benchmark::RunProgressData &progress)
        {
            Json samples = Json::array();
            for (const auto &sample : progress)
                samples.push_back(sample);
            return samples;
        }
    } // namespace

    ompl::base::PlannerStatus::StatusType RunRecord::status() const
    {
        const auto found = properties.find("status ENUM");
        if (found == properties.end())
            return ompl::base::PlannerStatus::UNKNOWN;
        try
        {
            const int value = std::stoi(found->second);
            if (value >= 0 && value < ompl::base::PlannerStatus::TYPE_COUNT)
                return ompl::base::PlannerStatus::StatusType(value);
        }
        catch (const std::logic_error &)
        {
        }
        return ompl::base::PlannerStatus::UNKNOWN;
    }

    std::string toJsonLine(const RunRecord &record)
    {
        const Json line = {{"planner", record.planner},
                           {"run", record.run},
                           {"wall_time", record.wallTime},
                           {"properties", record.properties},
                           {"progress", progressJson(record.progress)},
                           {"planner_parameters", record.plannerParameters}};
        return line.dump(); // escapes line breaks inside strings: one line
    }

    RunRecord parseRunRecord(const std::string &line, const std::string &where)
    {
        try
        {
            const Json json = Json::parse(line);
            RunRecord record;
            record.planner = json.at("planner").get<std::string>();
            record.run = json.at("run").get<unsigned>();
            record.wallTime = json.at("wall_time").get<double>();
            record.properties = json.at("properties").get<ompl::tools::Benchmark::RunProperties>();
            for (const Json &sample : json.at("progress"))
                record.progress.push_back(sample.get<std::map<std::string, std::string>>());
            record.plannerParameters = json.at("planner_parameters").get<std::map<std::string, std::string>>();
            return record;
        }
        catch (const nlohmann::json::exception &e)
        {
            throw InputError(where + ": not a run record (" + e.what() + ")");
        }
    }
} // namespace crplan
