// IK against KDL's NR_JL and LMA solvers, solver against solver on the same seeded targets in one run:
//   BM_SwingLeg/<leg mm>        the 2-link swing leg (benchcommon.h) at 50, 150, 600 and 1500 mm: GaitSwarm
//                               (the defaults), NR_JL and LMA, interleaved target by target
//   BM_SwingLegPurePso/<leg mm> GaitSwarm with refine = false (the paper's swarm) on the same targets
//   BM_SwingLegScaledTol/<mm>   GaitSwarm with the tolerance scaled with the leg (1e-6 m at 150 mm): evaluation
//                               counts only, identical at every size when the solver is scale-free
//   BM_Arm3                     a 3-link planar arm with limits, tip position (redundant): GaitSwarm and LMA
//   BM_Biped6                   the default biped's 6 joints from the stance sole to the swing sole: swing foot
//                               position and sole angle (redundant), GaitSwarm, NR_JL and LMA
//
// Interleaving: each target is solved by every solver before the next target, in an order that rotates with the
// target, and each solve is timed on its own (steady_clock around the call only). A slow spell of the shared host
// then hits every solver alike, and the ratios are taken within one repetition. Each repetition is exactly
// kIterations passes over the targets (no iteration-count estimation), so the summary printed at the end (a
// Markdown table) takes, over the repetitions, the median of each repetition's median, p99 and ratios.
//
// Per solver (prefix gs_, nr_, lma_):
//   solved   share inside the joint limits (angles wrapped, 1e-9 rad slack) with every goal within its tolerance
//            (points 1e-6 m, the biped's sole angle 1e-6 rad), judged by the benchmark's own FK
//   limits   share inside the joint limits whatever the residual (LMA knows no limits)
//   claim    share the solver itself reported as successful
//   med_us, p99_us   time per solve, microseconds (nearest rank)
//   fk       mean forward-kinematics evaluations per solve (GaitSwarm: IkResult::evaluations; NR_JL: calls to its
//            FK solver; LMA: its iterations, one FK and one Jacobian each)
// and ratios: gs/nr_med, gs/nr_p99, gs/lma_med, gs/lma_p99 (time, this repetition).

#include "benchcommon.h"

#include "ik/iksolver.h"
#include "io/robotfile.h"

#include "solvetimes.h"

#include <benchmark/benchmark.h>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/chainiksolverpos_nr_jl.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>

#include <QString>

#include <algorithm>
#include <chrono>
#include <functional>
#include <map>
#include <string>

namespace {

using Clock = std::chrono::steady_clock;
constexpr std::uint64_t kSolverSeed = 1000;  // GaitSwarm: target i is solved with seed kSolverSeed + i
constexpr int kIterations = 3;               // passes over the targets per repetition
constexpr double kAngleTolerance = 1e-6;     // rad: the biped's sole angle, for every solver

double microseconds(Clock::time_point a, Clock::time_point b)
{
    return std::chrono::duration<double, std::micro>(b - a).count();
}

/// One solver's answer to one target: joint angles in the problem's own joint order.
struct Answer {
    Eigen::VectorXd q;
    double us = 0.0;
    double fk = 0.0;
    bool claimed = false;
};

struct Verdict {
    bool reached = false;  ///< every goal within its tolerance
    bool inLimits = false;
    double residual = 0.0;  ///< m, the point's
};

/// One solver's tally over a repetition.
struct Tally {
    std::string name;
    std::function<Answer(size_t target)> solve;
    bench::SolveTimes us;
    long long solved = 0, inLimits = 0, claimed = 0;
    double fk = 0.0, worst = 0.0;
    void add(const Answer& a, const Verdict& v)
    {
        us.add(a.us);
        solved += v.reached && v.inLimits;
        inLimits += v.inLimits;
        claimed += a.claimed;
        fk += a.fk;
        worst = std::max(worst, v.residual);
    }
};

/// What the summary keeps of each repetition: per benchmark (in the order first run), per counter, one value a
/// repetition.
std::vector<std::pair<std::string, std::map<std::string, std::vector<double>>>>& rows()
{
    static std::vector<std::pair<std::string, std::map<std::string, std::vector<double>>>> r;
    return r;
}
std::map<std::string, std::vector<double>>& summaryFor(const std::string& name)
{
    for (auto& [n, counters] : rows())
        if (n == name)
            return counters;
    rows().emplace_back(name, std::map<std::string, std::vector<double>>{});
    return rows().back().second;
}

bool withinLimits(const Eigen::VectorXd& q, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi)
{
    for (int j = 0; j < q.size(); ++j) {
        const double a = bench::wrapPi(q[j]);
        if (a < lo[j] - 1e-9 || a > hi[j] + 1e-9)
            return false;
    }
    return true;
}

/// Runs every solver on every target, interleaved, kIterations times, and publishes and records the counters.
void runAll(benchmark::State& state, const std::string& name, std::vector<Tally>& solvers, size_t targets,
            const std::function<Verdict(size_t, const Eigen::VectorXd&)>& judge)
{
    for (auto _ : state)
        for (size_t i = 0; i < targets; ++i)
            for (size_t k = 0; k < solvers.size(); ++k) {
                Tally& t = solvers[(i + k) % solvers.size()];
                const Answer a = t.solve(i);
                t.add(a, judge(i, a.q));
            }
    auto& record = summaryFor(name);
    const auto put = [&](const std::string& key, double v) {
        state.counters[key] = v;
        record[key].push_back(v);
    };
    for (Tally& t : solvers) {
        const double n = t.us.count();
        put(t.name + "_solved", double(t.solved) / n);
        put(t.name + "_limits", double(t.inLimits) / n);
        put(t.name + "_claim", double(t.claimed) / n);
        put(t.name + "_med_us", t.us.percentile(0.5));
        put(t.name + "_p99_us", t.us.percentile(0.99));
        put(t.name + "_fk", t.fk / n);
        put(t.name + "_worst_um", t.worst * 1e6);
    }
    const auto ratio = [&](const std::string& a, const std::string& b, const char* p) {
        put(a + "/" + b + "_" + p, record[a + "_" + p + "_us"].back() / record[b + "_" + p + "_us"].back());
    };
    for (Tally& t : solvers)
        if (t.name != "gs") {
            ratio("gs", t.name, "med");
            ratio("gs", t.name, "p99");
        }
}

// ---- the solvers --------------------------------------------------------------------------------------------

/// ChainFkSolverPos_recursive that counts its calls (for NR_JL's fk).
class CountingFk final : public KDL::ChainFkSolverPos {
public:
    explicit CountingFk(const KDL::Chain& chain)
        : m_fk(chain)
    {
    }
    int JntToCart(const KDL::JntArray& q, KDL::Frame& out, int segment = -1) override
    {
        ++calls;
        return m_fk.JntToCart(q, out, segment);
    }
    int JntToCart(const KDL::JntArray& q, std::vector<KDL::Frame>& out, int segment = -1) override
    {
        ++calls;
        return m_fk.JntToCart(q, out, segment);
    }
    void updateInternalDataStructures() override { m_fk.updateInternalDataStructures(); }
    long long calls = 0;

private:
    KDL::ChainFkSolverPos_recursive m_fk;
};

KDL::JntArray jnt(const Eigen::VectorXd& v)
{
    KDL::JntArray q(unsigned(v.size()));
    q.data = v;
    return q;
}

/// GaitSwarm on `goals[i]` (seed kSolverSeed + i), answers in model joint order.
Tally gaitSwarm(const char* name, std::shared_ptr<const gs::KinematicModel> model, gs::IkSettings settings,
                std::shared_ptr<std::vector<gs::IkGoal>> goals)
{
    auto solver = std::make_shared<gs::IkSolver>(std::move(model), settings);
    Tally t;
    t.name = name;
    t.solve = [solver, goals](size_t i) {
        solver->setSeed(kSolverSeed + i);  // sets the next run's seed (no rebuild); not timed
        const auto t0 = Clock::now();
        const gs::IkResult r = solver->solve((*goals)[i]);
        const auto t1 = Clock::now();
        return Answer{r.angles, microseconds(t0, t1), double(r.evaluations), r.converged()};
    };
    return t;
}

/// NR_JL: Newton-Raphson on the 6-D twist (pinv velocity IK) clamped into the limits, 100 iterations, eps 1e-6 per
/// twist component. Its test includes the orientation, so it gets whole frames (the leg's: inside its limits the
/// orientation follows from the position, one knee branch; the biped's: the sole angle is part of its goal).
/// `toModel` maps its joint order to the model's.
Tally nrJl(const KDL::Chain& chain, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi, const Eigen::VectorXd& init,
           std::shared_ptr<std::vector<KDL::Frame>> frames,
           std::function<Eigen::VectorXd(const Eigen::VectorXd&)> toModel)
{
    struct State {
        KDL::Chain chain;
        CountingFk fk;
        KDL::ChainIkSolverVel_pinv vel;
        KDL::ChainIkSolverPos_NR_JL ik;
        KDL::JntArray init, out;
        State(const KDL::Chain& c, const KDL::JntArray& lo, const KDL::JntArray& hi, const KDL::JntArray& i)
            : chain(c)
            , fk(chain)
            , vel(chain)
            , ik(chain, lo, hi, fk, vel, 100, 1e-6)
            , init(i)
            , out(i.rows())
        {
        }
    };
    auto s = std::make_shared<State>(chain, jnt(lo), jnt(hi), jnt(init));
    Tally t;
    t.name = "nr";
    t.solve = [s, frames, toModel](size_t i) {
        s->fk.calls = 0;
        const auto t0 = Clock::now();
        const int rc = s->ik.CartToJnt(s->init, (*frames)[i], s->out);
        const auto t1 = Clock::now();
        return Answer{toModel(s->out.data), microseconds(t0, t1), double(s->fk.calls), rc >= 0};
    };
    return t;
}

/// LMA: Levenberg-Marquardt with `weights` (translation x y z, rotation x y z), eps 1e-6 on the weighted error
/// norm, 500 iterations. It has no joint limits.
Tally lma(const KDL::Chain& chain, const Eigen::Matrix<double, 6, 1>& weights, const Eigen::VectorXd& init,
          std::shared_ptr<std::vector<KDL::Frame>> frames,
          std::function<Eigen::VectorXd(const Eigen::VectorXd&)> toModel)
{
    struct State {
        KDL::Chain chain;
        KDL::ChainIkSolverPos_LMA ik;
        KDL::JntArray init, out;
        State(const KDL::Chain& c, const Eigen::Matrix<double, 6, 1>& w, const KDL::JntArray& i)
            : chain(c)
            , ik(chain, w, 1e-6, 500, 1e-15)
            , init(i)
            , out(i.rows())
        {
        }
    };
    auto s = std::make_shared<State>(chain, weights, jnt(init));
    Tally t;
    t.name = "lma";
    t.solve = [s, frames, toModel](size_t i) {
        const auto t0 = Clock::now();
        const int rc = s->ik.CartToJnt(s->init, (*frames)[i], s->out);
        const auto t1 = Clock::now();
        return Answer{toModel(s->out.data), microseconds(t0, t1), double(s->ik.lastNrOfIter), rc >= 0};
    };
    return t;
}

Eigen::VectorXd same(const Eigen::VectorXd& q) { return q; }

Eigen::Matrix<double, 6, 1> positionWeights()
{
    Eigen::Matrix<double, 6, 1> w;
    w << 1.0, 1.0, 1.0, 0.0, 0.0, 0.0;
    return w;
}

// ---- the swing leg at four sizes ----------------------------------------------------------------------------

struct Leg {
    double leg = bench::kLeg;
    std::vector<bench::Target> targets;
    std::shared_ptr<std::vector<gs::IkGoal>> goals = std::make_shared<std::vector<gs::IkGoal>>();
    std::shared_ptr<std::vector<KDL::Frame>> frames = std::make_shared<std::vector<KDL::Frame>>();
    Eigen::VectorXd lo = Eigen::Vector2d(bench::kHipMin, bench::kKneeMin);
    Eigen::VectorXd hi = Eigen::Vector2d(bench::kHipMax, bench::kKneeMax);
    /// KDL's initial guess for every target: the middle of the limits (-75, -65 deg).
    Eigen::VectorXd mid() const { return 0.5 * (lo + hi); }

    explicit Leg(double legMetres)
        : leg(legMetres)
        , targets(bench::swingLegTargets(legMetres))
    {
        bench::checkSwingLegTwins(leg);
        for (const bench::Target& t : targets) {
            gs::IkGoal g;
            g.points.push_back({QStringLiteral("tip"), t.p, 1.0});
            goals->push_back(g);
            frames->emplace_back(KDL::Rotation::RotZ(t.q1 + t.q2), KDL::Vector(t.p.x(), t.p.y(), 0.0));
        }
    }
    Verdict judge(size_t i, const Eigen::VectorXd& q) const
    {
        const bench::Verdict v = bench::judge(targets[i], q[0], q[1], leg);
        return {v.reached, v.inLimits, v.residual};
    }
};

void BM_SwingLeg(benchmark::State& state)
{
    const Leg leg(double(state.range(0)) / 1000.0);
    std::vector<Tally> solvers;
    solvers.push_back(gaitSwarm("gs", bench::swingLegModel(leg.leg), gs::IkSettings{}, leg.goals));
    solvers.push_back(nrJl(bench::swingLegKdl(leg.leg), leg.lo, leg.hi, leg.mid(), leg.frames, same));
    // LMA gets the position only (its weights), so a frame without the rotation.
    auto points = std::make_shared<std::vector<KDL::Frame>>();
    for (const KDL::Frame& f : *leg.frames)
        points->emplace_back(f.p);
    solvers.push_back(lma(bench::swingLegKdl(leg.leg), positionWeights(), leg.mid(), points, same));
    runAll(state, "leg " + std::to_string(state.range(0)) + " mm", solvers, leg.targets.size(),
           [&](size_t i, const Eigen::VectorXd& q) { return leg.judge(i, q); });
}

void BM_SwingLegPurePso(benchmark::State& state)
{
    const Leg leg(double(state.range(0)) / 1000.0);
    gs::IkSettings s;
    s.refine = false;
    std::vector<Tally> solvers{gaitSwarm("gs", bench::swingLegModel(leg.leg), s, leg.goals)};
    runAll(state, "leg " + std::to_string(state.range(0)) + " mm, pure PSO", solvers, leg.targets.size(),
           [&](size_t i, const Eigen::VectorXd& q) { return leg.judge(i, q); });
}

void BM_SwingLegScaledTol(benchmark::State& state)
{
    const Leg leg(double(state.range(0)) / 1000.0);
    gs::IkSettings s;
    s.tolerance = bench::kTolerance * leg.leg / bench::kLeg;
    std::vector<Tally> solvers{gaitSwarm("gs", bench::swingLegModel(leg.leg), s, leg.goals)};
    runAll(state, "leg " + std::to_string(state.range(0)) + " mm, tolerance scaled", solvers, leg.targets.size(),
           [&](size_t i, const Eigen::VectorXd& q) {
               Verdict v = leg.judge(i, q);
               v.reached = v.residual <= s.tolerance;
               return v;
           });
}

// ---- a 3-link arm -------------------------------------------------------------------------------------------

constexpr double kArmLengths[3] = {0.3, 0.25, 0.15};                                      // m
constexpr double kArmLo[3] = {-90 * bench::kDeg, -150 * bench::kDeg, -90 * bench::kDeg};  // rad
constexpr double kArmHi[3] = {135 * bench::kDeg, 0.0, 90 * bench::kDeg};                  // rad

Eigen::Vector2d armTip(const Eigen::VectorXd& q)  // our own FK, plain libm
{
    Eigen::Vector2d p = Eigen::Vector2d::Zero();
    double a = 0.0;
    for (int j = 0; j < 3; ++j) {
        a += q[j];
        p += kArmLengths[j] * Eigen::Vector2d(std::cos(a), std::sin(a));
    }
    return p;
}

void BM_Arm3(benchmark::State& state)
{
    gs::ChainDescription d;
    KDL::Chain chain;
    for (int j = 0; j < 3; ++j) {
        d.links.push_back(
            {kArmLengths[j], 0.1, kArmLengths[j] / 2, {QStringLiteral("j%1").arg(j), kArmLo[j], kArmHi[j]}});
        chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ), KDL::Frame(KDL::Vector(kArmLengths[j], 0, 0))));
    }
    const auto model = std::make_shared<gs::ChainModel>(d);
    const Eigen::VectorXd lo = model->lowerLimits(), hi = model->upperLimits();
    std::mt19937_64 rng(bench::kTargetSeed);
    auto goals = std::make_shared<std::vector<gs::IkGoal>>();
    auto frames = std::make_shared<std::vector<KDL::Frame>>();
    std::vector<Eigen::Vector2d> targets;
    for (int i = 0; i < bench::kTargetCount; ++i) {
        Eigen::VectorXd q(3);
        for (int j = 0; j < 3; ++j)
            q[j] = std::uniform_real_distribution<double>(kArmLo[j], kArmHi[j])(rng);
        targets.push_back(armTip(q));
        if ((model->pose(q).point(*model, QStringLiteral("tip")) - targets.back()).norm() > 1e-12)
            bench::fail("3-link arm: GaitSwarm and the benchmark's FK disagree");
        goals->push_back({});
        goals->back().points.push_back({QStringLiteral("tip"), targets.back(), 1.0});
        frames->emplace_back(KDL::Vector(targets.back().x(), targets.back().y(), 0.0));
    }
    std::vector<Tally> solvers;
    solvers.push_back(gaitSwarm("gs", model, gs::IkSettings{}, goals));
    solvers.push_back(lma(chain, positionWeights(), 0.5 * (lo + hi), frames, same));
    runAll(state, "3-link arm", solvers, targets.size(), [&](size_t i, const Eigen::VectorXd& q) {
        Verdict v;
        v.residual = (armTip(q) - targets[i]).norm();
        v.reached = v.residual <= bench::kTolerance;
        v.inLimits = withinLimits(q, lo, hi);
        return v;
    });
}

// ---- the biped's 6 joints: swing foot and sole --------------------------------------------------------------

void BM_Biped6(benchmark::State& state)
{
    const gs::RobotDescription robot = gs::defaultRobot();
    const auto model = gs::makeModel(robot, gs::Side::Left);
    const bench::BipedKdl b = bench::bipedKdl(robot.biped);
    bench::checkBipedTwins(*model, b);
    const Eigen::VectorXd lo = model->lowerLimits(), hi = model->upperLimits();
    const auto toKdl = [&b](const Eigen::VectorXd& q) {
        Eigen::VectorXd k(6);
        for (int j = 0; j < 6; ++j)
            k[j] = q[b.kdlToModel[j]];
        return k;
    };
    const auto toModel = [&b](const Eigen::VectorXd& k) {
        Eigen::VectorXd q(6);
        for (int j = 0; j < 6; ++j)
            q[b.kdlToModel[j]] = k[j];
        return q;
    };
    KDL::ChainFkSolverPos_recursive fk(b.chain);
    const auto frameOf = [&](const Eigen::VectorXd& q) {
        KDL::Frame f;
        fk.JntToCart(jnt(toKdl(q)), f);
        return f;
    };
    const int sole = model->angleIndex(QStringLiteral("swing_sole"));
    std::mt19937_64 rng(bench::kTargetSeed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    auto goals = std::make_shared<std::vector<gs::IkGoal>>();
    auto frames = std::make_shared<std::vector<KDL::Frame>>();
    for (int i = 0; i < bench::kTargetCount; ++i) {
        Eigen::VectorXd q(6);
        for (int j = 0; j < 6; ++j)
            q[j] = lo[j] + u(rng) * (hi[j] - lo[j]);
        const auto pose = model->pose(q);
        gs::IkGoal g;
        g.points.push_back({QStringLiteral("swing_foot"), pose.point(*model, QStringLiteral("swing_foot")), 1.0});
        g.angles.push_back({QStringLiteral("swing_sole"), pose.angles[size_t(sole)], 1.0});
        goals->push_back(g);
        frames->push_back(frameOf(q));
    }
    gs::IkSettings s;
    s.angleTolerance = kAngleTolerance;
    const Eigen::VectorXd mid = 0.5 * (lo + hi);
    Eigen::Matrix<double, 6, 1> w;
    w << 1.0, 1.0, 1.0, 0.0, 0.0, 1.0;  // position and the turn about z (the sole angle); the rest is planar
    std::vector<Tally> solvers;
    solvers.push_back(gaitSwarm("gs", model, s, goals));
    solvers.push_back(nrJl(b.chain, toKdl(lo), toKdl(hi), toKdl(mid), frames, toModel));
    solvers.push_back(lma(b.chain, w, toKdl(mid), frames, toModel));
    runAll(state, "biped, 6 joints", solvers, goals->size(), [&](size_t i, const Eigen::VectorXd& q) {
        const KDL::Frame f = frameOf(q), &t = (*frames)[i];
        Verdict v;
        v.residual = std::hypot(f.p.x() - t.p.x(), f.p.y() - t.p.y());
        double ra, pa, ya, rt, pt, yt;
        f.M.GetRPY(ra, pa, ya);
        t.M.GetRPY(rt, pt, yt);
        v.reached = v.residual <= bench::kTolerance && std::abs(bench::wrapPi(ya - yt)) <= kAngleTolerance;
        v.inLimits = withinLimits(q, lo, hi);
        return v;
    });
}

// ---- the summary --------------------------------------------------------------------------------------------

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}

/// A Markdown table: one row per benchmark and solver, the median over the repetitions of each counter.
void printSummary()
{
    std::printf("\n| benchmark | solver | solved | in limits | claimed | median us | p99 us | FK/solve | median / "
                "NR_JL | p99 / NR_JL | median / LMA | p99 / LMA | reps |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (auto& [bm, counters] : rows())
        for (const char* solver : {"gs", "nr", "lma"}) {
            const std::string p = solver;
            if (!counters.count(p + "_med_us"))
                continue;
            const auto get = [&](const std::string& key) {
                return counters.count(key) ? QString::number(median(counters[key]), 'g', 3) : QStringLiteral("");
            };
            const auto pct = [&](const std::string& key) {
                return QString::number(100.0 * median(counters[key]), 'f', 1) + u'%';
            };
            std::printf("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %zu |\n", bm.c_str(), solver,
                        qPrintable(pct(p + "_solved")), qPrintable(pct(p + "_limits")), qPrintable(pct(p + "_claim")),
                        qPrintable(get(p + "_med_us")), qPrintable(get(p + "_p99_us")), qPrintable(get(p + "_fk")),
                        p == "gs" ? qPrintable(get("gs/nr_med")) : "", p == "gs" ? qPrintable(get("gs/nr_p99")) : "",
                        p == "gs" ? qPrintable(get("gs/lma_med")) : "", p == "gs" ? qPrintable(get("gs/lma_p99")) : "",
                        counters[p + "_med_us"].size());
        }
}

}  // namespace

BENCHMARK(BM_SwingLeg)->Arg(50)->Arg(150)->Arg(600)->Arg(1500)->Iterations(kIterations)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SwingLegPurePso)->Arg(50)->Arg(150)->Arg(600)->Arg(1500)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SwingLegScaledTol)->Arg(50)->Arg(150)->Arg(600)->Arg(1500)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Arm3)->Iterations(kIterations)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Biped6)->Iterations(kIterations)->Unit(benchmark::kMillisecond);

int main(int argc, char** argv)
{
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    printSummary();
    return 0;
}
