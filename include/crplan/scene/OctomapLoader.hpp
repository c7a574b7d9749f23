#pragma once
// Reading occupancy maps for `type: octomap` obstacles: OctoMap's binary .bt and full .ot files.
#include <iosfwd>
#include <memory>
#include <string>

namespace octomap
{
    class OcTree;
}

namespace crplan
{
    /// Loads a .bt (OcTree::readBinary) or .ot (AbstractOcTree::read, must hold an OcTree) file.
    /// Throws InputError naming the file when it cannot be read, is of another tree type, or has
    /// no occupied leaf (an empty map would silently mean "no obstacle").
    std::shared_ptr<const octomap::OcTree> loadOctomap(const std::string &path);

    /// Writes `tree` in the .bt encoding loadOctomap reads: the bytes of OctoMap's writeBinaryConst,
    /// without the " done." it prints on stderr after every tree (Debian's OctoMap keeps its debug
    /// output). Whether it all arrived is the stream's state.
    void writeOctomapBinary(const octomap::OcTree &tree, std::ostream &out);

    /// Number of occupied leaves (pruned leaves count once, whatever their size).
    std::size_t occupiedLeafCount(const octomap::OcTree &tree);
} // namespace crplan
