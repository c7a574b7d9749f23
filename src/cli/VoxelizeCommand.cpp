// `crplan voxelize SCENE --resolution R -o OUT.bt`: a scene's primitive and mesh obstacles as an
// occupancy map, in the scene's units (use it with `scale: 1`).
#include "CliSupport.hpp"
#include "Commands.hpp"
#include "OptionRanges.hpp"

#include "crplan/core/Error.hpp"
#include "crplan/io/OutputSet.hpp"
#include "crplan/scene/OctomapLoader.hpp"
#include "crplan/scene/SceneLoader.hpp"
#include "crplan/collision/Voxelizer.hpp"

#include <octomap/OcTree.h>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <sstream>

namespace crplan::cli
{
    namespace
    {
        struct VoxelizeOptions
        {
            std::string scene;
            double resolution{1.0};
            std::string output;
            bool json{false};
        };

        /// The map format from the output's extension, checked before any work is done.
        bool isBinaryOutput(const std::string &path)
        {
            const std::string extension = std::filesystem::path(path).extension().string();
            if (extension != ".bt" && extension != ".ot")
                throw InputError("-o: '" + path + "' must end in .bt (binary) or .ot (full)");
            return extension == ".bt";
        }

        nlohmann::ordered_json summary(const VoxelizeOptions &o, const Eigen::AlignedBox3d &region,
                                       const octomap::OcTree &tree, std::uintmax_t bytes)
        {
            const auto vector = [](const Eigen::Vector3d &v) { return std::vector<double>{v.x(), v.y(), v.z()}; };
            return {{"scene", o.scene},
                    {"output", o.output},
                    {"resolution", tree.getResolution()},
                    {"region", {{"min", vector(region.min())}, {"max", vector(region.max())}}},
                    {"occupied_leaves", occupiedLeafCount(tree)},
                    {"bytes", bytes}};
        }

        std::string describeMap(const nlohmann::ordered_json &s)
        {
            std::ostringstream out;
            out << "voxelized " << s["scene"].get<std::string>() << " at resolution " << s["resolution"] << " over "
                << s["region"]["min"].dump() << " .. " << s["region"]["max"].dump() << "\n"
                << s["occupied_leaves"] << " occupied leaves -> " << s["output"].get<std::string>() << " ("
                << s["bytes"] << " bytes)\n";
            return out.str();
        }

        void run(const VoxelizeOptions &o)
        {
            const bool binary = isBinaryOutput(o.output);
            io::OutputSet files;
            io::OutputFile &file = files.add(o.output, "-o");
            const Scene scene = loadScene(o.scene);
            const Eigen::AlignedBox3d region = scene.bounds();
            const std::unique_ptr<octomap::OcTree> tree = voxelize(scene.obstacles, region, o.resolution);
            // As OcTree::writeBinary: the maximum-likelihood map, pruned, then written.
            if (binary)
            {
                tree->toMaxLikelihood();
                tree->prune();
                writeOctomapBinary(*tree, file.stream());
            }
            if (!(binary ? file.stream().good() : tree->write(file.stream())))
            {
                file.finish(); // OctoMap only says that the stream failed; this says why (a full disk)
                throw InputError("-o " + o.output + ": OctoMap could not write the map");
            }
            file.finish(); // written whole: its size is the output's
            const nlohmann::ordered_json result = summary(o, region, *tree, std::filesystem::file_size(file.temporary()));
            files.commit(report(o.json, result, describeMap(result)));
        }
    } // namespace

    void addVoxelizeCommand(CLI::App &app)
    {
        auto o = std::make_shared<VoxelizeOptions>();
        CLI::App *cmd = app.add_subcommand(
            "voxelize", "write a scene's primitive and mesh obstacles as an octomap over the scene's bounds");
        cmd->add_option("scene", o->scene, "scene YAML file")->required()->check(CLI::ExistingFile);
        cmd->add_option("--resolution", o->resolution, "voxel edge in scene units (cm)")->check(positive());
        cmd->add_option("-o,--out", o->output, "output map (.bt or .ot)")->required();
        cmd->add_flag("--json", o->json, "print JSON");
        cmd->callback([o] { run(*o); });
    }
} // namespace crplan::cli
