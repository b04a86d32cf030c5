// The physics check's speed against real time (docs/simulation.md, BENCHMARKS.md): the built-in walk and a
// 100-step walk, generated once each, then simulated `repeat` times; the best and median wall time per run.
//
//   bench_sim [repeat=N] [steps=N,N,...] [key=value ...]
//
// Keys set SimSettings for a what-if: ts (time step, s), vi / pi (velocity / position iterations), scale (length
// scale), mu (friction), gain (servo position gain, 1/s), ff (0/1 velocity feedforward), stall (N m, every joint),
// speed (deg/s, every joint), settle (s), engine (0 Box2D, 1 MuJoCo), world (MuJoCo's: 0 sagittal, 1 free). Each
// run prints one line: the walk, its outcome and the figures.

#include "gait/gaitgenerator.h"
#include "io/projectfile.h"
#include "sim/simfile.h"
#include "sim/simulator.h"

#include <QCoreApplication>
#include <QJsonDocument>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <numbers>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

/// This thread's CPU time, ms: on a shared machine it leaves out the time other processes had the core.
double cpuMs()
{
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return double(ts.tv_sec) * 1e3 + double(ts.tv_nsec) * 1e-6;
}

bool apply(gs::SimSettings& s, const std::string& key, double v)
{
    if (key == "ts")
        s.timeStep = v;
    else if (key == "vi")
        s.velocityIterations = int(v);
    else if (key == "pi")
        s.positionIterations = int(v);
    else if (key == "scale")
        s.lengthScale = v;
    else if (key == "mu")
        s.friction = v;
    else if (key == "gain")
        s.servo.positionGain = v;
    else if (key == "ff")
        s.servo.velocityFeedforward = v != 0.0;
    else if (key == "settle")
        s.settleTime = v;
    else if (key == "engine")
        s.engine = v != 0.0 ? gs::SimEngine::MuJoCo : gs::SimEngine::Box2D;
    else if (key == "world")
        s.world = v != 0.0 ? gs::SimWorldKind::Free : gs::SimWorldKind::Sagittal;
    else if (key == "stall" || key == "speed") {
        for (size_t j = 0; j < 6; ++j)
            (key == "stall" ? s.servo.stallTorqueOverride : s.servo.maxSpeedOverride)[j] =
                key == "stall" ? v : v * std::numbers::pi / 180.0;
    } else
        return false;
    return true;
}

}  // namespace

int main(int argc, char* argv[])
{
    QCoreApplication app(argc, argv);
    int repeat = 5;
    bool json = false;
    std::vector<int> stepCounts{4, 100};
    gs::SimSettings settings;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        const auto eq = a.find('=');
        if (eq == std::string::npos) {
            std::fprintf(stderr, "bench_sim: expected key=value, got %s\n", a.c_str());
            return 2;
        }
        const std::string key = a.substr(0, eq), value = a.substr(eq + 1);
        if (key == "json") {
            json = value != "0";
        } else if (key == "repeat") {
            repeat = std::max(1, std::stoi(value));
        } else if (key == "steps") {
            stepCounts.clear();
            for (size_t p = 0; p < value.size();) {
                const size_t c = value.find(',', p);
                stepCounts.push_back(std::stoi(value.substr(p, c - p)));
                p = c == std::string::npos ? value.size() : c + 1;
            }
        } else if (!apply(settings, key, std::stod(value))) {
            std::fprintf(stderr, "bench_sim: unknown key %s\n", key.c_str());
            return 2;
        }
    }
    if (const QString e = settings.validate(); !e.isEmpty()) {
        std::fprintf(stderr, "bench_sim: %s\n", qPrintable(e));
        return 2;
    }
    const gs::Project project = gs::defaultProject();
    std::printf("# time step %g s, %d/%d iterations, scale %g, gain %g 1/s, feedforward %d; %d runs each\n",
                settings.timeStep, settings.velocityIterations, settings.positionIterations, settings.lengthScale,
                settings.servo.positionGain, int(settings.servo.velocityFeedforward), repeat);
    std::printf("%-6s %8s %9s %9s %9s %10s %10s %10s %9s  %s\n", "steps", "walk_s", "best_ms", "median_ms", "cpu_ms",
                "x_real_best", "x_real_med", "x_real_cpu", "distance", "outcome");
    for (const int steps : stepCounts) {
        gs::GaitParameters p = project.gait;
        p.steps = steps;
        const gs::GaitOutcome g = gs::generateGait(project.robot, p);
        if (!g.gait) {
            std::fprintf(stderr, "bench_sim: %s\n", qPrintable(g.error));
            return 2;
        }
        std::vector<double> ms, cpu;
        gs::SimOutcome last;
        for (int r = 0; r < repeat; ++r) {
            const auto t0 = Clock::now();
            const double c0 = cpuMs();
            last = gs::simulateGait(*g.gait, settings);
            cpu.push_back(cpuMs() - c0);
            ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
            if (!last.result) {
                std::fprintf(stderr, "bench_sim: %s\n", qPrintable(last.error));
                return 2;
            }
        }
        std::sort(ms.begin(), ms.end());
        std::sort(cpu.begin(), cpu.end());
        const gs::SimReport& rep = last.result->report;
        const double simulated = double(rep.engineSteps) * settings.timeStep;  // settling included
        const double median = ms[ms.size() / 2];
        QString outcome = rep.fell ? QStringLiteral("fell %1 at %2 s (%3 %4)")
                                         .arg(gs::fallDirectionName(rep.fallDirection))
                                         .arg(rep.fallTime, 0, 'f', 3)
                                         .arg(gs::fallReasonName(rep.fallReason), rep.fallPart)
                                   : QStringLiteral("walked");
        if (rep.overStall())
            outcome += QStringLiteral(", over stall");
        double maxTorque = 0.0, maxError = 0.0;
        for (const gs::SimJointReport& j : rep.joints) {
            maxTorque = std::max(maxTorque, j.maxTorque / j.servo.stallTorque);
            maxError = std::max(maxError, j.maxError);
        }
        std::printf("%-6d %8.2f %9.2f %9.2f %9.2f %10.0f %10.0f %10.0f %9.4f  %s; torque <= %.0f%% of stall, "
                    "tracking <= %.2f deg, zmp rms %.1f mm, com max %.1f mm, slip <= %.2f mm\n",
                    steps, rep.duration, ms.front(), median, cpu.front(), simulated * 1000.0 / ms.front(),
                    simulated * 1000.0 / median, simulated * 1000.0 / cpu.front(), rep.distance, qPrintable(outcome),
                    100.0 * maxTorque, maxError * 180.0 / std::numbers::pi, rep.rmsZmpError * 1000.0,
                    rep.maxComError * 1000.0, rep.maxSlip * 1000.0);
        if (json)
            std::printf("%s\n", QJsonDocument(gs::simReportToJson(rep)).toJson(QJsonDocument::Compact).constData());
    }
    return 0;
}
