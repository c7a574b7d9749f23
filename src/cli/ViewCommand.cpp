// `crplan view SCENE [--path P.json]… [--trajectory T.csv]… -o VIEW.html`: the scene and its paths in the 3-D viewer
// page (docs/viewer.md).
#include "CliSupport.hpp"
#include "Commands.hpp"
#include "crplan/experiment/PathFile.hpp"
#include "crplan/teleop/TrajectoryFile.hpp"

#include "crplan/core/Error.hpp"
#include "crplan/io/OutputSet.hpp"
#include "crplan/io/OutputTarget.hpp"
#include "crplan/scene/SceneLoader.hpp"
#include "crplan/view/ViewerPage.hpp"

#include <filesystem>
#include <memory>

namespace crplan::cli
{
    namespace
    {
        struct ViewCliOptions
        {
            std::string scene;
            std::vector<std::string> paths;
            std::vector<std::string> trajectories;
            std::string output;
        };

        void run(const ViewCliOptions &o)
        {
            checkViewerOutput(o.output, "-o");
            io::checkOutputTarget(o.output, "-o");
            const Scene scene = loadScene(o.scene);
            std::vector<ViewerPath> paths;
            for (const std::string &file : o.paths)
                paths.push_back({std::filesystem::path(file).stem().string(), readPathFile(scene.robot, file)});
            for (const std::string &file : o.trajectories)
                paths.push_back({std::filesystem::path(file).stem().string(), readTrajectoryFile(scene.robot, file)});
            io::OutputSet files; // committed only if stdout has lost nothing
            files.addBytes(o.output, viewerPage(scene, paths), "-o");
            files.commit();
        }
    } // namespace

    void addViewCommand(CLI::App &app)
    {
        auto o = std::make_shared<ViewCliOptions>();
        CLI::App *cmd = app.add_subcommand("view", "write a 3-D viewer page (HTML) of a scene and paths");
        cmd->add_option("scene", o->scene, "scene YAML")->required();
        cmd->add_option("--path", o->paths, "path JSON (as `crplan plan --out` writes it; repeatable, overlaid)");
        cmd->add_option("--trajectory", o->trajectories,
                        "trajectory CSV (t, s1, kappa1, phi1, …; repeatable): its rows shown as a path");
        cmd->add_option("-o,--out", o->output, "output page (.html), self-contained")->required();
        cmd->callback([o] { run(*o); });
    }
} // namespace crplan::cli
