// Input files read whole and checked against their own structure (environments/README.md): a directory,
// a key given twice, or a map or mesh cut short is an InputError naming the file, never a silent partial load.
#include "crplan/scene/DataDirectories.hpp"
#include "crplan/scene/detail/MeshLoader.hpp"
#include "crplan/scene/OctomapLoader.hpp"
#include "crplan/io/YamlFields.hpp"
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

    TEST(StrictReaders, KeysGivenTwiceAreRejectedNamingBothLines)
    {
        expectInputError([] { yaml::loadText("goal: 1\nstart: 2\ngoal: 3\n", "twice.yaml"); },
                         {"twice.yaml", "'goal' given twice", "line 1 and line 3"});
        expectInputError(
            [] { yaml::loadText("obstacles:\n  - {type: sphere,\n     radius: 1, radius: 2}\n", "radius.yaml"); },
            {"radius.yaml: obstacles[0]", "'radius' given twice", "line 3, column 6 and line 3, column 17"});
        expectInputError([] { yaml::loadText("a:\n  b:\n    runs: 1\n    runs: 1\n", "nested.yaml"); },
                         {"nested.yaml: a.b", "'runs' given twice", "line 3 and line 4"});
        EXPECT_NO_THROW(yaml::loadText("a: {runs: 1}\nb: {runs: 1}\n", "distinct.yaml"));
    }

    namespace
    {
        /// `levels` levels of ten aliases of the level below, the first ten scalars, under the key `laughs`.
        std::string billionLaughs(int levels)
        {
            std::string yaml = "laughs:\n  a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
            for (int level = 1; level <= levels; ++level)
            {
                const std::string previous = "*a" + std::to_string(level - 1);
                yaml += "  a" + std::to_string(level) + ": &a" + std::to_string(level) + " [" + previous;
                for (int k = 1; k < 10; ++k)
                    yaml += ", " + previous;
                yaml += "]\n";
            }
            return yaml;
        }
    } // namespace

    TEST(StrictReaders, AliasesExpandingFarBeyondTheTextAreRejectedBeforeAnyWalk)
    {
        // 10^9 nodes from 800 bytes took 90 s in the key check before "unknown key"; five levels
        // (10^5 nodes) are already far beyond what the text's size allows.
        for (const int levels : {5, 9, 30})
        {
            const std::string scene = "robot: robots/octarm6.yaml\n" + billionLaughs(levels);
            expectInputError([&] { parseScene(scene, "laughs.yaml", environmentsDir()); },
                             {"laughs.yaml: line", "aliases expand it to more than", "YAML nodes"});
            expectInputError([&] { yaml::loadText(billionLaughs(levels), "laughs.yaml"); },
                             {"aliases expand it to more than"});
        }
        // A value of megabytes is quoted by its start only.
        try
        {
            yaml::loadText("goal: " + std::string(1'000'000, 'g') + "\n", "long.yaml").child("goal").toDouble();
            ADD_FAILURE() << "no InputError";
        }
        catch (const InputError &e)
        {
            EXPECT_LT(std::string(e.what()).size(), 200u);
        }
        expectInputError([] { yaml::loadText("a: &a [1, *a]\n", "loop.yaml"); },
                         {"loop.yaml: line 1", "an alias inside the node it names"});
        // A definition used a few times is what aliases are for.
        const yaml::Field shared =
            yaml::loadText("r: &r {type: sphere, radius: 1}\nobstacles: [*r, *r, *r, *r]\n", "shared.yaml");
        EXPECT_EQ(shared.child("obstacles").item(3).child("radius").toDouble(), 1.0);
    }

    TEST(StrictReaders, ADirectoryIsRejectedNamingIt)
    {
        const TempDir dir;
        const std::string folder = dir.file("scene.yaml");
        std::filesystem::create_directory(folder);
        expectInputError([&] { loadScene(folder); }, {folder, "a directory"});
        expectInputError([&] { yaml::loadFile(folder); }, {folder, "a directory"});
    }

    TEST(StrictReaders, CompleteMapsLoad)
    {
        const TempDir dir;
        for (const char *file : {"map.bt", "map.ot"})
        {
            writtenMap(dir, file);
            EXPECT_EQ(occupiedLeafCount(*loadOctomap(dir.file(file))), 10u) << file;
        }
    }

    TEST(StrictReaders, MapsCutShortOrLongOrMiscountedAreRejectedNamingThem)
    {
        const TempDir dir;
        const std::string bt = writtenMap(dir, "map.bt");
        const std::string ot = writtenMap(dir, "map.ot");
        struct Case
        {
            std::string file, bytes, why;
        };
        const Case cases[] = {
            {"no_last_byte.bt", bt.substr(0, bt.size() - 1), "truncated"},
            {"half.bt", bt.substr(0, bt.size() / 2), "no 'data' line"},
            {"extra_byte.bt", bt + "x", "1 bytes after the end"},
            {"half.ot", ot.substr(0, ot.size() / 2), "truncated"},
            {"no_last_byte.ot", ot.substr(0, ot.size() - 1), "truncated"},
            {"huge.ot", withSizeLine(ot, "4000000000"), "claims 4000000000 nodes"},
            {"huge.bt", withSizeLine(bt, "4000000000"), "claims 4000000000 nodes"},
            {"no_size.ot", withSizeLine(ot, "many"), "'size' needs one number"},
            {"header_only.bt", bt.substr(0, bt.find("data\n") + 5), "truncated"},
        };
        for (const Case &c : cases)
        {
            const std::string path = dir.write(c.file, c.bytes);
            expectInputError([&] { loadOctomap(path); }, {path, c.why});
        }
    }

    TEST(StrictReaders, AnAsciiStlCutShortIsRejectedNamingIt)
    {
        const TempDir dir;
        const std::string facet = "facet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 1 0 0\n  vertex 0 1 0\n"
                                  " endloop\nendfacet\n";
        const std::string whole = "solid t\n" + facet + facet + "endsolid t\n";
        EXPECT_EQ(detail::loadMesh(dir.write("whole.stl", whole)).triangles.size(), 2u);
        const std::string half = dir.write("half.stl", whole.substr(0, whole.size() / 2));
        expectInputError([&] { detail::loadMesh(half); }, {half, "endsolid"});
    }

    // fuzz_scene: a robot file name longer than a file name can be made std::filesystem throw
    // "File name too long" out of the loader.
    TEST(StrictReaders, AFileNameTooLongToLookUpIsRejectedNamingTheKey)
    {
        const std::string name(300, 'r');
        for (const std::string &scene : {"robot: " + name + "\n", "robot: " + name + "/" + name + ".yaml\n"})
            expectInputError([&] { parseScene(scene, "long.yaml", "."); }, {"long.yaml", "robot", "no such file", name});
    }
} // namespace crplan
