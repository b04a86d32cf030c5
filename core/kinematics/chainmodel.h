#pragma once
// A planar serial chain of revolute joints (eq. 12): the first angle from the base's +x axis,
// each next one relative to the previous link.

#include "kinematics/kinematicmodel.h"
#include "kinematics/robotdescription.h"

namespace gs {

/// Points: "base", then one per joint (its position, named after the joint), "tip", "com".
/// Angles: "<joint>_abs" for each link (absolute direction of the link the joint drives).
class ChainModel final : public KinematicModel {
public:
    explicit ChainModel(ChainDescription description);
    const ChainDescription& description() const { return m_desc; }
    void evaluate(const Eigen::Ref<const Eigen::MatrixXd>& q, BatchWorkspace& ws) const override;
    /// The sum of the link lengths, m: the chain's reach (no tip is ever farther from the base).
    double lengthScale() const override { return m_reach; }
    /// d p / d q_i = perp(p - joint_i) for every joint i upstream of p (perp(x, y) = (-y, x)); the COM's is the
    /// mass-weighted sum over what lies downstream; an absolute link angle's is 1 for every joint up to it.
    bool jacobian(const BatchWorkspace& ws, int col, const std::vector<int>& pointRows,
                  const std::vector<int>& angleRows, Eigen::Ref<Eigen::MatrixXd> J) const override;

private:
    ChainDescription m_desc;
    double m_reach = 0.0;
};

}  // namespace gs
