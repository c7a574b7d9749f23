#pragma once
// Path files as `crplan plan --out` writes them, made in tests from shapes.
#include "crplan/core/Kinematics.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace crplan::test
{
    /// {"states": [{"skp": …}, …]}, with each state's "xyz" end-points on `withXyzOf` when given.
    inline std::string pathJson(const std::vector<Shape> &states, const Robot *withXyzOf = nullptr)
    {
        nlohmann::json list = nlohmann::json::array();
        for (const auto &shape : states)
        {
            nlohmann::json skp = nlohmann::json::array();
            for (const auto &s : shape)
                skp.push_back({s.s, s.kappa, s.phi});
            nlohmann::json state = {{"skp", skp}};
            if (withXyzOf)
            {
                nlohmann::json xyz = nlohmann::json::array();
                for (const auto &p : forwardKinematics(*withXyzOf, shape))
                    xyz.push_back({p.x(), p.y(), p.z()});
                state["xyz"] = xyz;
            }
            list.push_back(state);
        }
        return nlohmann::json{{"states", list}}.dump();
    }
} // namespace crplan::test
