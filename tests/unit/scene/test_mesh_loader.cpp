// Triangle meshes as read for `type: mesh` obstacles: STL's per-facet vertices welded, and the
// closedness rule (scene/detail/MeshLoader.hpp) on hand-made meshes and the bundled rock.
#include "crplan/scene/detail/MeshLoader.hpp"

#include "crplan/scene/DataDirectories.hpp"

#include "Files.hpp"
#include "Meshes.hpp"

#include <gtest/gtest.h>

#include <sstream>

namespace crplan
{
    namespace
    {
        using test::TempDir;

        /// ASCII STL with each facet's true normal, as CAD tools write it: a vertex shared by facets
        /// of different normals is then not one vertex for Assimp.
        std::string stlWithNormals(const TriangleMesh &mesh)
        {
            std::ostringstream out;
            out.precision(17);
            out << "solid normals\n";
            for (const Eigen::Vector3i &t : mesh.triangles)
            {
                const Eigen::Vector3d &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
                out << "facet normal " << (b - a).cross(c - a).normalized().transpose() << "\nouter loop\n";
                for (const Eigen::Vector3d *v : {&a, &b, &c})
                    out << "vertex " << v->transpose() << "\n";
                out << "endloop\nendfacet\n";
            }
            out << "endsolid normals\n";
            return out.str();
        }

        void expectDefect(const TriangleMesh &mesh, const std::string &part)
        {
            const std::string defect = detail::closedSurfaceDefect(mesh);
            EXPECT_NE(defect.find(part), std::string::npos) << "'" << part << "' missing in: '" << defect << "'";
        }
    } // namespace

    TEST(MeshLoader, ClosednessRuleOnHandMadeMeshes)
    {
        const TriangleMesh cube = test::unitCube();
        EXPECT_EQ(detail::closedSurfaceDefect(cube), "");

        TriangleMesh insideOut = cube; // every triangle reversed: still closed (the inside has winding −1)
        for (Eigen::Vector3i &t : insideOut.triangles)
            std::swap(t[1], t[2]);
        EXPECT_EQ(detail::closedSurfaceDefect(insideOut), "");

        expectDefect(test::openBox(), "borders only one triangle");

        TriangleMesh flipped = cube; // one triangle against its neighbours
        std::swap(flipped.triangles[0][1], flipped.triangles[0][2]);
        expectDefect(flipped, "inconsistent orientation");

        TriangleMesh fin = cube; // a third triangle on the edge 0–1, out of the bottom face
        fin.vertices.emplace_back(0.0, -1.5, -0.5);
        fin.triangles.emplace_back(0, 1, 8);
        expectDefect(fin, "borders 3 triangles (not edge-manifold)");

        TriangleMesh doubled = cube; // two cubes glued along every face: each edge borders 4
        doubled.triangles.insert(doubled.triangles.end(), cube.triangles.begin(), cube.triangles.end());
        expectDefect(doubled, "not edge-manifold");

        TriangleMesh withSliver = cube; // a triangle with a repeated index bounds nothing
        withSliver.triangles.emplace_back(0, 0, 1);
        EXPECT_EQ(detail::closedSurfaceDefect(withSliver), "");
        TriangleMesh onlySlivers = cube;
        onlySlivers.triangles = {{0, 0, 1}, {2, 3, 3}};
        expectDefect(onlySlivers, "no triangle with three distinct vertices");

        TriangleMesh unshared = cube; // STL's own layout: three vertices per facet, nothing shared
        unshared.vertices.clear();
        for (Eigen::Vector3i &t : unshared.triangles)
            for (int k = 0; k < 3; ++k)
            {
                unshared.vertices.push_back(cube.vertices[t[k]]);
                t[k] = int(unshared.vertices.size()) - 1;
            }
        expectDefect(unshared, "borders only one triangle");
    }

    TEST(MeshLoader, WeldsFacetVerticesAndFindsClosedAndOpenMeshes)
    {
        const TempDir dir;
        const TriangleMesh cube = detail::loadMesh(dir.write("cube.stl", stlWithNormals(test::unitCube())));
        EXPECT_EQ(cube.vertices.size(), 8u);
        EXPECT_EQ(cube.triangles.size(), 12u);
        EXPECT_EQ(detail::closedSurfaceDefect(cube), "");
        EXPECT_TRUE(cube.closed);

        const TriangleMesh binary = detail::loadMesh(dir.write("cube_binary.stl", test::binaryStl(test::unitCube())));
        EXPECT_TRUE(binary.closed);

        const TriangleMesh open = detail::loadMesh(dir.write("open.stl", stlWithNormals(test::openBox())));
        EXPECT_EQ(open.vertices.size(), 8u);
        EXPECT_FALSE(open.closed);
    }

    TEST(MeshLoader, BundledRockIsClosed)
    {
        // environments/README.md: a closed, star-shaped solid (used by octarm6_rubble.yaml).
        const TriangleMesh rock = detail::loadMesh(bundledFile("meshes/rock.stl"));
        EXPECT_EQ(rock.triangles.size(), 20u);
        EXPECT_EQ(rock.vertices.size(), 12u); // an icosahedron's
        EXPECT_EQ(detail::closedSurfaceDefect(rock), "");
        EXPECT_TRUE(rock.closed);
    }
} // namespace crplan
