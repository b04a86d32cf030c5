#include "gait/gaitgenerator.h"

#include "base/units.h"
#include "ik/iksolver.h"
#include "kinematics/bipedmodel.h"
#include "kinematics/modelfactory.h"
#include "kinematics/robotvalidation.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>

namespace gs {

PlanInputs planInputs(const RobotDescription& robot, const GaitParameters& p)
{
    PlanInputs in;
    in.steps = p.steps;
    in.stepLength = p.stepLength;
    in.period = p.period;
    in.doubleSupportRatio = p.doubleSupportRatio;
    in.settle = p.settle;
    in.liftHeight = p.liftHeight;
    in.apexPhase = p.apexPhase;
    in.comHeight = p.comHeight;
    in.gravity = p.gravity;
    in.heel = robot.biped.foot.heel;
    in.toe = robot.biped.foot.toe;
    in.keyframes = p.keyframes;
    return in;
}

namespace {

constexpr double kNearLimit = degToRad(0.5);  // what "on a limit" means in the report

int frameCount(const WalkPlan& plan, double rate) { return int(std::floor(plan.duration() * rate + 1e-9)) + 1; }

/// Frame i of the walk: what the solver gave for the plan's targets at time t in phase `ph`.
GaitFrame frameOf(double t, const PhaseSpan& ph, const IkGoal& goal, const IkResult& r)
{
    GaitFrame f;
    f.time = t;
    f.angles = r.angles;
    f.status = r.status;
    f.residual = r.residual;
    f.angleResidual = r.angleResidual;
    f.iterations = r.iterations;
    f.evaluations = r.evaluations;
    f.phase = ph.phase;
    f.step = ph.step;
    f.stance = ph.stance;
    f.stanceX = ph.stanceX;
    f.comRef = goal.points[0].target;
    f.swingRef = goal.points[1].target;
    f.com = r.achieved[0];
    f.swing = r.achieved[1];
    return f;
}

std::shared_ptr<const BipedModel> rooted(const RobotDescription& robot, const PhaseSpan& phase)
{
    return std::make_shared<BipedModel>(robot.biped, phase.stance, Eigen::Vector2d(phase.stanceX, 0.0));
}

double maxPointJump(const BipedModel& a, const BipedModel& b, const Eigen::VectorXd& q)
{
    const auto pa = a.pose(q), pb = b.pose(q);
    double jump = 0.0;
    for (int k = 0; k < a.pointNames().size(); ++k) {
        const QString& name = a.pointNames()[k];
        if (name.startsWith(QLatin1String("stance")) || name.startsWith(QLatin1String("swing")))
            continue;  // role names swap meaning on re-rooting
        jump = std::max(jump, (pa.points[size_t(k)] - pb.points[size_t(b.pointIndex(name))]).norm());
    }
    return jump;
}

/// Each frame's phase, achieved COM and swing foot (from its angles), plan targets and support polygon; the stance
/// ankles, for the ankle torque. A frame never posed gets NaN angles and InvalidInput.
std::vector<Eigen::Vector2d> poseFrames(const RobotDescription& robot, const WalkPlan& plan,
                                        std::vector<GaitFrame>& frames)
{
    const int n = int(frames.size());
    const int dof = BipedModel::kDof;
    std::vector<Eigen::Vector2d> stanceAnkle(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) {
        GaitFrame& f = frames[size_t(i)];
        if (f.angles.size() != dof || !f.angles.allFinite()) {  // never posed: report, never evaluate
            f.angles = Eigen::VectorXd::Constant(dof, std::nan(""));
            f.status = StopReason::InvalidInput;
        }
        const PhaseSpan& ph = plan.phaseAt(f.time);
        f.phase = ph.phase;
        f.step = ph.step;
        f.stance = ph.stance;
        f.stanceX = ph.stanceX;
        const BipedModel model(robot.biped, ph.stance, {ph.stanceX, 0.0});
        const auto pose = model.pose(f.angles.allFinite() ? f.angles : Eigen::VectorXd::Zero(dof));
        f.com = pose.com();
        f.swing = pose.point(model, QStringLiteral("swing_foot"));
        stanceAnkle[size_t(i)] = pose.point(model, QStringLiteral("stance_ankle"));
        f.comRef = plan.com(f.time);
        f.swingRef = plan.swingFoot(f.time);
        f.zmpRef = plan.zmp(f.time);
        const auto [lo, hi] = plan.supportPolygon(f.time);
        f.supportMin = lo;
        f.supportMax = hi;
    }
    return stanceAnkle;
}

/// The largest jump of a model point where the stance foot changes (the chain re-rooted at the other foot).
double maxRerootJump(const RobotDescription& robot, const WalkPlan& plan, const std::vector<GaitFrame>& frames)
{
    double jump = 0.0;
    for (int i = 1; i < int(frames.size()); ++i)
        if (frames[size_t(i)].stance != frames[size_t(i - 1)].stance) {
            const PhaseSpan& before = plan.phaseAt(frames[size_t(i - 1)].time);
            const PhaseSpan& after = plan.phaseAt(frames[size_t(i)].time);
            const BipedModel a(robot.biped, before.stance, {before.stanceX, 0.0});
            const BipedModel b(robot.biped, after.stance, {after.stanceX, 0.0});
            jump = std::max(jump, maxPointJump(a, b, frames[size_t(i - 1)].angles));
        }
    return jump;
}

}  // namespace

void evaluateFrames(const RobotDescription& robot, const GaitParameters& params, std::vector<GaitFrame>& frames,
                    QualityReport& q)
{
    const WalkPlan plan(planInputs(robot, params));
    const double dt = 1.0 / params.rate;
    const auto model0 = makeModel(robot);
    const double mass = model0->totalMass();
    const Eigen::VectorXd lower = model0->lowerLimits(), upper = model0->upperLimits();
    const int n = int(frames.size());
    q = QualityReport{};
    q.frames = n;
    q.limitHits.assign(size_t(model0->dof()), 0);
    q.minComMargin = q.minZmpMargin = std::numeric_limits<double>::infinity();
    if (n == 0) {
        q.minComMargin = q.minZmpMargin = 0.0;
        return;
    }
    const std::vector<Eigen::Vector2d> stanceAnkle = poseFrames(robot, plan, frames);
    for (int i = 0; i < n; ++i) {
        GaitFrame& f = frames[size_t(i)];
        // COM acceleration of the achieved motion by central differences (one-sided at the ends).
        const int a = std::max(0, std::min(i - 1, n - 3)), b = a + 1, c = a + 2;
        Eigen::Vector2d acc = Eigen::Vector2d::Zero();
        if (n >= 3)
            acc = (frames[size_t(c)].com - 2.0 * frames[size_t(b)].com + frames[size_t(a)].com) / (dt * dt);
        f.zmp = lipm::zmp(f.com.x(), acc.x(), f.com.y(), params.gravity);
        f.comMargin = std::min(f.com.x() - f.supportMin, f.supportMax - f.com.x());
        f.zmpMargin = std::min(f.zmp - f.supportMin, f.supportMax - f.zmp);
        // Eq. 6 as the moment about the stance ankle that holds the pendulum: gravity and inertia of the COM.
        // (The paper's scalar form m g cos(theta) + m |a| l sin(theta) is its horizontal-acceleration case,
        // with the lever arm l on the gravity term.)
        const Eigen::Vector2d r = f.com - stanceAnkle[size_t(i)];
        f.ankleTorque = mass * (r.x() * (acc.y() + params.gravity) - r.y() * acc.x());

        q.maxComError = std::max(q.maxComError, (f.com - f.comRef).norm());
        q.maxSwingError = std::max(q.maxSwingError, (f.swing - f.swingRef).norm());
        q.minComMargin = std::min(q.minComMargin, f.comMargin);
        q.minZmpMargin = std::min(q.minZmpMargin, f.zmpMargin);
        q.framesNotConverged += f.status != StopReason::Converged;
        if (f.status != StopReason::Converged)
            for (int j = 0; j < f.angles.size(); ++j)
                q.limitHits[size_t(j)] += f.angles[j] <= lower[j] + kNearLimit || f.angles[j] >= upper[j] - kNearLimit;
        q.framesUnstable += !f.stable();
        q.framesZmpOutside += f.zmpMargin < 0.0;
        q.evaluations += f.evaluations;
        if (i > 0) {
            const double step = (f.angles - frames[size_t(i - 1)].angles).cwiseAbs().maxCoeff();
            q.maxJointStep = std::max(q.maxJointStep, step);
            q.framesOverSpeed += step / dt > params.maxJointSpeed;
        }
    }
    q.maxJointSpeed = q.maxJointStep / dt;
    q.maxRerootJump = maxRerootJump(robot, plan, frames);
}

Eigen::VectorXd walkStartPose()
{
    Eigen::VectorXd q(BipedModel::kDof);
    q << 0.35, -0.7, 0.35, 0.35, -0.7, 0.35;
    return q;
}

IkGoal walkFrameGoal(const GaitParameters& params)
{
    const GaitWeights& w = params.weights;
    IkGoal goal;
    goal.points = {{QStringLiteral("com"), {}, w.com}, {QStringLiteral("swing_foot"), {}, w.swing}};
    goal.angles = {{QStringLiteral("torso_pitch"), params.torsoPitch, w.torso},
                   {QStringLiteral("swing_sole"), 0.0, w.sole}};
    goal.referenceWeight = w.continuity;
    return goal;
}

GaitOutcome generateGait(const RobotDescription& robot, const GaitParameters& params, const GaitControl& control)
{
    const auto t0 = std::chrono::steady_clock::now();
    GaitOutcome out;
    out.errors = prefixed(validate(robot), QStringLiteral("robot"));
    if (out.errors.empty())
        out.errors = params.validateFor(robot);
    if (!out.errors.empty()) {
        out.error = formatErrors(out.errors);
        return out;
    }
    const WalkPlan plan(planInputs(robot, params));
    const int n = frameCount(plan, params.rate);
    Gait gait;
    gait.robot = robot;
    gait.parameters = params;
    gait.frames.reserve(size_t(n));

    const GaitWeights& w = params.weights;
    IkGoal goal = walkFrameGoal(params);

    PsoControl pso;
    pso.stop = control.stop;
    int frameIndex = 0;
    if (control.onSnapshot) {
        pso.snapshotIntervalMs = control.snapshotIntervalMs;
        pso.onSnapshot = [&](const SwarmSnapshot& s) { control.onSnapshot(frameIndex, s); };
    }
    Eigen::VectorXd previous = walkStartPose();
    const PhaseSpan* rootPhase = nullptr;
    std::unique_ptr<IkSolver> solver;
    for (int i = 0; i < n; ++i) {
        if (control.stop.stop_requested()) {
            gait.cancelled = true;
            break;
        }
        const double t = std::min(double(i) / params.rate, plan.duration());
        const PhaseSpan& ph = plan.phaseAt(t);
        if (!rootPhase || ph.stance != rootPhase->stance || ph.stanceX != rootPhase->stanceX) {
            // A new stance foot: a new chain rooted there; the joint vector carries over unchanged.
            solver = std::make_unique<IkSolver>(rooted(robot, ph), params.ik);
            rootPhase = &ph;
        }
        goal.points[0].target = plan.com(t);
        goal.points[1].target = plan.swingFoot(t);
        goal.reference = control.warmStart || i == 0 ? previous : Eigen::VectorXd();
        goal.referenceWeight = control.warmStart || i == 0 ? w.continuity : 0.0;
        const bool warm = control.warmStart || i == 0;
        frameIndex = i;
        const IkResult r = solver->solve(goal, pso, warm ? &previous : nullptr);
        if (r.status == StopReason::Cancelled) {
            gait.cancelled = true;
            break;
        }
        if (r.status == StopReason::InvalidInput) {  // a defect of the plan, not a hard frame: stop and say so
            out.error = QStringLiteral("frame at t = %1 s cannot be posed: %2").arg(t).arg(r.message);
            return out;
        }
        gait.frames.push_back(frameOf(t, ph, goal, r));
        if (control.onFrame)
            control.onFrame(gait.frames.back(), i, n);
        previous = r.angles;
        if (control.progress)
            control.progress(i + 1, n);
    }
    evaluateFrames(robot, params, gait.frames, gait.quality);
    gait.quality.timeMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    out.gait = std::move(gait);
    return out;
}

}  // namespace gs
