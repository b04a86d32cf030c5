// The gait engine: generating the default walk (warm-started frame to frame, and every frame cold), and the
// per-frame IK problem solved by GaitSwarm against pagmo2's particle swarms.
//
// BM_Gait/warm, BM_Gait/cold   gs::generateGait on the default project, GaitControl::warmStart true / false.
//   Counters (the run is deterministic, so they are the same every iteration):
//     ms            median wall time of one generation (steady_clock around generateGait)
//     us_per_frame  ms / frames
//     frames, evals_per_frame (QualityReport::evaluations / frames), not_converged, unstable, over_speed,
//     max_step_deg  (QualityReport::maxJointStep in degrees), max_com_um and max_swing_um (achieved against
//     reference, micrometres)
//
// The per-frame comparison takes every kSampleEvery-th frame of the default walk and builds the generator's own
// goal for it (COM and swing foot at their references, weight 1; torso pitch and swing sole, weight 0.01; no
// reference pull), on the chain rooted at that frame's stance foot. Every solver starts cold, kSeeds seeds a
// frame. At start-up the goals are checked against the generator: a fresh IkSolver on each sampled goal must
// return exactly the angles of the cold-generated walk's frame, or the program exits before anything is timed.
//   BM_GsFrame/refine     gs::IkSolver, the project's IK settings (the defaults: PSO + refinement)
//   BM_GsFrame/pure_pso   the same with refine = false
//   BM_PagmoPso/P         pagmo::pso (variant 5: Clerc's constriction, chi 0.7298, eta 2.05, lbest ring of
//                         4, max_vel 0.5; pagmo's defaults), population P, fitness per particle through
//                         gs::IkProblem::fitnessAt
//   BM_PagmoPsoGenBfe/P   pagmo::pso_gen with member_bfe: the whole population per generation through
//                         gs::IkProblem::evaluate (GaitSwarm's batch FK), so FK cost is the same as GaitSwarm's
// Everything runs on one thread (TBB, which pagmo uses, is limited to one).
// pagmo's swarms have no target-fitness stop: they evolve kChunk generations at a time (memory on, so the
// velocities carry over) and stop as soon as the champion meets the tolerances, or after kMaxGenerations.
//   Counters over all kSeeds x frames solves:
//     solve_rate    answers inside the joint limits with every point within 1e-6 m and every angle within
//                   1e-4 rad, judged by a separate IkProblem (never the solver's claim)
//     frames_all    frames that every seed solved
//     median_us, p90_us, mean_us   time per solve (steady_clock around the solve only)
//     evals         mean fitness (FK) evaluations per solve
//     worst_res_um  largest point residual of any answer

#include "gait/gaitgenerator.h"
#include "gait/walkplan.h"
#include "ik/ikproblem.h"
#include "ik/iksolver.h"
#include "io/projectfile.h"
#include "kinematics/bipedmodel.h"

#include "solvetimes.h"

#include <benchmark/benchmark.h>
#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/pso.hpp>
#include <pagmo/algorithms/pso_gen.hpp>
#include <pagmo/batch_evaluators/member_bfe.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/types.hpp>
#include <tbb/global_control.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <numbers>
#include <type_traits>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;
constexpr int kSampleEvery = 10;  // every 10th frame of the default walk
constexpr int kSeeds = 5;         // seeds 1..kSeeds for every solver on every sampled frame
constexpr unsigned kChunk = 25;   // pagmo: generations per evolve() call between tolerance checks
constexpr unsigned kMaxGenerations = 3000;

[[noreturn]] void fail(const char* what)
{
    std::fprintf(stderr, "benchmark set-up failed: %s\n", what);
    std::exit(2);
}

double microseconds(Clock::time_point a, Clock::time_point b)
{
    return std::chrono::duration<double, std::micro>(b - a).count();
}

const gs::Project& project()
{
    static const gs::Project p = [] {
        const gs::ProjectLoad l = gs::loadProjectFile(QString::fromLatin1(gs::kDefaultProjectResource));
        if (!l.project)
            fail(qPrintable(l.error));
        return *l.project;
    }();
    return p;
}

// ---- (a), (b): the whole walk --------------------------------------------------------------------------------

void BM_Gait(benchmark::State& state, bool warm)
{
    const gs::Project& p = project();
    gs::GaitControl control;
    control.warmStart = warm;
    std::vector<double> ms;
    gs::QualityReport q;
    for (auto _ : state) {
        const auto t0 = Clock::now();
        gs::GaitOutcome o = gs::generateGait(p.robot, p.gait, control);
        const auto t1 = Clock::now();
        if (!o.gait)
            fail(qPrintable(o.error));
        benchmark::DoNotOptimize(o.gait->frames.data());
        ms.push_back(microseconds(t0, t1) / 1000.0);
        q = o.gait->quality;
    }
    std::sort(ms.begin(), ms.end());
    const double median = ms[ms.size() / 2];
    state.counters["ms"] = median;
    state.counters["us_per_frame"] = median * 1000.0 / q.frames;
    state.counters["frames"] = q.frames;
    state.counters["evals_per_frame"] = double(q.evaluations) / q.frames;
    state.counters["not_converged"] = q.framesNotConverged;
    state.counters["unstable"] = q.framesUnstable;
    state.counters["over_speed"] = q.framesOverSpeed;
    state.counters["max_step_deg"] = q.maxJointStep * 180.0 / std::numbers::pi;
    state.counters["max_com_um"] = q.maxComError * 1e6;
    state.counters["max_swing_um"] = q.maxSwingError * 1e6;
}

// ---- (c): the per-frame problem -------------------------------------------------------------------------------

/// One sampled frame: its chain (rooted at the stance foot) and the generator's goal for it, cold (no pull).
struct Frame {
    int index = 0;
    std::shared_ptr<const gs::BipedModel> model;
    gs::IkGoal goal;
};

/// The goal generateGait builds for frame time t (core/gait/gaitgenerator.cpp), without the continuity pull.
Frame frameAt(const gs::Project& p, const gs::WalkPlan& plan, int index)
{
    const gs::GaitParameters& g = p.gait;
    const double t = std::min(double(index) / g.rate, plan.duration());
    const gs::PhaseSpan& ph = plan.phaseAt(t);
    Frame f;
    f.index = index;
    f.model = std::make_shared<gs::BipedModel>(p.robot.biped, ph.stance, Eigen::Vector2d(ph.stanceX, 0.0));
    const gs::GaitWeights& w = g.weights;
    f.goal.points = {{QStringLiteral("com"), plan.com(t), w.com},
                     {QStringLiteral("swing_foot"), plan.swingFoot(t), w.swing}};
    f.goal.angles = {{QStringLiteral("torso_pitch"), g.torsoPitch, w.torso},
                     {QStringLiteral("swing_sole"), 0.0, w.sole}};
    f.goal.referenceWeight = 0.0;
    return f;
}

/// Checks an answer the same way for every solver: its own IkProblem, the project's tolerances, the limits.
class Judge {
public:
    explicit Judge(const Frame& f)
        : m_problem(f.model, 1)
        , m_lo(f.model->lowerLimits())
        , m_hi(f.model->upperLimits())
    {
        if (!m_problem.setGoal(f.goal).isEmpty())
            fail("goal rejected");
        const gs::IkSettings& s = project().gait.ik;
        m_problem.setTolerances(s.tolerance, s.angleTolerance);
    }
    struct Verdict {
        bool solved = false;
        double residual = 0.0;
    };
    Verdict operator()(const Eigen::Ref<const Eigen::VectorXd>& q)
    {
        const gs::GoalErrors e = m_problem.errorsAt(q);
        const bool inLimits = (q.array() >= m_lo.array() - 1e-12).all() && (q.array() <= m_hi.array() + 1e-12).all();
        return {inLimits && m_problem.withinTolerance(e), e.point};
    }

private:
    gs::IkProblem m_problem;
    Eigen::VectorXd m_lo, m_hi;
};

struct Sample {
    std::vector<Frame> frames;
};

const Sample& sample()
{
    static const Sample s = [] {
        const gs::Project& p = project();
        const gs::WalkPlan plan(gs::planInputs(p.robot, p.gait));
        gs::GaitControl cold;
        cold.warmStart = false;
        const gs::GaitOutcome o = gs::generateGait(p.robot, p.gait, cold);
        if (!o.gait)
            fail(qPrintable(o.error));
        const std::vector<gs::GaitFrame>& walk = o.gait->frames;
        Sample out;
        for (int i = 0; i < int(walk.size()); i += kSampleEvery) {
            Frame f = frameAt(p, plan, i);
            // The generator solves frame 0 from the crouch with a pull even when cold; every later cold frame is
            // exactly this goal with the project's seed, so a fresh solver must repeat the generator's answer.
            if (i > 0) {
                gs::IkSolver solver(f.model, p.gait.ik);
                const gs::IkResult r = solver.solve(f.goal);
                if (r.angles.size() != walk[size_t(i)].angles.size() || r.angles != walk[size_t(i)].angles)
                    fail("the benchmark's per-frame goal does not reproduce the generator's cold frame");
            }
            out.frames.push_back(std::move(f));
        }
        return out;
    }();
    return s;
}

struct Solve {
    Eigen::VectorXd q;
    double us = 0.0;
    double evals = 0.0;
};

/// Solves every sampled frame with every seed (`solve(frame, seed) -> Solve`) and publishes the counters.
template <class SolveFn>
void solveFrames(benchmark::State& state, SolveFn&& solve)
{
    const Sample& s = sample();
    bench::SolveTimes us;
    long long solved = 0, framesAll = 0;
    double evals = 0.0, worst = 0.0;
    for (auto _ : state) {
        framesAll = 0;
        for (const Frame& f : s.frames) {
            Judge judge(f);
            bool all = true;
            for (unsigned seed = 1; seed <= unsigned(kSeeds); ++seed) {
                const Solve r = solve(f, seed);
                const Judge::Verdict v = judge(r.q);
                us.add(r.us);
                solved += v.solved;
                all = all && v.solved;
                evals += r.evals;
                worst = std::max(worst, v.residual);
            }
            framesAll += all;
        }
    }
    const double n = us.count();
    state.counters["frames"] = double(s.frames.size());
    state.counters["solve_rate"] = double(solved) / n;
    state.counters["frames_all"] = double(framesAll);
    state.counters["median_us"] = us.percentile(0.5);
    state.counters["p90_us"] = us.percentile(0.9);
    state.counters["mean_us"] = us.mean();
    state.counters["evals"] = evals / n;
    state.counters["worst_res_um"] = worst * 1e6;
}

void BM_GsFrame(benchmark::State& state, bool refine)
{
    gs::IkSettings settings = project().gait.ik;
    settings.refine = refine;
    const Frame* last = nullptr;
    std::unique_ptr<gs::IkSolver> solver;
    solveFrames(state, [&](const Frame& f, unsigned seed) {
        if (last != &f) {  // one solver a frame (the generator builds one per stance foot), not timed
            solver = std::make_unique<gs::IkSolver>(f.model, settings);
            last = &f;
        }
        solver->setSeed(seed);
        const auto t0 = Clock::now();
        const gs::IkResult r = solver->solve(f.goal);
        const auto t1 = Clock::now();
        return Solve{r.angles, microseconds(t0, t1), double(r.evaluations)};
    });
}

/// A pagmo user-defined problem whose fitness is GaitSwarm's per-frame IK fitness (gs::IkProblem). pagmo copies
/// its problems, so the IkProblem is shared; the benchmark is single-threaded.
struct FrameUdp {
    std::shared_ptr<gs::IkProblem> ik;

    pagmo::vector_double fitness(const pagmo::vector_double& x) const
    {
        return {ik->fitnessAt(Eigen::Map<const Eigen::VectorXd>(x.data(), Eigen::Index(x.size())))};
    }
    /// The whole population at once through the batch FK (pso_gen with member_bfe).
    pagmo::vector_double batch_fitness(const pagmo::vector_double& dvs) const
    {
        const Eigen::Index dim = ik->dimension(), n = Eigen::Index(dvs.size()) / dim;
        pagmo::vector_double f(static_cast<size_t>(n));
        ik->evaluate(Eigen::Map<const Eigen::MatrixXd>(dvs.data(), dim, n), Eigen::Map<Eigen::VectorXd>(f.data(), n));
        return f;
    }
    std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const
    {
        const Eigen::VectorXd& lo = ik->lowerBounds();
        const Eigen::VectorXd& hi = ik->upperBounds();
        return {pagmo::vector_double(lo.data(), lo.data() + lo.size()),
                pagmo::vector_double(hi.data(), hi.data() + hi.size())};
    }
};

/// pagmo's swarm on one frame: kChunk generations per evolve (memory on), a tolerance check of the champion in
/// between, at most kMaxGenerations. `Uda` is pagmo::pso or pagmo::pso_gen.
template <class Uda>
Solve pagmoSolve(const Frame& f, unsigned seed, unsigned popSize, bool batch)
{
    auto ik = std::make_shared<gs::IkProblem>(f.model, int(popSize));
    if (!ik->setGoal(f.goal).isEmpty())
        fail("goal rejected");
    Judge judge(f);
    pagmo::problem prob{FrameUdp{ik}};
    Uda uda(kChunk, 0.7298, 2.05, 2.05, 0.5, 5u, 2u, 4u, true, seed);
    if constexpr (std::is_same_v<Uda, pagmo::pso_gen>) {
        if (batch)
            uda.set_bfe(pagmo::bfe{pagmo::member_bfe{}});
    }
    pagmo::algorithm algo{uda};
    const auto t0 = Clock::now();
    pagmo::population pop = batch ? pagmo::population(prob, pagmo::bfe{pagmo::member_bfe{}}, popSize, seed)
                                  : pagmo::population(prob, popSize, seed);
    for (unsigned gen = 0; gen < kMaxGenerations; gen += kChunk) {
        pop = algo.evolve(std::move(pop));
        const pagmo::vector_double& x = pop.champion_x();
        if (judge(Eigen::Map<const Eigen::VectorXd>(x.data(), Eigen::Index(x.size()))).solved)
            break;
    }
    const auto t1 = Clock::now();
    const pagmo::vector_double& x = pop.champion_x();
    return Solve{Eigen::Map<const Eigen::VectorXd>(x.data(), Eigen::Index(x.size())), microseconds(t0, t1),
                 double(pop.get_problem().get_fevals())};
}

void BM_PagmoPso(benchmark::State& state)
{
    const unsigned popSize = unsigned(state.range(0));
    solveFrames(state, [&](const Frame& f, unsigned seed) { return pagmoSolve<pagmo::pso>(f, seed, popSize, false); });
}

void BM_PagmoPsoGenBfe(benchmark::State& state)
{
    const unsigned popSize = unsigned(state.range(0));
    solveFrames(state,
                [&](const Frame& f, unsigned seed) { return pagmoSolve<pagmo::pso_gen>(f, seed, popSize, true); });
}

}  // namespace

BENCHMARK_CAPTURE(BM_Gait, warm, true)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK_CAPTURE(BM_Gait, cold, false)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK_CAPTURE(BM_GsFrame, refine, true)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK_CAPTURE(BM_GsFrame, pure_pso, false)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_PagmoPso)->Arg(24)->Arg(50)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_PagmoPsoGenBfe)->Arg(24)->Arg(50)->Unit(benchmark::kMillisecond)->Iterations(1);

int main(int argc, char** argv)
{
    // pagmo checks batch fitness vectors in TBB parallel loops; one thread keeps every solver on one core.
    const tbb::global_control oneThread(tbb::global_control::max_allowed_parallelism, 1);
    sample();  // builds the sampled goals and checks them against the generator before anything is timed
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
