#include "crplan/scene/OctomapLoader.hpp"

#include "crplan/core/Error.hpp"
#include "crplan/io/InputFile.hpp"

#include <octomap/OcTree.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <sstream>

namespace crplan
{
    namespace
    {
        [[noreturn]] void reject(const std::string &path, const std::string &why)
        {
            throw InputError("octomap '" + path + "': " + why);
        }

        /// The two encodings (environments/README.md): .bt stores occupancy bits only, .ot a value per node.
        enum class Encoding
        {
            Binary,
            Full
        };

        /// What the text header before the node data says.
        struct Header
        {
            std::string treeType;
            unsigned long long nodes = 0;
            double resolution = 0.0;
            std::size_t dataStart = 0;  ///< offset of the first byte after the "data" line
        };

        template <class Number>
        Number headerNumber(std::istringstream &line, const std::string &keyword, const std::string &path)
        {
            Number value{};
            std::string rest;
            if (!(line >> value) || line >> rest)
                reject(path, "header line '" + keyword + "' needs one number");
            return value;
        }

        /// Parses the header ourselves: OctoMap's readers print "Reading ... octree type" on stderr for
        /// every file and check neither the node count nor the data's length.
        Header readHeader(const std::string &bytes, Encoding encoding, const std::string &path)
        {
            const std::string magic =
                encoding == Encoding::Binary ? "# Octomap OcTree binary file" : "# Octomap OcTree file";
            std::istringstream in(bytes);
            std::string line;
            if (!std::getline(in, line) || line.compare(0, magic.size(), magic) != 0)
                reject(path, "does not start with '" + magic + "'");
            Header header;
            bool hasSize = false;
            while (std::getline(in, line))
            {
                std::istringstream words(line);
                std::string keyword;
                if (!(words >> keyword) || keyword[0] == '#')
                    continue;
                if (keyword == "data")
                {
                    header.dataStart = in.tellg() == -1 ? bytes.size() : std::size_t(in.tellg());
                    if (header.treeType.empty() || !hasSize || header.resolution == 0.0)
                        reject(path, "header needs 'id', 'size' and 'res' before 'data'");
                    return header;
                }
                if (keyword == "id")
                {
                    if (!(words >> header.treeType))
                        reject(path, "header line 'id' names no tree type");
                }
                else if (keyword == "size")
                {
                    header.nodes = headerNumber<unsigned long long>(words, keyword, path);
                    hasSize = true;
                }
                else if (keyword == "res")
                {
                    header.resolution = headerNumber<double>(words, keyword, path);
                    if (!std::isfinite(header.resolution) || header.resolution <= 0.0)
                        reject(path, "header's resolution must be finite and > 0");
                }
                else
                    reject(path, "unknown header line '" + line + "'");
            }
            reject(path, "header has no 'data' line");
        }

        /// Walks the node data as OctoMap's reader will, without allocating: counts the nodes and checks
        /// that the tree is no deeper than OctoMap's 16 levels and ends exactly at the end of the file
        /// (OctoMap reads past a truncated file from uninitialised bytes and recurses without a bound).
        class NodeWalk
        {
        public:
            NodeWalk(const std::string &bytes, std::size_t start, Encoding encoding, const std::string &path)
                : bytes_(bytes), position_(start), encoding_(encoding), path_(path)
            {
            }

            unsigned long long countNodes()
            {
                node(0);
                if (position_ != bytes_.size())
                    reject(path_, std::to_string(bytes_.size() - position_) + " bytes after the end of the tree");
                return nodes_;
            }

        private:
            static constexpr unsigned deepest = 16;  // octomap::OcTree's tree depth

            const char *take(std::size_t count)
            {
                if (bytes_.size() - position_ < count)
                    reject(path_, "ends in the middle of its node data (truncated?)");
                position_ += count;
                return bytes_.data() + position_ - count;
            }

            void expectRoomForChildren(unsigned depth, unsigned children) const
            {
                if (children != 0 && depth == deepest)
                    reject(path_, "tree deeper than OctoMap's " + std::to_string(deepest) + " levels");
            }

            void node(unsigned depth)
            {
                ++nodes_;
                encoding_ == Encoding::Binary ? binaryNode(depth) : fullNode(depth);
            }

            /// Two bits per child: 01 occupied leaf, 10 free leaf, 11 inner node (read after both bytes).
            void binaryNode(unsigned depth)
            {
                const auto *pair = reinterpret_cast<const unsigned char *>(take(2));
                const unsigned children = pair[0] | unsigned(pair[1]) << 8;
                expectRoomForChildren(depth, children);
                for (unsigned child = 0; child < 8; ++child)
                {
                    const unsigned code = (children >> (2 * child)) & 3u;
                    nodes_ += code == 1 || code == 2;
                    if (code == 3)
                        node(depth + 1);
                }
            }

            /// A float log-odds value, then one bit per child present.
            void fullNode(unsigned depth)
            {
                float value = 0.0f;
                std::memcpy(&value, take(sizeof value), sizeof value);
                if (!std::isfinite(value))
                    reject(path_, "a node's value is not a finite number");
                const unsigned children = static_cast<unsigned char>(*take(1));
                expectRoomForChildren(depth, children);
                for (unsigned child = 0; child < 8; ++child)
                    if (children & (1u << child))
                        node(depth + 1);
            }

            const std::string &bytes_;
            std::size_t position_;
            Encoding encoding_;
            const std::string &path_;
            unsigned long long nodes_ = 0;
        };

        std::unique_ptr<octomap::OcTree> readTree(const std::string &path, Encoding encoding)
        {
            const std::string bytes = io::readInputFile(path, "octomap '" + path + "'");
            const Header header = readHeader(bytes, encoding, path);
            if (header.treeType != "OcTree")
                reject(path, "holds a '" + header.treeType + "', expected an OcTree");
            const unsigned long long nodes = NodeWalk(bytes, header.dataStart, encoding, path).countNodes();
            if (nodes != header.nodes)
                reject(path, "header claims " + std::to_string(header.nodes) + " nodes, the data holds " +
                                 std::to_string(nodes));
            auto tree = std::make_unique<octomap::OcTree>(header.resolution);
            std::istringstream data(bytes.substr(header.dataStart));
            encoding == Encoding::Binary ? tree->readBinaryData(data) : tree->readData(data);
            return tree;
        }

        Encoding encodingOf(const std::string &path)
        {
            const std::string extension = std::filesystem::path(path).extension().string();
            if (extension == ".bt")
                return Encoding::Binary;
            if (extension == ".ot")
                return Encoding::Full;
            reject(path, "unknown extension '" + extension + "' (expected .bt or .ot)");
        }
    } // namespace

    void writeOctomapBinary(const octomap::OcTree &tree, std::ostream &out)
    {
        out << "# Octomap OcTree binary file\n# (feel free to add / change comments, but leave the first line as it "
               "is!)\n#\nid "
            << tree.getTreeType() << "\nsize " << tree.size() << "\nres " << tree.getResolution() << "\ndata\n";
        tree.writeBinaryData(out);
    }

    std::size_t occupiedLeafCount(const octomap::OcTree &tree)
    {
        std::size_t count = 0;
        for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it)
            count += tree.isNodeOccupied(*it) ? 1 : 0;
        return count;
    }

    std::shared_ptr<const octomap::OcTree> loadOctomap(const std::string &path)
    {
        std::unique_ptr<octomap::OcTree> tree = readTree(path, encodingOf(path));
        if (occupiedLeafCount(*tree) == 0)
            reject(path, "is empty (no occupied voxel)");
        return tree;
    }
} // namespace crplan
