#include "kinematics/kinematicmodel.h"

namespace gs {

Eigen::VectorXd KinematicModel::lowerLimits() const
{
    Eigen::VectorXd v(dof());
    for (int i = 0; i < dof(); ++i)
        v[i] = m_joints[size_t(i)].minRad;
    return v;
}

Eigen::VectorXd KinematicModel::upperLimits() const
{
    Eigen::VectorXd v(dof());
    for (int i = 0; i < dof(); ++i)
        v[i] = m_joints[size_t(i)].maxRad;
    return v;
}

void KinematicModel::prepare(BatchWorkspace& ws, int particles) const
{
    const int links = dof() + 2;  // room for model-specific extra segments (feet, torso)
    ws.absAngle.resize(links, particles);
    ws.cosA.resize(links, particles);
    ws.sinA.resize(links, particles);
    ws.px.resize(m_pointNames.size(), particles);
    ws.py.resize(m_pointNames.size(), particles);
    ws.angles.resize(std::max<qsizetype>(1, m_angleNames.size()), particles);
}

KinematicModel::Pose KinematicModel::pose(const Eigen::Ref<const Eigen::VectorXd>& q) const
{
    BatchWorkspace ws;
    prepare(ws, 1);
    evaluate(q, ws);
    Pose p;
    for (int k = 0; k < ws.px.rows(); ++k)
        p.points.emplace_back(ws.px(k, 0), ws.py(k, 0));
    for (int k = 0; k < m_angleNames.size(); ++k)
        p.angles.push_back(ws.angles(k, 0));
    return p;
}

}  // namespace gs
