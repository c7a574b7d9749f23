#include "crplan/scene/detail/OctomapLoader.hpp"

#include "crplan/core/Error.hpp"

#include <octomap/OcTree.h>

#include <filesystem>

namespace crplan
{
    namespace
    {
        [[noreturn]] void reject(const std::string &path, const std::string &why)
        {
            throw InputError("octomap '" + path + "': " + why);
        }

        std::unique_ptr<octomap::OcTree> readTree(const std::string &path)
        {
            const std::string extension = std::filesystem::path(path).extension().string();
            if (extension == ".bt")
            {
                // The resolution is a placeholder: readBinary takes the file's.
                auto tree = std::make_unique<octomap::OcTree>(0.1);
                if (!tree->readBinary(path))
                    reject(path, "not a readable binary OcTree (.bt) file");
                return tree;
            }
            if (extension == ".ot")
            {
                std::unique_ptr<octomap::AbstractOcTree> abstract(octomap::AbstractOcTree::read(path));
                if (!abstract)
                    reject(path, "not a readable OcTree (.ot) file");
                auto *tree = dynamic_cast<octomap::OcTree *>(abstract.get());
                if (!tree)
                    reject(path, "holds a '" + abstract->getTreeType() + "', expected an OcTree");
                abstract.release();
                return std::unique_ptr<octomap::OcTree>(tree);
            }
            reject(path, "unknown extension '" + extension + "' (expected .bt or .ot)");
        }
    } // namespace

    std::size_t occupiedLeafCount(const octomap::OcTree &tree)
    {
        std::size_t count = 0;
        for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it)
            count += tree.isNodeOccupied(*it) ? 1 : 0;
        return count;
    }

    std::shared_ptr<const octomap::OcTree> loadOctomap(const std::string &path)
    {
        if (!std::filesystem::is_regular_file(path))
            reject(path, "no such file");
        std::unique_ptr<octomap::OcTree> tree = readTree(path);
        if (occupiedLeafCount(*tree) == 0)
            reject(path, "is empty (no occupied voxel)");
        return tree;
    }
} // namespace crplan
