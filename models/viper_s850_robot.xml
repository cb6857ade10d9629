<!--
  Adept Viper s850 6-DoF arm with a linear (pneumatic-style) parallel-jaw gripper: geometry,
  masses, inertias, joint torque motors and finger force actuators. MuJoCo 2.2.2 MJCF.
  This file holds no keyframe so that scenes can include it (MuJoCo checks a keyframe's qpos
  against the whole model): models/viper_s850.xml is the robot alone with its keyframes,
  models/scene_tabletop.xml the table-top scene.

  Kinematics: standard DH of docs/design.md section 5 (maker's data, the conventions of ViSP's
  vpViper850), T_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i):
      i   theta_i    d_i     a_i     alpha_i
      1   q1         0.335   0.075   -pi/2
      2   q2         0       0.365    0
      3   q3 - pi    0       0.090   -pi/2
      4   q4         0.405   0       +pi/2
      5   q5         0       0       -pi/2
      6   q6 - pi    0.080   0        0        (flange 0.080 m past the wrist centre)
  Body linkI is DH frame I-1; its hinge qI turns about the body z axis at the body origin, and
  the MuJoCo joint zero is qI = 0 of this table. The fixed pose of body I+1 in body I is
  Rz(offset_I) Tz(d_I) Tx(a_I) Rx(alpha_I), with offset_3 = offset_6 = -pi (no joint ref).
  Body/site `flange` is DH frame 6; at q = 0 it is at (0.35, 0, 0.82) with identity orientation.
  Site `tcp` (gripper frame g): 0.14 m past the flange, z = approach, y = finger closing direction.

  Units: metres, radians, kilograms, seconds. Base frame = world frame; table top z = 0.
  Collisions: robot geoms (class viper_link) have contype 1, conaffinity 0, so the arm never
  collides with itself but does touch anything with conaffinity bit 0 set (table, objects).
  Finger geoms (class viper_finger) have contype 3, conaffinity 2: they touch objects and each
  other, never the arm.
-->
<mujoco model="viper_s850_robot">
  <compiler angle="radian"/>

  <visual>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.6 0.6 0.6" specular="0.1 0.1 0.1"/>
  </visual>

  <asset>
    <material name="viper_grey" rgba="0.72 0.73 0.75 1" specular="0.4" shininess="0.4"/>
    <material name="viper_light" rgba="0.86 0.87 0.88 1" specular="0.4" shininess="0.4"/>
    <material name="viper_dark" rgba="0.22 0.23 0.25 1" specular="0.3" shininess="0.3"/>
    <material name="viper_pad" rgba="0.08 0.08 0.08 1" specular="0.1" shininess="0.1"/>
  </asset>

  <default>
    <default class="viper_link">
      <joint type="hinge" axis="0 0 1" pos="0 0 0" limited="true" damping="5" armature="0.5"/>
      <geom contype="1" conaffinity="0" condim="3" material="viper_grey"/>
      <site group="3" rgba="1 0.2 0.2 0.6" size="0.008"/>
      <default class="viper_wrist">
        <joint damping="1" armature="0.1"/>
      </default>
      <default class="viper_gripper">
        <geom material="viper_dark"/>
      </default>
      <default class="viper_finger">
        <geom type="box" contype="3" conaffinity="2" condim="4" friction="1.0 0.02 0.0001"
              solref="0.01 1" solimp="0.95 0.99 0.001" material="viper_dark"/>
      </default>
    </default>
  </default>

  <worldbody>
    <!-- Fixed base (DH frame 0) on the table top. -->
    <body name="base" pos="0 0 0" quat="1 0 0 0" childclass="viper_link">
      <inertial pos="0 0 0.09" mass="8" diaginertia="0.045 0.045 0.04"/>
      <geom name="base_plate" type="box" pos="0 0 0.008" size="0.12 0.12 0.008" material="viper_light"/>
      <geom name="base_pedestal" type="cylinder" pos="0 0 0.105" size="0.09 0.095"/>

      <!-- Link 1: turret, body frame = DH frame 0. -->
      <body name="link1" pos="0 0 0" quat="1 0 0 0">
        <joint name="q1" range="-2.9670597283903604 2.9670597283903604"/>
        <inertial pos="0.03 0 0.27" mass="6" diaginertia="0.035 0.04 0.025"/>
        <geom name="link1_column" type="cylinder" pos="0 0 0.25" size="0.085 0.05"/>
        <geom name="link1_neck" type="capsule" fromto="0 0 0.26 0.075 0 0.335" size="0.07"/>
        <geom name="link1_shoulder" type="cylinder" fromto="0.075 -0.085 0.335 0.075 0.085 0.335" size="0.075"/>

        <!-- Link 2: upper arm, body frame = DH frame 1 (x along the upper arm, z = q2 axis). -->
        <body name="link2" pos="0.075 0 0.335" quat="0.7071067811865476 -0.7071067811865476 0 0">
          <joint name="q2" range="-3.3161255787892263 0.7853981633974483"/>
          <inertial pos="0.17 0 0" mass="6" diaginertia="0.012 0.085 0.085"/>
          <geom name="link2_shoulder_hub" type="cylinder" pos="0 0 0" size="0.07 0.07"/>
          <geom name="link2_upper_arm" type="capsule" fromto="0.04 0 0 0.33 0 0" size="0.055"/>
          <geom name="link2_elbow_hub" type="cylinder" pos="0.365 0 0" size="0.06 0.065"/>

          <!-- Link 3: elbow, body frame = DH frame 2 (z = q3 axis); forearm along -y. -->
          <body name="link3" pos="0.365 0 0" quat="1 0 0 0">
            <joint name="q3" range="-0.5061454830783556 4.468042885105484"/>
            <inertial pos="-0.07 -0.05 0" mass="4" diaginertia="0.024 0.007 0.024"/>
            <geom name="link3_elbow_hub" type="cylinder" pos="0 0 0" size="0.055 0.06"/>
            <geom name="link3_elbow_arm" type="capsule" fromto="0 0 0 -0.09 0 0" size="0.055"/>
            <geom name="link3_forearm" type="capsule" fromto="-0.09 0.03 0 -0.09 -0.16 0" size="0.055"/>

            <!-- Link 4: forearm roll, body frame = DH frame 3 (z along the forearm). -->
            <body name="link4" pos="-0.09 0 0" quat="0 0 0.7071067811865476 -0.7071067811865476">
              <joint name="q4" class="viper_wrist" range="-3.3161255787892263 3.3161255787892263"/>
              <inertial pos="0 0 0.28" mass="2" diaginertia="0.0115 0.0115 0.0025"/>
              <geom name="link4_forearm" type="capsule" fromto="0 0 0.17 0 0 0.33" size="0.045"/>
              <geom name="link4_fork" type="box" pos="0 0 0.345" size="0.035 0.06 0.012"/>
              <geom name="link4_fork_left" type="box" pos="0 0.05 0.39" size="0.035 0.01 0.045"/>
              <geom name="link4_fork_right" type="box" pos="0 -0.05 0.39" size="0.035 0.01 0.045"/>

              <!-- Link 5: wrist pitch, body frame = DH frame 4 (wrist centre, z = q5 axis). -->
              <body name="link5" pos="0 0 0.405" quat="0.7071067811865476 0.7071067811865476 0 0">
                <joint name="q5" class="viper_wrist" range="-2.0943951023931953 2.0943951023931953"/>
                <inertial pos="0 0.01 0" mass="1.2" diaginertia="0.0009 0.0008 0.0009"/>
                <geom name="link5_hub" type="cylinder" pos="0 0 0" size="0.038 0.038"/>
                <geom name="link5_nose" type="capsule" fromto="0 0 0 0 0.045 0" size="0.034"/>

                <!-- Link 6: tool roll, body frame = DH frame 5 (z toward the flange). -->
                <body name="link6" pos="0 0 0" quat="0.7071067811865476 -0.7071067811865476 0 0">
                  <joint name="q6" class="viper_wrist" range="-6.283185307179586 6.283185307179586"/>
                  <inertial pos="0 0 0.07" mass="0.3" diaginertia="0.0001 0.0001 0.00016"/>
                  <geom name="link6_flange_disk" type="cylinder" pos="0 0 0.07" size="0.032 0.01"/>

                  <!-- Flange = DH frame 6 = Rz(-pi) Tz(0.080) in link6. Gripper attached here. -->
                  <body name="flange" pos="0 0 0.08" quat="0 0 0 -1">
                    <inertial pos="0 0 0.04" mass="0.8" diaginertia="0.0009 0.0005 0.0009"/>
                    <site name="flange" pos="0 0 0" quat="1 0 0 0"/>
                    <site name="tcp" pos="0 0 0.14" quat="1 0 0 0"/>
                    <geom name="gripper_adapter" class="viper_gripper" type="cylinder" pos="0 0 0.005" size="0.035 0.005"/>
                    <geom name="gripper_housing" class="viper_gripper" type="box" pos="0 0 0.04" size="0.03 0.055 0.03"/>

                    <!-- Fingers close along flange y; inner pad faces at y = +-0.040 (8 cm open) at
                         joint value 0, touching at 0.040 (fully closed). Each finger is a slide
                         joint driven by a force actuator, like a pneumatic cylinder; an equality
                         keeps the two symmetric (the gripper's rack). -->
                    <body name="finger_left" pos="0 0.04 0.07">
                      <joint name="finger_left" type="slide" axis="0 -1 0" range="0 0.04" damping="20" armature="0.05"/>
                      <inertial pos="0 0.009 0.05" mass="0.1" diaginertia="0.00007 0.00007 0.000007"/>
                      <geom name="finger_left_jaw" class="viper_finger" pos="0 0.01 0.045" size="0.012 0.006 0.045"/>
                      <geom name="finger_left_pad" class="viper_finger" pos="0 0.002 0.07" size="0.012 0.002 0.02" material="viper_pad"/>
                    </body>
                    <body name="finger_right" pos="0 -0.04 0.07">
                      <joint name="finger_right" type="slide" axis="0 1 0" range="0 0.04" damping="20" armature="0.05"/>
                      <inertial pos="0 -0.009 0.05" mass="0.1" diaginertia="0.00007 0.00007 0.000007"/>
                      <geom name="finger_right_jaw" class="viper_finger" pos="0 -0.01 0.045" size="0.012 0.006 0.045"/>
                      <geom name="finger_right_pad" class="viper_finger" pos="0 -0.002 0.07" size="0.012 0.002 0.02" material="viper_pad"/>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <equality>
    <joint name="fingers_symmetric" joint1="finger_left" joint2="finger_right" polycoef="0 1 0 0 0"/>
  </equality>

  <!-- Joint torque motors (N m, the controller adds gravity compensation) and finger forces (N,
       positive closes). Limits: about the Viper's peak torques; 40 N per finger. -->
  <actuator>
    <motor name="q1" joint="q1" ctrllimited="true" ctrlrange="-400 400"/>
    <motor name="q2" joint="q2" ctrllimited="true" ctrlrange="-400 400"/>
    <motor name="q3" joint="q3" ctrllimited="true" ctrlrange="-250 250"/>
    <motor name="q4" joint="q4" ctrllimited="true" ctrlrange="-60 60"/>
    <motor name="q5" joint="q5" ctrllimited="true" ctrlrange="-60 60"/>
    <motor name="q6" joint="q6" ctrllimited="true" ctrlrange="-40 40"/>
    <motor name="finger_left" joint="finger_left" ctrllimited="true" ctrlrange="-40 40"/>
    <motor name="finger_right" joint="finger_right" ctrllimited="true" ctrlrange="-40 40"/>
  </actuator>
</mujoco>
