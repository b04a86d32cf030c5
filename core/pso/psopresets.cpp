#include "pso/psopresets.h"

namespace gs {

namespace {

/// The recommended general-purpose swarm, chosen on standard functions against pagmo2 (BENCHMARKS.md, bench_pso):
/// the swarm explores, a local search finishes. The inertia falls from 0.8 only to 0.6, so the swarm keeps
/// exploring to the end (Griewank, Rastrigin) instead of converging for precision; a ring of one neighbour on each
/// side without the particle itself spreads news slowly and keeps it from collapsing early; reflecting walls keep
/// particles from piling up on a bound with zero velocity (Rosenbrock, Schwefel); c1 > c2 leans on each particle's
/// own memory; and the last 15% of the budget goes to the quasi-Newton local search from the best, then from the
/// other particles' bests (the precision; Rosenbrock's narrow valley, which a swarm crawls along for thousands of
/// iterations; and Griewank's basins the leader missed).
PsoSettings general()
{
    PsoSettings s;
    s.inertia = InertiaMode::Linear;
    s.wStart = 0.8;
    s.wEnd = 0.6;
    s.c1 = 1.8;
    s.c2 = 1.4;
    s.topology = Topology::Ring;
    s.ringNeighbours = 1;
    s.excludeSelf = true;
    s.bounds = BoundHandling::Reflect;
    s.localSearch = 0.15;
    return s;
}

PsoSettings paper()
{
    PsoSettings s;
    s.inertia = InertiaMode::Linear;
    s.wStart = 0.9;
    s.wEnd = 0.4;
    s.c1 = s.c2 = 2.0;
    s.topology = Topology::Global;
    return s;
}

PsoSettings gaitswarm()
{
    PsoSettings s;  // as IkSettings::defaultPso() (core/ik/iksettings.h); tst_pso checks they agree
    s.topology = Topology::Ring;
    s.stallIterations = 50;
    s.restarts = 4;
    return s;
}

PsoSettings constriction()
{
    PsoSettings s;
    s.useConstriction();
    return s;
}

struct Entry {
    const char* name;
    const char* description;
    PsoSettings (*make)();
};
const Entry kPresets[] = {
    {"general",
     "recommended for any problem: inertia 0.8 -> 0.6, c1 1.8, c2 1.4, ring of 1 on each side without itself, "
     "reflecting walls, the last 15% of the budget a local search from the best",
     &general},
    {"paper", "the paper's swarm: inertia 0.9 -> 0.4 over the iterations, c1 = c2 = 2, global best", &paper},
    {"gaitswarm",
     "GaitSwarm's IK defaults: inertia 0.7298, c1 = c2 = 1.49618, ring of 3, 4 restarts after 50-iteration stalls",
     &gaitswarm},
    {"constriction", "Clerc's constriction as published: chi 0.7298, c1 = c2 = 2.05, global best", &constriction},
};

}  // namespace

const std::vector<PsoPresetInfo>& psoPresets()
{
    static const std::vector<PsoPresetInfo> list = [] {
        std::vector<PsoPresetInfo> l;
        for (const Entry& e : kPresets)
            l.push_back({QString::fromLatin1(e.name), QString::fromLatin1(e.description)});
        return l;
    }();
    return list;
}

std::optional<PsoSettings> psoPreset(const QString& name)
{
    for (const Entry& e : kPresets)
        if (name == QLatin1String(e.name))
            return e.make();
    return std::nullopt;
}

QString defaultPsoPresetName() { return QString::fromLatin1(kPresets[0].name); }

std::optional<PsoSettings> withPsoPreset(const QString& name, const PsoSettings& s)
{
    std::optional<PsoSettings> p = psoPreset(name);
    if (!p)
        return std::nullopt;
    p->particles = s.particles;
    p->maxIterations = s.maxIterations;
    p->maxEvaluations = s.maxEvaluations;
    p->timeBudgetMs = s.timeBudgetMs;
    p->seed = s.seed;
    p->targetFitness = s.targetFitness;
    p->warmFraction = s.warmFraction;
    p->warmSpread = s.warmSpread;
    return p;
}

}  // namespace gs
