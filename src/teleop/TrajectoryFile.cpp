#include "crplan/teleop/TrajectoryFile.hpp"

#include "crplan/core/Error.hpp"
#include "crplan/core/InputBounds.hpp"
#include "crplan/io/InputFile.hpp"

#include <cmath>
#include <cstdlib>
#include <map>
#include <optional>
#include <sstream>

namespace crplan
{
    namespace
    {
        /// Agreement asked of stored end-points with forward kinematics (cm): generous for values
        /// printed to a few decimals, far below what another robot gives.
        constexpr double endpointTolerance = 1e-2;

        std::vector<std::string> cells(const std::string &line)
        {
            std::vector<std::string> out;
            std::stringstream in(line);
            for (std::string cell; std::getline(in, cell, ',');)
            {
                const auto first = cell.find_first_not_of(" \t\r");
                const auto last = cell.find_last_not_of(" \t\r");
                out.push_back(first == std::string::npos ? "" : cell.substr(first, last - first + 1));
            }
            return out;
        }

        class Columns
        {
        public:
            Columns(const std::vector<std::string> &header, std::string where)
                : where_(std::move(where))
            {
                for (std::size_t c = 0; c < header.size(); ++c)
                    index_[header[c]] = c;
            }

            bool has(const std::string &name) const { return index_.count(name) > 0; }

            std::size_t at(const std::string &name) const
            {
                const auto it = index_.find(name);
                if (it == index_.end())
                    throw InputError(where_ + ": no column " + name);
                return it->second;
            }

        private:
            std::map<std::string, std::size_t> index_;
            std::string where_;
        };

        double number(const std::vector<std::string> &row, std::size_t column, const std::string &name,
                      const std::string &where)
        {
            const std::string cell = column < row.size() ? row[column] : "";
            // strtod, not std::stod: a subnormal (which the writer may well write, io::exactDecimal)
            // reads back as itself instead of throwing out_of_range.
            char *end = nullptr;
            const double value = std::strtod(cell.c_str(), &end);
            if (cell.empty() || end != cell.c_str() + cell.size() || !std::isfinite(value))
                throw InputError(where + ", column " + name + ": " + bounds::quoted(cell) + " is not a finite number");
            return value;
        }
    } // namespace

    std::vector<Shape> readTrajectoryFile(const Robot &robot, const std::string &path)
    {
        const std::string file = "--trajectory " + path;
        return parseTrajectoryFile(robot, io::readInputFile(path, file), file);
    }

    std::vector<Shape> parseTrajectoryFile(const Robot &robot, const std::string &text, const std::string &file)
    {
        std::istringstream in(text);
        std::string line;
        if (!std::getline(in, line))
            throw InputError(file + ": is empty (expected a header line)");
        const Columns columns(cells(line), file);
        const int first = columns.has("s0") ? 0 : 1;
        const auto name = [first](const char *quantity, std::size_t section)
        { return quantity + std::to_string(section + std::size_t(first)); };
        const bool withXyz = columns.has(name("x", 0));
        std::vector<Shape> states;
        std::optional<double> lastTime;
        for (std::size_t rowNumber = 2; std::getline(in, line); ++rowNumber)
        {
            if (line.find_first_not_of(" \t\r") == std::string::npos)
                continue;
            const std::vector<std::string> row = cells(line);
            const std::string where = file + ": row " + std::to_string(rowNumber);
            const double t = number(row, columns.at("t"), "t", where);
            if (lastTime && t < *lastTime)
                throw InputError(where + ": t = " + bounds::quoted(row[columns.at("t")]) + " is before the previous row's");
            lastTime = t;
            Shape shape;
            for (std::size_t i = 0; i < robot.size(); ++i)
            {
                const auto read = [&](const char *quantity)
                { return number(row, columns.at(name(quantity, i)), name(quantity, i), where); };
                const SectionShape q{read("s"), read("kappa"), read("phi")};
                if (!(q.s > 0.0) || q.kappa < 0.0)
                    throw InputError(where + ", section " + name("", i) + ": need s > 0 and kappa >= 0");
                shape.push_back(q);
            }
            // Finite s and kappa can still bend by an overflowing angle s·kappa (kappa = 1e308).
            const Points ends = forwardKinematics(robot, shape);
            for (std::size_t i = 0; i < robot.size(); ++i)
                if (!ends[i].allFinite())
                    throw InputError(where + ", section " + name("", i) +
                                     ": the section's end-point is not finite (s times kappa overflows)");
            if (withXyz)
            {
                for (std::size_t i = 0; i < robot.size(); ++i)
                {
                    const auto read = [&](const char *quantity)
                    { return number(row, columns.at(name(quantity, i)), name(quantity, i), where); };
                    if ((Eigen::Vector3d(read("x"), read("y"), read("z")) - ends[i]).norm() > endpointTolerance)
                        throw InputError(where + ", " + name("x", i) + " … " + name("z", i) +
                                         ": not where forward kinematics of the row's shape puts it on " +
                                         robot.name() + " (a trajectory of another robot?)");
                }
            }
            states.push_back(std::move(shape));
        }
        if (states.empty())
            throw InputError(file + ": no rows after the header");
        // More sections in the file than the robot has: another robot.
        if (columns.has(name("s", robot.size())))
            throw InputError(file + ": column " + name("s", robot.size()) + " but " + robot.name() + " has " +
                             std::to_string(robot.size()) + " sections");
        return states;
    }
} // namespace crplan
