#include "crplan/render/detail/WeightOctantLayout.hpp"

#include <algorithm>
#include <cmath>

namespace crplan
{
    namespace
    {
        // Isometric picture coordinates (right, up) of a point; the axes drawn reach 1.25.
        Eigen::Vector2d isometric(const Eigen::Vector3d &p)
        {
            const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
            return {(p.y() - p.x()) * c, p.z() - (p.x() + p.y()) * s};
        }
        constexpr double halfWidth = 1.25 * 0.866 + 0.1;   // |u| of an axis end plus room for its label
        constexpr double below = 1.25 * 0.5 + 0.1, above = 1.25 + 0.1;
    } // namespace

    detail::OctantProjection::OctantProjection(double width, double height)
    {
        // Leave the top for the title and the left for the legend.
        const double top = 0.08 * height, left = 0.22 * width, right = 0.03 * width, bottom = 0.04 * height;
        const double usableWidth = width - left - right, usableHeight = height - top - bottom;
        scale_ = std::min(usableWidth / (2 * halfWidth), usableHeight / (above + below));
        origin_ = {left + 0.5 * usableWidth, top + 0.5 * usableHeight + 0.5 * (above - below) * scale_};
    }

    Eigen::Vector2d detail::OctantProjection::toPixel(const Eigen::Vector3d &point) const
    {
        const Eigen::Vector2d q = isometric(point);
        return {origin_.x() + scale_ * q.x(), origin_.y() - scale_ * q.y()};
    }
} // namespace crplan
