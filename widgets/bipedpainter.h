#pragma once
// Drawing a planar robot and a walk with QPainter: shared by the renderer and, next, the designer's views.
// World metres to pixels through a QTransform; y up in the world, down on screen.

#include "gait/gaitgenerator.h"
#include "kinematics/kinematicmodel.h"

#include <QColor>
#include <QImage>
#include <QPainter>
#include <QTransform>

namespace gs {

/// World (metres, y up) to pixels: `pixelsPerMetre`, with world (x0, 0) at pixel (left, groundY).
QTransform worldToPixels(double pixelsPerMetre, double x0, double left, double groundY);

/// Links of `pose` (a biped: torso, legs, feet; a chain: its links) and its COM marker.
void paintPose(QPainter& p, const KinematicModel& model, const KinematicModel::Pose& pose, const QTransform& world,
               const QColor& stance, const QColor& swing);

/// The walk as a film strip: a stick figure every `every` frames (and the last), each in its own slot centred on
/// its COM and labelled with its time (stance leg blue, swing leg orange, COM black; frames that did not converge
/// red), and below, the COM, its reference and the ZMP x over time against the support polygon.
QImage renderGait(const Gait& gait, QSize size, int every);

}  // namespace gs
