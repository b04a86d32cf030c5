#pragma once
// The sagittal projection of a URDF biped whose legs are known (core/urdf/legdetection.h): lengths, foot,
// masses and joint limits of GaitSwarm's planar biped, at the URDF's zero pose. Pure functions over plain values.
//
// Conventions (docs/urdf-import.md): a world point p becomes (forward, up) = ((p - O) . forward, (p - O) . up), O
// midway between the hip pitch axes; its lateral part (p - O) . left is dropped. A GaitSwarm joint angle is
// q = sign * q_urdf + zeroOffset (radians), sign = +1 when the URDF axis points to the robot's right: GaitSwarm's
// positive angles (hip flexion, knee extension, ankle dorsiflexion) turn about forward x up, which points right.
// zeroOffset is the angle GaitSwarm measures at the URDF's zero pose.

#include "kinematics/robotdescription.h"
#include "urdf/legdetection.h"

#include <array>

namespace gs {

/// Which leg's geometry both GaitSwarm legs take (masses are always both legs' mean, so the total is kept).
enum class LegChoice { Mean, Left, Right };

/// One of GaitSwarm's six joints and where it comes from.
struct ImportedJoint {
    QString urdfJoint;
    int sign = 1;                       ///< +1: the URDF axis points to the robot's right
    double zeroOffset = 0.0;            ///< rad: GaitSwarm's angle at the URDF's zero
    double minRad = 0.0, maxRad = 0.0;  ///< this leg's range in GaitSwarm's convention
    double effort = 0.0;                ///< N m, the URDF's <limit effort>
    double velocity = 0.0;              ///< rad/s, the URDF's <limit velocity>
    QString why;                        ///< how the joint was chosen
};

/// A link's mass and the segment it rides on ("torso", "left thigh", ...).
struct LumpedLink {
    QString link;
    QString segment;
    double mass = 0.0;
};

/// The numbers one leg gives (m), before the legs are merged.
struct LegGeometry {
    double thigh = 0.0, shank = 0.0, ankleHeight = 0.0, heel = 0.0, toe = 0.0;
    double thighLateral = 0.0, shankLateral = 0.0;  ///< the lateral offsets dropped
    Eigen::Vector2d hip = Eigen::Vector2d::Zero();  ///< (forward, up) from O
    bool soleFromGeometry = true;                   ///< false: the foot's link frames placed the sole
};

struct SagittalProjection {
    BipedDescription biped;
    std::array<ImportedJoint, 6> joints;  ///< robot order (kBipedJointNames)
    LegGeometry legs[2];                  ///< left, right
    std::vector<LumpedLink> lumped;       ///< every link with mass, in link order
    double urdfMass = 0.0;                ///< kg, the URDF's total
    double droppedComOffset = 0.0;        ///< m, the largest COM part perpendicular to its segment that was dropped
    double torsoComForward = 0.0;         ///< m, the torso's COM ahead of the hips (dropped: the file keeps its height)
    double comShift = 0.0;  ///< m, forward: how far the dropped offsets move the whole-body COM at the zero pose
    QStringList warnings;
    QString refusal;  ///< non-empty: nothing can be imported (the foot cannot be placed, limits do not overlap)
};

SagittalProjection projectSagittal(const UrdfDescription& d, const MeshBoxes& boxes, const LegStructure& legs,
                                   LegChoice choice = LegChoice::Mean);

}  // namespace gs
