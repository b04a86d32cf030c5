#pragma once
// The robot view: the planar robot, its joints' limits, the swarm thinking (every particle's pose as a ghost, the
// best strong, as the paper's Fig. 5), the targets as handles to drag, and in the gait designer the walk's paths,
// ZMP and support polygon. World in metres (y up); shown in mm and degrees. Data in through setters: the view owns
// no project and runs no solver.

#include "gait/gaitgenerator.h"
#include "kinematics/kinematicmodel.h"
#include "pso/swarm.h"

#include <QWidget>

#include <memory>
#include <optional>

namespace gs {

class RobotView : public QWidget {
    Q_OBJECT
public:
    enum class Handle { None, Target, Com };

    explicit RobotView(QWidget* parent = nullptr);

    void setModel(std::shared_ptr<const KinematicModel> model);
    std::shared_ptr<const KinematicModel> model() const { return m_model; }
    /// The pose drawn strong (dof radians); an empty vector draws no robot.
    void setPose(const Eigen::VectorXd& q);
    const Eigen::VectorXd& pose() const { return m_q; }
    /// The swarm to draw (its snapshot's model points); nothing clears it.
    void setSwarm(std::optional<SwarmSnapshot> snapshot);
    /// Poses kept by a trace (Fig. 6), drawn faint.
    void setTrace(std::vector<Eigen::VectorXd> poses);
    /// The handles: the target of the moved point and, when set, of the COM. A drag moves only what is set.
    void setTarget(std::optional<Eigen::Vector2d> target);
    void setComTarget(std::optional<Eigen::Vector2d> target);
    /// Which way the COM handle may move (the gait designer changes only its height).
    void setComVerticalOnly(bool on) { m_comVerticalOnly = on; }
    /// The walk drawn under the robot (paths, ZMP, support polygon at `frame`); nothing clears it.
    void setWalk(std::optional<Gait> gait, int frame);
    void setFrame(int frame);
    /// A second pose drawn ghosted over the first (the simulated robot beside the planned one); nothing clears it.
    void setGhost(std::optional<KinematicModel::Pose> pose);
    bool hasGhost() const { return m_ghost.has_value(); }

    void setShowLimits(bool on);
    void setShowWorkspace(bool on);
    void setShowSwarm(bool on);
    bool showLimits() const { return m_showLimits; }
    bool showWorkspace() const { return m_showWorkspace; }
    bool showSwarm() const { return m_showSwarm; }

    /// Scales and centres the view on the robot, the targets and the walk.
    void fit();
    QPointF toScreen(const Eigen::Vector2d& world) const;
    Eigen::Vector2d toWorld(const QPointF& screen) const;
    double pixelsPerMetre() const { return m_scale; }
    Handle dragging() const { return m_drag; }

    QSize sizeHint() const override { return {640, 480}; }

Q_SIGNALS:
    /// While a handle is dragged, at every move: where it is now (world, m).
    void handleMoved(gs::RobotView::Handle handle, const Eigen::Vector2d& world);
    /// At release: the whole drag, for one undo step.
    void handleReleased(gs::RobotView::Handle handle, const Eigen::Vector2d& from, const Eigen::Vector2d& to);
    /// The world point under the cursor (m), for a status bar.
    void cursorMoved(const Eigen::Vector2d& world);

protected:
    void paintEvent(QPaintEvent*) override;
    void mousePressEvent(QMouseEvent*) override;
    void mouseMoveEvent(QMouseEvent*) override;
    void mouseReleaseEvent(QMouseEvent*) override;
    void wheelEvent(QWheelEvent*) override;
    void keyPressEvent(QKeyEvent*) override;
    void keyReleaseEvent(QKeyEvent*) override;
    void resizeEvent(QResizeEvent*) override;
    bool event(QEvent*) override;

private:
    static constexpr double kHandleRadius = 9.0;  ///< px: drawn, and grabbed within 4 px more
    struct JointMark {
        QString name;
        Eigen::Vector2d centre;
        std::vector<Eigen::Vector2d> arc;  ///< unit directions of the moved segment over the joint's range
        Eigen::Vector2d now;               ///< its direction at the pose
        double angle = 0.0, minRad = 0.0, maxRad = 0.0;
    };
    void recomputePose();
    void recomputeWorkspace();
    Handle handleAt(const QPointF& p) const;
    std::optional<Eigen::Vector2d> handlePosition(Handle h) const;
    std::vector<std::vector<int>> skeleton() const;
    void drawGrid(QPainter& p) const;
    void drawWalk(QPainter& p) const;
    void drawSwarm(QPainter& p) const;
    void drawRobot(QPainter& p, const KinematicModel::Pose& pose, const QColor& a, const QColor& b, double width) const;
    void drawJoints(QPainter& p) const;
    void drawHandles(QPainter& p) const;
    void drawScale(QPainter& p) const;

    std::shared_ptr<const KinematicModel> m_model;
    Eigen::VectorXd m_q;
    std::optional<KinematicModel::Pose> m_pose;
    std::vector<JointMark> m_joints;
    std::optional<SwarmSnapshot> m_swarm;
    std::vector<KinematicModel::Pose> m_trace;
    std::optional<KinematicModel::Pose> m_ghost;
    std::vector<Eigen::Vector2d> m_workspace;
    std::optional<Eigen::Vector2d> m_target, m_com;
    bool m_comVerticalOnly = false;
    std::optional<Gait> m_walk;
    int m_frame = 0;
    bool m_showLimits = true, m_showWorkspace = false, m_showSwarm = true;
    bool m_fitted = false;

    double m_scale = 2000.0;         ///< pixels per metre
    Eigen::Vector2d m_origin{0, 0};  ///< the world point at the widget's centre
    Handle m_drag = Handle::None;
    Eigen::Vector2d m_dragFrom{0, 0}, m_dragAt{0, 0};
    bool m_panning = false, m_space = false;
    QPointF m_panFrom;
    Eigen::Vector2d m_cursor{0, 0};
};

}  // namespace gs
