<!-- TrajLab's simulated SCARA (MJCF for MuJoCo 2.2).

     This file is a template: it is compiled into trajlab_sim (core/sim/CMakeLists.txt embeds it;
     rebuild after an edit) and core/sim/scara_mjcf.cpp fills every placeholder in double braces
     from the scenario's robot (l1, l2, joint limits), robot.dynamics and servo.timestep (so the
     template itself is not loadable MJCF). Everything else - shapes,
     heights, colours, lights, the offscreen buffer - is hand-editable here. Keep the names the
     code looks up: joints joint1/joint2, bodies link1/link2, site tool, motors motor1/motor2.

     Structure: a fixed column (base) on the table; link 1 turns about the column's vertical axis
     (joint1); link 2 sits on top of link 1 at the elbow and turns about a vertical axis there
     (joint2); a quill hangs from link 2's end down to the tool tip (site "tool"). Each link's mass
     is an explicit inertial at mid-link; link 2's inertial includes the payload as a point mass at
     the tool. Geoms are visual only: no contacts (contype/conaffinity 0), which keeps mj_step at
     about 2.5x the speed of a model with contacts. Hinges have MuJoCo's damping (viscous
     friction), frictionloss (Coulomb friction) and armature (rotor inertia x gear ratio^2). The
     motors are torque actuators, ctrlrange the joint torque limits. Gravity acts along -z, so it
     loads no hinge. -->
<mujoco model="trajlab-scara">
  <compiler angle="radian" inertiafromgeom="false"/>
  <option timestep="{{timestep}}" integrator="Euler"/>

  <visual>
    <global offwidth="1920" offheight="1200" azimuth="135" elevation="-30"/>
    <quality shadowsize="2048"/>
    <map znear="0.01"/>
  </visual>

  <default>
    <geom contype="0" conaffinity="0"/>
    <joint type="hinge" axis="0 0 1" limited="true"/>
    <motor ctrllimited="true" gear="1"/>
  </default>

  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.82 0.84 0.86" rgb2="0.74 0.76 0.78"
             width="512" height="512"/>
    <material name="table" texture="grid" texrepeat="10 10" reflectance="0.05"/>
    <material name="base" rgba="0.30 0.32 0.36 1"/>
    <material name="link1" rgba="0.90 0.55 0.15 1"/>
    <material name="link2" rgba="0.95 0.70 0.25 1"/>
    <material name="joint" rgba="0.20 0.22 0.25 1"/>
    <material name="quill" rgba="0.75 0.77 0.80 1"/>
    <material name="tip" rgba="0.85 0.10 0.10 1"/>
  </asset>

  <worldbody>
    <light name="sun" pos="0 0 3" dir="0 0 -1" directional="true" diffuse="0.7 0.7 0.7"/>
    <light name="fill" pos="1 -1 2" dir="-1 1 -2" diffuse="0.3 0.3 0.3"/>
    <geom name="table" type="plane" size="1.5 1.5 0.05" material="table"/>
    <geom name="column" type="cylinder" pos="0 0 0.15" size="0.075 0.15" material="base"/>
    <geom name="foot" type="cylinder" pos="0 0 0.01" size="0.12 0.01" material="base"/>

    <body name="link1" pos="0 0 0.325">
      <joint name="joint1" range="{{q1_lo}} {{q1_hi}}" damping="{{damping1}}"
             frictionloss="{{friction1}}" armature="{{armature1}}"/>
      <inertial pos="{{com1}} 0 0" mass="{{mass1}}" diaginertia="{{ixx1}} {{izz1}} {{izz1}}"/>
      <geom name="link1" type="box" pos="{{half_l1}} 0 0" size="{{half_l1}} 0.04 0.025"
            material="link1"/>
      <geom name="shoulder" type="cylinder" size="0.055 0.03" material="joint"/>

      <body name="link2" pos="{{l1}} 0 0.05">
        <joint name="joint2" range="{{q2_lo}} {{q2_hi}}" damping="{{damping2}}"
               frictionloss="{{friction2}}" armature="{{armature2}}"/>
        <inertial pos="{{com2}} 0 0" mass="{{mass2}}" diaginertia="{{ixx2}} {{izz2}} {{izz2}}"/>
        <geom name="link2" type="box" pos="{{half_l2}} 0 0" size="{{half_l2}} 0.03 0.02"
              material="link2"/>
        <geom name="elbow" type="cylinder" size="0.045 0.03" material="joint"/>
        <geom name="quill_head" type="cylinder" pos="{{l2}} 0 0.03" size="0.03 0.04"
              material="joint"/>
        <geom name="quill" type="cylinder" pos="{{l2}} 0 -0.15" size="0.012 0.2" material="quill"/>
        <geom name="tip" type="sphere" pos="{{l2}} 0 -0.355" size="0.012" material="tip"/>
        <site name="tool" pos="{{l2}} 0 -0.355" size="0.006"/>
      </body>
    </body>
  </worldbody>

  <actuator>
    <motor name="motor1" joint="joint1" ctrlrange="-{{torque1}} {{torque1}}"/>
    <motor name="motor2" joint="joint2" ctrlrange="-{{torque2}} {{torque2}}"/>
  </actuator>
</mujoco>
