#pragma once
// The IK fitness as a batch Problem over a kinematic model: a particle is a joint vector (eq. 11) and its
// fitness the weighted squared distance of the goal's key points to their targets (eq. 13, 15).

#include "ik/ikgoal.h"
#include "kinematics/kinematicmodel.h"
#include "pso/problem.h"

#include <memory>

namespace gs {

class IkProblem final : public Problem {
public:
    /// Prepares workspaces for `particles` columns (and the refinement's Jacobian batch).
    IkProblem(std::shared_ptr<const KinematicModel> model, int particles);

    /// Sets the goal; empty when it is valid, otherwise a message naming what is wrong.
    QString setGoal(const IkGoal& goal);
    void setTolerances(double metres, double radians)
    {
        m_tol = metres;
        m_angleTol = radians;
        updateSatisfiableBound();
    }

    const KinematicModel& model() const { return *m_model; }
    int dimension() const override { return m_model->dof(); }
    const Eigen::VectorXd& lowerBounds() const override { return m_lb; }
    const Eigen::VectorXd& upperBounds() const override { return m_ub; }
    void evaluate(const Eigen::Ref<const Eigen::MatrixXd>& positions, Eigen::Ref<Eigen::VectorXd> fitness) override;
    /// A joint whose limits span a full turn (360 degrees) is continuous: it wraps around.
    bool periodic(int joint) const override;
    bool satisfied(const Eigen::Ref<const Eigen::VectorXd>& x, double f) override;

    /// Number of residual components: 2 per point goal, 1 per angle goal.
    int residualSize() const { return m_residualSize; }
    /// The weighted residual vector r(q) of the targets (not the reference pull): fitness = |r|^2 + pull.
    /// For column `col` of the last evaluateModel().
    void residualsOf(int col, Eigen::Ref<Eigen::VectorXd> r) const;
    /// The targets' part of the fitness of one pose (no reference pull): sum of weighted squared errors.
    double targetCost(const Eigen::Ref<const Eigen::VectorXd>& x);
    /// The full fitness (targets and reference pull) of one pose.
    double fitnessOf(const Eigen::Ref<const Eigen::VectorXd>& x);
    /// Evaluates `positions` and leaves the model values in the matching workspace (no fitness).
    void evaluateModel(const Eigen::Ref<const Eigen::MatrixXd>& positions);

    /// Largest point distance (m) and largest angle error (rad) of one pose.
    std::pair<double, double> residuals(const Eigen::Ref<const Eigen::VectorXd>& x);
    /// The analytic Jacobian of residualsOf() at the single pose `x` (rows scaled by the weights), when the model
    /// has one; false otherwise. Re-evaluates `x` only if it was not the last single pose evaluated.
    bool residualJacobian(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::MatrixXd> J);
    /// Largest point distance and angle error from a residual vector of residualsOf() (no evaluation).
    std::pair<double, double> residualsFromVector(const Eigen::Ref<const Eigen::VectorXd>& r) const;
    bool hasPull() const { return m_goal.referenceWeight > 0.0; }
    /// Whether residuals() are within the tolerances.
    bool withinTolerance(double pointResidual, double angleResidual) const
    {
        return pointResidual <= m_tol && angleResidual <= m_angleTol;
    }
    /// The workspace holding the last single-pose evaluation (after residuals()).
    const BatchWorkspace& singleWorkspace() const { return m_ws1; }
    const std::vector<int>& pointRows() const { return m_pointRows; }
    const std::vector<int>& angleRows() const { return m_angleRows; }
    double weightSum() const { return m_weightSum; }

    long long evaluationCount() const { return m_evalCount; }
    void resetEvaluationCount() { m_evalCount = 0; }

private:
    BatchWorkspace& workspaceFor(Eigen::Index cols);
    void updateSatisfiableBound();
    const BatchWorkspace& lastWorkspace() const { return *m_last; }

    std::shared_ptr<const KinematicModel> m_model;
    Eigen::VectorXd m_lb, m_ub;
    BatchWorkspace m_ws, m_wsJac, m_ws1, m_wsOther;
    BatchWorkspace* m_last = nullptr;
    Eigen::VectorXd m_fit1 = Eigen::VectorXd(1);
    Eigen::VectorXd m_lastSingle;  ///< the pose in m_ws1
    bool m_lastSingleValid = false;
    IkGoal m_goal;
    std::vector<int> m_pointRows, m_angleRows;
    int m_residualSize = 0;
    double m_weightSum = 0.0;
    double m_tol = 1e-6, m_angleTol = 1e-4;
    long long m_evalCount = 0;
    double m_satisfiableBelow = 0.0;
};

}  // namespace gs
