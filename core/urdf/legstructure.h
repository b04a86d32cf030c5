#pragma once
// Which URDF joints are GaitSwarm's six, found by structure (core/urdf/legdetection.h): the plain result.

#include "kinematics/jointtable.h"

#include <Eigen/Core>
#include <QMap>
#include <QString>
#include <QStringList>

#include <array>
#include <vector>

namespace gs {

struct UrdfLeg {
    int foot = -1;               ///< the lowest link of the leg at the zero pose (link index)
    std::vector<int> chain;      ///< the joints from the trunk down to `foot`, top first
    std::array<int, 3> pitch{};  ///< hip, knee, ankle pitch joints (joint indices)
    std::array<QString, 3> why;  ///< how each was chosen ("axis ... from the lateral axis", "--map")
    std::vector<int> frozen;     ///< the other moving joints of the chain, held at 0
};

struct LegStructure {
    int trunk = -1;                                      ///< the link both legs hang from
    UrdfLeg legs[2];                                     ///< [0] left, [1] right
    Eigen::Vector3d forward = Eigen::Vector3d::UnitX();  ///< world, unit: the robot faces it
    Eigen::Vector3d up = Eigen::Vector3d::UnitZ();       ///< world, unit: from the ankles to the hips
    Eigen::Vector3d left = Eigen::Vector3d::UnitY();     ///< world, unit: up x forward, from the right hip to the left
    QString sidesFrom;                                   ///< how left was told from right
};

/// --map: GaitSwarm joint name (kBipedJointNames) -> URDF joint name.
using JointMap = QMap<QString, QString>;

}  // namespace gs
