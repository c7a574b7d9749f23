// crplan: motion planning for multi-section continuum manipulators.
#include "Commands.hpp"

#include "crplan/core/Error.hpp"
#include "crplan/io/Interruption.hpp"
#include "crplan/io/StandardOutput.hpp"

#include <ompl/config.h>
#include <ompl/util/Console.h>

#include <iostream>
#include <sstream>

namespace
{
    /// CLI11 reports only "A subcommand is required" when the first word is none: name it.
    void reportUnknownSubcommand(const CLI::App &app)
    {
        std::ostringstream known;
        for (const CLI::App *command : app.get_subcommands({}))
            known << (known.tellp() > 0 ? ", " : "") << command->get_name();
        const std::string word = app.remaining().front();
        std::cerr << "crplan: error: " << (word.rfind('-', 0) == 0 ? "unknown option '" : "unknown subcommand '")
                  << word << "' (subcommands: " << known.str() << "; crplan --help lists them)\n";
    }

    /// `--version` on `app` and on each of its subcommands, however deep (crplan plan --version too).
    void addVersionFlag(CLI::App &app, const std::string &version)
    {
        app.set_version_flag("--version", version, "print crplan's version and exit");
        for (CLI::App *command : app.get_subcommands({}))
            addVersionFlag(*command, version);
    }

    /// The command's exit status.
    int run(int argc, char **argv)
    {
        CLI::App app{"crplan: motion planning for multi-section constant-curvature continuum manipulators"};
        app.require_subcommand(1);
        crplan::cli::addKinematicsCommands(app);
        crplan::cli::addPerfCommand(app);
        crplan::cli::addVoxelizeCommand(app);
        crplan::cli::addDistanceFieldCommand(app);
        crplan::cli::addPlanCommands(app);
        crplan::cli::addCheckCommand(app);
        crplan::cli::addBenchmarkCommand(app);
        crplan::cli::addRenderCommand(app);
        crplan::cli::addThesisSweepCommand(app);
        crplan::cli::addViewCommand(app);
        crplan::cli::addTrajectoryCommand(app);
        crplan::cli::addTeleopCommand(app);
        crplan::cli::addProblemsCommand(app);
        addVersionFlag(app, std::string("crplan ") + CRPLAN_VERSION + " (OMPL " + std::to_string(OMPL_MAJOR_VERSION) +
                                "." + std::to_string(OMPL_MINOR_VERSION) + "." + std::to_string(OMPL_PATCH_VERSION) + ")");
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        try
        {
            app.parse(argc, argv);
        }
        catch (const crplan::cli::ExitCode &e)
        {
            return e.code;
        }
        catch (const CLI::ParseError &e)
        {
            // CLI11 prints the message (or the help); a usage error is bad input like any other: 2.
            if (app.get_subcommands().empty() && !app.remaining().empty())
            {
                reportUnknownSubcommand(app);
                return 2;
            }
            return app.exit(e) == 0 ? 0 : 2;
        }
        catch (const crplan::io::Interrupted &e)
        {
            std::cerr << "crplan: " << e.what() << "\n";
            return 128 + e.signal();
        }
        catch (const crplan::InputError &e)
        {
            std::cerr << "crplan: error: " << e.what() << "\n";
            return 2;
        }
        catch (const crplan::IkError &e)
        {
            std::cerr << "crplan: error: " << e.what() << "\n";
            return 2;
        }
        catch (const std::exception &e)
        {
            std::cerr << "crplan: internal error: " << e.what() << "\n";
            return 1;
        }
        return 0;
    }
} // namespace

int main(int argc, char **argv)
{
    // SIGINT, SIGTERM and SIGHUP leave no temporaries, staging folders or helper programs behind.
    crplan::io::handleInterruptions();
    const int status = run(argc, argv);
    // Output that never arrived (a full disk, /dev/full) makes a command that ended well fail; one
    // that failed has said why already.
    try
    {
        crplan::io::closeStandardOutput();
    }
    catch (const crplan::InputError &e)
    {
        if (status != 0)
            return status;
        std::cerr << "crplan: error: " << e.what() << "\n";
        return 2;
    }
    return status;
}
