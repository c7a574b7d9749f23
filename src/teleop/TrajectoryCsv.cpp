#include "crplan/teleop/TrajectoryCsv.hpp"

#include "crplan/core/JonesLimits.hpp"
#include "crplan/io/ExactDecimal.hpp"

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <sstream>
#include <vector>

namespace crplan
{
    namespace
    {
        std::vector<std::string> fields(const std::string &line)
        {
            std::vector<std::string> out;
            std::stringstream in(line.substr(0, line.find('\n')));
            for (std::string field; std::getline(in, field, ',');)
                out.push_back(field);
            return out;
        }

        /// Every number exactly (io::exactDecimal): a row re-reads as the very sample that was
        /// checked, so a κ clamped onto κ_max stays within the limits (docs/trajectories.md §1).
        void append(std::string &out, double value)
        {
            out += ',';
            io::appendExactDecimal(out, value);
        }
    } // namespace

    std::string TrajectoryCsv::header() const
    {
        std::string out = "t";
        for (std::size_t i = 1; i <= robot_.size(); ++i)
        {
            const std::string n = std::to_string(i);
            for (const char *column : {"s", "kappa", "phi", "x", "y", "z"})
                out += "," + std::string(column) + n;
            for (int j = 1; j <= 3; ++j)
                out += ",l" + n + "_" + std::to_string(j);
        }
        return out + ",within_limits,clearance,mode,active,clamped,refused\n";
    }

    std::string TrajectoryCsv::row(double t, const Shape &shape, const SampleStatus &status) const
    {
        std::string out = io::exactDecimal(t);
        const Points ends = forwardKinematics(robot_, shape);
        for (std::size_t i = 0; i < robot_.size(); ++i)
        {
            for (const double value : {shape[i].s, shape[i].kappa, shape[i].phi, ends[i].x(), ends[i].y(), ends[i].z()})
                append(out, value);
            for (const double length : JonesLimits(robot_.section(i)).actuatorLengths(shape[i]))
                append(out, length);
        }
        out += withinLimits(robot_, shape.data()) ? ",1" : ",0";
        append(out, status.clearance);
        out +=
            "," + status.mode + "," + status.active + (status.clamped ? ",1" : ",0") + (status.refused ? ",1" : ",0");
        return out + "\n";
    }

    std::string TrajectoryCsv::jsonLine(double t, const Shape &shape, const SampleStatus &status) const
    {
        const std::vector<std::string> names = fields(header()), values = fields(row(t, shape, status));
        nlohmann::ordered_json line;
        for (std::size_t c = 0; c < names.size(); ++c)
        {
            if (names[c] == "mode" || names[c] == "active")
                line[names[c]] = values[c];
            else
                // strtod, not std::stod: a subnormal reads back rather than throwing. A clearance of inf
                // (no obstacle) is null: JSON has none.
                line[names[c]] = std::strtod(values[c].c_str(), nullptr);
        }
        return line.dump() + "\n";
    }

    std::string sectionRange(std::size_t first, std::size_t count)
    {
        return std::to_string(first + 1) + "-" + std::to_string(first + count);
    }
} // namespace crplan
