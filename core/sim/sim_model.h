#pragma once
// The MuJoCo model of a scenario's SCARA with its own simulation state: RAII owner of one mjModel
// and one mjData. Movable, not copyable; clone() gives an independent copy (its own mjModel and
// mjData), so that each view or simulation can keep one.

#include <array>
#include <string>

#include "common/vec2.h"

// MuJoCo's types, declared as <mujoco/mujoco.h> does (include it to use them).
typedef struct mjModel_ mjModel;
typedef struct mjData_ mjData;

namespace trajlab {

struct Scenario;

class SimModel {
 public:
  // Builds scaraMjcf(scenario) (loaded from memory: no file is written). Throws Error for a bad
  // setting, or "MuJoCo could not load the SCARA model: …" with MuJoCo's reason.
  explicit SimModel(const Scenario& scenario);
  // Any MJCF text with the names of resources/models/scara.xml (joint1, joint2, link1, link2,
  // tool, motor1, motor2). Throws Error with MuJoCo's reason, or naming what is missing.
  static SimModel fromMjcf(const std::string& mjcf);

  SimModel(SimModel&& other) noexcept;
  SimModel& operator=(SimModel&& other) noexcept;
  SimModel(const SimModel&) = delete;
  SimModel& operator=(const SimModel&) = delete;
  ~SimModel();

  // An independent copy: its own mjModel and mjData, the state copied.
  SimModel clone() const;

  mjModel* model() { return model_; }
  const mjModel* model() const { return model_; }
  mjData* data() { return data_; }
  const mjData* data() const { return data_; }

  // Where joint j (0: θ1, 1: θ2) is: its address in qpos, its dof in qvel/qacc/qfrc_*, and the
  // actuator (index into ctrl) of its motor.
  int qposAddress(int joint) const { return qposAddress_[joint]; }
  int dofAddress(int joint) const { return dofAddress_[joint]; }
  int actuator(int joint) const { return actuator_[joint]; }
  // The tool tip's site and the links' bodies (0: link 1, 1: link 2).
  int toolSite() const { return toolSite_; }
  int linkBody(int link) const { return linkBody_[link]; }

  // Kinematic playback: writes the joint angles [rad], zero velocities, and runs mj_forward, so
  // that every position (bodies, sites, the tool) is that of pose q.
  void setPose(const Joints& q);
  // The joint angles and velocities now [rad], [rad/s].
  Joints q() const;
  Joints dq() const;
  // The tool tip in the base frame now: (x, y) [m] (its height is the model's, fixed).
  Vec2 toolPoint() const;

 private:
  SimModel(mjModel* model, mjData* data);  // takes ownership; looks the names up
  void release();

  mjModel* model_ = nullptr;
  mjData* data_ = nullptr;
  std::array<int, 2> qposAddress_{};
  std::array<int, 2> dofAddress_{};
  std::array<int, 2> actuator_{};
  std::array<int, 2> linkBody_{};
  int toolSite_ = -1;
};

}  // namespace trajlab
