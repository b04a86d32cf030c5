#include "kinematics/bipedmodel.h"

#include <cmath>
#include <stdexcept>

namespace gs {

namespace {
enum Row {
    Hip, TorsoTop,
    StKnee, StAnkle, StFoot, StToe, StHeel,
    SwKnee, SwAnkle, SwFoot, SwToe, SwHeel,
    FirstLeft, FirstRight = FirstLeft + 5, Com = FirstRight + 5
};
enum AngleRow { TorsoPitch, LeftSole, RightSole, StanceSole, SwingSole };
// Rows of BatchWorkspace::absAngle.
enum Seg { StShankSeg, StThighSeg, TorsoSeg, SwThighSeg, SwShankSeg, SwFootSeg };
constexpr double kHalfPi = 1.57079632679489661923;
}  // namespace

QString sideName(Side s)
{
    return s == Side::Left ? QStringLiteral("left") : QStringLiteral("right");
}

BipedModel::BipedModel(BipedDescription description, Side stance, Eigen::Vector2d stanceFoot)
    : m_desc(std::move(description))
    , m_stance(stance)
    , m_stanceFoot(stanceFoot)
{
    for (const char* side : {"left", "right"}) {
        const QString s = QString::fromLatin1(side);
        m_joints.push_back({s + QStringLiteral("_hip"), m_desc.hip.minRad, m_desc.hip.maxRad});
        m_joints.push_back({s + QStringLiteral("_knee"), m_desc.knee.minRad, m_desc.knee.maxRad});
        m_joints.push_back({s + QStringLiteral("_ankle"), m_desc.ankle.minRad, m_desc.ankle.maxRad});
    }
    m_pointNames << QStringLiteral("hip") << QStringLiteral("torso_top");
    for (const char* side : {"stance", "swing", "left", "right"})
        for (const char* part : {"knee", "ankle", "foot", "toe", "heel"})
            m_pointNames << QStringLiteral("%1_%2").arg(QLatin1String(side), QLatin1String(part));
    m_pointNames << QStringLiteral("com");
    m_angleNames << QStringLiteral("torso_pitch") << QStringLiteral("left_sole") << QStringLiteral("right_sole")
                 << QStringLiteral("stance_sole") << QStringLiteral("swing_sole");

    m_totalMass = m_desc.torso.mass + 2.0 * (m_desc.thigh.mass + m_desc.shank.mass + m_desc.foot.mass);
    for (const PointMass& pm : m_desc.pointMasses) {
        const int row = pointIndex(pm.at);
        if (row < 0 || row == comIndex())  // the file reader rejects these with a message; code must not pass them
            throw std::invalid_argument("point mass at an unknown point: " + pm.at.toStdString());
        m_extraMasses.emplace_back(row, pm.mass);
        m_totalMass += pm.mass;
    }
}

void BipedModel::evaluate(const Eigen::Ref<const Eigen::MatrixXd>& q, BatchWorkspace& ws) const
{
    const int st = m_stance == Side::Left ? 0 : 3;
    const int sw = 3 - st;
    const auto hS = q.row(st).array(), kS = q.row(st + 1).array(), aS = q.row(st + 2).array();
    const auto hW = q.row(sw).array(), kW = q.row(sw + 1).array(), aW = q.row(sw + 2).array();

    // Absolute segment directions, from the flat stance foot up and then down the swing leg.
    auto& A = ws.absAngle;
    A.row(StShankSeg) = -kHalfPi - aS;          // knee -> ankle
    A.row(StThighSeg) = A.row(StShankSeg) - kS;    // hip -> knee
    A.row(TorsoSeg) = A.row(StThighSeg) + 2.0 * kHalfPi - hS;  // hip -> torso top
    A.row(SwThighSeg) = A.row(StThighSeg) - hS + hW;            // hip -> knee
    A.row(SwShankSeg) = A.row(SwThighSeg) + kW;                 // knee -> ankle
    A.row(SwFootSeg) = A.row(SwShankSeg) + kHalfPi + aW;        // heel -> toe along the sole
    for (int seg = StShankSeg; seg <= SwFootSeg; ++seg)
        sinCosRow(A, seg, ws.cosA, ws.sinA);
    const auto& C = ws.cosA;
    const auto& S = ws.sinA;

    const double ha = m_desc.foot.ankleHeight, toe = m_desc.foot.toe, heel = m_desc.foot.heel;
    const double lth = m_desc.thigh.length, lsh = m_desc.shank.length, lt = m_desc.torso.length;
    auto& X = ws.px;
    auto& Y = ws.py;
    X.row(StFoot).setConstant(m_stanceFoot.x());
    Y.row(StFoot).setConstant(m_stanceFoot.y());
    X.row(StToe).setConstant(m_stanceFoot.x() + toe);
    Y.row(StToe).setConstant(m_stanceFoot.y());
    X.row(StHeel).setConstant(m_stanceFoot.x() - heel);
    Y.row(StHeel).setConstant(m_stanceFoot.y());
    X.row(StAnkle).setConstant(m_stanceFoot.x());
    Y.row(StAnkle).setConstant(m_stanceFoot.y() + ha);
    X.row(StKnee) = X.row(StAnkle) - lsh * C.row(StShankSeg);
    Y.row(StKnee) = Y.row(StAnkle) - lsh * S.row(StShankSeg);
    X.row(Hip) = X.row(StKnee) - lth * C.row(StThighSeg);
    Y.row(Hip) = Y.row(StKnee) - lth * S.row(StThighSeg);
    X.row(TorsoTop) = X.row(Hip) + lt * C.row(TorsoSeg);
    Y.row(TorsoTop) = Y.row(Hip) + lt * S.row(TorsoSeg);
    X.row(SwKnee) = X.row(Hip) + lth * C.row(SwThighSeg);
    Y.row(SwKnee) = Y.row(Hip) + lth * S.row(SwThighSeg);
    X.row(SwAnkle) = X.row(SwKnee) + lsh * C.row(SwShankSeg);
    Y.row(SwAnkle) = Y.row(SwKnee) + lsh * S.row(SwShankSeg);
    X.row(SwFoot) = X.row(SwAnkle) + ha * S.row(SwFootSeg);
    Y.row(SwFoot) = Y.row(SwAnkle) - ha * C.row(SwFootSeg);
    X.row(SwToe) = X.row(SwFoot) + toe * C.row(SwFootSeg);
    Y.row(SwToe) = Y.row(SwFoot) + toe * S.row(SwFootSeg);
    X.row(SwHeel) = X.row(SwFoot) - heel * C.row(SwFootSeg);
    Y.row(SwHeel) = Y.row(SwFoot) - heel * S.row(SwFootSeg);
    const int leftFrom = m_stance == Side::Left ? StKnee : SwKnee;
    const int rightFrom = m_stance == Side::Left ? SwKnee : StKnee;
    X.middleRows(FirstLeft, 5) = X.middleRows(leftFrom, 5);
    Y.middleRows(FirstLeft, 5) = Y.middleRows(leftFrom, 5);
    X.middleRows(FirstRight, 5) = X.middleRows(rightFrom, 5);
    Y.middleRows(FirstRight, 5) = Y.middleRows(rightFrom, 5);

    // Centre of mass, eq. 5: mass-weighted mean of every segment's COM and the point masses.
    const Segment& to = m_desc.torso;
    const Segment& th = m_desc.thigh;
    const Segment& sh = m_desc.shank;
    const FootSpec& f = m_desc.foot;
    auto comX = X.row(Com);
    auto comY = Y.row(Com);
    comX = to.mass * (X.row(Hip) + to.comOffset * C.row(TorsoSeg))
           + th.mass * (2.0 * X.row(Hip) + th.comOffset * (C.row(StThighSeg) + C.row(SwThighSeg)))
           + sh.mass * (X.row(StKnee) + X.row(SwKnee) + sh.comOffset * (C.row(StShankSeg) + C.row(SwShankSeg)))
           + f.mass * (X.row(StFoot) + f.com.x() + X.row(SwFoot) + f.com.x() * C.row(SwFootSeg)
                       - f.com.y() * S.row(SwFootSeg));
    comY = to.mass * (Y.row(Hip) + to.comOffset * S.row(TorsoSeg))
           + th.mass * (2.0 * Y.row(Hip) + th.comOffset * (S.row(StThighSeg) + S.row(SwThighSeg)))
           + sh.mass * (Y.row(StKnee) + Y.row(SwKnee) + sh.comOffset * (S.row(StShankSeg) + S.row(SwShankSeg)))
           + f.mass * (Y.row(StFoot) + f.com.y() + Y.row(SwFoot) + f.com.x() * S.row(SwFootSeg)
                       + f.com.y() * C.row(SwFootSeg));
    for (const auto& [row, mass] : m_extraMasses) {
        comX += mass * X.row(row);
        comY += mass * Y.row(row);
    }
    if (m_totalMass > 0.0) {
        comX /= m_totalMass;
        comY /= m_totalMass;
    } else {
        comX = X.row(Hip);
        comY = Y.row(Hip);
    }

    auto& G = ws.angles;
    G.row(TorsoPitch) = A.row(TorsoSeg) - kHalfPi;
    G.row(StanceSole).setZero();
    G.row(SwingSole) = A.row(SwFootSeg);
    G.row(m_stance == Side::Left ? LeftSole : RightSole).setZero();
    G.row(m_stance == Side::Left ? RightSole : LeftSole) = A.row(SwFootSeg);
}

}  // namespace gs
