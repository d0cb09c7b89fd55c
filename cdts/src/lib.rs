//! Robots, kinematic chains, the cooperative dual-task space and its tasks (filled by the kinematics issue).
