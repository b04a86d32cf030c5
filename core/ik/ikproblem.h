#pragma once
// The IK fitness as a batch Problem over a kinematic model: a particle is a joint vector (eq. 11) and its
// fitness the weighted squared distance of the goal's key points to their targets (eq. 13, 15).

#include "ik/ikgoal.h"
#include "kinematics/kinematicmodel.h"
#include "pso/problem.h"

#include <memory>

namespace gs {

/// How far one pose is from the goal: the largest point distance (m) and the largest angle error (rad).
struct GoalErrors {
    double point = 0.0;
    double angle = 0.0;
};

/// Its workspaces point into one another: it can be neither copied nor moved (IkSolver owns one).
class IkProblem final : public Problem {
public:
    /// Prepares workspaces for `particles` columns (and the refinement's Jacobian batch).
    IkProblem(std::shared_ptr<const KinematicModel> model, int particles);
    IkProblem(const IkProblem&) = delete;
    IkProblem& operator=(const IkProblem&) = delete;

    /// Sets the goal; empty when it is valid, otherwise a message naming what is wrong.
    QString setGoal(const IkGoal& goal);
    void setTolerances(double metres, double radians)
    {
        m_tol = metres;
        m_angleTol = radians;
        updateSatisfiableBound();
    }
    /// Resizes the swarm's workspace (allocates only when the count changes).
    void setParticles(int particles);
    /// Searches inside [lower, upper] (radians, dof() values each) instead of the model's joint limits.
    /// Empty when they are usable (finite, lower <= upper), otherwise the message; the old bounds stay.
    QString setBounds(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper);

    const KinematicModel& model() const { return *m_model; }
    int dimension() const override { return m_model->dof(); }
    const Eigen::VectorXd& lowerBounds() const override { return m_lb; }
    const Eigen::VectorXd& upperBounds() const override { return m_ub; }
    void evaluate(const Eigen::Ref<const Eigen::MatrixXd>& positions, Eigen::Ref<Eigen::VectorXd> fitness) override;
    /// A joint whose limits span a full turn (360 degrees) is continuous: it wraps around.
    bool periodic(int joint) const override;
    bool satisfied(const Eigen::Ref<const Eigen::VectorXd>& x, double f) override;

    /// Evaluates `positions` (dof x P) by forward kinematics and keeps the model's values for the calls below;
    /// counts P evaluations.
    void evaluateModel(const Eigen::Ref<const Eigen::MatrixXd>& positions);
    /// Number of residual components: 2 per point goal, 1 per angle goal.
    int residualSize() const { return m_residualSize; }
    /// The weighted residual vector r of column `col` of the last evaluateModel(): the targets only (no reference
    /// pull), so that the targets' cost is |r|^2.
    void lastResidualVector(int col, Eigen::Ref<Eigen::VectorXd> r) const;
    /// The analytic Jacobian of lastResidualVector() at the single pose `x` (rows scaled by the weights), when the
    /// model has one; false otherwise. Evaluates `x` unless it was the last single pose evaluated.
    bool residualJacobianAt(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::MatrixXd> J);
    /// The errors a residual vector from lastResidualVector() stands for (no evaluation).
    GoalErrors errorsOf(const Eigen::Ref<const Eigen::VectorXd>& residualVector) const;

    /// Evaluates one pose: its errors, its targets' cost (sum of weighted squared errors, no pull), its full fitness.
    GoalErrors errorsAt(const Eigen::Ref<const Eigen::VectorXd>& x);
    double targetCostAt(const Eigen::Ref<const Eigen::VectorXd>& x);
    double fitnessAt(const Eigen::Ref<const Eigen::VectorXd>& x);
    /// Evaluates one pose: where each goal point and goal angle lands (goal order) and the COM.
    void achievedAt(const Eigen::Ref<const Eigen::VectorXd>& x, std::vector<Eigen::Vector2d>& points,
                    std::vector<double>& angles, Eigen::Vector2d& com);
    /// Every model point of every column of `positions`, m (rows in pointNames() order): for drawing a swarm.
    /// Uses a workspace of its own and is not counted as evaluations; allocates (it is not for the hot loop).
    void modelPoints(const Eigen::Ref<const Eigen::MatrixXd>& positions, Eigen::MatrixXd& x, Eigen::MatrixXd& y);

    bool withinTolerance(const GoalErrors& e) const { return e.point <= m_tol && e.angle <= m_angleTol; }
    double tolerance() const { return m_tol; }  ///< m
    /// The goal as set, and the model point row of each of its point goals (goal order).
    const IkGoal& goal() const { return m_goal; }
    const std::vector<int>& pointRows() const { return m_pointRows; }
    bool hasPull() const { return m_goal.referenceWeight > 0.0; }
    /// The model's length scale, m (KinematicModel::lengthScale()).
    double lengthScale() const { return m_model->lengthScale(); }
    /// The targets' cost of a pose whose every point misses by `fraction` times the length scale and every angle by
    /// `fraction` rad: fraction^2 (L^2 * sum of point weights + sum of angle weights). Scales with the robot as the
    /// cost does, so thresholds made from it are scale-free.
    double costAtRelativeError(double fraction) const
    {
        const double l = lengthScale();
        return fraction * fraction * (l * l * m_pointWeightSum + m_angleWeightSum);
    }

    long long evaluationCount() const { return m_evalCount; }
    void resetEvaluationCount() { m_evalCount = 0; }

private:
    BatchWorkspace& workspaceFor(Eigen::Index cols);
    void updateSatisfiableBound();

    std::shared_ptr<const KinematicModel> m_model;
    Eigen::VectorXd m_lb, m_ub;
    // Workspaces by batch size: the swarm's, the Jacobian's central differences, single poses, any other size.
    BatchWorkspace m_ws, m_wsJac, m_ws1, m_wsOther, m_wsDraw;
    BatchWorkspace* m_last = nullptr;  ///< the workspace of the last evaluateModel()
    Eigen::VectorXd m_fit1 = Eigen::VectorXd(1);
    Eigen::VectorXd m_lastSingle;  ///< the pose in m_ws1
    bool m_lastSingleValid = false;
    IkGoal m_goal;
    std::vector<int> m_pointRows, m_angleRows;
    int m_residualSize = 0;
    double m_pointWeightSum = 0.0, m_angleWeightSum = 0.0;
    double m_tol = 1e-6, m_angleTol = 1e-4;
    long long m_evalCount = 0;
    double m_satisfiableBelow = 0.0;
};

}  // namespace gs
