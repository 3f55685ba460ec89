#pragma once
// The physical robot and its joint servo as plain values: what `robot.dynamics` and `servo` in a
// scenario file set, and what the MuJoCo model and the servo simulation are built from. Header
// only and MuJoCo-free, so that the scenario (trajlab_core) can hold it.
//
// The defaults describe a small SCARA of l1 = 0.294 m, l2 = 0.362 m (the paper's): links of
// aluminium about 8 cm (link 1) and 6 cm (link 2) wide, a 1 kg quill and gripper at the tool,
// a 200 W motor on a 1:80 harmonic drive at joint 1 and a 100 W motor on a 1:50 drive at joint 2.
// Index 0 is joint/link 1, index 1 joint/link 2.

#include <array>

namespace trajlab {

using JointPair = std::array<double, 2>;  // one value per joint (θ1, θ2) or link (1, 2)

struct RobotDynamics {
  // Link masses [kg]; each link's centre of mass lies at mid-link (between its joint and the next
  // joint, or the tool).
  JointPair linkMass{4.0, 2.5};
  // Moment of inertia of each link about the vertical axis through its centre of mass [kg·m²]
  // (a uniform bar m (l² + w²) / 12 with the widths above: 4 (0.294² + 0.08²) / 12 ≈ 0.031,
  // 2.5 (0.362² + 0.06²) / 12 ≈ 0.028).
  JointPair linkInertia{0.031, 0.028};
  // Point mass at the tool tip: quill, gripper and load [kg].
  double payload = 1.0;
  // Viscous joint friction [N·m·s/rad], at the joint.
  JointPair damping{0.5, 0.2};
  // Coulomb joint friction [N·m], at the joint (MuJoCo's frictionloss).
  JointPair friction{1.0, 0.5};
  // Motor rotor inertia [kg·m²], at the motor shaft.
  JointPair rotorInertia{3.4e-5, 1.4e-5};
  // Gear ratio: motor turns per joint turn (≥ 1 for a reducer).
  JointPair gearRatio{80.0, 50.0};
  // Largest torque the drive gives at the joint [N·m] (motor peak torque × gear ratio ×
  // efficiency).
  JointPair torqueLimit{150.0, 60.0};

  // The rotor inertia seen at joint j: rotor inertia × gear ratio² [kg·m²] (MuJoCo's armature).
  double armature(int j) const { return rotorInertia[j] * gearRatio[j] * gearRatio[j]; }

  bool operator==(const RobotDynamics&) const = default;
};

struct ServoSettings {
  // Position gain [N·m/rad] and velocity gain [N·m·s/rad] per joint: about a 60 rad/s, critically
  // damped loop on the default robot's joint inertias (0.88 and 0.28 kg·m² with the arm at 90°).
  JointPair kp{3000.0, 1000.0};
  JointPair kd{100.0, 30.0};
  // Velocity feed-forward: the velocity gain acts on (q̇_commanded − q̇) instead of −q̇.
  bool velocityFeedForward = true;
  // Acceleration feed-forward: adds M(q)·q̈_commanded + c(q, q̇) (the model's own joint-space
  // inertia and Coriolis/centrifugal terms), the computed-torque feed-forward.
  bool accelerationFeedForward = false;
  // Encoder pulses per joint radian: set-point and measured position are whole pulses (0 = no
  // quantisation).
  double pulsesPerRad = 0.0;
  // MuJoCo's integration timestep [s]; the simulation rounds it so that each servo period is a
  // whole number of steps.
  double timestep = 0.0005;

  bool operator==(const ServoSettings&) const = default;
};

}  // namespace trajlab
