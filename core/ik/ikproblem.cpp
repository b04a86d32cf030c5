#include "ik/ikproblem.h"

#include "base/units.h"

#include <cmath>

namespace gs {

namespace {
constexpr double kTwoPi = 2.0 * kPi;
}  // namespace

IkProblem::IkProblem(std::shared_ptr<const KinematicModel> model, int particles)
    : m_model(std::move(model))
    , m_lb(m_model->lowerLimits())
    , m_ub(m_model->upperLimits())
{
    m_model->prepare(m_ws, std::max(1, particles));
    m_model->prepare(m_wsJac, 2 * m_model->dof());
    m_model->prepare(m_ws1, 1);
    m_last = &m_ws1;
    m_lastSingle.resize(m_model->dof());
}

void IkProblem::setParticles(int particles)
{
    if (m_ws.particles() != std::max(1, particles))
        m_model->prepare(m_ws, std::max(1, particles));
}

QString IkProblem::setBounds(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper)
{
    const int n = m_model->dof();
    if (lower.size() != n || upper.size() != n)
        return QStringLiteral("bounds have %1 lower and %2 upper values, the robot has %3 joints")
            .arg(lower.size())
            .arg(upper.size())
            .arg(n);
    for (int j = 0; j < n; ++j)
        if (!std::isfinite(lower[j]) || !std::isfinite(upper[j]) || lower[j] > upper[j])
            return QStringLiteral("bounds of %1 are [%2, %3] rad: they must be finite with lower <= upper")
                .arg(m_model->joints()[size_t(j)].name)
                .arg(lower[j])
                .arg(upper[j]);
    m_lb = lower;
    m_ub = upper;
    return QString();
}

QString IkProblem::setGoal(const IkGoal& goal)
{
    m_pointRows.clear();
    m_angleRows.clear();
    m_pointWeightSum = 0.0;
    m_angleWeightSum = 0.0;
    if (goal.points.empty() && goal.angles.empty())
        return QStringLiteral("the goal has no target: give at least one point or angle");
    for (const PointTarget& p : goal.points) {
        const int row = m_model->pointIndex(p.point);
        if (row < 0)
            return QStringLiteral("unknown point \"%1\" (this robot has: %2)")
                .arg(p.point, m_model->pointNames().join(QStringLiteral(", ")));
        if (!p.target.allFinite())
            return QStringLiteral("target of point \"%1\" is (%2, %3): it must be finite")
                .arg(p.point)
                .arg(p.target.x())
                .arg(p.target.y());
        if (!std::isfinite(p.weight) || p.weight <= 0.0)
            return QStringLiteral("weight of point \"%1\" is %2: it must be > 0").arg(p.point).arg(p.weight);
        if (row == m_model->comIndex() && !(m_model->totalMass() > 0.0))
            return QStringLiteral("a centre-of-mass target needs a robot with mass (this one has none)");
        m_pointRows.push_back(row);
        m_pointWeightSum += p.weight;
    }
    for (const AngleTarget& a : goal.angles) {
        const int row = m_model->angleIndex(a.angle);
        if (row < 0)
            return QStringLiteral("unknown angle \"%1\" (this robot has: %2)")
                .arg(a.angle, m_model->angleNames().join(QStringLiteral(", ")));
        if (!std::isfinite(a.targetRad))
            return QStringLiteral("target of angle \"%1\" is %2: it must be finite").arg(a.angle).arg(a.targetRad);
        if (!std::isfinite(a.weight) || a.weight <= 0.0)
            return QStringLiteral("weight of angle \"%1\" is %2: it must be > 0").arg(a.angle).arg(a.weight);
        m_angleRows.push_back(row);
        m_angleWeightSum += a.weight;
    }
    if (!std::isfinite(goal.referenceWeight) || goal.referenceWeight < 0.0)
        return QStringLiteral("reference weight is %1: it must be >= 0").arg(goal.referenceWeight);
    if (goal.referenceWeight > 0.0) {
        if (goal.reference.size() != m_model->dof())
            return QStringLiteral("reference pose has %1 angles, the robot has %2 joints")
                .arg(goal.reference.size())
                .arg(m_model->dof());
        if (!goal.reference.allFinite())
            return QStringLiteral("reference pose has a non-finite angle");
    }
    m_goal = goal;
    m_residualSize = int(2 * m_pointRows.size() + m_angleRows.size());
    updateSatisfiableBound();
    return QString();
}

void IkProblem::updateSatisfiableBound()
{
    double bound = 0.0;
    for (const PointTarget& p : m_goal.points)
        bound += p.weight * m_tol * m_tol;
    for (const AngleTarget& a : m_goal.angles)
        bound += a.weight * m_angleTol * m_angleTol;
    m_satisfiableBelow = bound * (1.0 + 1e-9);
}

bool IkProblem::periodic(int joint) const { return std::abs((m_ub[joint] - m_lb[joint]) - kTwoPi) < 1e-9; }

BatchWorkspace& IkProblem::workspaceFor(Eigen::Index cols)
{
    for (BatchWorkspace* ws : {&m_ws1, &m_ws, &m_wsJac})  // single poses always land in m_ws1
        if (ws->particles() == cols)
            return *ws;
    m_model->prepare(m_wsOther, int(cols));  // an unusual batch size: allocates, once per size
    return m_wsOther;
}

void IkProblem::evaluateModel(const Eigen::Ref<const Eigen::MatrixXd>& positions)
{
    BatchWorkspace& ws = workspaceFor(positions.cols());
    m_model->evaluate(positions, ws);
    m_evalCount += positions.cols();
    m_last = &ws;
    if (&ws == &m_ws1) {
        m_lastSingle = positions.col(0);
        m_lastSingleValid = true;
    }
}

void IkProblem::evaluate(const Eigen::Ref<const Eigen::MatrixXd>& positions, Eigen::Ref<Eigen::VectorXd> fitness)
{
    evaluateModel(positions);
    const BatchWorkspace& ws = *m_last;
    auto f = fitness.transpose().array();
    f.setZero();
    for (size_t k = 0; k < m_pointRows.size(); ++k) {
        const int row = m_pointRows[k];
        const PointTarget& p = m_goal.points[k];
        f += p.weight * ((ws.px.row(row) - p.target.x()).square() + (ws.py.row(row) - p.target.y()).square());
    }
    for (size_t k = 0; k < m_angleRows.size(); ++k) {
        const AngleTarget& a = m_goal.angles[k];
        const auto d = ws.angles.row(m_angleRows[k]) - a.targetRad;
        f += a.weight * (d - kTwoPi * (d / kTwoPi).round()).square();
    }
    if (m_goal.referenceWeight > 0.0)  // column by column: a partial reduction would allocate a temporary
        for (Eigen::Index i = 0; i < positions.cols(); ++i)
            fitness[i] += m_goal.referenceWeight * (positions.col(i) - m_goal.reference).squaredNorm();
}

double IkProblem::targetCostAt(const Eigen::Ref<const Eigen::VectorXd>& x)
{
    evaluateModel(x);
    const BatchWorkspace& ws = *m_last;
    double cost = 0.0;
    for (size_t i = 0; i < m_pointRows.size(); ++i)
        cost += m_goal.points[i].weight *
                (Eigen::Vector2d(ws.px(m_pointRows[i], 0), ws.py(m_pointRows[i], 0)) - m_goal.points[i].target)
                    .squaredNorm();
    for (size_t i = 0; i < m_angleRows.size(); ++i)
        cost +=
            m_goal.angles[i].weight * std::pow(wrapToPi(ws.angles(m_angleRows[i], 0) - m_goal.angles[i].targetRad), 2);
    return cost;
}

double IkProblem::fitnessAt(const Eigen::Ref<const Eigen::VectorXd>& x)
{
    evaluate(x, m_fit1);
    return m_fit1[0];
}

void IkProblem::lastResidualVector(int col, Eigen::Ref<Eigen::VectorXd> r) const
{
    const BatchWorkspace& ws = *m_last;
    int k = 0;
    for (size_t i = 0; i < m_pointRows.size(); ++i) {
        const double s = std::sqrt(m_goal.points[i].weight);
        r[k++] = s * (ws.px(m_pointRows[i], col) - m_goal.points[i].target.x());
        r[k++] = s * (ws.py(m_pointRows[i], col) - m_goal.points[i].target.y());
    }
    for (size_t i = 0; i < m_angleRows.size(); ++i)
        r[k++] =
            std::sqrt(m_goal.angles[i].weight) * wrapToPi(ws.angles(m_angleRows[i], col) - m_goal.angles[i].targetRad);
}

GoalErrors IkProblem::errorsAt(const Eigen::Ref<const Eigen::VectorXd>& x)
{
    evaluateModel(x);
    const BatchWorkspace& ws = *m_last;
    GoalErrors e;
    for (size_t i = 0; i < m_pointRows.size(); ++i)
        e.point = std::max(e.point, std::hypot(ws.px(m_pointRows[i], 0) - m_goal.points[i].target.x(),
                                               ws.py(m_pointRows[i], 0) - m_goal.points[i].target.y()));
    for (size_t i = 0; i < m_angleRows.size(); ++i)
        e.angle = std::max(e.angle, std::abs(wrapToPi(ws.angles(m_angleRows[i], 0) - m_goal.angles[i].targetRad)));
    return e;
}

void IkProblem::achievedAt(const Eigen::Ref<const Eigen::VectorXd>& x, std::vector<Eigen::Vector2d>& points,
                           std::vector<double>& angles, Eigen::Vector2d& com)
{
    if (!m_lastSingleValid || m_lastSingle != x)
        evaluateModel(x);
    const BatchWorkspace& ws = m_ws1;
    points.clear();
    angles.clear();
    for (int row : m_pointRows)
        points.emplace_back(ws.px(row, 0), ws.py(row, 0));
    for (int row : m_angleRows)
        angles.push_back(ws.angles(row, 0));
    com = {ws.px(m_model->comIndex(), 0), ws.py(m_model->comIndex(), 0)};
}

void IkProblem::modelPoints(const Eigen::Ref<const Eigen::MatrixXd>& positions, Eigen::MatrixXd& x, Eigen::MatrixXd& y)
{
    if (m_wsDraw.particles() != positions.cols())
        m_model->prepare(m_wsDraw, int(positions.cols()));
    m_model->evaluate(positions, m_wsDraw);
    x = m_wsDraw.px.matrix();
    y = m_wsDraw.py.matrix();
}

bool IkProblem::residualJacobianAt(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::MatrixXd> J)
{
    if (!m_lastSingleValid || m_lastSingle != x)
        evaluateModel(x);
    if (!m_model->jacobian(m_ws1, 0, m_pointRows, m_angleRows, J))
        return false;
    int k = 0;
    for (size_t i = 0; i < m_pointRows.size(); ++i, k += 2)
        J.middleRows(k, 2) *= std::sqrt(m_goal.points[i].weight);
    for (size_t i = 0; i < m_angleRows.size(); ++i, ++k)
        J.row(k) *= std::sqrt(m_goal.angles[i].weight);
    return true;
}

GoalErrors IkProblem::errorsOf(const Eigen::Ref<const Eigen::VectorXd>& r) const
{
    GoalErrors e;
    int k = 0;
    for (size_t i = 0; i < m_pointRows.size(); ++i, k += 2)
        e.point = std::max(e.point, std::hypot(r[k], r[k + 1]) / std::sqrt(m_goal.points[i].weight));
    for (size_t i = 0; i < m_angleRows.size(); ++i, ++k)
        e.angle = std::max(e.angle, std::abs(r[k]) / std::sqrt(m_goal.angles[i].weight));
    return e;
}

bool IkProblem::satisfied(const Eigen::Ref<const Eigen::VectorXd>& x, double f)
{
    // Without a pull, fitness above what every target at its tolerance would cost cannot be within them.
    if (!hasPull() && f > m_satisfiableBelow)
        return false;
    return withinTolerance(errorsAt(x));
}

}  // namespace gs
