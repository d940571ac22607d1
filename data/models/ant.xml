<!-- Ant for AntBulletEnv-v0: the morphology, sizes, joint ranges and friction of PyBullet's ant.
     The torso floats freely (PyBullet's file has no root joint: a body with mass at the root
     becomes a floating base; here the free joint says so) and starts 0.75 m up. Masses follow
     from the geoms at 1000 kg/m3 (PyBullet ignores the density 5 of the MuJoCo model): the torso
     sphere alone weighs 65 kg. The legs touch only the ground (conaffinity 0). Motor gears are
     PyBullet's power 2.5 x power_coef 100, in PyBullet's joint order (the order of the bodies).
     The ankle axes (+-1, 1, 0) are kept unnormalised, as PyBullet hands them to btMultiBody: each
     ankle has twice the generalised inertia of a unit axis (MuJoCo normalises them).
     limited and ctrllimited are explicit, so MuJoCo (with or without autolimits) and our loader
     (PyBullet's rules) read the same limits. -->
<mujoco model="ant">
  <compiler angle="degree" coordinate="local" inertiafromgeom="true"/>
  <default>
    <joint limited="true" armature="1" damping="1"/>
    <geom type="capsule" size="0.08" friction="1.5 0.1 0.1" contype="1" conaffinity="0" condim="3"/>
    <motor ctrllimited="true" ctrlrange="-1 1" gear="250"/>
  </default>
  <worldbody>
    <body name="torso" pos="0 0 0.75">
      <joint name="root" type="free"/>
      <geom name="torso_geom" type="sphere" size="0.25"/>
      <body name="front_left_leg">
        <geom name="aux_1_geom" fromto="0 0 0  0.2 0.2 0"/>
        <body name="aux_1" pos="0.2 0.2 0">
          <joint name="hip_1" axis="0 0 1" range="-40 40"/>
          <geom name="left_leg_geom" fromto="0 0 0  0.2 0.2 0"/>
          <body name="front_left_foot" pos="0.2 0.2 0">
            <joint name="ankle_1" axis="-1 1 0" range="30 100"/>
            <geom name="left_ankle_geom" fromto="0 0 0  0.4 0.4 0"/>
          </body>
        </body>
      </body>
      <body name="front_right_leg">
        <geom name="aux_2_geom" fromto="0 0 0  -0.2 0.2 0"/>
        <body name="aux_2" pos="-0.2 0.2 0">
          <joint name="hip_2" axis="0 0 1" range="-40 40"/>
          <geom name="right_leg_geom" fromto="0 0 0  -0.2 0.2 0"/>
          <body name="front_right_foot" pos="-0.2 0.2 0">
            <joint name="ankle_2" axis="1 1 0" range="-100 -30"/>
            <geom name="right_ankle_geom" fromto="0 0 0  -0.4 0.4 0"/>
          </body>
        </body>
      </body>
      <body name="left_back_leg">
        <geom name="aux_3_geom" fromto="0 0 0  -0.2 -0.2 0"/>
        <body name="aux_3" pos="-0.2 -0.2 0">
          <joint name="hip_3" axis="0 0 1" range="-40 40"/>
          <geom name="back_leg_geom" fromto="0 0 0  -0.2 -0.2 0"/>
          <body name="left_back_foot" pos="-0.2 -0.2 0">
            <joint name="ankle_3" axis="-1 1 0" range="-100 -30"/>
            <geom name="third_ankle_geom" fromto="0 0 0  -0.4 -0.4 0"/>
          </body>
        </body>
      </body>
      <body name="right_back_leg">
        <geom name="aux_4_geom" fromto="0 0 0  0.2 -0.2 0"/>
        <body name="aux_4" pos="0.2 -0.2 0">
          <joint name="hip_4" axis="0 0 1" range="-40 40"/>
          <geom name="rightback_leg_geom" fromto="0 0 0  0.2 -0.2 0"/>
          <body name="right_back_foot" pos="0.2 -0.2 0">
            <joint name="ankle_4" axis="1 1 0" range="30 100"/>
            <geom name="fourth_ankle_geom" fromto="0 0 0  0.4 -0.4 0"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor joint="hip_1"/>
    <motor joint="ankle_1"/>
    <motor joint="hip_2"/>
    <motor joint="ankle_2"/>
    <motor joint="hip_3"/>
    <motor joint="ankle_3"/>
    <motor joint="hip_4"/>
    <motor joint="ankle_4"/>
  </actuator>
</mujoco>
