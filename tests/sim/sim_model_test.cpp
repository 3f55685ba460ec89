// The MuJoCo model of the SCARA: built from the scenario, its tool where the kinematics says,
// independent clones, and MuJoCo's errors as trajlab::Error.

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "common/limits.h"
#include "robot/scara.h"
#include "scenario/sim_checks.h"
#include "sim/mujoco_handlers.h"
#include "sim/scara_mjcf.h"
#include "sim/sim_model.h"
#include "support/error_of.h"
#include "scenario/scenario.h"

namespace trajlab {
namespace {

TEST(SimModel, ToolSiteFollowsTheKinematicsOfTheScenario) {
  Scenario s = paperExample();
  s.robot.l1 = 0.25;
  s.robot.l2 = 0.4;
  SimModel sim(s);
  const Scara robot(s.robot.params());
  for (const Joints& q : {Joints(0, 0), Joints(0.3, 1.2), Joints(-2.5, -0.7), Joints(7.0, 3.0)}) {
    sim.setPose(q);
    EXPECT_NEAR((sim.toolPoint() - robot.forward(q)).norm(), 0, 1e-12) << q.transpose();
    EXPECT_EQ(sim.q(), q);
  }
}

TEST(SimModel, CarriesTheDynamicsOfTheScenario) {
  const Scenario s = paperExample();
  const SimModel sim(s);
  const mjModel* m = sim.model();
  const RobotDynamics& d = s.robot.dynamics;
  EXPECT_EQ(m->nu, 2);
  EXPECT_EQ(m->opt.timestep, s.servo.timestep);
  EXPECT_DOUBLE_EQ(m->body_mass[sim.linkBody(0)], d.linkMass[0]);
  EXPECT_DOUBLE_EQ(m->body_mass[sim.linkBody(1)], d.linkMass[1] + d.payload);
  EXPECT_DOUBLE_EQ(m->dof_armature[sim.dofAddress(0)], 3.4e-5 * 80 * 80);
  EXPECT_DOUBLE_EQ(m->dof_damping[sim.dofAddress(1)], d.damping[1]);
  EXPECT_DOUBLE_EQ(m->dof_frictionloss[sim.dofAddress(0)], d.friction[0]);
  EXPECT_DOUBLE_EQ(m->actuator_ctrlrange[2 * sim.actuator(1) + 1], d.torqueLimit[1]);
  // No contacts anywhere.
  for (int g = 0; g < m->ngeom; ++g) {
    EXPECT_EQ(m->geom_contype[g], 0);
    EXPECT_EQ(m->geom_conaffinity[g], 0);
  }
  EXPECT_GE(m->vis.global.offwidth, 1920);
  EXPECT_GE(m->vis.global.offheight, 1200);
}

TEST(SimModel, CloneHasItsOwnState) {
  SimModel a(paperExample());
  a.setPose({0.1, 0.2});
  SimModel b = a.clone();
  EXPECT_EQ(b.q(), Joints(0.1, 0.2));
  b.setPose({1.0, 1.5});
  EXPECT_EQ(a.q(), Joints(0.1, 0.2));
  EXPECT_NE(a.model(), b.model());
  SimModel moved = std::move(b);
  EXPECT_EQ(moved.q(), Joints(1.0, 1.5));
}

TEST(SimModel, BadMjcfIsAnErrorWithMujocosReason) {
  const std::string message = errorOf([] { SimModel::fromMjcf("<mujoco><worldbody>"); });
  EXPECT_EQ(message.rfind("MuJoCo could not load the SCARA model: ", 0), 0u) << message;
}

TEST(SimModel, ModelWithoutTheScaraNamesIsRefused) {
  EXPECT_EQ(errorOf([] { SimModel::fromMjcf("<mujoco/>"); }),
            "the SCARA model has no joint named 'joint1'");
}

TEST(SimModel, MujocoErrorBecomesAnErrorInsteadOfExiting) {
  installMujocoHandlers();
  EXPECT_EQ(errorOf([] { mju_error("something broke"); }), "MuJoCo: something broke");
}

TEST(SimModel, ModelTheEngineCannotRunIsAnError) {
  // Its stack is too small for one mj_forward: the compiler's own trial run says so at load...
  std::string mjcf = scaraMjcf(paperExample());
  mjcf.insert(mjcf.find("<visual>"), "<size nstack=\"10\"/>\n");
  EXPECT_EQ(errorOf([&] { SimModel::fromMjcf(mjcf); }),
            "MuJoCo could not load the SCARA model: engine error: Stack overflow");
  // ...and a model shrunk after loading makes the engine call mju_error, which throws through it.
  const SimModel sim(paperExample());
  mjModel* m = mj_copyModel(nullptr, sim.model());
  m->nstack = 10;
  mjData* d = mj_makeData(m);
  const std::string message = errorOf([&] { mj_forward(m, d); });
  mj_deleteData(d);
  mj_deleteModel(m);
  EXPECT_EQ(message, "MuJoCo: Stack overflow");
}

// MuJoCo refuses a moving body lighter than mjMINVAL (1e-15) with its raw message and an MJCF
// line; the scenario checks refuse such masses and inertias first, with a margin.
TEST(SimModel, MassesAndInertiasBelowMujocosMinimumAreTheScenarioChecksToRefuse) {
  Scenario s = paperExample();
  s.robot.dynamics.linkMass = {limits::kMinLinkMass, limits::kMinLinkMass};
  s.robot.dynamics.linkInertia = {limits::kMinLinkInertia, limits::kMinLinkInertia};
  s.robot.dynamics.payload = 0;
  EXPECT_TRUE(dynamicsProblems(s.robot.dynamics).empty());
  const SimModel atTheMinimum(s);  // MuJoCo takes it
  std::string mjcf = scaraMjcf(s);
  const std::string mass = "mass=\"1.0000000000000001e-09\"";
  ASSERT_NE(mjcf.find(mass), std::string::npos);
  mjcf.replace(mjcf.find(mass), mass.size(), "mass=\"1e-16\"");
  const std::string message = errorOf([&] { SimModel::fromMjcf(mjcf); });
  EXPECT_NE(message.find("mass and inertia of moving bodies must be larger than mjMINVAL"),
            std::string::npos)
      << message;
  s.robot.dynamics.linkMass[0] = 1e-16;
  EXPECT_EQ(dynamicsProblems(s.robot.dynamics),
            std::vector<std::string>{
                "robot.dynamics.link_mass[0] = 1e-16 must be at least 1e-09 [kg]"});
}

TEST(SimModel, MujocoWarningsAreKept) {
  installMujocoHandlers();
  takeMujocoWarnings();
  mju_warning("look out");
  EXPECT_EQ(takeMujocoWarnings(), std::vector<std::string>{"MuJoCo: look out"});
  EXPECT_TRUE(takeMujocoWarnings().empty());
}

TEST(SimModel, MjcfIsFilledCompletely) {
  const std::string mjcf = scaraMjcf(paperExample());
  EXPECT_EQ(mjcf.find("{{"), std::string::npos);
  EXPECT_NE(mjcf.find("<site name=\"tool\""), std::string::npos);
}

}  // namespace
}  // namespace trajlab
