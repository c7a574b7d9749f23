#include "crplan/experiment/PathFile.hpp"

#include "crplan/core/Error.hpp"
#include "crplan/core/InputBounds.hpp"
#include "crplan/io/InputFile.hpp"

#include <nlohmann/json.hpp>

#include <cmath>

namespace crplan
{
    namespace
    {
        /// Agreement asked of a stored end-point with forward kinematics of the stored shape (cm);
        /// the writer prints doubles exactly, so only a different robot exceeds it.
        constexpr double endpointTolerance = 1e-6;

        Eigen::Vector3d row(const nlohmann::json &value, const std::string &where)
        {
            if (!value.is_array() || value.size() != 3)
                throw InputError(where + ": expected an array of 3 numbers");
            Eigen::Vector3d out;
            for (int i = 0; i < 3; ++i)
            {
                const auto &v = value[std::size_t(i)];
                if (!v.is_number() || !std::isfinite(v.get<double>()))
                    throw InputError(where + "[" + std::to_string(i) + "]: " + bounds::quoted(v.dump()) +
                                     " is not a finite number");
                out[i] = v.get<double>();
            }
            return out;
        }

        const nlohmann::json &rows(const nlohmann::json &state, const char *key, const Robot &robot,
                                   const std::string &where)
        {
            const auto &value = state.at(key);
            if (!value.is_array())
                throw InputError(where + ": expected an array");
            robot.expectOnePerSection(value.size(), where);
            return value;
        }

        Shape readState(const Robot &robot, const nlohmann::json &state, const std::string &where)
        {
            if (!state.is_object() || !state.contains("skp"))
                throw InputError(where + ": expected an object with \"skp\"");
            const auto &skp = rows(state, "skp", robot, where + ".skp");
            Shape shape;
            for (std::size_t j = 0; j < skp.size(); ++j)
            {
                const std::string entry = where + ".skp[" + std::to_string(j) + "]";
                const Eigen::Vector3d v = row(skp[j], entry);
                if (!(v[0] > 0.0) || v[1] < 0.0)
                    throw InputError(entry + ": need s > 0 and kappa >= 0");
                shape.push_back({v[0], v[1], v[2]});
            }
            // Finite s and kappa can still bend by an overflowing angle s·kappa (kappa = 1e308).
            const Points ends = forwardKinematics(robot, shape);
            for (std::size_t j = 0; j < ends.size(); ++j)
                if (!ends[j].allFinite())
                    throw InputError(where + ".skp[" + std::to_string(j) +
                                     "]: the section's end-point is not finite (s times kappa overflows)");
            if (state.contains("xyz"))
            {
                const auto &xyz = rows(state, "xyz", robot, where + ".xyz");
                for (std::size_t j = 0; j < xyz.size(); ++j)
                {
                    const std::string entry = where + ".xyz[" + std::to_string(j) + "]";
                    if ((row(xyz[j], entry) - ends[j]).norm() > endpointTolerance)
                        throw InputError(entry + ": not where forward kinematics of the skp row puts it on " +
                                         robot.name() + " (a path for another robot?)");
                }
            }
            return shape;
        }

        nlohmann::json parsedJson(const std::string &text, const std::string &name)
        {
            try
            {
                return nlohmann::json::parse(text);
            }
            catch (const nlohmann::json::exception &e)
            {
                throw InputError(name + ": not valid JSON (" + e.what() + ")");
            }
        }

        std::vector<Shape> statesOf(const Robot &robot, const nlohmann::json &root, const std::string &name)
        {
            if (!root.is_object() || !root.contains("states") || !root["states"].is_array() || root["states"].empty())
                throw InputError(name + ": expected {\"states\": [...]} with at least one state");
            std::vector<Shape> states;
            for (std::size_t i = 0; i < root["states"].size(); ++i)
                states.push_back(readState(robot, root["states"][i], name + ": states[" + std::to_string(i) + "]"));
            return states;
        }

        std::optional<ShapeInterpolation> interpolationOf(const nlohmann::json &root, const std::string &name)
        {
            if (!root.is_object() || !root.contains("interpolation"))
                return std::nullopt;
            const nlohmann::json &value = root["interpolation"];
            if (!value.is_string())
                throw InputError(name + ": interpolation: expected \"actuator\" or \"bending\", got " +
                                 bounds::quoted(value.dump()));
            return parseShapeInterpolation(value.get<std::string>(), name + ": interpolation");
        }

        nlohmann::ordered_json rowsJson(const std::vector<Eigen::Vector3d> &values)
        {
            nlohmann::ordered_json out = nlohmann::ordered_json::array();
            for (const auto &v : values)
                out.push_back({v.x(), v.y(), v.z()});
            return out;
        }
    } // namespace

    std::vector<Shape> readPathFile(const Robot &robot, const std::string &path)
    {
        const std::string name = "--path " + path;
        return parsePathFile(robot, io::readInputFile(path, name), name);
    }

    std::vector<Shape> parsePathFile(const Robot &robot, const std::string &text, const std::string &name)
    {
        return statesOf(robot, parsedJson(text, name), name);
    }

    std::optional<ShapeInterpolation> readPathInterpolation(const std::string &path)
    {
        const std::string name = "--path " + path;
        return interpolationOf(parsedJson(io::readInputFile(path, name), name), name);
    }

    PathFileContents readPathFileContents(const Robot &robot, const std::string &path, const std::string &name)
    {
        const nlohmann::json root = parsedJson(io::readInputFile(path, name), name);
        return {statesOf(robot, root, name), interpolationOf(root, name)};
    }

    std::string pathFileText(const Robot &robot, const std::vector<Shape> &path, ShapeInterpolation interpolation)
    {
        nlohmann::ordered_json states = nlohmann::ordered_json::array();
        for (const Shape &shape : path)
        {
            std::vector<Eigen::Vector3d> skp;
            for (const auto &s : shape)
                skp.emplace_back(s.s, s.kappa, s.phi);
            states.push_back({{"skp", rowsJson(skp)}, {"xyz", rowsJson(forwardKinematics(robot, shape))}});
        }
        const nlohmann::ordered_json file = {{"interpolation", toString(interpolation)}, {"states", states}};
        return file.dump(1) + "\n";
    }
} // namespace crplan
