#pragma once
// A Euclidean distance field of one octomap or mesh obstacle on a regular world-aligned grid, for
// the potentials' obstacle terms (docs/potentials.md §4.4): distances looked up and trilinearly
// interpolated instead of measured. Validity never reads it.
#include "crplan/scene/Scene.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <limits>
#include <string>
#include <vector>

namespace crplan
{
    /// `$CRPLAN_CACHE_DIR`, else `$XDG_CACHE_HOME/crplan`, else `$HOME/.cache/crplan`, with
    /// `/distance-fields` appended; empty when none of them is set.
    std::string defaultCacheDirectory();

    struct DistanceFieldOptions
    {
        /// Cell edge (world units); 0 picks the default: an octomap's voxel (times its scale), for
        /// meshes the arm's reach / 128, doubled until the grid has at most kMaxCells cells.
        double resolution{0.0};
        /// Where built fields are kept between runs (never in the repository); empty = no cache.
        std::string cacheDirectory{defaultCacheDirectory()};
        /// Told, once per entry, that a cache entry was unreadable, corrupt or another source's and
        /// is being built anew; by default a warning on stderr.
        std::function<void(const std::string &)> report{reportOnStandardError};

        static void reportOnStandardError(const std::string &message);

        static constexpr double kMaxCells = 16e6;
    };

    /// How far a field's value may be from the exact distance D to its obstacle (world units,
    /// docs/potentials.md §4.4 "Error bound"): at any point p of the reach box,
    /// D(p) ≥ min(value − over, band) and, inside the grid, D(p) ≤ value + under.
    struct FieldErrors
    {
        double over{0.0};  ///< how much the value may exceed D
        double under{0.0}; ///< how much it may fall short of D
        /// The least distance from the reach box to any part of the obstacle the grid leaves out.
        double band{std::numeric_limits<double>::infinity()};
    };

    /// Distances from the obstacle's occupied cells, sampled at cell centres origin + (i + ½)·h.
    /// Inside the grid the value agrees with the exact distance to the obstacle within errors();
    /// past the grid it continues as the distance to the nearest grid centre plus that centre's
    /// value (an upper bound, continuous). An obstacle with nothing occupied gives +inf.
    class DistanceField
    {
    public:
        DistanceField() = default;
        DistanceField(Eigen::Vector3d origin, double resolution, Eigen::Vector3i cells, std::vector<float> values,
                      FieldErrors errors);

        double resolution() const { return h_; }
        const Eigen::Vector3i &cells() const { return n_; }
        std::size_t cellCount() const { return values_.size(); }
        std::size_t bytes() const { return values_.size() * sizeof(float); }
        /// The world box the cells cover.
        Eigen::AlignedBox3d bounds() const { return {origin_, origin_ + h_ * n_.cast<double>()}; }
        /// The proven bounds on the value's error (docs/potentials.md §4.4 "Error bound").
        const FieldErrors &errors() const { return errors_; }
        /// |value − exact distance| inside the grid: the larger of errors().over and .under.
        double errorBound() const { return std::max(errors_.over, errors_.under); }
        /// Cell (x, y, z)'s value (world units).
        float value(int x, int y, int z) const { return values_[index(x, y, z)]; }

        /// Trilinearly interpolated distance at `p` (world units).
        double distance(double px, double py, double pz) const;
        double distance(const Eigen::Vector3d &p) const { return distance(p.x(), p.y(), p.z()); }
        /// The same for `double` or for four points at once (Lanes4); defined in detail/FieldLookup.hpp.
        template <class T> T distanceAt(const T &px, const T &py, const T &pz) const;

        /// Writes the field in a binary form that load() reads, whole or not at all (crplan/io):
        /// a header with `source`, the key of what it was built from (0: unknown), the grid and the
        /// error bounds, then the values, then a CRC-32 of all that. InputError naming the file on
        /// I/O failure.
        void save(const std::string &path, std::uint64_t source = 0) const;
        /// The same bytes into `out` (e.g. an io::OutputFile's stream, committed with other files).
        void writeTo(std::ostream &out, std::uint64_t source = 0) const;
        /// The field save() wrote; InputError naming the file when it is not a regular file or not
        /// a field, is truncated or overlong, fails its checksum, or (`source` not 0) was saved
        /// with another source key.
        static DistanceField load(const std::string &path, std::uint64_t source = 0);

    private:
        std::size_t index(int x, int y, int z) const
        {
            return (std::size_t(z) * std::size_t(n_.y()) + std::size_t(y)) * std::size_t(n_.x()) + std::size_t(x);
        }

        Eigen::Vector3d origin_{Eigen::Vector3d::Zero()};
        double h_{1.0}, inverse_{1.0};
        Eigen::Vector3i n_{Eigen::Vector3i::Zero()};
        double last_[3]{0.0, 0.0, 0.0}; ///< n − 1 per axis: the last centre's index
        std::vector<float> values_;     ///< [(z · ny + y) · nx + x]
        FieldErrors errors_;
    };

    /// What building a field took.
    struct DistanceFieldBuild
    {
        DistanceField field;
        double seconds{0.0};   ///< to build, or to read from the cache
        bool fromCache{false};
        std::string cacheFile; ///< empty without a cache
    };

    /// The field of an octomap or mesh obstacle over the part of the world the arm of `robot` can
    /// reach (Scene::bounds()' reach box) near the obstacle: its occupied bounds grown by 32 cells,
    /// within the reach box grown by 32 cells. Octomaps count their occupied leaves, meshes are
    /// voxelised (Voxelizer.hpp). Reads and writes the cache of `options` when it names one (keyed
    /// by the obstacle's contents, pose, scale, the region and the resolution: the key names the
    /// file and is kept in it). Every entry read is checked (its key, grid and checksum); one that
    /// fails is reported (options.report), removed and built anew, never used. Throws InputError
    /// for other obstacle types or a non-positive resolution.
    DistanceFieldBuild buildDistanceField(const Obstacle &obstacle, const Robot &robot,
                                          const DistanceFieldOptions &options);

    /// Whether buildDistanceField takes obstacles of this type (octomaps and meshes).
    bool hasDistanceField(Obstacle::Type type);
} // namespace crplan
