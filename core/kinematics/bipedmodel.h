#pragma once
// The planar biped in the sagittal plane, rooted at its stance foot (the paper's "support leg is fixed").
//
// Angle conventions (see docs/conventions.md): all angles counter-clockwise positive seen from the
// robot's left side, robot facing +x. At q = 0 the robot stands straight: legs vertical, torso upright,
// feet flat. Hip: thigh relative to the torso axis (flexion, thigh forward, is positive). Knee: shank
// relative to the thigh (flexion is negative). Ankle: sole relative to the shank's normal
// (dorsiflexion, toes up, is positive). The stance sole is flat on the ground at `stanceFoot`.

#include "kinematics/kinematicmodel.h"
#include "kinematics/robotdescription.h"
#include "kinematics/side.h"

namespace gs {

/// Points: hip, torso_top, {stance,swing,left,right}_{knee,ankle,foot,toe,heel}, com.
/// "foot" is the sole point under the ankle. Angles: torso_pitch (torso axis from vertical; 0 upright,
/// positive leaning back), {left,right,stance,swing}_sole (sole from horizontal; 0 level).
class BipedModel final : public KinematicModel {
public:
    static constexpr int kDof = 6;
    enum Joint { LeftHip, LeftKnee, LeftAnkle, RightHip, RightKnee, RightAnkle };

    BipedModel(BipedDescription description, Side stance, Eigen::Vector2d stanceFoot = {0.0, 0.0});

    const BipedDescription& description() const { return m_desc; }
    Side stance() const { return m_stance; }
    Eigen::Vector2d stanceFoot() const { return m_stanceFoot; }

    void evaluate(const Eigen::Ref<const Eigen::MatrixXd>& q, BatchWorkspace& ws) const override;
    /// The leg, m: thigh + shank + ankle height (the hip's height above the sole, standing straight).
    double lengthScale() const override;
    /// Every point is a constant plus lengths along the six segment directions A_s (and their normals), and each
    /// A_s is linear in q: d p / d q = sum_s d p / d A_s * d A_s / d q.
    bool jacobian(const BatchWorkspace& ws, int col, const std::vector<int>& pointRows,
                  const std::vector<int>& angleRows, Eigen::Ref<Eigen::MatrixXd> J) const override;

private:
    BipedDescription m_desc;
    Side m_stance;
    Eigen::Vector2d m_stanceFoot;
};

}  // namespace gs
