#include "kinematics/bipedmodel.h"

#include "base/units.h"
#include "kinematics/jointtable.h"

#include <cmath>

namespace gs {

namespace {
enum Row {
    Hip,
    TorsoTop,
    StKnee,
    StAnkle,
    StFoot,
    StToe,
    StHeel,
    SwKnee,
    SwAnkle,
    SwFoot,
    SwToe,
    SwHeel,
    FirstLeft,
    FirstRight = FirstLeft + 5,
    Com = FirstRight + 5
};
enum AngleRow { TorsoPitch, LeftSole, RightSole, StanceSole, SwingSole };
// Rows of BatchWorkspace::absAngle.
enum Seg { StShankSeg, StThighSeg, TorsoSeg, SwThighSeg, SwShankSeg, SwFootSeg };
constexpr double kHalfPi = kPi / 2.0;
}  // namespace

BipedModel::BipedModel(BipedDescription description, Side stance, Eigen::Vector2d stanceFoot)
    : m_desc(std::move(description))
    , m_stance(stance)
    , m_stanceFoot(stanceFoot)
{
    const JointSpec* role[3] = {&m_desc.hip, &m_desc.knee, &m_desc.ankle};  // kBipedJointNames' order, per leg
    for (int j = 0; j < kBipedJointCount; ++j)
        m_joints.push_back({QLatin1String(kBipedJointNames[size_t(j)]), role[j % 3]->minRad, role[j % 3]->maxRad});
    m_pointNames << QStringLiteral("hip") << QStringLiteral("torso_top");
    for (const char* side : {"stance", "swing", "left", "right"})
        for (const char* part : {"knee", "ankle", "foot", "toe", "heel"})
            m_pointNames << QStringLiteral("%1_%2").arg(QLatin1String(side), QLatin1String(part));
    m_pointNames << QStringLiteral("com");
    m_angleNames << QStringLiteral("torso_pitch") << QStringLiteral("left_sole") << QStringLiteral("right_sole")
                 << QStringLiteral("stance_sole") << QStringLiteral("swing_sole");

    m_totalMass = m_desc.torso.mass + 2.0 * (m_desc.thigh.mass + m_desc.shank.mass + m_desc.foot.mass);
    addPointMasses(m_desc.pointMasses);
}

double BipedModel::lengthScale() const { return m_desc.thigh.length + m_desc.shank.length + m_desc.foot.ankleHeight; }

void BipedModel::evaluate(const Eigen::Ref<const Eigen::MatrixXd>& q, BatchWorkspace& ws) const
{
    const int st = m_stance == Side::Left ? 0 : 3;
    const int sw = 3 - st;
    const auto hS = q.row(st).array(), kS = q.row(st + 1).array(), aS = q.row(st + 2).array();
    const auto hW = q.row(sw).array(), kW = q.row(sw + 1).array(), aW = q.row(sw + 2).array();

    // Absolute segment directions, from the flat stance foot up and then down the swing leg.
    auto& A = ws.absAngle;
    A.row(StShankSeg) = -kHalfPi - aS;                         // knee -> ankle
    A.row(StThighSeg) = A.row(StShankSeg) - kS;                // hip -> knee
    A.row(TorsoSeg) = A.row(StThighSeg) + 2.0 * kHalfPi - hS;  // hip -> torso top
    A.row(SwThighSeg) = A.row(StThighSeg) - hS + hW;           // hip -> knee
    A.row(SwShankSeg) = A.row(SwThighSeg) + kW;                // knee -> ankle
    A.row(SwFootSeg) = A.row(SwShankSeg) + kHalfPi + aW;       // heel -> toe along the sole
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
    comX = to.mass * (X.row(Hip) + to.comOffset * C.row(TorsoSeg)) +
           th.mass * (2.0 * X.row(Hip) + th.comOffset * (C.row(StThighSeg) + C.row(SwThighSeg))) +
           sh.mass * (X.row(StKnee) + X.row(SwKnee) + sh.comOffset * (C.row(StShankSeg) + C.row(SwShankSeg))) +
           f.mass * (X.row(StFoot) + f.com.x() + X.row(SwFoot) + f.com.x() * C.row(SwFootSeg) -
                     f.com.y() * S.row(SwFootSeg));
    comY = to.mass * (Y.row(Hip) + to.comOffset * S.row(TorsoSeg)) +
           th.mass * (2.0 * Y.row(Hip) + th.comOffset * (S.row(StThighSeg) + S.row(SwThighSeg))) +
           sh.mass * (Y.row(StKnee) + Y.row(SwKnee) + sh.comOffset * (S.row(StShankSeg) + S.row(SwShankSeg))) +
           f.mass * (Y.row(StFoot) + f.com.y() + Y.row(SwFoot) + f.com.x() * S.row(SwFootSeg) +
                     f.com.y() * C.row(SwFootSeg));
    finishCom(ws, Hip);

    auto& G = ws.angles;
    G.row(TorsoPitch) = A.row(TorsoSeg) - kHalfPi;
    G.row(StanceSole).setZero();
    G.row(SwingSole) = A.row(SwFootSeg);
    G.row(m_stance == Side::Left ? LeftSole : RightSole).setZero();
    G.row(m_stance == Side::Left ? RightSole : LeftSole) = A.row(SwFootSeg);
}

bool BipedModel::jacobian(const BatchWorkspace& ws, int col, const std::vector<int>& pointRows,
                          const std::vector<int>& angleRows, Eigen::Ref<Eigen::MatrixXd> J) const
{
    const int st = m_stance == Side::Left ? 0 : 3;
    const int sw = 3 - st;
    // dA/dq: rows the segments (StShank .. SwFoot), columns the joints in robot order.
    Eigen::Matrix<double, 6, 6> G = Eigen::Matrix<double, 6, 6>::Zero();
    G(StShankSeg, st + 2) = -1.0;
    G.row(StThighSeg) = G.row(StShankSeg);
    G(StThighSeg, st + 1) = -1.0;
    G.row(TorsoSeg) = G.row(StThighSeg);
    G(TorsoSeg, st) = -1.0;
    G.row(SwThighSeg) = G.row(TorsoSeg);
    G(SwThighSeg, sw) = 1.0;
    G.row(SwShankSeg) = G.row(SwThighSeg);
    G(SwShankSeg, sw + 1) = 1.0;
    G.row(SwFootSeg) = G.row(SwShankSeg);
    G(SwFootSeg, sw + 2) = 1.0;

    const auto u = [&](int s) { return Eigen::Vector2d(ws.cosA(s, col), ws.sinA(s, col)); };
    const auto perp = [&](int s) { return Eigen::Vector2d(-ws.sinA(s, col), ws.cosA(s, col)); };
    // d/dA of (c u(A)) is c perp(A); of (c perp(A)) is -c u(A).
    using Row = Eigen::Matrix<double, 2, 6>;
    const auto alongU = [&](int s, double c) -> Row { return c * perp(s) * G.row(s); };
    const auto alongPerp = [&](int s, double c) -> Row { return -c * u(s) * G.row(s); };

    const double ha = m_desc.foot.ankleHeight, lth = m_desc.thigh.length, lsh = m_desc.shank.length;
    const Row zero = Row::Zero();
    const Row stKnee = alongU(StShankSeg, -lsh);
    const Row hip = stKnee + alongU(StThighSeg, -lth);
    const Row swKnee = hip + alongU(SwThighSeg, lth);
    const Row swAnkle = swKnee + alongU(SwShankSeg, lsh);
    const Row swFoot = swAnkle + alongPerp(SwFootSeg, -ha);  // ankle - ha * perp(sole)
    const auto derivative = [&](int row) -> Row {
        // Side names alias the role rows.
        if (row >= FirstLeft && row < FirstRight)
            row = (m_stance == Side::Left ? StKnee : SwKnee) + (row - FirstLeft);
        else if (row >= FirstRight && row < Com)
            row = (m_stance == Side::Left ? SwKnee : StKnee) + (row - FirstRight);
        switch (row) {
        case Hip: return hip;
        case TorsoTop: return hip + alongU(TorsoSeg, m_desc.torso.length);
        case StKnee: return stKnee;
        case SwKnee: return swKnee;
        case SwAnkle: return swAnkle;
        case SwFoot: return swFoot;
        case SwToe: return swFoot + alongU(SwFootSeg, m_desc.foot.toe);
        case SwHeel: return swFoot + alongU(SwFootSeg, -m_desc.foot.heel);
        default: return zero;  // the stance foot, ankle, toe and heel do not move
        }
    };
    const auto comDerivative = [&]() -> Row {
        if (!(m_totalMass > 0.0))
            return zero;
        const Segment& to = m_desc.torso;
        const Segment& th = m_desc.thigh;
        const Segment& sh = m_desc.shank;
        const FootSpec& f = m_desc.foot;
        Row d = to.mass * (hip + alongU(TorsoSeg, to.comOffset)) +
                th.mass * (2.0 * hip + alongU(StThighSeg, th.comOffset) + alongU(SwThighSeg, th.comOffset)) +
                sh.mass * (stKnee + swKnee + alongU(StShankSeg, sh.comOffset) + alongU(SwShankSeg, sh.comOffset)) +
                f.mass * (swFoot + alongU(SwFootSeg, f.com.x()) + alongPerp(SwFootSeg, f.com.y()));
        for (const auto& [row, mass] : m_extraMasses)
            d += mass * derivative(row);
        return d / m_totalMass;
    };

    int r = 0;
    for (const int k : pointRows) {
        J.middleRows(r, 2) = k == Com ? comDerivative() : derivative(k);
        r += 2;
    }
    for (const int a : angleRows) {
        const bool swingSole =
            a == SwingSole || (a == LeftSole && m_stance == Side::Right) || (a == RightSole && m_stance == Side::Left);
        if (a == TorsoPitch)
            J.row(r) = G.row(TorsoSeg);
        else if (swingSole)
            J.row(r) = G.row(SwFootSeg);
        else
            J.row(r).setZero();  // the stance sole is flat by construction
        ++r;
    }
    return true;
}

}  // namespace gs
