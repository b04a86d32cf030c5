#pragma once
// What both benchmark programs share: the 2-link swing leg, its seeded targets, an FK of our own to judge
// solutions with, and KDL twins of the GaitSwarm models (checked against them at start-up).
//
// The swing leg as a planar chain rooted at the hip, angles counter-clockwise from +x (the robot faces +x):
//   joint 1 "hip":  thigh direction from +x. The biped's hip limits, -60..90 deg from the downward
//                   vertical, become -150..0 deg in this frame (abs = -90 deg + hip).
//   joint 2 "knee": shank relative to the thigh, -130..0 deg (as in the biped).
//   thigh 0.075 m, shank 0.075 m (the default biped's lengths); bench_ik also scales it (thigh = shank = leg / 2).

#include "kinematics/bipedmodel.h"
#include "kinematics/chainmodel.h"
#include "kinematics/modelfactory.h"

#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>

#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <numbers>
#include <random>
#include <vector>

namespace bench {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;
constexpr double kThigh = 0.075, kShank = 0.075;            // m
constexpr double kLeg = kThigh + kShank;                    // m: the default leg
constexpr double kHipMin = -150.0 * kDeg, kHipMax = 0.0;    // rad, from +x
constexpr double kKneeMin = -130.0 * kDeg, kKneeMax = 0.0;  // rad, relative to the thigh
constexpr double kTolerance = 1e-6;                         // m: what "solved" means, for every solver
constexpr int kTargetCount = 1000;
constexpr std::uint64_t kTargetSeed = 20240611;

/// The swing leg with `leg` = thigh + shank, m (the two halves equal; COM offsets scaled with it).
inline gs::ChainDescription swingLegDescription(double leg = kLeg)
{
    const double k = leg / kLeg;
    gs::ChainDescription d;
    d.links.push_back({kThigh * k, 0.08, 0.03 * k, {QStringLiteral("hip"), kHipMin, kHipMax}});
    d.links.push_back({kShank * k, 0.075, 0.04 * k, {QStringLiteral("knee"), kKneeMin, kKneeMax}});
    return d;
}

inline std::shared_ptr<const gs::ChainModel> swingLegModel(double leg = kLeg)
{
    return std::make_shared<gs::ChainModel>(swingLegDescription(leg));
}

/// The same chain for KDL: a revolute joint about z, then the link along the rotated x axis.
inline KDL::Chain swingLegKdl(double leg = kLeg)
{
    const double k = leg / kLeg;
    KDL::Chain c;
    c.addSegment(KDL::Segment("thigh", KDL::Joint("hip", KDL::Joint::RotZ), KDL::Frame(KDL::Vector(kThigh * k, 0, 0))));
    c.addSegment(
        KDL::Segment("shank", KDL::Joint("knee", KDL::Joint::RotZ), KDL::Frame(KDL::Vector(kShank * k, 0, 0))));
    return c;
}

/// Our own forward kinematics of the swing leg (plain libm), used to judge every solver's answer.
inline Eigen::Vector2d swingLegTip(double q1, double q2, double leg = kLeg)
{
    const double k = leg / kLeg, a = kThigh * k, b = kShank * k;
    return {a * std::cos(q1) + b * std::cos(q1 + q2), a * std::sin(q1) + b * std::sin(q1 + q2)};
}

struct Target {
    double q1 = 0.0, q2 = 0.0;  ///< the sampled pose (never shown to a solver)
    Eigen::Vector2d p;          ///< its tip, m
};

/// kTargetCount reachable targets: joint angles uniform inside the limits, through the FK above. The same angles
/// at every leg length, so a longer leg's targets are the default's scaled.
inline std::vector<Target> swingLegTargets(double leg = kLeg)
{
    std::mt19937_64 rng(kTargetSeed);
    std::uniform_real_distribution<double> u1(kHipMin, kHipMax), u2(kKneeMin, kKneeMax);
    std::vector<Target> t(kTargetCount);
    for (Target& x : t) {
        x.q1 = u1(rng);
        x.q2 = u2(rng);
        x.p = swingLegTip(x.q1, x.q2, leg);
    }
    return t;
}

/// Angle into (-pi, pi]: a revolute joint at q and q + 2 pi is the same pose (KDL's LMA knows no limits).
inline double wrapPi(double a)
{
    a = std::remainder(a, 2.0 * kPi);
    return a <= -kPi ? a + 2.0 * kPi : a;
}

/// Whether (q1, q2) is a solution of target `t`: inside the limits (after wrapping, 1e-9 rad slack) and its
/// tip within kTolerance by our FK.
struct Verdict {
    bool reached = false;  ///< the tip within kTolerance
    bool inLimits = false;
    double residual = 0.0;  ///< m
    bool solved() const { return reached && inLimits; }
};
inline Verdict judge(const Target& t, double q1, double q2, double leg = kLeg)
{
    Verdict v;
    v.residual = (swingLegTip(q1, q2, leg) - t.p).norm();
    v.reached = v.residual <= kTolerance;
    const double a = wrapPi(q1), b = wrapPi(q2), slack = 1e-9;
    v.inLimits = a >= kHipMin - slack && a <= kHipMax + slack && b >= kKneeMin - slack && b <= kKneeMax + slack;
    return v;
}

[[noreturn]] inline void fail(const char* what)
{
    std::fprintf(stderr, "benchmark set-up failed: %s\n", what);
    std::exit(2);
}

/// The 6-joint default biped as a KDL chain from the stance sole point to the swing foot's sole point, in the
/// biped's joint order (left hip, knee, ankle, right hip, knee, ankle) mapped by `kdlToModel`.
/// Stance on the left, stance sole at (0, 0) (makeModel's default). Segment directions follow BipedModel's
/// conventions (docs/conventions.md). A KDL Segment's tip frame is its pose at joint position 0 (a Joint offset
/// is folded into it, not added), so the constant turns sit in the frames:
///   fixed segment: up to the stance ankle (0, ankleHeight), turned +pi/2 (the x axis points up the shank)
///   stance ankle: RotZ scale -1, then the shank         (shank direction pi/2 - ankle_s)
///   stance knee:  RotZ scale -1, then the thigh, then turned pi (the x axis points down the swing thigh)
///   stance hip:   RotZ scale -1, length 0
///   swing hip:    RotZ, then the thigh
///   swing knee:   RotZ, then the shank
///   swing ankle:  RotZ, then ankleHeight to the sole point under the ankle
struct BipedKdl {
    KDL::Chain chain;
    int kdlToModel[6] = {2, 1, 0, 3, 4, 5};  ///< KDL joint k is model joint kdlToModel[k]
};
inline BipedKdl bipedKdl(const gs::BipedDescription& d)
{
    using KDL::Frame;
    using KDL::Joint;
    using KDL::Rotation;
    using KDL::Segment;
    using KDL::Vector;
    BipedKdl b;
    b.chain.addSegment(
        Segment("stance_foot", Joint(Joint::Fixed), Frame(Rotation::RotZ(kPi / 2), Vector(0, d.foot.ankleHeight, 0))));
    b.chain.addSegment(
        Segment("stance_shank", Joint("stance_ankle", Joint::RotZ, -1.0), Frame(Vector(d.shank.length, 0, 0))));
    b.chain.addSegment(Segment("stance_thigh", Joint("stance_knee", Joint::RotZ, -1.0),
                               Frame(Rotation::RotZ(kPi), Vector(d.thigh.length, 0, 0))));
    b.chain.addSegment(Segment("pelvis", Joint("stance_hip", Joint::RotZ, -1.0), Frame::Identity()));
    b.chain.addSegment(Segment("swing_thigh", Joint("swing_hip", Joint::RotZ), Frame(Vector(d.thigh.length, 0, 0))));
    b.chain.addSegment(Segment("swing_shank", Joint("swing_knee", Joint::RotZ), Frame(Vector(d.shank.length, 0, 0))));
    b.chain.addSegment(
        Segment("swing_foot", Joint("swing_ankle", Joint::RotZ), Frame(Vector(d.foot.ankleHeight, 0, 0))));
    return b;
}

/// Uniform joint vectors inside `model`'s limits, one column a particle.
inline Eigen::MatrixXd randomPoses(const gs::KinematicModel& model, int particles, std::uint64_t seed)
{
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const Eigen::VectorXd lo = model.lowerLimits(), hi = model.upperLimits();
    Eigen::MatrixXd q(model.dof(), particles);
    for (int j = 0; j < particles; ++j)
        for (int i = 0; i < model.dof(); ++i)
            q(i, j) = lo[i] + u(rng) * (hi[i] - lo[i]);
    return q;
}

/// Exits unless GaitSwarm's model, KDL's chain and (for the leg) our own FK agree to 1e-12 m on random poses:
/// the benchmarks compare the same kinematics or nothing.
inline void checkSwingLegTwins(double leg = kLeg)
{
    auto model = swingLegModel(leg);
    KDL::Chain chain = swingLegKdl(leg);
    KDL::ChainFkSolverPos_recursive fk(chain);
    const Eigen::MatrixXd q = randomPoses(*model, 200, 7);
    gs::BatchWorkspace ws;
    model->prepare(ws, int(q.cols()));
    model->evaluate(q, ws);
    const int tip = model->pointIndex(QStringLiteral("tip"));
    KDL::JntArray jq(2);
    KDL::Frame f;
    for (int j = 0; j < q.cols(); ++j) {
        jq.data = q.col(j);
        fk.JntToCart(jq, f);
        const Eigen::Vector2d ours = swingLegTip(q(0, j), q(1, j), leg);
        const Eigen::Vector2d gsTip(ws.px(tip, j), ws.py(tip, j));
        const double eps = 1e-12 * std::max(1.0, leg / kLeg);
        if ((ours - gsTip).norm() > eps || (ours - Eigen::Vector2d(f.p.x(), f.p.y())).norm() > eps)
            fail("swing leg: GaitSwarm, KDL and the benchmark's FK disagree");
    }
}

inline void checkBipedTwins(const gs::KinematicModel& model, const BipedKdl& b)
{
    KDL::ChainFkSolverPos_recursive fk(b.chain);
    const Eigen::MatrixXd q = randomPoses(model, 200, 8);
    gs::BatchWorkspace ws;
    model.prepare(ws, int(q.cols()));
    model.evaluate(q, ws);
    const int foot = model.pointIndex(QStringLiteral("swing_foot"));
    KDL::JntArray jq(6);
    KDL::Frame f;
    for (int j = 0; j < q.cols(); ++j) {
        for (int k = 0; k < 6; ++k)
            jq(k) = q(b.kdlToModel[k], j);
        fk.JntToCart(jq, f);
        const Eigen::Vector2d kdl(f.p.x(), f.p.y());
        const Eigen::Vector2d ours(ws.px(foot, j), ws.py(foot, j));
        if ((kdl - ours).norm() > 1e-12) {
            std::fprintf(stderr, "pose %d: GaitSwarm (%.9f, %.9f), KDL (%.9f, %.9f)\n", j, ours.x(), ours.y(), kdl.x(),
                         kdl.y());
            fail("biped: GaitSwarm's swing_foot and the KDL chain disagree");
        }
    }
}

}  // namespace bench
