#pragma once
// The planar kinematic model interface: a robot as a function from joint angles to named points.
//
// Units: lengths in metres, masses in kilograms, angles in radians (degrees only at the edges).
// World frame: x forward, y up, angles counter-clockwise positive (seen from the robot's left side).

#include "kinematics/batchworkspace.h"
#include "kinematics/robotdescription.h"

#include <Eigen/Core>
#include <QString>
#include <QStringList>

#include <vector>

namespace gs {

/// One revolute joint: its name and limits in radians (min <= max).
struct JointInfo {
    QString name;
    double minRad = 0.0;
    double maxRad = 0.0;
};

/// A planar robot evaluated in batches: column j of the input is particle j's joint vector.
/// Implementations are immutable after construction and safe to share between threads;
/// every mutable buffer lives in the caller's BatchWorkspace.
class KinematicModel {
public:
    virtual ~KinematicModel() = default;

    int dof() const { return int(m_joints.size()); }
    const std::vector<JointInfo>& joints() const { return m_joints; }
    Eigen::VectorXd lowerLimits() const;  ///< dof() values, radians
    Eigen::VectorXd upperLimits() const;  ///< dof() values, radians

    /// Named points the model computes, in evaluate()'s row order. The last one is always "com".
    const QStringList& pointNames() const { return m_pointNames; }
    int pointIndex(const QString& name) const { return int(m_pointNames.indexOf(name)); }
    int comIndex() const { return int(m_pointNames.size()) - 1; }

    /// Named angles (radians; each model documents its reference: a chain's "<joint>_abs" from +x, the
    /// biped's torso pitch from vertical and sole angles from horizontal), in evaluate()'s row order.
    const QStringList& angleNames() const { return m_angleNames; }
    int angleIndex(const QString& name) const { return int(m_angleNames.indexOf(name)); }

    double totalMass() const { return m_totalMass; }

    /// The model's own length, m (> 0): what the solver's relative thresholds multiply, so that a robot and the
    /// same robot scaled by k (targets scaled too) are solved alike. Each model documents its choice (a chain: the
    /// sum of its link lengths, its reach; the biped: its leg, thigh + shank + ankle height). Scaled with the robot.
    virtual double lengthScale() const = 0;

    /// Sizes `ws` for `particles` columns (allocates only when the size changes).
    void prepare(BatchWorkspace& ws, int particles) const;

    /// Forward kinematics and centre of mass (eq. 5, 12-13) for every column of `q` (dof() x P).
    /// `ws` must have been prepared for P particles. Allocates nothing.
    virtual void evaluate(const Eigen::Ref<const Eigen::MatrixXd>& q, BatchWorkspace& ws) const = 0;

    /// Analytic derivatives at the pose evaluated into column `col` of `ws`: for each of `pointRows` two rows of `J`
    /// (d x / dq, d y / dq), then for each of `angleRows` one row (d angle / dq); J is (2 points + angles) x dof.
    /// Returns false when the model has no analytic form (callers then differentiate numerically).
    /// Allocates nothing.
    virtual bool jacobian(const BatchWorkspace& /*ws*/, int /*col*/, const std::vector<int>& /*pointRows*/,
                          const std::vector<int>& /*angleRows*/, Eigen::Ref<Eigen::MatrixXd> /*J*/) const
    {
        return false;
    }

    /// Convenience for one pose (allocates a workspace; not for hot loops).
    struct Pose {
        std::vector<Eigen::Vector2d> points;  ///< in pointNames() order
        std::vector<double> angles;           ///< in angleNames() order
        Eigen::Vector2d point(const KinematicModel& m, const QString& name) const
        {
            return points.at(size_t(m.pointIndex(name)));
        }
        Eigen::Vector2d com() const { return points.back(); }
    };
    Pose pose(const Eigen::Ref<const Eigen::VectorXd>& q) const;

protected:
    /// Adds each point mass at its named point (m_pointNames must be complete) to the total mass. A point that
    /// does not exist, or the COM itself, is a programming error (file readers and validate() reject it first).
    void addPointMasses(const std::vector<PointMass>& masses);
    /// The COM rows of `ws` hold the segments' mass-weighted sum: adds the point masses and divides by the total
    /// mass (eq. 5). A massless model puts its COM on the point at `fallbackRow`.
    void finishCom(BatchWorkspace& ws, int fallbackRow) const;

    std::vector<JointInfo> m_joints;
    QStringList m_pointNames;
    QStringList m_angleNames;
    double m_totalMass = 0.0;
    std::vector<std::pair<int, double>> m_extraMasses;  ///< (point row, kg)
};

}  // namespace gs
