#pragma once
// A URDF robot as plain GaitSwarm values (read by core/urdf/urdfreader.h): the links and joints of its tree, with
// the numbers the import uses. SI units and radians, as in the URDF. No urdfdom type appears here or after it.

#include <Eigen/Geometry>
#include <QString>

#include <vector>

namespace gs {

/// One collision shape of a link, in the link's frame.
struct UrdfShape {
    enum class Kind { Box, Cylinder, Sphere, Mesh };
    Kind kind = Kind::Box;
    Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  ///< shape frame in the link frame (m)
    Eigen::Vector3d size = Eigen::Vector3d::Zero();   ///< m: box (x, y, z); cylinder (radius, length, 0) along its z;
                                                      ///< sphere (radius, 0, 0)
    QString meshFile;                                 ///< Mesh: the filename as the URDF spells it
    Eigen::Vector3d scale = Eigen::Vector3d::Ones();  ///< Mesh: per-axis scale
};

struct UrdfLink {
    QString name;
    double mass = 0.0;                              ///< kg (0 without <inertial>)
    Eigen::Vector3d com = Eigen::Vector3d::Zero();  ///< m, the inertial origin in the link frame
    std::vector<UrdfShape> collisions;
    int parentJoint = -1;  ///< index into UrdfDescription::joints; -1 for the root
    std::vector<int> childJoints;
};

enum class UrdfJointType { Revolute, Continuous, Prismatic, Fixed, Floating, Planar };

struct UrdfJoint {
    QString name;
    UrdfJointType type = UrdfJointType::Fixed;
    int parent = -1;                                           ///< link index
    int child = -1;                                            ///< link index
    Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  ///< joint frame (= child link frame at q = 0) in the
                                                               ///< parent link's frame (m)
    Eigen::Vector3d axis = Eigen::Vector3d::UnitX();           ///< unit, in the joint frame
    bool hasLimits = false;
    double lower = 0.0, upper = 0.0;  ///< rad (revolute)
    double effort = 0.0;              ///< N m (revolute)
    double velocity = 0.0;            ///< rad/s (revolute)
    QString mimics;                   ///< <mimic joint>: the joint this one follows; empty when it moves on its own
    bool moves() const { return type != UrdfJointType::Fixed; }
};

struct UrdfDescription {
    QString name;  ///< the <robot name>
    QString file;  ///< the path it was read from
    int root = 0;  ///< link index
    std::vector<UrdfLink> links;
    std::vector<UrdfJoint> joints;

    int linkIndex(const QString& linkName) const;
    int jointIndex(const QString& jointName) const;
};

/// The name of a joint type as the URDF spells it ("revolute", "continuous", ...).
const char* urdfJointTypeName(UrdfJointType type);

}  // namespace gs
