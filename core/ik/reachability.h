#pragma once
// What a model's geometry proves about where its points can go inside given joint bounds: enough to call a point
// goal unreachable, with the distance no pose can close, without searching for it.
//
// Every model point gets, where one can be proven, a ring (annulus) around a fixed centre that holds it in every
// pose inside the bounds:
// - a chain's points, around its base: links composed two at a time exactly (the relative joint between them sets
//   the pair's shortest and longest span), longer stretches by the triangle inequality;
// - the biped's, around its stance ankle: the stance foot's points are fixed, the stance knee at the shank's
//   length, the hip on the shank-thigh pair's ring, everything above or beyond it by the triangle inequality; the
//   COM gets no ring (nothing is proven about it).
// A chain's first two joints' points are also solved exactly, the first joint's limits included: the shortest
// distance from a target to the set that point can reach, and the pose at it.
//
// Proofs are conservative: a gap counts only when it exceeds the tolerance by a margin (1e-12 of the length scale)
// that covers rounding; joint values within 1e-9 rad of a limit count as inside. Never "unreachable" by accident.

#include "ik/ikproblem.h"

#include <Eigen/Core>
#include <QString>

#include <vector>

namespace gs {

class BipedModel;
class ChainModel;

class Reachability {
public:
    /// Rings for every point of `model` inside [lower, upper] (radians, dof() values each). Allocates.
    Reachability(const KinematicModel& model, const Eigen::VectorXd& lower, const Eigen::VectorXd& upper);

    enum class Kind {
        None,    ///< nothing proven
        Beyond,  ///< the target lies beyond the ring's outer radius
        Inside,  ///< the target lies inside the ring's inner radius (the dead zone the limits leave)
        Exact,   ///< the exact solution: no pose inside the limits comes closer (e.g. the first joint's range)
    };
    struct Verdict {
        bool proven = false;       ///< some point goal is farther than the tolerance from every pose
        int goalPoint = -1;        ///< the point goal with the largest gap
        Kind kind = Kind::None;    ///< of that goal
        double gap = 0.0;          ///< m: its distance no pose inside the bounds can close
        double distance = 0.0;     ///< m: from the ring's centre to its target (Beyond, Inside)
        double radius = 0.0;       ///< m: the ring's outer (Beyond) or inner (Inside) radius
        double costBound = 0.0;    ///< no pose's targets' cost is lower: sum of point weight * gap^2 over the goals
        bool optimalPose = false;  ///< exact(): `pose` was written and attains costBound (one point goal, no angle)
    };
    /// The rings alone, for the problem's goal and tolerance: no trigonometry, a square root per point goal.
    Verdict quick(const IkProblem& problem) const;
    /// As tight as this class can prove: the rings, and the exact solution for a chain's first two joints' points.
    /// For a goal of one point and no angle, writes the closest pose into `pose` (dof values) when it knows it.
    /// Allocates nothing.
    Verdict exact(const IkProblem& problem, Eigen::Ref<Eigen::VectorXd> pose) const;
    /// Whether exact() can prove more than quick() for this problem's goal.
    bool hasExact(const IkProblem& problem) const;
    /// One sentence naming the point, its target's distance and what cannot be closed.
    QString explain(const IkProblem& problem, const Verdict& v) const;

private:
    struct Ring {
        bool known = false;
        Eigen::Vector2d centre = Eigen::Vector2d::Zero();
        double inner = 0.0, outer = 0.0;  ///< m
        const char* centreName = "";
    };
    /// The exact shortest distance from `target` to what chain point `row` (2: after one link, 3: after two) can
    /// reach, with the joint values at it (q0, q1).
    double exactChain(int row, const Eigen::Vector2d& target, double& q0, double& q1) const;
    bool straightPose(int row, const Eigen::Vector2d& target, Eigen::Ref<Eigen::VectorXd> pose) const;
    void chainRings(const ChainModel& chain);
    void bipedRings(const BipedModel& biped);
    Verdict judge(const IkProblem& problem, bool exactToo, Eigen::Ref<Eigen::VectorXd>* pose) const;

    std::vector<Ring> m_rings;  ///< per model point row
    Eigen::VectorXd m_lo, m_hi;
    double m_scale = 1.0;  ///< m: the model's length scale
    // A chain's data for the exact cases.
    bool m_chain = false;
    Eigen::Vector2d m_base = Eigen::Vector2d::Zero();
    std::vector<double> m_lengths;
    std::vector<double> m_straightReach;  ///< per row: the reach of the straight pose when the limits allow it, or -1
};

}  // namespace gs
