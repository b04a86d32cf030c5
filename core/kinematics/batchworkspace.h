#pragma once
// Reusable scratch buffers for batch forward kinematics: one column a particle.

#include <Eigen/Core>

namespace gs {

/// Row-major so that one point (or one angle) over all particles is contiguous and vectorises.
using RowArray = Eigen::Array<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct BatchWorkspace {
    RowArray absAngle;  ///< model-specific absolute link angles, rad
    RowArray cosA;      ///< cos(absAngle)
    RowArray sinA;      ///< sin(absAngle)
    RowArray px;        ///< point x per named point, m (last row: COM)
    RowArray py;        ///< point y per named point, m (last row: COM)
    RowArray angles;    ///< named absolute angles, rad
    int particles() const { return int(px.cols()); }
};

}  // namespace gs
