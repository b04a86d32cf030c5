#pragma once
// A walk sized to the robot (docs/project-file.md): when a project starts from a robot, the built-in walk's gait
// settings, made for the built-in robot, are scaled to it by dynamic similarity. Lengths (step length, lift height,
// COM height, keyframe offsets) scale with the leg length L = thigh + shank + ankle height; times (period, settle)
// with sqrt(L / g), so that the Froude number v^2 / (g L) of the walk is the built-in walk's.

#include "io/projectfile.h"

#include <QString>

namespace gs {

struct SizedProject {
    Project project;
    double lengthScale = 1.0;  ///< the robot's leg length over the built-in robot's
    double timeScale = 1.0;    ///< sqrt(lengthScale)
    QString note;              ///< what was scaled and by how much; empty when nothing was (scale 1, not a biped)
};

/// The leg length a walk's lengths scale with (m): the hip above the sole, legs straight.
double legLength(const BipedDescription& b);

/// The built-in project on `robot`, its gait settings sized to it. A robot that is not a biped, or has the built-in
/// robot's leg length, gets them unchanged (and no note).
SizedProject projectSizedTo(const RobotDescription& robot);

/// For a walk that converges on few frames: the settings whose proportion to `robot` (step length and lift height
/// to the leg length, COM height to the standing COM height, period to sqrt(leg length / g)) differs from the
/// built-in walk's to the built-in robot by more than half, each with both proportions. Empty when none does (or
/// the robot is not a biped).
QString sizingHint(const RobotDescription& robot, const GaitParameters& gait);

}  // namespace gs
