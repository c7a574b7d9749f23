#include "crplan/experiment/RunRecord.hpp"

#include "crplan/core/Error.hpp"

#include <nlohmann/json.hpp>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>

namespace crplan
{
    namespace
    {
        using Json = nlohmann::ordered_json;

        /// Text the log's line format carries unchanged: ompl_benchmark_statistics splits runs at
        /// line breaks and values at "; ".
        bool fitsOneLogField(const std::string &text)
        {
            return text.find_first_of(";\n\r") == std::string::npos;
        }

        bool isInteger(const std::string &value)
        {
            long long parsed = 0;
            const char *end = value.data() + value.size();
            const auto [at, error] = std::from_chars(value.data(), end, parsed);
            return error == std::errc() && at == end;
        }

        bool isReal(const std::string &value)
        {
            if (value == "nan" || value == "inf" || value == "-inf")
                return true;
            char *end = nullptr;
            std::strtod(value.c_str(), &end);
            return !value.empty() && !std::isspace(static_cast<unsigned char>(value[0])) &&
                   end == value.c_str() + value.size();
        }

        /// "name TYPE": a name the tool can make a database column of (letters, digits, spaces and
        /// underscores, starting with a letter) and one of OMPL's property types.
        std::string propertyType(const std::string &key)
        {
            const std::size_t space = key.rfind(' ');
            if (space == std::string::npos || space == 0 || !std::isalpha(static_cast<unsigned char>(key[0])))
                return {};
            for (std::size_t i = 0; i < space; ++i)
                if (!std::isalnum(static_cast<unsigned char>(key[i])) && key[i] != ' ' && key[i] != '_')
                    return {};
            return key.substr(space + 1);
        }

        /// Why property `key` = `value` cannot be in OMPL's log, or empty when it can.
        std::string propertyProblem(const std::string &key, const std::string &value)
        {
            // OMPL's planners also write DOUBLE (BIT*'s "best cost DOUBLE"), a problem set TEXT
            // (docs/problems.md); the statistics tool stores either as its column's type.
            const std::string type = propertyType(key) == "DOUBLE" ? "REAL" : propertyType(key);
            if (type != "REAL" && type != "INTEGER" && type != "BOOLEAN" && type != "ENUM" && type != "TEXT")
                return "is not \"name TYPE\" with TYPE one of REAL, DOUBLE, INTEGER, BOOLEAN, ENUM, TEXT";
            if (value.empty())
                return {}; // the tool stores it as NULL
            if (!fitsOneLogField(value))
                return "holds a ';' or a line break";
            if (type == "REAL" && !isReal(value))
                return "is not a number";
            if ((type == "INTEGER" || type == "ENUM") && !isInteger(value))
                return "is not an integer";
            if (type == "BOOLEAN" && value != "0" && value != "1")
                return "is not 0 or 1";
            if (key == "status ENUM" && (std::stoll(value) < 0 || std::stoll(value) >= ompl::base::PlannerStatus::TYPE_COUNT))
                return "is not one of OMPL's " + std::to_string(int(ompl::base::PlannerStatus::TYPE_COUNT)) +
                       " planner statuses";
            return {};
        }

        /// InputError naming `where` and the field unless `record` can be a run of OMPL's log.
        void checkRecord(const RunRecord &record, const std::string &where)
        {
            const auto fail = [&](const std::string &field, const std::string &problem)
            { throw InputError(where + ": " + field + " " + problem); };
            if (!std::isfinite(record.wallTime) || record.wallTime < 0.0)
                fail("wall_time", "is not a finite number of seconds >= 0");
            for (const char *required : {"time REAL", "status ENUM", "solved BOOLEAN"})
            {
                const auto found = record.properties.find(required);
                if (found == record.properties.end() || found->second.empty())
                    fail(std::string("properties[\"") + required + "\"]", "is missing");
            }
            // The one property crplan reads as a number itself (progress, the outcome summary).
            const std::string &time = record.properties.at("time REAL");
            const double seconds = isReal(time) ? std::strtod(time.c_str(), nullptr) : -1.0;
            if (!std::isfinite(seconds) || seconds < 0.0)
                fail("properties[\"time REAL\"] = " + Json(time).dump(), "is not a finite number of seconds >= 0");
            for (const auto &[key, value] : record.properties)
                if (const std::string problem = propertyProblem(key, value); !problem.empty())
                    fail("properties[" + Json(key).dump() + "] = " + Json(value).dump(), problem);
            for (const auto &[key, value] : record.plannerParameters)
                if (key.empty() || key.find_first_of("\n\r") != std::string::npos ||
                    value.find_first_of("\n\r") != std::string::npos)
                    fail("planner_parameters[" + Json(key).dump() + "]", "is empty or holds a line break");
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
                           {"planner_parameters", record.plannerParameters}};
        return line.dump(); // escapes line breaks inside strings: one line
    }

    RunRecord parseRunRecord(const std::string &line, const std::string &where)
    {
        RunRecord record;
        try
        {
            const Json json = Json::parse(line);
            record.planner = json.at("planner").get<std::string>();
            // get<unsigned>() would wrap -1 and 2^40 silently.
            const Json &run = json.at("run");
            if (!run.is_number_unsigned() || run.get<std::uint64_t>() > std::numeric_limits<unsigned>::max())
                throw InputError(where + ": run " + run.dump() + " is not a run index");
            record.run = run.get<unsigned>();
            record.wallTime = json.at("wall_time").get<double>();
            record.properties = json.at("properties").get<ompl::tools::Benchmark::RunProperties>();
            record.plannerParameters = json.at("planner_parameters").get<std::map<std::string, std::string>>();
        }
        catch (const nlohmann::json::exception &e)
        {
            throw InputError(where + ": not a run record (" + e.what() + ")");
        }
        checkRecord(record, where);
        return record;
    }
} // namespace crplan
