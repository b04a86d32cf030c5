// The walk controller (walkcontroller.h): regeneration, the handles dragged in the view (swing-foot keyframes, the
// COM height), and the physics run, each accepted only for the walk revision it was made from.

#include "walkcontroller.h"

#include "gait/walkplan.h"
#include "io/gaitfile.h"

#include <cmath>

namespace gs {

WalkController::WalkController(ProjectModel* model, QObject* parent)
    : QObject(parent)
    , m_model(model)
{
    connect(&m_gaits, &GaitJobs::finished, this, &WalkController::onGait);
    connect(&m_gaits, &GaitJobs::progress, this, [this](const JobTicket& t, int done, int total) {
        if (t.from.walk == m_model->revision().walk)
            Q_EMIT gaitProgress(done, total);
    });
    connect(&m_sims, &SimJobs::progress, this, [this](const JobTicket& t, int done, int total) {
        if (t.from.walk == m_model->revision().walk)
            Q_EMIT simulationProgress(done, total);
    });
    connect(&m_sims, &SimJobs::finished, this, &WalkController::onSimulated);
    connect(model, &ProjectModel::projectChanged, this, &WalkController::onProjectChanged);
    connect(model, &ProjectModel::modeChanged, this, [this](DesignMode mode) {
        if (mode == DesignMode::Gait && !m_gait && !generating())
            regenerate();
    });
}

void WalkController::onProjectChanged(const ProjectChange& change)
{
    if (!change.walk)
        return;
    dropSimulation();
    regenerate();  // the walk follows every edit of it, in both modes (the plots and the timeline show it)
}

void WalkController::cancel()
{
    m_gaits.stop();
    cancelSimulation();
}

QString WalkController::exportGait(const QString& path) const
{
    if (!m_gait)
        return tr("%1: no walk to export (%2)")
            .arg(path, m_gaitError.isEmpty() ? tr("not generated yet") : m_gaitError);
    return saveGait(*m_gait, path);
}

QString WalkController::dragComHeight(double height, quint64 gesture)
{
    static const ProjectField& field = *findProjectField(QStringLiteral("gait.com_height"));
    return m_model->editFieldChecked(field, height, gesture);
}

// ---- the walk ----

void WalkController::regenerate()
{
    m_gaits.start(m_model->revision(), m_model->project().robot, m_model->project().gait);
    Q_EMIT gaitStarted();
}

void WalkController::onGait(const JobTicket& t, const GaitOutcome& o)
{
    if (t.from.walk != m_model->revision().walk)
        return;  // the walk of an older robot or older parameters
    m_gaitRev = t.from.walk;
    if (o.gait) {
        m_gait = o.gait;
        m_gaitError.clear();
        if (m_frame >= int(m_gait->frames.size()))
            m_frame = std::max(0, int(m_gait->frames.size()) - 1);
    } else {
        m_gait.reset();
        m_gaitError = o.error;
        Q_EMIT message(o.error);
    }
    Q_EMIT gaitFinished();
    Q_EMIT currentFrameChanged(m_frame);
    if (m_simulateWhenReady) {
        m_simulateWhenReady = false;
        simulate();
    }
}

QString WalkController::dragSwingFoot(int frame, const Eigen::Vector2d& point, quint64 gesture, bool everyStep)
{
    if (!m_gait || frame < 0 || frame >= int(m_gait->frames.size()))
        return tr("no walk at frame %1").arg(frame);
    const Project& project = m_model->project();
    const WalkPlan plan(planInputs(project.robot, project.gait));
    const std::optional<SwingKeyframe> k = plan.keyframeThrough(m_gait->frames[size_t(frame)].time, point, everyStep);
    if (!k)
        return tr("frame %1 is in double support: both feet are down, there is no swing to shape").arg(frame);
    Project p = project;
    std::vector<SwingKeyframe>& keys = p.gait.keyframes;
    const int i = findKeyframe(keys, k->step, k->phase);
    if (i >= 0)
        keys[size_t(i)] = *k;
    else
        keys.push_back(*k);
    if (const FieldErrors e = p.gait.validateFor(p.robot); !e.empty())
        return formatErrors(e);
    if (i >= 0 && keys[size_t(i)] == project.gait.keyframes[size_t(i)])
        return QString();  // where it already is
    if (i >= 0)
        m_model->setKeyframe(i, *k, gesture);
    else
        m_model->addKeyframe(*k, gesture);
    return QString();
}

std::vector<std::pair<int, int>> WalkController::keyframeFrames() const
{
    std::vector<std::pair<int, int>> out;
    const Project& project = m_model->project();
    const std::vector<SwingKeyframe>& keys = project.gait.keyframes;
    if (keys.empty())
        return out;
    const WalkPlan plan(planInputs(project.robot, project.gait));
    const double rate = project.gait.rate;
    for (size_t i = 0; i < keys.size(); ++i)
        for (int step = 1; step <= project.gait.steps; ++step)
            if (keys[i].step == step || keys[i].step == SwingKeyframe::kEveryStep)
                out.push_back({int(std::lround(plan.timeAt(step, keys[i].phase) * rate)), int(i)});
    return out;
}

void WalkController::simulate()
{
    m_sim.reset();
    m_simError.clear();
    if (generating()) {  // the walk shown is about to be replaced: simulate the one being made, once it is there
        m_sims.cancel();
        m_simulateWhenReady = true;
        Q_EMIT simulationStarted();
        return;
    }
    QString why;
    if (!m_gait)
        why = m_gaitError.isEmpty() ? tr("not generated yet") : m_gaitError;
    else if (m_gait->cancelled)
        why = tr("the walk was cancelled before its end: generate it again");
    if (!why.isEmpty()) {
        m_simError = tr("No walk to simulate: %1").arg(why);
        Q_EMIT message(m_simError);
        Q_EMIT simulationFinished();
        return;
    }
    Revision from = m_model->revision();
    from.walk = m_gaitRev;  // the walk simulated is the one stored (current: nothing is being generated)
    m_sims.start(from, *m_gait);
    Q_EMIT simulationStarted();
}

void WalkController::cancelSimulation()
{
    if (m_simulateWhenReady) {
        m_simulateWhenReady = false;
        m_simError = tr("Physics run cancelled before it started: no verdict.");
        Q_EMIT simulationFinished();
    }
    m_sims.stop();  // it reports how far it got, and is shown as cancelled (onSimulated)
}

void WalkController::dropSimulation()
{
    const bool had = m_sim || simulating();
    m_sims.cancel();
    m_simulateWhenReady = false;
    m_sim.reset();
    if (!had)
        return;
    m_simError = tr("The walk changed since the physics run: no verdict for it. Try it in physics again "
                    "(Ctrl+Shift+P).");
    Q_EMIT simulationFinished();
}

void WalkController::onSimulated(const JobTicket& t, const SimOutcome& o)
{
    if (t.from.walk != m_model->revision().walk)
        return;  // a run of an older walk
    m_sim.reset();
    m_simError = o.error;
    if (o.result && o.result->cancelled) {
        m_simError = tr("Physics run cancelled after %1 of %2 frames: no verdict.")
                         .arg(o.result->frames.size())
                         .arg(m_gait ? m_gait->frames.size() : 0);
    } else if (o.result) {
        m_sim = o.result;
        m_simRev = t.from.walk;
    }
    if (!m_simError.isEmpty())
        Q_EMIT message(m_simError);
    Q_EMIT simulationFinished();
}

void WalkController::setCurrentFrame(int frame)
{
    const int n = m_gait ? int(m_gait->frames.size()) : 0;
    frame = std::clamp(frame, 0, std::max(0, n - 1));
    if (frame == m_frame)
        return;
    m_frame = frame;
    Q_EMIT currentFrameChanged(frame);
}

}  // namespace gs
