#include "crplan/scene/detail/MeshLoader.hpp"

#include "crplan/core/Error.hpp"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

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
    } // namespace

    TriangleMesh loadMesh(const std::string &path)
    {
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
