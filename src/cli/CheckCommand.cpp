// `crplan check SCENE (--xyz | --skp)`: is one configuration valid in a scene — within the Jones
// limits (docs/jones-limits.md) and clear of the obstacles by more than the scene's safety margin
// (docs/kinematics.md §3, docs/potentials.md §4) — and by how much.
#include "CliSupport.hpp"
#include "Commands.hpp"

#include "crplan/collision/CollisionWorld.hpp"
#include "crplan/core/Error.hpp"
#include "crplan/scene/SceneLoader.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <memory>
#include <sstream>

namespace crplan::cli
{
    namespace
    {
        struct CheckOptions
        {
            std::string scene;
            std::string xyz;
            std::string skp;
            bool json{false};
        };

        Shape configuration(const CheckOptions &o, const Robot &robot)
        {
            const char *option = o.xyz.empty() ? "--skp" : "--xyz";
            const auto rows = parseRows(o.xyz.empty() ? o.skp : o.xyz, option);
            if (rows.size() != robot.size())
                throw InputError(std::string(option) + ": " + std::to_string(rows.size()) +
                                 " rows given, the robot of '" + o.scene + "' has " + std::to_string(robot.size()) +
                                 " sections");
            if (!o.xyz.empty())
                return inverseKinematics(robot, rows);
            const Shape shape = toShape(rows, "--skp");
            finiteEndpoints(robot, shape, "--skp");
            return shape;
        }

        void run(const CheckOptions &o)
        {
            const Scene scene = loadScene(o.scene);
            const Shape shape = configuration(o, scene.robot);
            const auto limits = limitReport(scene.robot, shape);
            const bool within = std::all_of(limits.begin(), limits.end(), [](const auto &r) { return r.within; });
            const CollisionWorld world(scene);
            const bool collision = world.inCollision(shape.data());
            const double clearance = world.clearance(shape.data());

            nlohmann::ordered_json sections = nlohmann::ordered_json::array();
            std::ostringstream text;
            // "collision" is CollisionWorld's: contact, or a clearance within the scene's safety margin.
            text << std::fixed << std::setprecision(4) << (within && !collision ? "valid" : "invalid")
                 << "\nwithin limits: " << (within ? "yes" : "no") << "\ncollision: " << (collision ? "yes" : "no")
                 << "\nclearance: " << clearance << "\nsafety margin: " << world.safetyMargin() << "\n";
            for (std::size_t i = 0; i < limits.size(); ++i)
            {
                sections.push_back({{"within_limits", limits[i].within}, {"kappa_max", limits[i].kappaMax}});
                text << "section " << i + 1 << ": kappa_max " << limits[i].kappaMax << ", " << limits[i].describe()
                     << "\n";
            }
            // JSON has no infinity: a scene without reachable obstacles reports clearance null.
            const nlohmann::ordered_json json = {
                {"valid", within && !collision},
                {"within_limits", within},
                {"collision", collision},
                {"clearance", std::isfinite(clearance) ? nlohmann::ordered_json(clearance) : nlohmann::ordered_json()},
                {"safety_margin", world.safetyMargin()},
                {"sections", sections}};
            emit(o.json, json, text.str());
        }
    } // namespace

    void addCheckCommand(CLI::App &app)
    {
        auto o = std::make_shared<CheckOptions>();
        CLI::App *cmd =
            app.add_subcommand("check", "Jones limits, collision and clearance of one configuration in a scene");
        cmd->add_option("scene", o->scene, "scene file")->required()->check(CLI::ExistingFile);
        auto *xyz = cmd->add_option("--xyz", o->xyz, "per section world end-point 'x y z', sections separated by ';'");
        auto *skp = cmd->add_option("--skp", o->skp, "per section 's kappa phi', sections separated by ';'");
        xyz->excludes(skp);
        cmd->add_flag("--json", o->json, "print JSON instead of text");
        cmd->callback(
            [o]
            {
                if (o->xyz.empty() == o->skp.empty())
                    throw InputError("check: give the configuration with exactly one of --xyz and --skp");
                run(*o);
            });
    }
} // namespace crplan::cli
