#include "sim/simulator.h"

#include "pso/psosettings.h"
#include "sim/simrobot.h"
#include "sim/simverdict.h"
#include "sim/simworld.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

namespace gs {

QString fallReasonName(FallReason r)
{
    switch (r) {
    case FallReason::None: return QStringLiteral("none");
    case FallReason::TorsoLow: return QStringLiteral("torso_low");
    case FallReason::PartTouched: return QStringLiteral("part_touched");
    }
    return QString();
}

QString fallDirectionName(FallDirection d)
{
    switch (d) {
    case FallDirection::None: return QStringLiteral("none");
    case FallDirection::Forward: return QStringLiteral("forward");
    case FallDirection::Backward: return QStringLiteral("backward");
    case FallDirection::Left: return QStringLiteral("left");
    case FallDirection::Right: return QStringLiteral("right");
    }
    return QString();
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
/// The motor at its bound: Box2D clamps the accumulated impulse to exactly dt * max torque (in float).
constexpr double kSaturated = 1.0 - 1e-5;
/// A contact point on a foot higher than this share of the ankle height above the sole is not on the sole.
constexpr double kSoleBand = 0.5;
/// A sole is on the ground when the ground pushes it with at least this share of the robot's weight: a foot that
/// only grazes it (within the engine's slop, a fraction of a millimetre) is not standing on it.
constexpr double kBearing = 0.01;
/// Frames a run may have: each keeps its simulated pose (under 1 kB), so 200000 is under 200 MB.
constexpr size_t kMaxFrames = 200000;

QString num(double v) { return formatValue(v); }  // integers without an exponent, others shortest round-trip

bool down(GaitPhase p, Side s)
{
    return p == GaitPhase::DoubleSupport || (p == GaitPhase::SingleLeft) == (s == Side::Left);
}

/// What the plan says at each frame, computed once before the run.
struct PlanFrame {
    Vector6d target = Vector6d::Zero();  ///< rad, within the joint limits
    Eigen::Vector2d com = Eigen::Vector2d::Zero();
    double zmp = 0.0, torsoPitch = 0.0;
    std::array<double, 2> footX{};
    int stepReport = -1;  ///< index into SimReport::steps in single support, else -1
};

QString checkGait(const Gait& gait)
{
    if (gait.frames.empty())
        return QStringLiteral("gait.frames: the gait has no frames to simulate");
    for (size_t i = 0; i < gait.frames.size(); ++i) {
        const GaitFrame& f = gait.frames[i];
        if (f.angles.size() != 6 || !f.angles.allFinite())
            return QStringLiteral("frames[%1].angles_deg: the frame has no finite pose to simulate").arg(i);
        if (!std::isfinite(f.time))
            return QStringLiteral("frames[%1].time_s = %2: must be finite").arg(i).arg(num(f.time));
        if (!std::isfinite(f.stanceX) || std::abs(f.stanceX) > 1000.0)
            return QStringLiteral("frames[%1].stance_foot_x = %2: must lie within 1000 m of the origin")
                .arg(i)
                .arg(num(f.stanceX));
        if (i > 0 && !(f.time > gait.frames[i - 1].time))
            return QStringLiteral("frames[%1].time_s = %2: frame times must rise strictly (previous %3)")
                .arg(i)
                .arg(num(f.time), num(gait.frames[i - 1].time));
    }
    const double g = gait.parameters.gravity;
    if (!std::isfinite(g) || g < 0.1 || g > 100.0)
        return QStringLiteral("gait.gravity = %1: must lie in [0.1, 100] m/s^2").arg(num(g));
    if (gait.frames.size() > kMaxFrames)
        return QStringLiteral("frames: %1 frames; the simulation takes at most %2 (it keeps a pose for each)")
            .arg(gait.frames.size())
            .arg(kMaxFrames);
    if (gait.frames.back().time - gait.frames.front().time > 3600.0)
        return QStringLiteral("frames: the walk lasts %1 s; the simulation takes at most an hour")
            .arg(num(gait.frames.back().time - gait.frames.front().time));
    return QString();
}

std::vector<PlanFrame> planFrames(const Gait& gait, std::vector<SimStepReport>& steps)
{
    const BipedDescription& d = gait.robot.biped;
    const Vector6d lo =
        (Vector6d() << d.hip.minRad, d.knee.minRad, d.ankle.minRad, d.hip.minRad, d.knee.minRad, d.ankle.minRad)
            .finished();
    const Vector6d hi =
        (Vector6d() << d.hip.maxRad, d.knee.maxRad, d.ankle.maxRad, d.hip.maxRad, d.knee.maxRad, d.ankle.maxRad)
            .finished();
    const int n = int(gait.frames.size());
    std::vector<PlanFrame> plan(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) {
        const GaitFrame& f = gait.frames[size_t(i)];
        PlanFrame& p = plan[size_t(i)];
        p.target = f.angles.cwiseMax(lo).cwiseMin(hi);
        const BipedModel model(d, f.stance, {f.stanceX, 0.0});
        const auto pose = model.pose(f.angles);
        p.com = pose.com();
        p.torsoPitch = pose.angles[size_t(model.angleIndex(QStringLiteral("torso_pitch")))];
        p.footX = {pose.point(model, QStringLiteral("left_foot")).x(),
                   pose.point(model, QStringLiteral("right_foot")).x()};
        if (f.phase != GaitPhase::DoubleSupport) {
            if (steps.empty() || steps.back().step != f.step || steps.back().stance != f.stance)
                steps.push_back({f.step, f.stance, 0.0});
            p.stepReport = int(steps.size()) - 1;
        }
    }
    // Cart-table ZMP of the planned COM, its acceleration by second differences over the frames' own times (central
    // inside, the neighbour's stencil at the ends), as the gait's report computes it.
    const double g = gait.parameters.gravity;
    for (int i = 0; i < n; ++i) {
        double ax = 0.0;
        if (n >= 3) {
            const int a = std::max(0, std::min(i - 1, n - 3));
            const double t0 = gait.frames[size_t(a)].time, t1 = gait.frames[size_t(a + 1)].time,
                         t2 = gait.frames[size_t(a + 2)].time;
            const double x0 = plan[size_t(a)].com.x(), x1 = plan[size_t(a + 1)].com.x(),
                         x2 = plan[size_t(a + 2)].com.x();
            ax = 2.0 * ((x2 - x1) / (t2 - t1) - (x1 - x0) / (t1 - t0)) / (t2 - t0);
        }
        plan[size_t(i)].zmp = plan[size_t(i)].com.x() - plan[size_t(i)].com.y() / g * ax;
    }
    return plan;
}

/// One run: the world, the robot and everything that accumulates while it steps.
class Run {
public:
    Run(const Gait& gait, const SimSettings& settings, SimResult& res)
        : m_gait(gait)
        , m_frames(gait.frames)
        , m_settings(settings)
        , m_res(res)
        , m_rep(res.report)
        , m_servos(servoSpecs(gait.robot, settings.servo))
        , m_plan(planFrames(gait, m_rep.steps))
        , m_world(settings.engine, settings.world, settings.lengthScale, gait.parameters.gravity, settings.timeStep,
                  settings.velocityIterations, settings.positionIterations)
    {
        const BipedDescription& d = gait.robot.biped;
        for (const ServoSpec& s : m_servos)
            m_rep.joints.push_back({s});
        m_slip.assign(m_rep.steps.size(), {HUGE_VAL, -HUGE_VAL});
        // Ground under every footprint, with room to fall; the robot in the first frame's pose.
        double xmin = HUGE_VAL, xmax = -HUGE_VAL;
        for (const PlanFrame& p : m_plan)
            for (double x : p.footX) {
                xmin = std::min(xmin, x);
                xmax = std::max(xmax, x);
            }
        m_world.addGround(xmin - 2.0, xmax + 2.0, settings.friction);
        // Posed at the first targets (the first frame within the joint limits): a body never starts past a stop.
        m_bot.emplace(m_world, gait.robot, settings, Eigen::VectorXd(m_plan[0].target), m_frames[0].stance,
                      m_frames[0].stanceX);
        m_world.findContacts();
        m_rep.fallHipHeight = settings.fallHipFraction * (d.thigh.length + d.shank.length + d.foot.ankleHeight);
        m_weight = m_bot->totalMass() * gait.parameters.gravity;
        m_t0 = m_frames.front().time;
        m_settleSteps = std::llround(settings.settleTime / settings.timeStep);
        m_total = m_settleSteps + std::llround((m_frames.back().time - m_t0) / settings.timeStep);
        // While settling the torques are averaged over windows as long as the first frame interval (20 ms for a
        // one-frame gait), so the settle's loads count as the walk's frames do.
        m_window =
            std::max(1LL, std::llround((m_frames.size() > 1 ? m_frames[1].time - m_t0 : 0.02) / settings.timeStep));
        m_rep.duration = m_frames.back().time - m_t0;
        m_comStart = m_comEnd = m_bot->com();
        m_planEndX = m_plan.front().com.x();
        m_res.frames.resize(m_frames.size());
        for (SimFrame& f : m_res.frames) {  // sized here, so the loop allocates nothing
            f.pose.points.resize(23);
            f.pose.angles.resize(5);
        }
    }

    void run(const SimControl& control)
    {
        const int n = int(m_frames.size());
        recordDue(0, control);
        for (long long k = 1; k <= m_total; ++k) {
            step(k);
            recordDue(k, control);
            m_rep.engineSteps = k;
            if (control.stop.stop_requested() && m_next < n) {
                m_res.cancelled = true;
                m_res.frames.resize(size_t(m_next));
                break;
            }
        }
        finish();
    }

    QString engineWarning() const { return m_world.warning(); }

private:
    long long frameStep(int i) const
    {
        return std::min(m_total, m_settleSteps + std::llround((m_frames[size_t(i)].time - m_t0) / m_settings.timeStep));
    }

    void step(long long k)
    {
        const int n = int(m_frames.size());
        const double dt = m_settings.timeStep;
        const bool walking = k > m_settleSteps;
        const double t = m_t0 + double(k - m_settleSteps) * dt;  // at the end of this step
        while (m_seg + 1 < n && m_frames[size_t(m_seg + 1)].time <= t)
            ++m_seg;
        const SimRobot& bot = *m_bot;
        // Targets: the first frame while settling, then linear between frames (the segment's slope as its speed).
        for (int j = 0; j < 6; ++j) {
            double target = m_plan[size_t(m_seg)].target[j], speed = 0.0;
            if (walking && m_seg + 1 < n) {
                const double ta = m_frames[size_t(m_seg)].time, tb = m_frames[size_t(m_seg + 1)].time;
                const double qa = m_plan[size_t(m_seg)].target[j], qb = m_plan[size_t(m_seg + 1)].target[j];
                speed = (qb - qa) / (tb - ta);
                target = qa + speed * (t - ta);
            }
            m_target[j] = target;
            const ServoSpec& s = m_servos[size_t(j)];
            const ServoDrive drive =
                servoDrive(target, speed, bot.jointAngle(j), bot.jointSpeed(j), m_settings.servo.positionGain,
                           m_settings.servo.velocityFeedforward, s.maxSpeed, s.stallTorque);
            m_world.setMotor(bot.joint(j), drive.speed, drive.maxTorque, s.stallTorque / s.maxSpeed);
        }
        m_world.step();
        const int touched = sense();
        for (int j = 0; j < 6; ++j) {
            m_torque[j] = m_world.motorTorque(bot.joint(j));
            m_torqueSum[j] += m_torque[j];
            m_windowSum[j] += m_torque[j];
        }
        ++m_windowSteps;
        if (!m_rep.fell) {
            checkFall(t, touched);
            if (m_rep.fell || (!walking && m_windowSteps >= m_window))
                flushTorqueWindow(t);  // the fall's last torques and the settle's count too
        }
        if (!m_rep.fell)
            accumulate(t, walking);
        if (k == m_settleSteps)
            m_comStart = bot.com();
    }

    /// The largest frame-averaged torques: over each frame's interval, and over windows while settling.
    void flushTorqueWindow(double t)
    {
        if (m_windowSteps == 0)
            return;
        for (int j = 0; j < 6; ++j) {
            SimJointReport& jr = m_rep.joints[size_t(j)];
            const double mean = std::abs(m_windowSum[j] / double(m_windowSteps));
            if (mean > jr.maxTorque) {
                jr.maxTorque = mean;
                jr.maxTorqueTime = t;
            }
        }
        m_windowSum.setZero();
        m_windowSteps = 0;
    }

    /// Ground contacts after a step: which soles touch, the load and its pressure centre. Returns the body of a
    /// part other than a sole that touches the ground, or -1.
    int sense()
    {
        const int nc = std::min(m_world.groundContacts(m_contacts), int(m_contacts.size()));
        const double ankle = m_gait.robot.biped.foot.ankleHeight;
        std::array<double, 2> load{};
        int touched = -1;
        for (int c = 0; c < nc; ++c) {
            const SimWorld::Contact& k = m_contacts[size_t(c)];
            const int body = m_bot->bodyOf(k.body);
            const bool foot = body == SimRobot::LeftFoot || body == SimRobot::RightFoot;
            if (!foot || !(m_world.localPoint(k.body, k.point).y() < -(1.0 - kSoleBand) * ankle)) {
                touched = body;
                continue;
            }
            load[body == SimRobot::LeftFoot ? 0 : 1] += k.force.y();
            m_sumFy += k.force.y();
            m_sumXFy += k.point.x() * k.force.y();
            m_sumF += k.force;
        }
        for (size_t s = 0; s < 2; ++s) {
            m_sole[s] = load[s] >= kBearing * m_weight;
            m_loadSum[s] += load[s];
        }
        ++m_interval;
        return touched;
    }

    void checkFall(double t, int touched)
    {
        const SimRobot& bot = *m_bot;
        FallReason why = FallReason::None;
        if (touched >= 0)
            why = FallReason::PartTouched;
        else if (bot.hip().y() < m_rep.fallHipHeight)
            why = FallReason::TorsoLow;
        if (why == FallReason::None)
            return;
        m_rep.fell = true;
        m_rep.fallTime = t;
        m_rep.fallReason = why;
        m_rep.fallPart =
            why == FallReason::TorsoLow ? QStringLiteral("hip") : SimRobot::bodyName(SimRobot::Body(touched));
        const double mid =
            0.5 * (bot.point(Side::Left, SimRobot::Foot).x() + bot.point(Side::Right, SimRobot::Foot).x());
        m_rep.fallDirection = bot.com().x() >= mid ? FallDirection::Forward : FallDirection::Backward;
        if (const double roll = bot.torsoRoll(); std::abs(roll) > std::abs(bot.torsoPitch()))
            m_rep.fallDirection = roll > 0.0 ? FallDirection::Right : FallDirection::Left;  // left side up: rightward
        m_rep.endTorsoPitch = bot.torsoPitch();
        m_comEnd = bot.com();
    }

    /// Per-step statistics before a fall, settling included (holding the first pose is a load like any other).
    void accumulate(double t, bool walking)
    {
        const SimRobot& bot = *m_bot;
        const double dt = m_settings.timeStep;
        ++m_counted;
        for (int j = 0; j < 6; ++j) {
            SimJointReport& jr = m_rep.joints[size_t(j)];
            const double e = std::abs(m_target[j] - bot.jointAngle(j));  // both at the end of the step
            m_errorSq[size_t(j)] += e * e;
            if (e > jr.maxError) {
                jr.maxError = e;
                jr.maxErrorTime = t;
            }
            const double tau = std::abs(m_torque[j]);
            jr.peakTorque = std::max(jr.peakTorque, tau);
            if (tau >= kSaturated * jr.servo.stallTorque) {
                if (!(jr.saturatedTime > 0.0))
                    jr.firstSaturation = t;
                jr.saturatedTime += dt;
            }
            const double w = bot.jointSpeed(j);
            jr.maxSpeed = std::max(jr.maxSpeed, std::abs(w));
            if (walking)
                jr.work += std::abs(m_torque[j] * w) * dt;
        }
        const GaitPhase phase = m_frames[size_t(m_seg)].phase;
        for (int s = 0; s < 2; ++s) {
            const bool planned = down(phase, Side(s));
            if (planned && !m_sole[size_t(s)])
                m_rep.feet[size_t(s)].offWhilePlannedDown += dt;
            if (!planned && m_sole[size_t(s)])
                m_rep.feet[size_t(s)].onWhilePlannedUp += dt;
        }
        if (const int sr = m_plan[size_t(m_seg)].stepReport; sr >= 0) {
            const double x = bot.point(m_rep.steps[size_t(sr)].stance, SimRobot::Foot).x();
            auto& [lo, hi] = m_slip[size_t(sr)];
            lo = std::min(lo, x);
            hi = std::max(hi, x);
        }
        const double pitch = bot.torsoPitch(), roll = bot.torsoRoll();
        if (std::abs(roll) > std::abs(m_rep.maxTorsoRoll))
            m_rep.maxTorsoRoll = roll;
        m_rep.endTorsoPitch = pitch;
        if (std::abs(pitch) > std::abs(m_rep.maxTorsoPitch)) {
            m_rep.maxTorsoPitch = pitch;
            m_rep.maxTorsoPitchTime = t;
        }
    }

    void recordDue(long long k, const SimControl& control)
    {
        const int n = int(m_frames.size());
        while (m_next < n && frameStep(m_next) <= k) {
            record(m_next++);
            if (control.progress)
                control.progress(m_next, n);
        }
    }

    void record(int i)
    {
        const SimRobot& bot = *m_bot;
        SimFrame& f = m_res.frames[size_t(i)];
        const GaitFrame& gf = m_frames[size_t(i)];
        const PlanFrame& p = m_plan[size_t(i)];
        f.time = gf.time;
        f.phase = gf.phase;
        f.stance = gf.stance;
        for (int j = 0; j < 6; ++j)
            f.angles[j] = bot.jointAngle(j);
        f.targets = p.target;
        f.torques = m_interval > 0 ? Vector6d(m_torqueSum / m_interval) : m_torque;
        bot.pose(gf.stance, f.pose);
        f.com = f.pose.points.back();
        f.planCom = p.com;
        f.planZmp = p.zmp;
        f.stanceFootX = bot.point(gf.stance, SimRobot::Foot).x();
        f.planStanceFootX = gf.stanceX;
        const bool loaded = m_interval > 0 && m_sumFy > 1e-3 * m_weight * m_interval;
        f.zmp = loaded ? m_sumXFy / m_sumFy : kNaN;
        f.groundForce = m_interval > 0 ? Eigen::Vector2d(m_sumF / m_interval) : Eigen::Vector2d::Zero();
        f.contact = m_sole;
        for (size_t s = 0; s < 2; ++s)
            f.soleLoad[s] = m_interval > 0 ? m_loadSum[s] / m_interval : 0.0;
        f.plannedDown = {down(gf.phase, Side::Left), down(gf.phase, Side::Right)};
        f.comError = (f.com - f.planCom).norm();
        f.trackingError = (f.targets - f.angles).cwiseAbs().maxCoeff();
        if (!m_rep.fell) {
            // Against the plan in the world, and seen from the stance foot (what balance depends on: a walk whose
            // steps land short drifts behind its plan without being any less balanced).
            const Eigen::Vector2d shift(f.stanceFootX - f.planStanceFootX, 0.0);
            const double local = (f.com - shift - f.planCom).norm();
            m_com.add(f.comError, local);
            m_comEnd = f.com;
            m_planEndX = p.com.x();
            if (loaded)
                m_zmp.add(std::abs(f.zmp - f.planZmp), std::abs(f.zmp - shift.x() - f.planZmp));
            flushTorqueWindow(f.time);
        }
        m_sumFy = m_sumXFy = 0.0;
        m_sumF.setZero();
        m_loadSum = {0.0, 0.0};
        m_torqueSum.setZero();
        m_interval = 0;
    }

    void finish()
    {
        SimReport& r = m_rep;
        for (size_t j = 0; j < 6; ++j)
            r.joints[j].rmsError = m_counted > 0 ? std::sqrt(m_errorSq[j] / double(m_counted)) : 0.0;
        for (size_t s = 0; s < r.steps.size(); ++s)
            r.steps[s].slip = m_slip[s].second >= m_slip[s].first ? m_slip[s].second - m_slip[s].first : 0.0;
        for (const SimStepReport& s : r.steps)
            r.maxSlip = std::max(r.maxSlip, s.slip);
        for (const PlanFrame& p : m_plan)
            if (std::abs(p.torsoPitch) > std::abs(r.planMaxTorsoPitch))
                r.planMaxTorsoPitch = p.torsoPitch;
        m_com.store(r.maxComErrorWorld, r.rmsComErrorWorld, r.maxComError, r.rmsComError);
        m_zmp.store(r.maxZmpErrorWorld, r.rmsZmpErrorWorld, r.maxZmpError, r.rmsZmpError);
        r.zmpFrames = m_zmp.count;
        r.distance = m_comEnd.x() - m_comStart.x();
        r.plannedDistance = m_planEndX - m_plan.front().com.x();
        r.plannedWalkDistance = m_plan.back().com.x() - m_plan.front().com.x();
        if (!m_res.cancelled)
            r.checks = simChecks(r, m_settings.verdict);
    }

    /// Largest and RMS of an error, in the world and seen from the stance foot.
    struct ErrorStats {
        double maxWorld = 0.0, sqWorld = 0.0, maxLocal = 0.0, sqLocal = 0.0;
        int count = 0;
        void add(double world, double local)
        {
            maxWorld = std::max(maxWorld, world);
            maxLocal = std::max(maxLocal, local);
            sqWorld += world * world;
            sqLocal += local * local;
            ++count;
        }
        void store(double& mw, double& rw, double& ml, double& rl) const
        {
            mw = maxWorld;
            ml = maxLocal;
            rw = count > 0 ? std::sqrt(sqWorld / count) : 0.0;
            rl = count > 0 ? std::sqrt(sqLocal / count) : 0.0;
        }
    };

    const Gait& m_gait;
    const std::vector<GaitFrame>& m_frames;
    const SimSettings& m_settings;
    SimResult& m_res;
    SimReport& m_rep;
    const std::vector<ServoSpec> m_servos;
    const std::vector<PlanFrame> m_plan;
    SimWorld m_world;
    std::optional<SimRobot> m_bot;
    std::vector<std::pair<double, double>> m_slip;  ///< per step report: smallest and largest stance foot x
    std::array<SimWorld::Contact, 64> m_contacts;
    std::array<bool, 2> m_sole{};       ///< left, right bear load after the last step
    std::array<double, 2> m_loadSum{};  ///< N, the soles' loads summed since the last frame
    Vector6d m_torque = Vector6d::Zero(), m_torqueSum = Vector6d::Zero(), m_target = Vector6d::Zero();
    Vector6d m_windowSum = Vector6d::Zero();  ///< N m, torques summed since the last flushTorqueWindow()
    long long m_window = 1, m_windowSteps = 0;
    std::array<double, 6> m_errorSq{};
    double m_sumFy = 0.0, m_sumXFy = 0.0, m_weight = 0.0, m_t0 = 0.0, m_planEndX = 0.0;
    Eigen::Vector2d m_sumF = Eigen::Vector2d::Zero(), m_comStart = Eigen::Vector2d::Zero(),
                    m_comEnd = Eigen::Vector2d::Zero();
    int m_interval = 0, m_next = 0, m_seg = 0;
    long long m_settleSteps = 0, m_total = 0, m_counted = 0;
    ErrorStats m_com, m_zmp;
};

}  // namespace

SimOutcome simulateGait(const Gait& gait, const SimSettings& settings, const SimControl& control)
{
    const auto wall0 = std::chrono::steady_clock::now();
    SimOutcome out;
    if (QString e = checkGait(gait); !e.isEmpty()) {
        out.error = e;
        return out;
    }
    if (QString e = SimRobot::check(gait.robot, settings); !e.isEmpty()) {
        out.error = e;
        return out;
    }
    SimResult res;
    res.robot = gait.robot;
    res.settings = settings;
    res.gravity = gait.parameters.gravity;
    try {
        Run run(gait, settings, res);
        run.run(control);
        // An engine that went unstable (and reset itself) or ran out of contact buffer gave no honest walk.
        if (const QString w = run.engineWarning(); !w.isEmpty()) {
            out.error = QStringLiteral("sim.engine = %1: %2").arg(simEngineName(settings.engine), w);
            return out;
        }
    } catch (const std::exception& e) {  // an engine that refused the model or failed in a step (simworld.h)
        out.error =
            QStringLiteral("sim.engine = %1: %2").arg(simEngineName(settings.engine), QString::fromUtf8(e.what()));
        return out;
    }
    res.report.wallMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - wall0).count();
    out.result = std::move(res);
    return out;
}

}  // namespace gs
