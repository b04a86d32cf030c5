#pragma once
// Closed-form inverse kinematics of a planar 2-link arm: the independent truth the tests hold IK-PSO to.
// Tip = (l1 cos q1 + l2 cos(q1+q2), l1 sin q1 + l2 sin(q1+q2)) from the base (eq. 12).

#include <Eigen/Core>

#include <cmath>
#include <optional>

namespace gs::test {

/// Both elbow branches (q2 >= 0 first, then q2 <= 0) of a reachable target; nullopt when unreachable.
inline std::optional<std::pair<Eigen::Vector2d, Eigen::Vector2d>> twoLinkIk(double l1, double l2, Eigen::Vector2d t)
{
    const double d2 = t.squaredNorm();
    const double c2 = (d2 - l1 * l1 - l2 * l2) / (2.0 * l1 * l2);
    if (c2 < -1.0 - 1e-12 || c2 > 1.0 + 1e-12)
        return std::nullopt;
    const double q2 = std::acos(std::clamp(c2, -1.0, 1.0));
    auto branch = [&](double q2b) {
        const double q1 = std::atan2(t.y(), t.x()) - std::atan2(l2 * std::sin(q2b), l1 + l2 * std::cos(q2b));
        return Eigen::Vector2d(std::remainder(q1, 2.0 * M_PI), q2b);
    };
    return std::make_pair(branch(q2), branch(-q2));
}

inline Eigen::Vector2d twoLinkTip(double l1, double l2, double q1, double q2)
{
    return {l1 * std::cos(q1) + l2 * std::cos(q1 + q2), l1 * std::sin(q1) + l2 * std::sin(q1 + q2)};
}

}  // namespace gs::test
