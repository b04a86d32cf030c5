#include "kinematics/chainmodel.h"

namespace gs {

ChainModel::ChainModel(ChainDescription description)
    : m_desc(std::move(description))
{
    m_pointNames << QStringLiteral("base");
    for (const ChainLink& l : m_desc.links) {
        m_joints.push_back({l.joint.name, l.joint.minRad, l.joint.maxRad});
        m_pointNames << l.joint.name;
        m_angleNames << l.joint.name + QStringLiteral("_abs");
        m_totalMass += l.mass;
        m_reach += l.length;
    }
    m_pointNames << QStringLiteral("tip") << QStringLiteral("com");
    addPointMasses(m_desc.pointMasses);
}

void ChainModel::evaluate(const Eigen::Ref<const Eigen::MatrixXd>& q, BatchWorkspace& ws) const
{
    const int n = dof();
    // Row k of px/py: 0 base, 1..n joints (joint j sits at the start of link j), n+1 tip, n+2 com.
    ws.px.topRows(2).setConstant(m_desc.base.x());  // the base and the first joint coincide
    ws.py.topRows(2).setConstant(m_desc.base.y());
    auto comX = ws.px.row(n + 2);
    auto comY = ws.py.row(n + 2);
    comX.setZero();
    comY.setZero();
    for (int j = 0; j < n; ++j) {
        if (j == 0)
            ws.absAngle.row(0) = q.row(0).array();
        else
            ws.absAngle.row(j) = ws.absAngle.row(j - 1) + q.row(j).array();
        sinCosRow(ws.absAngle, j, ws.cosA, ws.sinA);
        const ChainLink& l = m_desc.links[size_t(j)];
        ws.px.row(j + 2) = ws.px.row(j + 1) + l.length * ws.cosA.row(j);
        ws.py.row(j + 2) = ws.py.row(j + 1) + l.length * ws.sinA.row(j);
        if (l.mass > 0.0) {
            comX += l.mass * (ws.px.row(j + 1) + l.comOffset * ws.cosA.row(j));
            comY += l.mass * (ws.py.row(j + 1) + l.comOffset * ws.sinA.row(j));
        }
    }
    finishCom(ws, 0);
    ws.angles.topRows(n) = ws.absAngle.topRows(n);
}

bool ChainModel::jacobian(const BatchWorkspace& ws, int col, const std::vector<int>& pointRows,
                          const std::vector<int>& angleRows, Eigen::Ref<Eigen::MatrixXd> J) const
{
    const int n = dof();
    const int comRow = n + 2;
    // Joint i sits at row i + 1; the point at row k (base 0, joints 1..n, tip n + 1) moves with joints 0..k-2.
    const auto jointX = [&](int i) { return ws.px(i + 1, col); };
    const auto jointY = [&](int i) { return ws.py(i + 1, col); };
    int r = 0;
    for (const int k : pointRows) {
        for (int i = 0; i < n; ++i) {
            double dx = 0.0, dy = 0.0;
            if (k == comRow) {
                if (m_totalMass > 0.0) {
                    for (int l = i; l < n; ++l) {  // links at and after joint i
                        const ChainLink& link = m_desc.links[size_t(l)];
                        const double cx = ws.px(l + 1, col) + link.comOffset * ws.cosA(l, col);
                        const double cy = ws.py(l + 1, col) + link.comOffset * ws.sinA(l, col);
                        dx -= link.mass * (cy - jointY(i));
                        dy += link.mass * (cx - jointX(i));
                    }
                    for (const auto& [row, mass] : m_extraMasses)
                        if (i <= row - 2) {
                            dx -= mass * (ws.py(row, col) - jointY(i));
                            dy += mass * (ws.px(row, col) - jointX(i));
                        }
                    dx /= m_totalMass;
                    dy /= m_totalMass;
                }
            } else if (i <= k - 2) {
                dx = -(ws.py(k, col) - jointY(i));
                dy = ws.px(k, col) - jointX(i);
            }
            J(r, i) = dx;
            J(r + 1, i) = dy;
        }
        r += 2;
    }
    for (const int a : angleRows) {  // "<joint j>_abs" is row j: q_0 + ... + q_j
        for (int i = 0; i < n; ++i)
            J(r, i) = i <= a ? 1.0 : 0.0;
        ++r;
    }
    return true;
}

}  // namespace gs
