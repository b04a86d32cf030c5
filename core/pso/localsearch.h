#pragma once
// A derivative-free local search for any batch Problem: quasi-Newton (BFGS, inverse-Hessian form) on a gradient
// by central differences, with a batched backtracking line search, projected onto the box. The swarm spends the
// share of its budget PsoSettings::localSearch names on it, from its best point, when it would otherwise stop: the
// swarm finds the basin, the local search goes down it (a narrow valley such as Rosenbrock's takes a swarm
// thousands of iterations; BFGS follows it).
//
// Every evaluation is a batch: the 2n points of one gradient in one call, the trial steps of one line search in
// another. Every buffer is allocated by the constructor: run() allocates nothing.

#include "pso/problem.h"

#include <Eigen/Core>

#include <vector>

namespace gs {

class LocalSearch {
public:
    /// Decides, for each improvement, whether the search may go on.
    class Monitor {
    public:
        virtual ~Monitor() = default;
        /// `x` (fitness `f`) is the new best: return true to stop here (the goal is met).
        virtual bool improved(const Eigen::VectorXd& x, double f) = 0;
        /// Asked before each batch: true to stop (cancelled, out of time).
        virtual bool interrupted() = 0;
    };

    /// The problem's bounds and periodic dimensions (wrapped, as the swarm does).
    explicit LocalSearch(Problem& problem);
    LocalSearch(const LocalSearch&) = delete;
    LocalSearch& operator=(const LocalSearch&) = delete;

    enum class End {
        Budget,       ///< the next batch would take the evaluations past the budget
        Stationary,   ///< no step lowers the fitness: a local minimum, to the precision of the differences
        GoalMet,      ///< the monitor took an improvement as meeting the goal
        Interrupted,  ///< the monitor asked to stop
    };
    struct Outcome {
        End end = End::Budget;
        long long evaluations = 0;
    };
    /// Improves `x` (fitness `f`, both updated in place) with at most `budget` evaluations. Ends when the budget
    /// cannot pay for the next batch, when no step lowers the fitness any more (a local minimum, to the precision
    /// of the differences), or when the monitor says so.
    Outcome run(Eigen::VectorXd& x, double& f, long long budget, Monitor& monitor);

    /// Evaluations a single gradient costs (2 per dimension) and the steps one line search tries.
    int gradientCost() const { return 2 * m_dim; }
    static constexpr int kTrialSteps = 12;

private:
    void project(Eigen::Ref<Eigen::VectorXd> x) const;
    void gradient(const Eigen::VectorXd& x, Eigen::VectorXd& g);
    void resetInverseHessian(double scale);
    void updateInverseHessian();

    Problem& m_problem;
    int m_dim = 0;
    Eigen::VectorXd m_lb, m_ub, m_range;
    std::vector<char> m_periodic;
    Eigen::MatrixXd m_batch;  ///< dimension x max(2 dimension, kTrialSteps)
    Eigen::VectorXd m_batchFit;
    Eigen::MatrixXd m_h;  ///< inverse Hessian estimate
    Eigen::VectorXd m_g, m_gNew, m_p, m_s, m_y, m_hy, m_xNew;
    Eigen::VectorXd m_span;  ///< each coordinate's central difference: the distance between its two points
};

}  // namespace gs
