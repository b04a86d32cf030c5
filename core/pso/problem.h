#pragma once
// A batch objective with box bounds: what the swarm minimises.

#include <Eigen/Core>

namespace gs {

class Problem {
public:
    virtual ~Problem() = default;
    virtual int dimension() const = 0;
    /// Box bounds, dimension() values each, finite, lower <= upper.
    virtual const Eigen::VectorXd& lowerBounds() const = 0;
    virtual const Eigen::VectorXd& upperBounds() const = 0;
    /// Fitness (lower is better) of every column of `positions` (dimension() x P) into `fitness` (P).
    /// Called from the solver's hot loop: must not allocate.
    virtual void evaluate(const Eigen::Ref<const Eigen::MatrixXd>& positions, Eigen::Ref<Eigen::VectorXd> fitness) = 0;
    /// A periodic dimension (a joint that turns a full circle: upper - lower = one period) wraps around instead of
    /// being bounded. Asked once, when a swarm is built.
    virtual bool periodic(int /*dimension*/) const { return false; }
    /// Whether `x` (with fitness `f`) already meets the goal; asked each time the best improves.
    virtual bool satisfied(const Eigen::Ref<const Eigen::VectorXd>& /*x*/, double /*f*/) { return false; }
};

}  // namespace gs
