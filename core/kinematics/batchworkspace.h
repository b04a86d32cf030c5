#pragma once
// Reusable scratch buffers for batch forward kinematics: one column a particle.

#include <Eigen/Core>

#include <cmath>

namespace gs {

/// Row-major so that one point (or one angle) over all particles is contiguous and vectorises.
using RowArray = Eigen::Array<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// C(row) = cos(A(row)), S(row) = sin(A(row)) in one pass (the compiler fuses them into one sincos).
inline void sinCosRow(const RowArray& A, Eigen::Index row, RowArray& C, RowArray& S)
{
    const double* a = &A(row, 0);
    double* c = &C(row, 0);
    double* s = &S(row, 0);
    for (Eigen::Index k = 0; k < A.cols(); ++k) {
        const double x = a[k];
        c[k] = std::cos(x);
        s[k] = std::sin(x);
    }
}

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
