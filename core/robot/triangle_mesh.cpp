// Mesh files through assimp into TriangleMesh; Collada units and up axes are applied here.
#include "core/robot/triangle_mesh.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <Eigen/Geometry>
#include <assimp/Importer.hpp>
#include <fstream>
#include <iterator>
#include <map>
#include <mutex>
#include <regex>

#include "core/util/diagnostic.h"

namespace sb {
namespace {

std::string lowerExtension(const std::filesystem::path& file) {
    std::string ext = file.extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

// assimp applies a Collada file's <unit> to the root node, but turns a Z_UP file into its own
// y-up convention, while URDF is z-up. So assimp ignores the up axis and we map it to z here.
Eigen::Matrix3f colladaUpCorrection(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::string head(8192, '\0');
    in.read(head.data(), static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<std::size_t>(in.gcount()));
    std::smatch m;
    Eigen::Matrix3f up = Eigen::Matrix3f::Identity();
    if (std::regex_search(head, m, std::regex(R"(<up_axis>\s*([XYZ])_UP\s*</up_axis>)"))) {
        const char axis = m[1].str()[0];
        if (axis == 'Y') up = Eigen::AngleAxisf(float(M_PI / 2), Eigen::Vector3f::UnitX()).matrix();
        if (axis == 'X')
            up = Eigen::AngleAxisf(float(-M_PI / 2), Eigen::Vector3f::UnitY()).matrix();
    }
    return up;
}

void appendNode(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent,
                TriangleMesh& out) {
    const aiMatrix4x4 transform = parent * node.mTransformation;
    aiMatrix3x3 normalMatrix(transform);
    normalMatrix.Inverse().Transpose();
    for (unsigned k = 0; k < node.mNumMeshes; ++k) {
        const aiMesh& mesh = *scene.mMeshes[node.mMeshes[k]];
        const auto base = static_cast<std::uint32_t>(out.vertices.size());
        for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
            const aiVector3D p = transform * mesh.mVertices[v];
            out.vertices.emplace_back(p.x, p.y, p.z);
            aiVector3D n = mesh.HasNormals() ? normalMatrix * mesh.mNormals[v] : aiVector3D();
            n.Normalize();
            out.normals.emplace_back(n.x, n.y, n.z);
        }
        for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
            const aiFace& face = mesh.mFaces[f];
            if (face.mNumIndices != 3) continue;  // points and lines left by triangulation
            for (unsigned i = 0; i < 3; ++i) out.indices.push_back(base + face.mIndices[i]);
        }
    }
    for (unsigned c = 0; c < node.mNumChildren; ++c) {
        appendNode(scene, *node.mChildren[c], transform, out);
    }
}

}  // namespace

TriangleMesh loadMesh(const std::filesystem::path& file) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) failAt(file, 0, 0, "mesh file not found");
    Assimp::Importer importer;
    importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
    const aiScene* scene = importer.ReadFile(
        file.string(), aiProcess_Triangulate | aiProcess_GenSmoothNormals |
                           aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
    if (scene == nullptr || scene->mRootNode == nullptr) {
        failAt(file, 0, 0, std::string("cannot read mesh: ") + importer.GetErrorString());
    }
    TriangleMesh mesh;
    appendNode(*scene, *scene->mRootNode, aiMatrix4x4(), mesh);
    if (mesh.indices.empty()) failAt(file, 0, 0, "mesh holds no triangles");
    if (lowerExtension(file) == ".dae") {
        const Eigen::Matrix3f c = colladaUpCorrection(file);  // a rotation
        for (Eigen::Vector3f& v : mesh.vertices) v = c * v;
        for (Eigen::Vector3f& v : mesh.normals) v = c * v;
    }
    return mesh;
}

std::shared_ptr<const TriangleMesh> cachedMesh(const std::filesystem::path& file) {
    static std::mutex mutex;
    static std::map<std::pair<std::string, std::filesystem::file_time_type>,
                    std::shared_ptr<const TriangleMesh>>
        cache;
    std::error_code ec;
    const auto key = std::make_pair(std::filesystem::absolute(file).lexically_normal().string(),
                                    std::filesystem::last_write_time(file, ec));
    {
        std::lock_guard<std::mutex> lock(mutex);
        if (auto it = cache.find(key); it != cache.end()) return it->second;
    }
    auto mesh = std::make_shared<const TriangleMesh>(loadMesh(file));  // outside the lock
    std::lock_guard<std::mutex> lock(mutex);
    cache[key] = mesh;
    return mesh;
}

TriangleMesh boxMesh(const Eigen::Vector3f& size) {
    TriangleMesh m;
    const Eigen::Vector3f h = 0.5F * size;
    // Six faces, four vertices each, so every face has its own flat normal.
    for (int axis = 0; axis < 3; ++axis) {
        for (float sign : {-1.0F, 1.0F}) {
            Eigen::Vector3f n = Eigen::Vector3f::Zero();
            n[axis] = sign;
            const int u = (axis + 1) % 3;
            const int v = (axis + 2) % 3;
            const auto base = static_cast<std::uint32_t>(m.vertices.size());
            for (auto [a, b] :
                 {std::pair{-1.0F, -1.0F}, {1.0F, -1.0F}, {1.0F, 1.0F}, {-1.0F, 1.0F}}) {
                Eigen::Vector3f p;
                p[axis] = sign * h[axis];
                p[u] = a * h[u];
                p[v] = b * h[v];
                m.vertices.push_back(p);
                m.normals.push_back(n);
            }
            // Counter-clockwise seen from outside.
            const std::array<std::uint32_t, 6> quad =
                sign > 0 ? std::array<std::uint32_t, 6>{0, 1, 2, 0, 2, 3}
                         : std::array<std::uint32_t, 6>{0, 2, 1, 0, 3, 2};
            for (std::uint32_t i : quad) m.indices.push_back(base + i);
        }
    }
    return m;
}

}  // namespace sb
