// The swarm itself on standard test functions: GaitSwarm's gs::Swarm against pagmo2's particle swarms, side by
// side in one run (a plain program: a table of final fitnesses is not a Google Benchmark timing).
//
//   bench_pso [--seeds N] [--first-seed S] [--iterations G] [--particles P] [--dim D] [--functions a,b,...] [--solvers
//   a,b,...]
//             [--finals] [--log SOLVER/FUNCTION/SEED/EVERY]
//
// Solvers (--solvers, comma-separated; default: all three pagmo swarms, GaitSwarm's generic defaults and every
// named preset):
//   pagmo_v1   pagmo::pso, variant 1 (inertia weight), pagmo's default parameters otherwise: omega 0.7298,
//              eta1 = eta2 = 2.05, max_vel 0.5, lbest ring of 4
//   pagmo_v5   pagmo::pso, variant 5 (Clerc's constriction; pagmo's default algorithm), the same parameters
//   pagmo_gen  pagmo::pso_gen (the generational swarm), its defaults (variant 5 as above), with member_bfe: the
//              whole population per generation through one batch call, as GaitSwarm evaluates
//   defaults   gs::Swarm with PsoSettings{} (constant inertia 0.7298, c1 = c2 = 1.49618, global best)
//   NAME       gs::Swarm with gs::psoPreset(NAME); NAME+key=value+... overrides fields (names as in the project
//              file's "pso" object: inertia, w, inertia_start, inertia_end, chi, c1, c2, vmax, topology,
//              ring_neighbours, bounds, stall_iterations, restarts, ...); a bare +key=value starts from defaults
//
// Every solver gets the same budget: a swarm of P (40), an initial evaluation and G (2000) iterations
// (generations): P * (G + 1) = 80,040 evaluations a run, checked (a run over it exits with an error). Nothing
// stops early on success: GaitSwarm's target fitness is -infinity (it cannot be met), and pagmo's swarms have no
// target fitness at all. A GaitSwarm preset with restarts spends evaluations on restarts that take no iteration:
// PsoSettings::maxEvaluations holds it to the same budget (it then ends before its last iteration), and one that
// stalls for good ends early (the table's evals/run says so). Seeds S..S+N-1 (1..10) for every solver on every
// function.
//
// Time: steady_clock around the whole run (pagmo: the population's construction, which evaluates it, plus
// evolve(); GaitSwarm: Swarm::run()). The fitness's own time is summed inside the problem wrappers (one interval
// per pagmo fitness() call, one per batch for pso_gen and GaitSwarm). The swarm's overhead per evaluation is
//   (total - fitness intervals - calls * (timer pair - timer interval)) / evaluations
// where "timer pair" is the measured cost of two steady_clock::now() calls and "timer interval" what one empty
// interval reads (both calibrated at start-up): the part of the timer that falls outside the intervals is
// charged to neither side.
//
// pagmo is held to one thread (TBB, which pagmo's batch checks use), as every other benchmark here.

#include "pso/psopresets.h"
#include "pso/swarm.h"

#include "psofunctions.h"

#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/pso.hpp>
#include <pagmo/algorithms/pso_gen.hpp>
#include <pagmo/batch_evaluators/member_bfe.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/population.hpp>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <numeric>
#include <string>
#include <vector>

namespace {

using bench::FitnessClock;
using bench::Fn;

struct Options {
    int seeds = 10;
    int firstSeed = 1;
    int iterations = 2000;
    int particles = 40;
    unsigned dim = 30;
    std::vector<Fn> functions{std::begin(bench::kAllFunctions), std::end(bench::kAllFunctions)};
    std::vector<std::string> solvers;
    std::string log;      // SOLVER/FUNCTION/SEED/EVERY
    bool finals = false;  // print every seed's final fitness under each row
};

[[noreturn]] void usage(const char* why)
{
    std::fprintf(stderr, "bench_pso: %s\n", why);
    std::exit(2);
}

std::vector<std::string> split(const std::string& s, char sep)
{
    std::vector<std::string> out;
    size_t a = 0;
    while (a <= s.size()) {
        const size_t b = s.find(sep, a);
        out.push_back(s.substr(a, b == std::string::npos ? std::string::npos : b - a));
        if (b == std::string::npos)
            break;
        a = b + 1;
    }
    return out;
}

int toInt(const std::string& s, const char* what)
{
    char* end = nullptr;
    const long v = std::strtol(s.c_str(), &end, 10);
    if (s.empty() || *end || v < 1 || v > 100000000)
        usage((std::string(what) + " must be a positive integer, not '" + s + "'").c_str());
    return int(v);
}

double toDouble(const std::string& s, const std::string& what)
{
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || *end)
        usage((what + " must be a number, not '" + s + "'").c_str());
    return v;
}

Fn fnFromName(const std::string& s)
{
    for (Fn f : bench::kAllFunctions)
        if (s == bench::fnName(f))
            return f;
    usage(("unknown function '" + s + "'").c_str());
}

bool isPagmo(const std::string& s) { return s == "pagmo_v1" || s == "pagmo_v5" || s == "pagmo_gen"; }

/// GaitSwarm settings from a solver name: "defaults", a preset, and +key=value overrides.
gs::PsoSettings gsSettings(const std::string& spec)
{
    const std::vector<std::string> parts = split(spec, '+');
    gs::PsoSettings s;
    if (!parts[0].empty() && parts[0] != "defaults") {
        const auto p = gs::psoPreset(QString::fromStdString(parts[0]));
        if (!p)
            usage(("unknown solver or preset '" + parts[0] + "'").c_str());
        s = *p;
    }
    for (size_t i = 1; i < parts.size(); ++i) {
        const size_t eq = parts[i].find('=');
        if (eq == std::string::npos)
            usage(("override '" + parts[i] + "' is not key=value").c_str());
        const std::string k = parts[i].substr(0, eq), v = parts[i].substr(eq + 1);
        const QString qv = QString::fromStdString(v);
        auto num = [&] { return toDouble(v, k); };
        if (k == "inertia") {
            if (v == "constriction")
                s.useConstriction();
            else if (const auto m = gs::inertiaModeFromString(qv))
                s.inertia = *m;
            else
                usage(("bad inertia '" + v + "'").c_str());
        } else if (k == "w")
            s.w = num();
        else if (k == "inertia_start")
            s.wStart = num();
        else if (k == "inertia_end")
            s.wEnd = num();
        else if (k == "chi")
            s.chi = num();
        else if (k == "c1")
            s.c1 = num();
        else if (k == "c2")
            s.c2 = num();
        else if (k == "vmax")
            s.vmaxFraction = num();
        else if (k == "topology") {
            const auto t = gs::topologyFromString(qv);
            if (!t)
                usage(("bad topology '" + v + "'").c_str());
            s.topology = *t;
        } else if (k == "ring_neighbours")
            s.ringNeighbours = int(num());
        else if (k == "bounds") {
            const auto b = gs::boundHandlingFromString(qv);
            if (!b)
                usage(("bad bounds '" + v + "'").c_str());
            s.bounds = *b;
        } else if (k == "stall_iterations")
            s.stallIterations = int(num());
        else if (k == "restarts")
            s.restarts = int(num());
        else if (k == "stall_tolerance")
            s.stallTolerance = num();
        else if (k == "exclude_self")
            s.excludeSelf = num() != 0.0;
        else if (k == "local_search")
            s.localSearch = num();
        else
            usage(("unknown setting '" + k + "'").c_str());
    }
    return s;
}

/// The cost of the fitness timer: a pair of now() calls, and what an empty interval between them reads.
struct TimerCost {
    double pairNs = 0.0, intervalNs = 0.0;
};
TimerCost calibrateTimer()
{
    constexpr int n = 2000000;
    double inside = 0.0;
    const auto t0 = bench::Clock::now();
    for (int i = 0; i < n; ++i) {
        const auto a = bench::Clock::now();
        const auto b = bench::Clock::now();
        inside += bench::nsBetween(a, b);
    }
    const auto t1 = bench::Clock::now();
    return {bench::nsBetween(t0, t1) / n, inside / n};
}

struct Run {
    double fitness = 0.0;
    long long evaluations = 0;
    double totalNs = 0.0;
    FitnessClock clock;
    std::vector<double> x;  ///< the best position
};

/// Swarm statistics for --log: mean pairwise distance and mean |v|, both normalised by each dimension's range
/// (as pagmo's own log), and the share of coordinates on a bound.
void logSwarm(const gs::Swarm& s, const Eigen::VectorXd& lb, const Eigen::VectorXd& ub)
{
    const Eigen::MatrixXd& x = s.positions();
    const Eigen::VectorXd range = ub - lb;
    const Eigen::Index n = x.cols();
    double dist = 0.0;
    for (Eigen::Index i = 0; i < n; ++i)
        for (Eigen::Index j = i + 1; j < n; ++j)
            dist += ((x.col(i) - x.col(j)).array() / range.array()).matrix().norm();
    dist /= double(n * (n - 1) / 2);
    const double vel = (s.velocities().array().abs().colwise() / range.array()).mean();
    const double onBound = double(((x.array().colwise() - lb.array()) == 0.0).count() +
                                  ((x.array().colwise() - ub.array()) == 0.0).count()) /
                           double(x.size());
    std::printf("%7d %9lld %15.6g %13.4g %13.4g %9.3f", s.iteration(), s.evaluations(), s.bestFitness(), vel, dist,
                onBound);
    const Eigen::VectorXd& b = s.bestPosition();  // the best's coordinates on a bound, as dimension:value
    for (Eigen::Index d = 0; d < b.size(); ++d)
        if (b[d] == lb[d] || b[d] == ub[d])
            std::printf(" %d:%g", int(d), b[d]);
    std::printf("\n");
}

template <Fn F>
Run runGs(const Options& o, const std::string& spec, unsigned seed, int logEvery)
{
    const auto box = bench::boundsOf(F, o.dim);
    Run r;
    bench::GsProblem<F> problem(o.dim, box, r.clock);
    gs::PsoSettings s = gsSettings(spec);
    s.particles = o.particles;
    s.maxIterations = o.iterations;
    s.targetFitness = -std::numeric_limits<double>::infinity();  // never met: the whole budget runs
    s.seed = seed;
    s.maxEvaluations = (long long)o.particles * (o.iterations + 1);
    gs::Swarm swarm(problem, s);
    if (!swarm.error().isEmpty())
        usage(qPrintable(swarm.error()));
    gs::PsoControl control;
    if (logEvery > 0) {
        std::printf("%7s %9s %15s %13s %13s %9s %s\n", "iter", "evals", "best", "mean|v|", "avg dist", "on bound",
                    "best's coordinates on a bound");
        control.onIteration = [&](int it, double) {
            if (it % logEvery == 0 || it == o.iterations)
                logSwarm(swarm, problem.lowerBounds(), problem.upperBounds());
        };
    }
    const auto t0 = bench::Clock::now();
    const gs::PsoResult res = swarm.run(control);
    const auto t1 = bench::Clock::now();
    r.totalNs = bench::nsBetween(t0, t1);
    r.fitness = res.bestFitness;
    r.evaluations = res.evaluations;
    r.x.assign(res.best.data(), res.best.data() + res.best.size());
    return r;
}

template <Fn F>
Run runPagmo(const Options& o, const std::string& which, unsigned seed, int logEvery)
{
    Run r;
    auto clock = std::make_shared<FitnessClock>();
    pagmo::problem prob{bench::PagmoUdp<F>{o.dim, bench::boundsOf(F, o.dim), clock}};
    const unsigned gens = unsigned(o.iterations);
    const bool gen = which == "pagmo_gen";
    pagmo::algorithm algo;
    if (gen) {
        pagmo::pso_gen uda(gens, 0.7298, 2.05, 2.05, 0.5, 5u, 2u, 4u, false, seed);
        uda.set_bfe(pagmo::bfe{pagmo::member_bfe{}});
        algo = pagmo::algorithm{uda};
    } else {
        algo = pagmo::algorithm{
            pagmo::pso(gens, 0.7298, 2.05, 2.05, 0.5, which == "pagmo_v1" ? 1u : 5u, 2u, 4u, false, seed)};
    }
    if (logEvery > 0)
        algo.set_verbosity(unsigned(logEvery));
    const auto t0 = bench::Clock::now();
    pagmo::population pop =
        gen ? pagmo::population(prob, pagmo::bfe{pagmo::member_bfe{}}, pagmo::pop_size_t(o.particles), seed)
            : pagmo::population(prob, pagmo::pop_size_t(o.particles), seed);
    pop = algo.evolve(std::move(pop));
    const auto t1 = bench::Clock::now();
    r.totalNs = bench::nsBetween(t0, t1);
    r.fitness = pop.champion_f()[0];
    r.x = pop.champion_x();
    r.evaluations = (long long)pop.get_problem().get_fevals();
    r.clock = *clock;
    return r;
}

template <Fn F>
Run runOne(const Options& o, const std::string& solver, unsigned seed, int logEvery = 0)
{
    return isPagmo(solver) ? runPagmo<F>(o, solver, seed, logEvery) : runGs<F>(o, solver, seed, logEvery);
}

Run dispatch(Fn f, const Options& o, const std::string& solver, unsigned seed, int logEvery = 0)
{
    switch (f) {
    case Fn::Rastrigin: return runOne<Fn::Rastrigin>(o, solver, seed, logEvery);
    case Fn::Griewank: return runOne<Fn::Griewank>(o, solver, seed, logEvery);
    case Fn::Rosenbrock: return runOne<Fn::Rosenbrock>(o, solver, seed, logEvery);
    case Fn::Ackley: return runOne<Fn::Ackley>(o, solver, seed, logEvery);
    case Fn::Schwefel: return runOne<Fn::Schwefel>(o, solver, seed, logEvery);
    case Fn::Sphere: return runOne<Fn::Sphere>(o, solver, seed, logEvery);
    }
    return {};
}

struct Summary {
    std::string solver;
    double mean = 0, best = 0, worst = 0, median = 0, evals = 0;
    double msPerRun = 0, fitnessNsPerEval = 0, overheadNsPerEval = 0;
};

Options parse(int argc, char** argv)
{
    Options o;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc)
                usage((a + " needs a value").c_str());
            return argv[++i];
        };
        if (a == "--seeds")
            o.seeds = toInt(value(), "--seeds");
        else if (a == "--first-seed")
            o.firstSeed = toInt(value(), "--first-seed");
        else if (a == "--iterations")
            o.iterations = toInt(value(), "--iterations");
        else if (a == "--particles")
            o.particles = toInt(value(), "--particles");
        else if (a == "--dim")
            o.dim = unsigned(toInt(value(), "--dim"));
        else if (a == "--functions") {
            o.functions.clear();
            for (const std::string& f : split(value(), ','))
                o.functions.push_back(fnFromName(f));
        } else if (a == "--solvers")
            o.solvers = split(value(), ',');
        else if (a == "--log")
            o.log = value();
        else if (a == "--finals")
            o.finals = true;
        else
            usage(("unknown option '" + a + "'").c_str());
    }
    if (o.solvers.empty()) {
        o.solvers = {"pagmo_v1", "pagmo_v5", "pagmo_gen", "defaults"};
        for (const gs::PsoPresetInfo& p : gs::psoPresets())
            o.solvers.push_back(p.name.toStdString());
    }
    for (const std::string& s : o.solvers)
        if (!isPagmo(s))
            gsSettings(s);  // reject a bad name before anything runs
    return o;
}

}  // namespace

int main(int argc, char** argv)
{
    const tbb::global_control oneThread(tbb::global_control::max_allowed_parallelism, 1);
    const Options o = parse(argc, argv);
    bench::checkAgainstPagmo(o.dim);

    if (!o.log.empty()) {  // one run, its swarm logged
        const std::vector<std::string> p = split(o.log, '/');
        if (p.size() != 4)
            usage("--log takes SOLVER/FUNCTION/SEED/EVERY");
        if (!isPagmo(p[0]))
            gsSettings(p[0]);
        const Run r = dispatch(fnFromName(p[1]), o, p[0], unsigned(toInt(p[2], "seed")), toInt(p[3], "every"));
        std::printf("final %.6g after %lld evaluations at", r.fitness, r.evaluations);
        for (double v : r.x)
            std::printf(" %.4g", v);
        std::printf("\n");
        return 0;
    }

    const TimerCost timer = calibrateTimer();
    const long long budget = (long long)o.particles * (o.iterations + 1);
    std::printf("bench_pso: %u-D, swarm %d, %d iterations (%lld evaluations a run), seeds %d..%d\n", o.dim, o.particles,
                o.iterations, budget, o.firstSeed, o.firstSeed + o.seeds - 1);
    std::printf("timer: a pair of now() %.1f ns, an empty interval reads %.1f ns\n\n", timer.pairNs, timer.intervalNs);

    std::vector<std::vector<Summary>> all;  // [function][solver]
    for (Fn f : o.functions) {
        const auto box = bench::boundsOf(f, o.dim);
        std::printf("## %s, box [%g, %g]^%u\n\n", bench::fnName(f), box.first[0], box.second[0], o.dim);
        std::printf(
            "| solver | mean | best | median | worst | evals/run | ms/run | fitness ns/eval | overhead ns/eval |\n");
        std::printf("|---|---|---|---|---|---|---|---|---|\n");
        std::vector<Summary> rows;
        for (const std::string& solver : o.solvers) {
            std::vector<double> fit;
            double total = 0.0, fitNs = 0.0, overNs = 0.0, evals = 0.0;
            for (int seed = o.firstSeed; seed < o.firstSeed + o.seeds; ++seed) {
                const Run r = dispatch(f, o, solver, unsigned(seed));
                if (r.evaluations > budget || r.clock.evaluations != r.evaluations) {
                    std::fprintf(stderr, "%s on %s, seed %d: %lld evaluations (%lld timed), budget %lld\n",
                                 solver.c_str(), bench::fnName(f), seed, r.evaluations, r.clock.evaluations, budget);
                    return 2;
                }
                fit.push_back(r.fitness);
                total += r.totalNs;
                fitNs += r.clock.ns - double(r.clock.calls) * timer.intervalNs;
                overNs += r.totalNs - r.clock.ns - double(r.clock.calls) * (timer.pairNs - timer.intervalNs);
                evals += double(r.evaluations);
            }
            std::vector<double> sorted = fit;
            std::sort(sorted.begin(), sorted.end());
            Summary s;
            s.solver = solver;
            s.mean = std::accumulate(fit.begin(), fit.end(), 0.0) / double(fit.size());
            s.best = sorted.front();
            s.worst = sorted.back();
            s.median = sorted[(sorted.size() - 1) / 2];
            s.evals = evals / o.seeds;
            s.msPerRun = total / 1e6 / o.seeds;
            s.fitnessNsPerEval = fitNs / evals;
            s.overheadNsPerEval = overNs / evals;
            std::printf("| %s | %.3g | %.3g | %.3g | %.3g | %.0f | %.1f | %.1f | %.1f |\n", solver.c_str(), s.mean,
                        s.best, s.median, s.worst, s.evals, s.msPerRun, s.fitnessNsPerEval, s.overheadNsPerEval);
            if (o.finals) {
                std::printf("    finals (seed %d..%d):", o.firstSeed, o.firstSeed + o.seeds - 1);
                for (double v : fit)
                    std::printf(" %.3g", v);
                std::printf("\n");
            }
            std::fflush(stdout);
            rows.push_back(s);
        }
        std::printf("\n");
        all.push_back(rows);
    }

    // Against pagmo: per function, pagmo's best mean (and that swarm's worst), then each GaitSwarm solver.
    std::printf("## Against pagmo's best swarm on each function\n\n");
    std::printf("| solver | functions with mean <= pagmo's best mean | and worst <= that swarm's worst | "
                "worst <= pagmo's worst of all | overhead / cheapest pagmo's (max over functions) |\n");
    std::printf("|---|---|---|---|---|\n");
    for (size_t k = 0; k < o.solvers.size(); ++k) {
        if (isPagmo(o.solvers[k]))
            continue;
        int meanOk = 0, worstOk = 0, worstAllOk = 0, compared = 0;
        double ratio = 0.0;
        for (const std::vector<Summary>& rows : all) {
            const Summary* bestPagmo = nullptr;
            double pagmoWorst = -std::numeric_limits<double>::infinity();
            double cheapest = std::numeric_limits<double>::infinity();
            for (const Summary& s : rows)
                if (isPagmo(s.solver)) {
                    if (!bestPagmo || s.mean < bestPagmo->mean)
                        bestPagmo = &s;
                    pagmoWorst = std::max(pagmoWorst, s.worst);
                    cheapest = std::min(cheapest, s.overheadNsPerEval);
                }
            if (!bestPagmo)
                continue;
            ++compared;
            const Summary& g = rows[k];
            meanOk += g.mean <= bestPagmo->mean;
            worstOk += g.mean <= bestPagmo->mean && g.worst <= bestPagmo->worst;
            worstAllOk += g.worst <= pagmoWorst;
            ratio = std::max(ratio, g.overheadNsPerEval / cheapest);
        }
        if (compared)
            std::printf("| %s | %d/%d | %d/%d | %d/%d | %.3f |\n", o.solvers[k].c_str(), meanOk, compared, worstOk,
                        compared, worstAllOk, compared, ratio);
    }
    return 0;
}
