// `crplan fk` and `crplan ik`: kinematics and the limit report of one configuration.
#include "CliSupport.hpp"
#include "Commands.hpp"

#include "crplan/core/Error.hpp"
#include "crplan/scene/RobotLoader.hpp"

#include <memory>

namespace crplan::cli
{
    namespace
    {
        struct Options
        {
            std::string robot;
            std::string rows;
            bool json{false};
        };

        Robot robotFor(const Options &o, std::size_t rows, const char *option)
        {
            Robot robot = loadRobot(o.robot);
            if (rows != robot.size())
                throw InputError(std::string(option) + ": " + std::to_string(rows) + " rows given, robot '" +
                                 o.robot + "' has " + std::to_string(robot.size()) + " sections");
            return robot;
        }

        void runFk(const Options &o)
        {
            const Shape shape = toShape(parseRows(o.rows, "--skp"), "--skp");
            const Robot robot = robotFor(o, shape.size(), "--skp");
            const Points endpoints = finiteEndpoints(robot, shape, "--skp");
            emit(o.json, sectionsJson(robot, shape, endpoints), sectionsTable(robot, shape, endpoints));
        }

        void runIk(const Options &o)
        {
            const Points endpoints = parseRows(o.rows, "--xyz");
            const Robot robot = robotFor(o, endpoints.size(), "--xyz");
            const Shape shape = inverseKinematics(robot, endpoints);
            emit(o.json, sectionsJson(robot, shape, endpoints), sectionsTable(robot, shape, endpoints));
        }

        void add(CLI::App &app, const char *name, const char *help, const char *rowsOption, const char *rowsHelp,
                 void (*run)(const Options &))
        {
            auto options = std::make_shared<Options>();
            CLI::App *cmd = app.add_subcommand(name, help);
            cmd->add_option("--robot", options->robot, "robot YAML file")->required()->check(CLI::ExistingFile);
            cmd->add_option(rowsOption, options->rows, rowsHelp)->required();
            cmd->add_flag("--json", options->json, "print JSON instead of a table");
            cmd->callback([options, run] { run(*options); });
        }
    }  // namespace

    void addKinematicsCommands(CLI::App &app)
    {
        add(app, "fk", "forward kinematics, actuator lengths and limits of a configuration", "--skp",
            "per section 's kappa phi', sections separated by ';'", runFk);
        add(app, "ik", "inverse kinematics of section end-points, with the limit report", "--xyz",
            "per section world end-point 'x y z', sections separated by ';'", runIk);
    }
}  // namespace crplan::cli
