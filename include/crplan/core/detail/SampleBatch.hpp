#pragma once
// The body samples of up to kMaxLanes sections that start from one base frame (a prefix's
// siblings in the greedy planner's prefix tree), stored coordinate by coordinate so that loops
// over the lanes vectorise: each section is one lane. Each lane also carries its arc chords'
// sagitta, by which their capsules are grown (docs/kinematics.md §3 "A conservative body").
#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace crplan
{
    class SampleBatch
    {
    public:
        /// Enough for a full neighbourhood's 27 variants of one section.
        static constexpr std::size_t kMaxLanes = 32;

        /// `points` per lane: the shared base point (point 0), then one section's samples.
        explicit SampleBatch(std::size_t points = 0) { reshape(points); }

        void reshape(std::size_t points)
        {
            points_ = points;
            for (std::vector<double> &c : xyz_)
                c.resize(points * kMaxLanes);
        }

        std::size_t points() const { return points_; }
        std::size_t lanes() const { return lanes_; }
        /// At most kMaxLanes.
        void setLanes(std::size_t lanes) { lanes_ = lanes; }
        /// lanes() rounded up to whole blocks of four: the lanes that batch loops fill (those past
        /// lanes() repeat a real one), so that they run without remainders.
        std::size_t paddedLanes() const { return (lanes_ + 3) / 4 * 4; }

        /// Coordinate r (0 = x, 1 = y, 2 = z) of point j, one per lane.
        double *coordinate(int r, std::size_t j) { return xyz_[r].data() + j * kMaxLanes; }
        const double *coordinate(int r, std::size_t j) const { return xyz_[r].data() + j * kMaxLanes; }
        const double *x(std::size_t j) const { return coordinate(0, j); }
        const double *y(std::size_t j) const { return coordinate(1, j); }
        const double *z(std::size_t j) const { return coordinate(2, j); }

        Eigen::Vector3d point(std::size_t j, std::size_t lane) const
        {
            return {x(j)[lane], y(j)[lane], z(j)[lane]};
        }
        void setPoint(std::size_t j, std::size_t lane, const Eigen::Vector3d &p)
        {
            for (int r = 0; r < 3; ++r)
                coordinate(r, j)[lane] = p[r];
        }

        /// The segments from point j − 1 to point j, j = 1 … arcSegments(), are chords of the
        /// section's arc; those after it are straight (the dead length).
        std::size_t arcSegments() const { return arcSegments_; }
        void setArcSegments(std::size_t count) { arcSegments_ = count; }
        /// Lane l's chord sagitta (arcChordSagitta): what the capsules of its arc chords add to the radius.
        double sagitta(std::size_t lane) const { return sagitta_[lane]; }
        void setSagitta(std::size_t lane, double h) { sagitta_[lane] = h; }
        /// The growth of lane l's capsule from point j − 1 to point j (j ≥ 1).
        double growth(std::size_t j, std::size_t lane) const { return j <= arcSegments_ ? sagitta_[lane] : 0.0; }

        /// One lane holding the chain points[0…count−1], whose first `arcSegments` segments are arc
        /// chords of sagitta `sagitta`.
        void assign(const Eigen::Vector3d *points, std::size_t count, std::size_t arcSegments, double sagitta)
        {
            if (count != points_)
                reshape(count);
            lanes_ = 1;
            arcSegments_ = arcSegments;
            sagitta_[0] = sagitta;
            for (std::size_t j = 0; j < count; ++j)
                setPoint(j, 0, points[j]);
        }

    private:
        std::size_t points_{0};
        std::size_t lanes_{0};
        std::size_t arcSegments_{0};
        double sagitta_[kMaxLanes]{};
        std::vector<double> xyz_[3]; ///< x, y, z: [j · kMaxLanes + lane]
    };
} // namespace crplan
