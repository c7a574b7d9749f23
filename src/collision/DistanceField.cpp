#include "crplan/collision/DistanceField.hpp"

#include "crplan/collision/Voxelizer.hpp"
#include "crplan/collision/detail/FieldLookup.hpp"
#include "crplan/collision/detail/GridDistanceTransform.hpp"
#include "crplan/collision/detail/OctreeGeometry.hpp"
#include "crplan/core/Error.hpp"
#include "crplan/io/OutputFile.hpp"
#include "crplan/scene/ObstacleGeometry.hpp"

#include <boost/crc.hpp>
#include <octomap/OcTree.h>

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>


namespace crplan
{
    namespace
    {
        // 2: with its FieldErrors; 3: with the source key and a CRC-32.
        constexpr char kMagic[8] = {'C', 'R', 'P', 'D', 'F', 'L', 'D', '3'};
        constexpr double kBandCells = 32.0; ///< cells of the grid around the obstacle and the reach box

        /// FNV-1a over byte strings: a stable key for the cache (std::hash may change between builds).
        class ContentKey
        {
        public:
            void add(const void *data, std::size_t size)
            {
                const auto *bytes = static_cast<const unsigned char *>(data);
                for (std::size_t i = 0; i < size; ++i)
                    hash_ = (hash_ ^ bytes[i]) * 1099511628211ull;
            }
            template <class T> void add(const T &value) { add(&value, sizeof value); }
            std::uint64_t value() const { return hash_; }

        private:
            std::uint64_t hash_{14695981039346656037ull};
        };

        /// Where the obstacle's cells sit: an octomap's voxel boundaries (unrotated maps then
        /// give each voxel whole cells), the world origin for voxelised meshes.
        Eigen::Vector3d gridAnchor(const Obstacle &obstacle)
        {
            return obstacle.type == Obstacle::Type::Octomap ? Eigen::Vector3d(obstacle.pose.translation())
                                                            : Eigen::Vector3d::Zero();
        }

        Eigen::AlignedBox3d occupiedWorldBounds(const Obstacle &obstacle)
        {
            if (obstacle.type == Obstacle::Type::Mesh)
                return obstacle.bounds();
            const Eigen::AlignedBox3d local = detail::occupiedBounds(*obstacle.octree);
            if (local.isEmpty())
                return local;
            return transformedBox({obstacle.scale * local.min(), obstacle.scale * local.max()}, obstacle.pose);
        }

        double defaultResolution(const Obstacle &obstacle, const Robot &robot)
        {
            return obstacle.type == Obstacle::Type::Octomap ? obstacle.octree->getResolution() * obstacle.scale
                                                            : robot.reach() / 128.0;
        }

        Eigen::AlignedBox3d grown(const Eigen::AlignedBox3d &box, double by)
        {
            return {box.min() - Eigen::Vector3d::Constant(by), box.max() + Eigen::Vector3d::Constant(by)};
        }

        /// The grid at resolution h: origin on the anchor's lattice, at least two cells per axis.
        detail::OccupancyGrid gridAt(const Eigen::AlignedBox3d &occupied, const Eigen::AlignedBox3d &reach,
                             const Eigen::Vector3d &anchor, double h)
        {
            const Eigen::AlignedBox3d region =
                grown(occupied, kBandCells * h).intersection(grown(reach, kBandCells * h));
            const Eigen::Vector3d origin = anchor + h * ((region.min() - anchor) / h).array().floor().matrix();
            Eigen::Vector3i n;
            for (int r = 0; r < 3; ++r)
                n[r] = std::max(2, int(std::ceil((region.max()[r] - origin[r]) / h)));
            return {origin, h, n};
        }

        double cellCount(const detail::OccupancyGrid &grid)
        {
            return double(grid.n.x()) * double(grid.n.y()) * double(grid.n.z());
        }

        std::uint64_t cacheKey(const Obstacle &obstacle, const detail::OccupancyGrid &grid)
        {
            ContentKey key;
            key.add(kMagic, sizeof kMagic);
            key.add(obstacle.type);
            if (obstacle.type == Obstacle::Type::Octomap)
            {
                // What the field depends on: the occupied leaves (key and depth) at the map's resolution;
                // not the map's .bt bytes, whose OctoMap writer prints " done." on stderr.
                const octomap::OcTree &tree = *obstacle.octree;
                key.add(tree.getResolution());
                for (auto leaf = tree.begin_leafs(); leaf != tree.end_leafs(); ++leaf)
                    if (tree.isNodeOccupied(*leaf))
                    {
                        const octomap::OcTreeKey cell = leaf.getKey();
                        key.add(cell[0]);
                        key.add(cell[1]);
                        key.add(cell[2]);
                        key.add(leaf.getDepth());
                    }
            }
            else
            {
                key.add(obstacle.mesh->vertices.data(), obstacle.mesh->vertices.size() * sizeof(Eigen::Vector3d));
                key.add(obstacle.mesh->triangles.data(), obstacle.mesh->triangles.size() * sizeof(Eigen::Vector3i));
                key.add(obstacle.solid); // a solid's field is 0 inside, a surface's only on it
            }
            key.add(obstacle.pose.matrix().data(), 16 * sizeof(double));
            key.add(obstacle.scale);
            key.add(grid.origin.data(), 3 * sizeof(double));
            key.add(grid.h);
            key.add(grid.n.data(), 3 * sizeof(int));
            return key.value();
        }

        std::string hex(std::uint64_t key)
        {
            std::ostringstream out;
            out << std::hex << key;
            return out.str();
        }

        /// docs/potentials.md §4.4 "Error bound", with ρ = √3·h/2 (half a cell diagonal). At a centre
        /// c the value f(c) is within ρ of D(c) both ways (every point of the obstacle lies in a
        /// marked cell, every marked centre within ρ0 ≤ ρ of the obstacle; ρ0 = 0 when the marked
        /// cells are the leaves' volume). Interpolating with weights w_i at centres c_i (Σ w_i c_i = p):
        /// over: f(c_i) ≤ |c_i − m| for the marked centre m nearest p's nearest obstacle point, so
        ///   value ≤ √(Σ w_i |c_i − m|²) = √(|p − m|² + V) ≤ √((D + ρ)² + ρ²) ≤ D + √2·ρ
        ///   (V = Σ w_i |c_i − p|² ≤ 3h²/4 = ρ²);
        /// under: value ≥ Σ w_i (D(c_i) − ρ0) ≥ D − Σ w_i |c_i − p| − ρ0 ≥ D − ρ − ρ0.
        /// Both grow by the placement's displacement and by the float values' rounding.
        FieldErrors fieldErrors(const detail::OccupancyGrid &grid, const detail::LeafMarking &marking, const std::vector<float> &values)
        {
            const double rho = 0.5 * std::sqrt(3.0) * grid.h;
            float largest = 0.0f;
            for (const float v : values)
                if (std::isfinite(v))
                    largest = std::max(largest, v);
            const double rounding = std::ldexp(double(largest), -23) + 1e-12 * grid.h;
            FieldErrors errors;
            errors.over = std::sqrt(2.0) * rho + marking.displacement + rounding;
            errors.under = rho + (marking.onCells ? 0.0 : rho) + marking.displacement + rounding;
            // The region is the occupied box and the reach box, each grown by kBandCells cells,
            // intersected: what it leaves out is that far from the reach box, and a point of the
            // reach box past the last centres is a cell less from anything the grid holds.
            errors.band = (kBandCells - 1.0) * grid.h;
            return errors;
        }

        DistanceField computeField(const Obstacle &obstacle, detail::OccupancyGrid grid)
        {
            // Meshes: world-unit voxels on the grid's own cells (the grid's origin is on the voxel
            // lattice); a voxel's centre is marked within ρ of the mesh, so not onCells.
            const detail::LeafMarking marking =
                obstacle.type == Obstacle::Type::Octomap
                    ? detail::markOccupiedLeaves(*obstacle.octree, obstacle.pose, obstacle.scale, grid)
                    : detail::LeafMarking{false, detail::markOccupiedLeaves(*voxelize({obstacle}, grid.bounds(), grid.h),
                                                            Eigen::Isometry3d::Identity(), 1.0, grid)
                                             .displacement};
            std::vector<float> values = detail::euclideanDistances(grid);
            const FieldErrors errors = fieldErrors(grid, marking, values);
            return {grid.origin, grid.h, grid.n, std::move(values), errors};
        }

        /// The file's fixed part before the values.
        struct FieldHeader
        {
            char magic[sizeof kMagic];
            std::uint64_t source;
            double origin[3];
            double h;
            std::int32_t n[3];
            std::int32_t reserved; ///< 0; no padding, so every byte is written
            double over, under, band;
        };
        static_assert(sizeof(FieldHeader) == 88, "the file layout");

        /// The regular file's bytes; InputError naming it otherwise (a FIFO would block the read).
        std::string readFieldFile(const std::string &path)
        {
            std::error_code error;
            const std::filesystem::file_status status = std::filesystem::status(path, error);
            if (!std::filesystem::is_regular_file(status))
                throw InputError("distance field '" + path + "': " +
                                 (std::filesystem::exists(status) ? "not a regular file" : "no such file"));
            std::ifstream in(path, std::ios::binary);
            std::ostringstream bytes;
            if (in)
                bytes << in.rdbuf();
            if (!in)
                throw InputError("distance field '" + path + "': cannot read");
            return bytes.str();
        }

        std::uint32_t checksum(const char *data, std::size_t size)
        {
            boost::crc_32_type crc;
            crc.process_bytes(data, size);
            return crc.checksum();
        }
    } // namespace

    void DistanceFieldOptions::reportOnStandardError(const std::string &message)
    {
        std::cerr << "crplan: warning: " << message << "\n";
    }

    std::string defaultCacheDirectory()
    {
        std::string base;
        if (const char *dir = std::getenv("CRPLAN_CACHE_DIR"); dir && *dir)
            base = dir;
        else if (const char *xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg)
            base = std::string(xdg) + "/crplan";
        else if (const char *home = std::getenv("HOME"); home && *home)
            base = std::string(home) + "/.cache/crplan";
        return base.empty() ? base : base + "/distance-fields";
    }

    DistanceField::DistanceField(Eigen::Vector3d origin, double resolution, Eigen::Vector3i cells,
                                 std::vector<float> values, FieldErrors errors)
        : origin_(std::move(origin))
        , h_(resolution)
        , inverse_(1.0 / resolution)
        , n_(std::move(cells))
        , values_(std::move(values))
        , errors_(errors)
    {
        if (n_.minCoeff() < 2 || values_.size() != std::size_t(n_.x()) * std::size_t(n_.y()) * std::size_t(n_.z()))
            throw InputError("distance field: " + std::to_string(values_.size()) + " values for a grid of " +
                             std::to_string(n_.x()) + " × " + std::to_string(n_.y()) + " × " +
                             std::to_string(n_.z()) + " cells (at least 2 per axis)");
        for (int r = 0; r < 3; ++r)
            last_[r] = double(n_[r] - 1);
    }

    double DistanceField::distance(double px, double py, double pz) const
    {
        return values_.empty() ? std::numeric_limits<double>::infinity() : distanceAt(px, py, pz);
    }

    void DistanceField::save(const std::string &path, std::uint64_t source) const
    {
        // Each writer has its own temporary, so concurrent builds of one field (parallel tests)
        // never mix and a reader never sees half a file.
        io::OutputFile file(path, "distance field");
        writeTo(file.stream(), source);
        file.commit();
    }

    void DistanceField::writeTo(std::ostream &out, std::uint64_t source) const
    {
        FieldHeader header{};
        std::copy(kMagic, kMagic + sizeof kMagic, header.magic);
        header.source = source;
        for (int r = 0; r < 3; ++r)
        {
            header.origin[r] = origin_[r];
            header.n[r] = n_[r];
        }
        header.h = h_;
        header.over = errors_.over;
        header.under = errors_.under;
        header.band = errors_.band;
        const char *values = reinterpret_cast<const char *>(values_.data());
        boost::crc_32_type crc;
        crc.process_bytes(&header, sizeof header);
        crc.process_bytes(values, bytes());
        const std::uint32_t sum = crc.checksum();
        out.write(reinterpret_cast<const char *>(&header), sizeof header);
        out.write(values, std::streamsize(bytes()));
        out.write(reinterpret_cast<const char *>(&sum), sizeof sum);
    }

    DistanceField DistanceField::load(const std::string &path, std::uint64_t source)
    {
        const std::string bytes = readFieldFile(path);
        const std::string name = "distance field '" + path + "': ";
        FieldHeader header{};
        if (bytes.size() < sizeof header || !std::equal(kMagic, kMagic + sizeof kMagic, bytes.data()))
            throw InputError(name + "not a crplan distance field (of this version)");
        std::memcpy(&header, bytes.data(), sizeof header);
        const Eigen::Vector3d origin(header.origin[0], header.origin[1], header.origin[2]);
        const Eigen::Vector3i n(header.n[0], header.n[1], header.n[2]);
        const FieldErrors errors{header.over, header.under, header.band};
        const double cells = double(n.x()) * n.y() * n.z();
        if (!origin.allFinite() || !std::isfinite(header.h) || !(header.h > 0.0) || n.minCoeff() < 2 ||
            cells > 64 * DistanceFieldOptions::kMaxCells || !(errors.over >= 0.0) || !(errors.under >= 0.0) ||
            !(errors.band >= 0.0))
            throw InputError(name + "malformed header");
        const std::size_t count = std::size_t(n.x()) * std::size_t(n.y()) * std::size_t(n.z());
        const std::size_t size = sizeof header + count * sizeof(float) + sizeof(std::uint32_t);
        if (bytes.size() != size)
            throw InputError(name + std::to_string(bytes.size()) + " bytes, " +
                             (bytes.size() < size ? "truncated" : "overlong") + " (its grid needs " +
                             std::to_string(size) + ")");
        std::uint32_t stored = 0;
        std::memcpy(&stored, bytes.data() + size - sizeof stored, sizeof stored);
        if (stored != checksum(bytes.data(), size - sizeof stored))
            throw InputError(name + "its checksum does not match its contents (corrupt)");
        if (source != 0 && header.source != source)
            throw InputError(name + "built from another obstacle, pose, scale or grid (source key " +
                             hex(header.source) + ", expected " + hex(source) + ")");
        std::vector<float> values(count);
        std::memcpy(values.data(), bytes.data() + sizeof header, count * sizeof(float));
        return {origin, header.h, n, std::move(values), errors};
    }

    bool hasDistanceField(Obstacle::Type type)
    {
        return type == Obstacle::Type::Octomap || type == Obstacle::Type::Mesh;
    }

    DistanceFieldBuild buildDistanceField(const Obstacle &obstacle, const Robot &robot,
                                          const DistanceFieldOptions &options)
    {
        if (!hasDistanceField(obstacle.type))
            throw InputError(std::string("distance field: obstacle '") + obstacle.name + "' is a " +
                             toString(obstacle.type) + "; only octomaps and meshes have one");
        double h = options.resolution > 0.0 ? options.resolution : defaultResolution(obstacle, robot);
        if (!std::isfinite(h) || !(h > 0.0) || options.resolution < 0.0)
            throw InputError("distance field: resolution must be a finite number > 0, got " +
                             std::to_string(options.resolution));
        const auto start = std::chrono::steady_clock::now();
        const auto seconds = [&start]
        { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
        DistanceFieldBuild build;
        const Eigen::AlignedBox3d occupied = occupiedWorldBounds(obstacle);
        if (occupied.isEmpty())
            return build; // nothing to be near: +inf everywhere
        const Eigen::Vector3d base = robot.base().translation();
        const Eigen::AlignedBox3d reach(base - Eigen::Vector3d::Constant(robot.reach()),
                                        base + Eigen::Vector3d::Constant(robot.reach()));
        detail::OccupancyGrid grid = gridAt(occupied, reach, gridAnchor(obstacle), h);
        while (cellCount(grid) > DistanceFieldOptions::kMaxCells)
        {
            h *= 2.0; // doubling keeps an octomap's coarser cells on its voxel boundaries
            grid = gridAt(occupied, reach, gridAnchor(obstacle), h);
        }
        const std::uint64_t key = cacheKey(obstacle, grid);
        if (!options.cacheDirectory.empty())
            build.cacheFile = options.cacheDirectory + "/" + hex(key) + ".field";
        std::error_code missing;
        if (!build.cacheFile.empty() && std::filesystem::symlink_status(build.cacheFile, missing).type() !=
                                            std::filesystem::file_type::not_found)
        {
            try
            {
                build.field = DistanceField::load(build.cacheFile, key);
                if (build.field.bounds().min() != grid.origin || build.field.resolution() != grid.h ||
                    build.field.cells() != grid.n)
                    throw InputError("distance field '" + build.cacheFile + "': not on the grid its name says");
                build.fromCache = true;
                build.seconds = seconds();
                return build;
            }
            catch (const InputError &e)
            {
                // Never used; replaced below, so reported once.
                if (options.report)
                    options.report(std::string(e.what()) + "; building the field anew");
                std::error_code ignored;
                std::filesystem::remove(build.cacheFile, ignored);
            }
        }
        build.field = computeField(obstacle, std::move(grid));
        build.seconds = seconds();
        if (!build.cacheFile.empty())
        {
            // A cache that cannot be written only costs the next run the build.
            std::error_code error;
            std::filesystem::create_directories(options.cacheDirectory, error);
            try
            {
                build.field.save(build.cacheFile, key);
            }
            catch (const InputError &)
            {
                build.cacheFile.clear();
            }
        }
        return build;
    }
} // namespace crplan
