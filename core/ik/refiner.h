#pragma once
// Bounded damped least squares (Levenberg-Marquardt with Marquardt scaling) inside the joint limits:
// polishes a pose the swarm found. Joints on a limit that the gradient pushes outward are held.
// It minimises the targets' residuals only: the reference pull has chosen the solution branch through the
// swarm, and damped steps stay near the starting pose, so the pull never trades accuracy for closeness.

#include "ik/ikproblem.h"

#include <Eigen/Cholesky>
#include <Eigen/Core>

namespace gs {

/// Holds a reference to its IkProblem: it can be neither copied nor moved.
class Refiner {
public:
    explicit Refiner(IkProblem& problem);  ///< allocates every buffer for the problem's current goal size
    Refiner(const Refiner&) = delete;
    Refiner& operator=(const Refiner&) = delete;

    struct Outcome {
        double fitness = 0.0;        ///< the targets' cost |r|^2
        double residual = 0.0;       ///< m, largest point distance
        double angleResidual = 0.0;  ///< rad, largest angle error
        int iterations = 0;
        /// It stopped at a (possibly constrained) minimum: no damped step lowered the cost any more. Outside the
        /// tolerances, that is a local minimum the pose cannot leave (a trap), not a refinement cut short.
        bool atMinimum = false;
    };
    /// Improves `x` in place (its target residuals never worse than they came in), within the bounds, for at most
    /// `maxIterations` damped steps. With `stopCrawling` it also stops (atMinimum) once three steps in a row have not
    /// halved the cost: a search that is looking for a solution gives such a pose up early; a final polish of the
    /// best effort (false) goes on to the minimum. Allocates nothing.
    Outcome refine(Eigen::Ref<Eigen::VectorXd> x, int maxIterations, bool stopCrawling = true);

private:
    void resize();
    double costAt(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> r);
    void jacobian(const Eigen::Ref<const Eigen::VectorXd>& x);

    IkProblem& m_problem;
    int m_n = 0, m_m = 0;
    Eigen::VectorXd m_r, m_rTrial, m_g, m_gMasked, m_dx, m_xTrial, m_rPlus, m_rMinus;
    Eigen::MatrixXd m_J, m_JtJ, m_A, m_cols;
    Eigen::VectorXi m_held;  ///< joints held on their limits in this step
    Eigen::LDLT<Eigen::MatrixXd> m_ldlt;
};

}  // namespace gs
