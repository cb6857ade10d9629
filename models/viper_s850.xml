<!--
  Adept Viper s850 with its parallel-jaw gripper, alone (the robot of models/viper_s850_robot.xml
  plus keyframes). Loads in mujoco-simulate. qpos = q1..q6 (rad), finger_left, finger_right (m).
-->
<mujoco model="viper_s850">
  <include file="viper_s850_robot.xml"/>

  <keyframe>
    <key name="zero" qpos="0 0 0 0 0 0 0 0"/>
    <!-- Gripper pointing down (tcp z = world -z, tcp y = world +y), TCP at (0.60, -0.10, 0.275),
         0.25 m above the default object centre; elbow up, q5 = 53.2 deg; fingers open. -->
    <key name="home" qpos="-0.16514867741462685 -1.1321382163244147 3.344961752393714 0 0.9287691175204935 -0.16514867741462685 0 0"/>
  </keyframe>
</mujoco>
