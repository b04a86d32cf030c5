#include "pso/localsearch.h"

#include "base/units.h"

#include <algorithm>
#include <cmath>

namespace gs {

namespace {
/// Central-difference step relative to a coordinate's magnitude: about the cube root of the double epsilon, which
/// balances the truncation error (h^2) against the rounding error (eps / h).
constexpr double kRelativeStep = 1e-5;
/// The magnitude is at least this share of the coordinate's range, so a coordinate near 0 gets a usable step.
constexpr double kStepFloor = 1e-3;
/// The first step after a reset moves at most this share of the box's diagonal.
constexpr double kFirstStep = 0.01;
}  // namespace

LocalSearch::LocalSearch(Problem& problem)
    : m_problem(problem)
    , m_dim(problem.dimension())
    , m_lb(problem.lowerBounds())
    , m_ub(problem.upperBounds())
{
    m_range = m_ub - m_lb;
    for (int d = 0; d < m_dim; ++d)
        m_periodic.push_back(problem.periodic(d) ? 1 : 0);
    m_batch.resize(m_dim, std::max(2 * m_dim, kTrialSteps));
    m_batchFit.resize(m_batch.cols());
    m_h.resize(m_dim, m_dim);
    for (Eigen::VectorXd* v : {&m_g, &m_gNew, &m_p, &m_s, &m_y, &m_hy, &m_xNew, &m_span})
        v->resize(m_dim);
}

void LocalSearch::project(Eigen::Ref<Eigen::VectorXd> x) const
{
    for (int d = 0; d < m_dim; ++d) {
        if (x[d] >= m_lb[d] && x[d] <= m_ub[d])
            continue;
        x[d] = m_periodic[size_t(d)] ? wrapInto(x[d], m_lb[d], m_range[d]) : std::clamp(x[d], m_lb[d], m_ub[d]);
    }
}

void LocalSearch::gradient(const Eigen::VectorXd& x, Eigen::VectorXd& g)
{
    const int n = m_dim;
    for (int d = 0; d < n; ++d) {
        const double h = kRelativeStep * std::max(std::abs(x[d]), kStepFloor * m_range[d]);
        m_batch.col(2 * d) = x;
        m_batch.col(2 * d + 1) = x;
        if (m_periodic[size_t(d)]) {  // goes round
            m_batch(d, 2 * d) = wrapInto(x[d] + h, m_lb[d], m_range[d]);
            m_batch(d, 2 * d + 1) = wrapInto(x[d] - h, m_lb[d], m_range[d]);
            m_span[d] = h + h;
        } else {  // inside the box: a one-sided difference at a bound
            const double up = std::min(x[d] + h, m_ub[d]), down = std::max(x[d] - h, m_lb[d]);
            m_batch(d, 2 * d) = up;
            m_batch(d, 2 * d + 1) = down;
            m_span[d] = (up - x[d]) + (x[d] - down);
        }
    }
    m_problem.evaluate(m_batch.leftCols(2 * n), m_batchFit.head(2 * n));
    for (int d = 0; d < n; ++d) {
        const double df = m_batchFit[2 * d] - m_batchFit[2 * d + 1];
        // A flat coordinate (no range) or a fitness that is not finite on either side gives no direction.
        g[d] = m_span[d] > 0.0 && std::isfinite(df) ? df / m_span[d] : 0.0;
    }
}

void LocalSearch::resetInverseHessian(double scale)
{
    m_h.setZero();
    m_h.diagonal().setConstant(scale);
}

void LocalSearch::updateInverseHessian()
{
    // H+ = H - rho (H y s' + s y' H) + (rho^2 y'Hy + rho) s s',  rho = 1 / s'y  (H symmetric, so y'H = (Hy)').
    const int n = m_dim;
    const double sy = m_s.dot(m_y);
    for (int i = 0; i < n; ++i) {
        double acc = 0.0;
        for (int j = 0; j < n; ++j)
            acc += m_h(i, j) * m_y[j];
        m_hy[i] = acc;
    }
    const double rho = 1.0 / sy;
    const double a = rho * rho * m_y.dot(m_hy) + rho;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
            m_h(i, j) += a * m_s[i] * m_s[j] - rho * (m_hy[i] * m_s[j] + m_s[i] * m_hy[j]);
}

LocalSearch::Outcome LocalSearch::run(Eigen::VectorXd& x, double& f, long long budget, Monitor& monitor)
{
    Outcome out;
    const int n = m_dim;
    // Whether the next batch may run; if not, why not.
    const auto affordable = [&](int cost) {
        if (monitor.interrupted())
            out.end = End::Interrupted;
        else if (out.evaluations + cost > budget)
            out.end = End::Budget;
        else
            return true;
        return false;
    };
    if (n < 1 || !std::isfinite(f) || !affordable(gradientCost()))
        return out;
    gradient(x, m_g);
    out.evaluations += gradientCost();
    // After a reset the inverse Hessian is a multiple of I. Its scale makes the first step the distance to the
    // minimum of a quadratic whose minimum is 0 (2 f / |g| along -g), at most a share of the box's diagonal.
    const auto firstScale = [&] {
        const double gn = m_g.stableNorm();  // no overflow for a gradient above 1e154
        if (!(gn > 0.0 && std::isfinite(gn)))
            return 0.0;
        double len = kFirstStep * m_range.norm();
        if (f > 0.0)
            len = std::min(len, 2.0 * f / gn);
        return len / gn;
    };
    resetInverseHessian(firstScale());
    bool fresh = true;
    for (;;) {
        m_p.noalias() = m_h * m_g;  // (into m_p, then negated: -(H g) as one expression makes a temporary)
        m_p = -m_p;
        for (int d = 0; d < n; ++d)  // a coordinate on a bound that the step pushes outward stays there
            if (!m_periodic[size_t(d)] && ((x[d] <= m_lb[d] && m_p[d] < 0.0) || (x[d] >= m_ub[d] && m_p[d] > 0.0)))
                m_p[d] = 0.0;
        bool moved = false;
        if (m_p.squaredNorm() > 0.0) {
            if (!affordable(kTrialSteps))
                return out;
            // Trial steps in one batch: after a reset, whose scale is a guess, a wide ladder (4 ... 4^-10);
            // along a quasi-Newton direction, whose natural step is 1, a finer one (2 ... 2^-10).
            const double ratio = fresh ? 0.25 : 0.5;
            double alpha = fresh ? 4.0 : 2.0;
            for (int k = 0; k < kTrialSteps; ++k, alpha *= ratio) {
                m_batch.col(k) = x + alpha * m_p;
                project(m_batch.col(k));
            }
            m_problem.evaluate(m_batch.leftCols(kTrialSteps), m_batchFit.head(kTrialSteps));
            out.evaluations += kTrialSteps;
            int best = -1;
            double bestFit = f;
            for (int k = 0; k < kTrialSteps; ++k)
                if (m_batchFit[k] < bestFit) {
                    bestFit = m_batchFit[k];
                    best = k;
                }
            if (best >= 0) {
                m_xNew = m_batch.col(best);
                m_s = m_xNew - x;
                moved = m_s.squaredNorm() > 0.0;
            }
            if (moved) {
                x = m_xNew;
                f = bestFit;
                if (monitor.improved(x, f)) {
                    out.end = End::GoalMet;
                    return out;
                }
            }
        }
        if (!moved) {
            if (fresh) {  // not even a small step down the gradient: a local minimum, as far as we can see
                out.end = End::Stationary;
                return out;
            }
            resetInverseHessian(firstScale());
            fresh = true;
            continue;
        }
        if (!affordable(gradientCost()))
            return out;
        gradient(x, m_gNew);
        out.evaluations += gradientCost();
        m_y = m_gNew - m_g;
        m_g = m_gNew;
        const double sy = m_s.dot(m_y);
        if (sy > 1e-12 * m_s.norm() * m_y.norm() && sy > 0.0) {  // positive curvature: the update keeps H positive
            if (fresh) {  // Nocedal and Wright (6.20): scale the first estimate by the curvature just seen
                resetInverseHessian(sy / m_y.squaredNorm());
                fresh = false;
            }
            updateInverseHessian();
        }
    }
}

}  // namespace gs
