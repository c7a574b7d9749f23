#include "crplan/scene/detail/MeshLoader.hpp"

#include "crplan/core/Error.hpp"
#include "crplan/io/InputFile.hpp"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <map>
#include <sstream>
#include <tuple>

namespace crplan
{
    namespace
    {
        [[noreturn]] void reject(const std::string &path, const std::string &why)
        {
            throw InputError("mesh '" + path + "': " + why);
        }

        void append(const std::string &path, const aiMesh &mesh, TriangleMesh &out)
        {
            const int offset = int(out.vertices.size());
            for (unsigned v = 0; v < mesh.mNumVertices; ++v)
            {
                const aiVector3D &p = mesh.mVertices[v];
                const Eigen::Vector3d vertex(p.x, p.y, p.z);
                if (!vertex.allFinite())
                    reject(path, "vertex " + std::to_string(out.vertices.size()) + " is not finite");
                out.vertices.push_back(vertex);
            }
            for (unsigned f = 0; f < mesh.mNumFaces; ++f)
            {
                const aiFace &face = mesh.mFaces[f];
                // Triangulation leaves only points and lines as non-triangles; they bound no volume.
                if (face.mNumIndices != 3)
                    continue;
                out.triangles.emplace_back(offset + int(face.mIndices[0]), offset + int(face.mIndices[1]),
                                           offset + int(face.mIndices[2]));
            }
        }

        /// Binary STL: an 80-byte header, a facet count, 50 bytes per facet; its header may begin with
        /// "solid" too, so the length decides (as in Assimp's own test).
        bool isBinaryStl(const std::string &bytes)
        {
            constexpr std::size_t header = 80, facet = 50;
            if (bytes.size() < header + sizeof(std::uint32_t))
                return false;
            std::uint32_t facets = 0;
            std::memcpy(&facets, bytes.data() + header, sizeof facets);
            return bytes.size() == header + sizeof facets + facet * std::size_t(facets);
        }

        /// Assimp reads an ASCII STL cut short without complaint, keeping the facets before the cut.
        void expectCompleteStl(const std::string &path)
        {
            const std::string bytes = io::readInputFile(path, "mesh '" + path + "'");
            if (bytes.compare(0, 5, "solid") != 0 || isBinaryStl(bytes))
                return;
            const std::size_t lastCharacter = bytes.find_last_not_of(" \t\r\n");
            const std::size_t lineBreak = bytes.find_last_of('\n', lastCharacter);
            const std::size_t lineStart = lineBreak == std::string::npos ? 0 : lineBreak + 1;
            const std::size_t lastLine = bytes.find_first_not_of(" \t", lineStart);
            if (bytes.compare(lastLine, 8, "endsolid") != 0)
                reject(path, "ASCII STL without its closing 'endsolid' line (truncated?)");
        }

        /// Lexicographic order on positions (-0 and +0 compare equal, as they should).
        struct PositionLess
        {
            bool operator()(const Eigen::Vector3d &a, const Eigen::Vector3d &b) const
            {
                return std::tie(a.x(), a.y(), a.z()) < std::tie(b.x(), b.y(), b.z());
            }
        };

        /// One vertex per distinct position, in order of first use; triangles re-indexed.
        void weld(TriangleMesh &mesh)
        {
            std::map<Eigen::Vector3d, int, PositionLess> index;
            std::vector<Eigen::Vector3d> vertices;
            std::vector<int> welded(mesh.vertices.size());
            for (std::size_t v = 0; v < mesh.vertices.size(); ++v)
            {
                const auto [at, inserted] = index.emplace(mesh.vertices[v], int(vertices.size()));
                if (inserted)
                    vertices.push_back(mesh.vertices[v]);
                welded[v] = at->second;
            }
            for (Eigen::Vector3i &t : mesh.triangles)
                t = Eigen::Vector3i(welded[t[0]], welded[t[1]], welded[t[2]]);
            mesh.vertices = std::move(vertices);
        }

        /// An edge as the triangles run it: from `from` to `to`.
        struct DirectedEdge
        {
            int from, to;
            int low() const { return std::min(from, to); }
            int high() const { return std::max(from, to); }
        };

        std::string describeEdge(const TriangleMesh &mesh, int a, int b)
        {
            std::ostringstream out;
            out << "edge between vertices " << a << " (" << mesh.vertices[a].transpose() << ") and " << b << " ("
                << mesh.vertices[b].transpose() << ")";
            return out.str();
        }

        /// What is wrong with an edge that `forward` triangles run from its lower vertex index to
        /// its higher and `backward` the other way; "" when it is one of each.
        std::string edgeDefect(int forward, int backward)
        {
            const int triangles = forward + backward;
            if (triangles == 1)
                return "borders only one triangle (the surface has a hole or a boundary there)";
            if (triangles > 2)
                return "borders " + std::to_string(triangles) + " triangles (not edge-manifold)";
            if (forward != backward)
                return "is run in the same direction by both its triangles (inconsistent orientation)";
            return "";
        }
    } // namespace

    std::string detail::closedSurfaceDefect(const TriangleMesh &mesh)
    {
        std::vector<DirectedEdge> edges;
        edges.reserve(3 * mesh.triangles.size());
        for (const Eigen::Vector3i &t : mesh.triangles)
            if (t[0] != t[1] && t[1] != t[2] && t[2] != t[0])
                for (int k = 0; k < 3; ++k)
                    edges.push_back({t[k], t[(k + 1) % 3]});
        if (edges.empty())
            return "it has no triangle with three distinct vertices";
        const auto undirected = [](const DirectedEdge &e) { return std::make_pair(e.low(), e.high()); };
        std::sort(edges.begin(), edges.end(),
                  [&](const DirectedEdge &a, const DirectedEdge &b) { return undirected(a) < undirected(b); });
        for (auto first = edges.begin(); first != edges.end();)
        {
            const auto last = std::find_if(first, edges.end(),
                                           [&](const DirectedEdge &e) { return undirected(e) != undirected(*first); });
            const auto forward = int(std::count_if(first, last, [](const DirectedEdge &e) { return e.from < e.to; }));
            const std::string defect = edgeDefect(forward, int(last - first) - forward);
            if (!defect.empty())
                return describeEdge(mesh, first->low(), first->high()) + " " + defect;
            first = last;
        }
        return "";
    }

    TriangleMesh detail::loadMesh(const std::string &path)
    {
        const std::string extension = std::filesystem::path(path).extension().string();
        if (extension == ".stl" || extension == ".STL")
            expectCompleteStl(path);
        Assimp::Importer importer;
        const aiScene *scene =
            importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                        aiProcess_PreTransformVertices | aiProcess_ValidateDataStructure);
        if (!scene)
            reject(path, std::string("cannot read: ") + importer.GetErrorString());
        TriangleMesh mesh;
        for (unsigned m = 0; m < scene->mNumMeshes; ++m)
            append(path, *scene->mMeshes[m], mesh);
        if (mesh.triangles.empty())
            reject(path, "holds no triangle");
        weld(mesh);
        mesh.closed = detail::closedSurfaceDefect(mesh).empty();
        return mesh;
    }
} // namespace crplan
