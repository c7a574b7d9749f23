#include "crplan/scene/detail/MeshLoader.hpp"

#include "crplan/core/Error.hpp"
#include "crplan/scene/detail/InputFile.hpp"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cstdint>
#include <cstring>
#include <filesystem>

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
            const std::string bytes = readInputFile(path, "mesh '" + path + "'");
            if (bytes.compare(0, 5, "solid") != 0 || isBinaryStl(bytes))
                return;
            const std::size_t lastCharacter = bytes.find_last_not_of(" \t\r\n");
            const std::size_t lineBreak = bytes.find_last_of('\n', lastCharacter);
            const std::size_t lineStart = lineBreak == std::string::npos ? 0 : lineBreak + 1;
            const std::size_t lastLine = bytes.find_first_not_of(" \t", lineStart);
            if (bytes.compare(lastLine, 8, "endsolid") != 0)
                reject(path, "ASCII STL without its closing 'endsolid' line (truncated?)");
        }
    } // namespace

    TriangleMesh loadMesh(const std::string &path)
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
        return mesh;
    }
} // namespace crplan
