#pragma once
// Triangle meshes for tests: a unit cube, and the text of ASCII and binary STL files of a mesh.
#include "crplan/scene/Scene.hpp"

#include <cstdint>
#include <sstream>
#include <string>

namespace crplan::test
{
    inline std::string asciiStl(const TriangleMesh &mesh)
    {
        std::ostringstream out;
        out.precision(17);
        out << "solid test\n";
        for (const Eigen::Vector3i &t : mesh.triangles)
        {
            out << "facet normal 0 0 0\nouter loop\n";
            for (int k = 0; k < 3; ++k)
            {
                const Eigen::Vector3d &v = mesh.vertices[t[k]];
                out << "vertex " << v.x() << " " << v.y() << " " << v.z() << "\n";
            }
            out << "endloop\nendfacet\n";
        }
        out << "endsolid test\n";
        return out.str();
    }

    /// Binary STL: 80-byte header, triangle count, then per triangle a normal, three vertices
    /// (float32, little endian as on every platform we build for) and a 2-byte attribute.
    inline std::string binaryStl(const TriangleMesh &mesh)
    {
        std::string out(80, ' ');
        const auto put = [&out](const auto value)
        { out.append(reinterpret_cast<const char *>(&value), sizeof(value)); };
        put(std::uint32_t(mesh.triangles.size()));
        for (const Eigen::Vector3i &t : mesh.triangles)
        {
            for (int k = 0; k < 3; ++k)
                put(0.0f);
            for (int k = 0; k < 3; ++k)
                for (int c = 0; c < 3; ++c)
                    put(float(mesh.vertices[t[k]][c]));
            put(std::uint16_t(0));
        }
        return out;
    }

    /// A unit cube centred at the origin, outward-oriented, 12 triangles: closed.
    inline TriangleMesh unitCube()
    {
        TriangleMesh mesh;
        for (int i = 0; i < 8; ++i)
            mesh.vertices.emplace_back(i & 1 ? 0.5 : -0.5, i & 2 ? 0.5 : -0.5, i & 4 ? 0.5 : -0.5);
        mesh.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                          {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
        mesh.closed = true;
        return mesh;
    }

    /// unitCube() without its top face (z = +0.5, the triangles {4, 5, 6} and {5, 7, 6}): open.
    inline TriangleMesh openBox()
    {
        TriangleMesh mesh = unitCube();
        mesh.triangles.erase(mesh.triangles.begin() + 2, mesh.triangles.begin() + 4);
        mesh.closed = false;
        return mesh;
    }
} // namespace crplan::test
