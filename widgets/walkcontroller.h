#pragma once
// The open project's walk and its physics check: the walk is generated off the UI thread (core/jobs/gaitjobs) after
// every change of its inputs, in both modes (the plots and the timeline show it), and "Try in physics" runs it on the
// simulated robot (core/jobs/simjobs). It observes the project model; every request carries the walk revision it was
// made from and a result is accepted only for the current walk: a walk or a physics run of an older robot or older
// parameters is never stored, never shown.

#include "gait/gaitgenerator.h"
#include "jobs/gaitjobs.h"
#include "jobs/simjobs.h"
#include "projectmodel.h"

#include <QObject>

#include <optional>

namespace gs {

class WalkController : public QObject {
    Q_OBJECT
public:
    explicit WalkController(ProjectModel* model, QObject* parent = nullptr);

    ProjectModel* projectModel() const { return m_model; }

    // ---- the walk ----
    const std::optional<Gait>& gait() const { return m_gait; }
    QString gaitError() const { return m_gaitError; }
    /// Whether the walk of the current revision is still being generated.
    bool generating() const { return m_gaits.pending(); }
    void regenerate();
    /// The status bar's Cancel: stops the walk and keeps the frames solved so far (marked cancelled).
    void cancelGait() { m_gaits.stop(); }
    /// The Cancel action (Esc): stops the walk (its frames so far kept, marked cancelled) and the physics run.
    void cancel();
    int currentFrame() const { return m_frame; }
    void setCurrentFrame(int frame);
    /// The current walk as CSV or JSON by the suffix: the same bytes as `gaitswarm-cli gait` (time fields aside).
    QString exportGait(const QString& path) const;

    /// A drag of the swing foot at `frame` to `point` (m): the keyframe that takes the walk through it there, for
    /// the frame's step (or every step), replacing one already at that phase. A KeyframeEdit; the moves of one
    /// `gesture` (a drag) merge into one step. Empty when done, else the core's reason (the walk stays as it was).
    QString dragSwingFoot(int frame, const Eigen::Vector2d& point, quint64 gesture, bool everyStep = false);
    /// A drag of the COM handle to height `height` (m): gait.com_height, the moves of one `gesture` one step. Empty
    /// when done, else why not (the walk stays as it was).
    QString dragComHeight(double height, quint64 gesture);
    /// The frames the keyframes fall on (each step a keyframe shapes), and the keyframe index of each.
    std::vector<std::pair<int, int>> keyframeFrames() const;

    // ---- the physics check ----
    /// "Try in physics": the current walk on the simulated robot (core/sim), off the UI thread.
    /// When the walk is still being generated, the run starts as soon as it is there.
    void simulate();
    /// Stops the physics run in progress: it is shown as cancelled (simulationError()), never as a result.
    void cancelSimulation();
    bool simulating() const { return m_sims.pending() || m_simulateWhenReady; }
    /// The last finished simulation of the current walk (none after the walk changed, none for a cancelled run).
    const std::optional<SimResult>& simulation() const { return m_sim; }
    /// Why there is no simulation: a bad walk, a cancelled or superseded run (empty when none was asked for).
    QString simulationError() const { return m_simError; }

    /// The walk revisions the stored results were computed from (0: none stored).
    quint64 gaitRevision() const { return m_gait ? m_gaitRev : 0; }
    quint64 simulationRevision() const { return m_sim ? m_simRev : 0; }
    /// The lanes, for tests (to hold a job in flight: JobLane::setResultGate).
    GaitJobs& gaitJobs() { return m_gaits; }
    SimJobs& simJobs() { return m_sims; }

Q_SIGNALS:
    void gaitStarted();
    void gaitProgress(int framesDone, int framesTotal);
    void gaitFinished();
    void currentFrameChanged(int frame);
    void simulationStarted();
    void simulationProgress(int framesDone, int framesTotal);
    void simulationFinished();
    void message(const QString& text);

private:
    void onProjectChanged(const ProjectChange& change);
    /// The walk changed: the physics run in flight is discarded and the last one dropped, saying why.
    void dropSimulation();
    void onGait(const JobTicket& t, const GaitOutcome& o);
    void onSimulated(const JobTicket& t, const SimOutcome& o);

    ProjectModel* m_model;
    GaitJobs m_gaits;
    std::optional<Gait> m_gait;
    quint64 m_gaitRev = 0, m_simRev = 0;
    QString m_gaitError;
    int m_frame = 0;

    SimJobs m_sims;
    std::optional<SimResult> m_sim;
    QString m_simError;
    bool m_simulateWhenReady = false;
};

}  // namespace gs
