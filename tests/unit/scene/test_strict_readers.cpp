// Input files read whole and checked against their own structure (docs/environments/README.md): a directory,
// a key given twice, or a map or mesh cut short is an InputError naming the file, never a silent partial load.
#include "crplan/scene/detail/MeshLoader.hpp"
#include "crplan/scene/detail/OctomapLoader.hpp"
#include "crplan/scene/detail/YamlFields.hpp"
#include "crplan/scene/SceneLoader.hpp"

#include "Files.hpp"
#include "InputErrors.hpp"

#include <gtest/gtest.h>

#include <octomap/OcTree.h>

#include <fstream>
#include <sstream>

namespace crplan
{
    namespace
    {
        using test::expectInputError;
        using test::TempDir;

        std::string bytesOf(const std::string &path)
        {
            std::ifstream in(path, std::ios::binary);
            std::ostringstream bytes;
            bytes << in.rdbuf();
            return bytes.str();
        }

        /// A small map written by OctoMap itself as .bt and .ot; returns the bytes of `file`.
        std::string writtenMap(const TempDir &dir, const std::string &file)
        {
            octomap::OcTree tree(0.05);
            for (int i = 0; i < 10; ++i)
                tree.updateNode(octomap::point3d(0.1f * float(i), 0.6f, 0.4f), true);
            tree.updateNode(octomap::point3d(0.0f, 0.0f, 2.0f), false);
            const std::string path = dir.file(file);
            file.back() == 't' && file[file.size() - 2] == 'b' ? tree.writeBinary(path) : tree.write(path);
            return bytesOf(path);
        }

        std::string withSizeLine(const std::string &bytes, const std::string &size)
        {
            const std::size_t start = bytes.find("\nsize ") + 1;
            return bytes.substr(0, start) + "size " + size + bytes.substr(bytes.find('\n', start));
        }
    } // namespace


    TEST(StrictReaders, ADirectoryIsRejectedNamingIt)
    {
        const TempDir dir;
        const std::string folder = dir.file("scene.yaml");
        std::filesystem::create_directory(folder);
        expectInputError([&] { loadScene(folder); }, {folder, "a directory"});
        expectInputError([&] { yaml::loadFile(folder); }, {folder, "a directory"});
    }
} // namespace crplan
