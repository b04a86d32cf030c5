#include "ik/refiner.h"

#include "base/units.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gs {

namespace {
constexpr double kStep = 1e-6;  // rad, central-difference step
}

Refiner::Refiner(IkProblem& problem)
    : m_problem(problem)
{
    resize();
}

void Refiner::resize()
{
    m_n = m_problem.dimension();
    m_m = m_problem.residualSize();
    for (Eigen::VectorXd* v : {&m_r, &m_rTrial, &m_rPlus, &m_rMinus})
        v->resize(m_m);
    for (Eigen::VectorXd* v : {&m_g, &m_gMasked, &m_dx, &m_xTrial})
        v->resize(m_n);
    m_J.resize(m_m, m_n);
    m_JtJ.resize(m_n, m_n);
    m_A.resize(m_n, m_n);
    m_cols.resize(m_n, 2 * m_n);
    m_held.resize(m_n);
    // Sized by factorising an n x n identity: Eigen 3.4's LDLT(Index) constructor leaves m_info uninitialised, and
    // moving such an object loads an invalid ComputationInfo (undefined behaviour, stopped by UBSan). compute()
    // sets every member and allocates every buffer the solves reuse.
    m_ldlt.compute(Eigen::MatrixXd::Identity(m_n, m_n));
}

double Refiner::costAt(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> r)
{
    m_problem.evaluateModel(x);
    m_problem.lastResidualVector(0, r);
    return r.squaredNorm();
}

void Refiner::jacobian(const Eigen::Ref<const Eigen::VectorXd>& x)
{
    if (m_problem.residualJacobianAt(x, m_J))
        return;
    // No analytic form: central differences, all 2 n perturbed poses in one batch.
    for (int j = 0; j < m_n; ++j) {
        m_cols.col(2 * j) = x;
        m_cols.col(2 * j + 1) = x;
        m_cols(j, 2 * j) += kStep;
        m_cols(j, 2 * j + 1) -= kStep;
    }
    m_problem.evaluateModel(m_cols);
    for (int j = 0; j < m_n; ++j) {
        m_problem.lastResidualVector(2 * j, m_rPlus);
        m_problem.lastResidualVector(2 * j + 1, m_rMinus);
        m_J.col(j) = (m_rPlus - m_rMinus) / (2.0 * kStep);
    }
}

Refiner::Outcome Refiner::refine(Eigen::Ref<Eigen::VectorXd> x, int maxIterations, bool stopCrawling)
{
    if (m_m != m_problem.residualSize() || m_n != m_problem.dimension())
        resize();  // the goal changed shape since construction
    const Eigen::VectorXd& lb = m_problem.lowerBounds();
    const Eigen::VectorXd& ub = m_problem.upperBounds();
    Outcome out;
    double cost = costAt(x, m_r);
    double lambda = 1e-3;
    bool done = false;
    // The cost after each of the last kSlowSpan accepted steps: crawling (along a limit, into a minimum outside the
    // tolerances) is stopped once that many steps have not even halved it.
    constexpr int kSlowSpan = 3;
    double recent[kSlowSpan] = {cost, cost, cost};
    int accepts = 0;
    for (int it = 0; it < maxIterations && !done; ++it) {
        out.iterations = it + 1;
        if (m_problem.withinTolerance(m_problem.errorsOf(m_r)))
            break;
        jacobian(x);
        m_JtJ.noalias() = m_J.transpose() * m_J;
        m_g.noalias() = m_J.transpose() * m_r;
        // Marquardt's scaling, with a floor relative to the largest curvature (a joint that moves nothing still
        // gets a damped, finite step): scale-free, as J^T J scales with the robot's length squared.
        const double largest = std::max(m_JtJ.diagonal().maxCoeff(), std::numeric_limits<double>::min());
        const double floor = 1e-9 * largest;
        bool accepted = false;
        for (int tries = 0; tries < 12 && !accepted; ++tries) {
            // Joints on a limit that the step would push outward are held there (an active set): first those the
            // gradient pushes out, then any whose solved step still points out, solving again until none does.
            // Clamping such a joint instead would bend the step away from the direction that was solved for.
            m_held.setZero();
            for (int j = 0; j < m_n; ++j)
                if (!m_problem.periodic(j))  // a full-circle joint has no limit to hold it
                    m_held[j] = (x[j] <= lb[j] && m_g[j] > 0.0) || (x[j] >= ub[j] && m_g[j] < 0.0);
            for (int pass = 0; pass <= m_n; ++pass) {
                m_A = m_JtJ;
                m_A.diagonal() += lambda * (m_JtJ.diagonal().array() + floor).matrix();
                Eigen::VectorXd& g = m_gMasked;
                g = -m_g;
                for (int j = 0; j < m_n; ++j)
                    if (m_held[j]) {
                        m_A.row(j).setZero();
                        m_A.col(j).setZero();
                        m_A(j, j) = largest;  // any positive value gives dx_j = 0; this one scales like the rest
                        g[j] = 0.0;
                    }
                m_ldlt.compute(m_A);
                m_dx = m_ldlt.solve(g);
                bool more = false;
                for (int j = 0; j < m_n; ++j)
                    if (!m_held[j] && !m_problem.periodic(j) &&
                        ((x[j] <= lb[j] && m_dx[j] < 0.0) || (x[j] >= ub[j] && m_dx[j] > 0.0))) {
                        m_held[j] = 1;
                        more = true;
                    }
                if (!more)
                    break;
            }
            m_xTrial = x + m_dx;
            for (int j = 0; j < m_n; ++j) {
                if (m_problem.periodic(j))
                    m_xTrial[j] = wrapInto(m_xTrial[j], lb[j], ub[j] - lb[j]);
                else
                    m_xTrial[j] = std::clamp(m_xTrial[j], lb[j], ub[j]);
            }
            const double trial = costAt(m_xTrial, m_rTrial);
            if (trial < cost) {
                const double gain = cost - trial;
                x = m_xTrial;
                m_r = m_rTrial;
                cost = trial;
                lambda = std::max(lambda * 0.1, 1e-6);
                accepted = true;
                done = gain <= 1e-15 * cost;  // at a (possibly constrained) minimum
                const double before = recent[accepts % kSlowSpan];
                recent[accepts % kSlowSpan] = cost;
                ++accepts;
                if (stopCrawling && accepts >= 2 * kSlowSpan && cost > 0.5 * before)
                    done = true;  // crawling: as good as a minimum
                out.atMinimum = done;
            } else {
                lambda *= 10.0;
            }
        }
        if (!accepted) {
            out.atMinimum = true;
            break;
        }
    }
    out.fitness = cost;
    const GoalErrors e = m_problem.errorsOf(m_r);
    out.residual = e.point;
    out.angleResidual = e.angle;
    return out;
}

}  // namespace gs
