<!--
  Planar 2-link arm of the paper's Figs. 2-3 (velocity manipulability ellipses). MuJoCo 2.2.2 MJCF.

  Link lengths l1 = l2 = 1.0 m; the arm moves in the world x-z plane. Both hinges turn about
  -y, so a positive q rotates x toward +z (counter-clockwise with x right, z up):
      tcp = (cos q1 + cos(q1 + q2), 0, sin q1 + sin(q1 + q2)).
  At q = 0 the arm is stretched along +x. Site `tcp` is the tip of link 2 (identity orientation).
  Units: metres, radians, kilograms, seconds. No actuators; the arm geoms never collide
  (contype = conaffinity = 0); the floor is far below the 2 m reach.
-->
<mujoco model="planar_2link">
  <compiler angle="radian"/>
  <option gravity="0 0 -9.81"/>

  <visual>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.6 0.6 0.6" specular="0.1 0.1 0.1"/>
  </visual>

  <asset>
    <texture name="planar_grid" type="2d" builtin="checker" rgb1="0.25 0.27 0.3" rgb2="0.3 0.32 0.35" width="256" height="256"/>
    <material name="planar_floor" texture="planar_grid" texrepeat="8 8"/>
    <material name="planar_link" rgba="0.75 0.76 0.78 1"/>
    <material name="planar_joint" rgba="0.2 0.3 0.6 1"/>
  </asset>

  <default>
    <default class="planar_link">
      <joint type="hinge" axis="0 -1 0" pos="0 0 0" limited="true" range="-3.141592653589793 3.141592653589793" damping="0.1"/>
      <geom contype="0" conaffinity="0" material="planar_link"/>
      <site size="0.02" rgba="1 0.2 0.2 1"/>
    </default>
  </default>

  <worldbody>
    <light name="planar_light" pos="0 -4 4" dir="0 1 -1" directional="true" diffuse="0.7 0.7 0.7"/>
    <geom name="floor" type="plane" pos="0 0 -3" size="5 5 0.1" material="planar_floor"/>

    <body name="base" pos="0 0 0" childclass="planar_link">
      <geom name="base_hub" type="cylinder" fromto="0 -0.08 0 0 0.08 0" size="0.08" material="planar_joint"/>

      <body name="link1" pos="0 0 0">
        <joint name="q1"/>
        <inertial pos="0.5 0 0" mass="1" diaginertia="0.0005 0.0836 0.0836"/>
        <geom name="link1_bar" type="capsule" fromto="0 0 0 1 0 0" size="0.04"/>

        <body name="link2" pos="1 0 0">
          <joint name="q2"/>
          <inertial pos="0.5 0 0" mass="1" diaginertia="0.0005 0.0836 0.0836"/>
          <geom name="link2_hub" type="cylinder" fromto="0 -0.06 0 0 0.06 0" size="0.06" material="planar_joint"/>
          <geom name="link2_bar" type="capsule" fromto="0 0 0 1 0 0" size="0.04"/>
          <site name="tcp" pos="1 0 0" quat="1 0 0 0"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
