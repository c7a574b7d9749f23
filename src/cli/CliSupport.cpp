#include "CliSupport.hpp"

#include "crplan/core/Error.hpp"
#include "crplan/io/StandardOutput.hpp"

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>

namespace crplan::cli
{
    std::vector<Eigen::Vector3d> parseRows(const std::string &text, const std::string &option)
    {
        std::vector<Eigen::Vector3d> rows;
        std::stringstream all(text);
        std::string row;
        while (std::getline(all, row, ';'))
        {
            if (row.find_first_not_of(" \t\n") == std::string::npos)
                continue;
            std::istringstream in(row);
            std::vector<double> values;
            std::string token;
            while (in >> token)
            {
                std::size_t used = 0;
                double v = 0.0;
                try
                {
                    v = std::stod(token, &used);
                }
                catch (const std::exception &)
                {
                    used = 0;
                }
                if (used != token.size() || !std::isfinite(v))
                    throw InputError(option + ": '" + token + "' in row " + std::to_string(rows.size() + 1) +
                                     " is not a finite number");
                values.push_back(v);
            }
            if (values.size() != 3)
                throw InputError(option + ": row " + std::to_string(rows.size() + 1) + " '" + row + "' has " +
                                 std::to_string(values.size()) + " numbers, expected 3");
            rows.emplace_back(values[0], values[1], values[2]);
        }
        if (rows.empty())
            throw InputError(option + ": no rows given (expected \"a b c; a b c; ...\")");
        return rows;
    }

    Shape toShape(const std::vector<Eigen::Vector3d> &rows, const std::string &option)
    {
        Shape shape;
        for (const auto &r : rows)
        {
            const std::string row = option + ": row " + std::to_string(shape.size() + 1);
            if (!(r[0] > 0.0))
                throw InputError(row + ": s must be > 0");
            if (r[1] < 0.0)
                throw InputError(row + ": kappa must be >= 0 (bend the other way with phi + pi)");
            shape.push_back({r[0], r[1], r[2]});
        }
        return shape;
    }

    Points finiteEndpoints(const Robot &robot, const Shape &shape, const std::string &option)
    {
        const Points endpoints = forwardKinematics(robot, shape);
        for (std::size_t i = 0; i < endpoints.size(); ++i)
            if (!endpoints[i].allFinite())
                throw InputError(option + ": row " + std::to_string(i + 1) +
                                 ": the section's end-point is not finite (s times kappa, or the coordinates, "
                                 "overflow)");
        return endpoints;
    }

    nlohmann::ordered_json sectionsJson(const Robot &robot, const Shape &shape, const Points &endpoints)
    {
        nlohmann::ordered_json sections = nlohmann::ordered_json::array();
        const auto reports = limitReport(robot, shape);
        for (std::size_t i = 0; i < robot.size(); ++i)
        {
            const auto &r = reports[i];
            sections.push_back({{"s", shape[i].s},
                                {"kappa", shape[i].kappa},
                                {"phi", shape[i].phi},
                                {"endpoint", {endpoints[i].x(), endpoints[i].y(), endpoints[i].z()}},
                                {"actuator_lengths", r.actuatorLengths},
                                {"kappa_max", r.kappaMax},
                                {"within_limits", r.within},
                                {"limits", r.describe()}});
        }
        return {{"sections", sections}};
    }

    std::string sectionsTable(const Robot &robot, const Shape &shape, const Points &endpoints)
    {
        std::ostringstream out;
        out << robot.name() << "\n" << std::fixed << std::setprecision(4);
        out << "sec        s      kappa        phi   endpoint (x, y, z)                actuator lengths"
               "              kappa_max  limits\n";
        const auto reports = limitReport(robot, shape);
        for (std::size_t i = 0; i < robot.size(); ++i)
        {
            const auto &r = reports[i];
            out << std::setw(3) << i + 1 << std::setw(9) << shape[i].s << std::setw(11) << shape[i].kappa
                << std::setw(11) << shape[i].phi << "   (" << std::setw(8) << endpoints[i].x() << ", "
                << std::setw(8) << endpoints[i].y() << ", " << std::setw(8) << endpoints[i].z() << ")  ";
            for (double l : r.actuatorLengths)
                out << std::setw(8) << l << " ";
            out << std::setw(10) << r.kappaMax << "  " << r.describe() << "\n";
        }
        return out.str();
    }

    std::string report(bool asJson, const nlohmann::ordered_json &json, const std::string &text)
    {
        return asJson ? json.dump(2) + "\n" : text;
    }

    void emit(bool asJson, const nlohmann::ordered_json &json, const std::string &text)
    {
        io::writeStandardOutput(report(asJson, json, text));
    }

    void checkViewerOutput(const std::string &file, const std::string &option)
    {
        const std::string extension = std::filesystem::path(file).extension().string();
        if (extension != ".html" && extension != ".htm")
            throw InputError(option + " " + file + ": expected a .html file");
    }

    std::map<std::string, std::string> parseSettings(const std::vector<std::string> &items)
    {
        std::map<std::string, std::string> out;
        for (const auto &item : items)
        {
            const auto eq = item.find('=');
            if (eq == std::string::npos || eq == 0 || eq + 1 == item.size())
                throw InputError("--set '" + item + "': expected key=value");
            const std::string key = item.substr(0, eq);
            if (!out.emplace(key, item.substr(eq + 1)).second)
                throw InputError("--set " + key + " is given twice ('" + key + "=" + out[key] + "' and '" +
                                 item + "'): give each parameter once");
        }
        return out;
    }
}  // namespace crplan::cli
