<!-- Walker2D for Walker2DBulletEnv-v0: the morphology, sizes, joint ranges and friction of
     PyBullet's walker2d, in local coordinates, body frames at the world origin in the reference
     pose (the planar root joints pivot at ground level, as in PyBullet). The legs do not collide
     with each other (conaffinity 0), only with the ground. Masses follow from the capsules
     (1000 kg/m3). Motor gears are PyBullet's power 0.40 x power_coef (100; feet 30).
     limited and ctrllimited are explicit, so MuJoCo (with or without autolimits) and our loader
     (PyBullet's rules) read the same limits. -->
<mujoco model="walker2d">
  <compiler angle="degree" coordinate="local" inertiafromgeom="true"/>
  <default>
    <joint limited="true" damping="0.1" armature="0.01"/>
    <geom type="capsule" friction="0.8 0.1 0.1" contype="1" conaffinity="0" condim="3" density="1000"/>
    <motor ctrllimited="true" ctrlrange="-1 1"/>
  </default>
  <worldbody>
    <body name="torso">
      <joint name="rootx" type="slide" axis="1 0 0" limited="false"/>
      <joint name="rootz" type="slide" axis="0 0 1" limited="false"/>
      <joint name="rooty" type="hinge" axis="0 1 0" limited="false"/>
      <geom name="torso_geom" fromto="0 0 1.45  0 0 1.05" size="0.05"/>
      <body name="thigh">
        <joint name="thigh_joint" pos="0 0 1.05" axis="0 -1 0" range="-150 0"/>
        <geom name="thigh_geom" fromto="0 0 1.05  0 0 0.6" size="0.05"/>
        <body name="leg">
          <joint name="leg_joint" pos="0 0 0.6" axis="0 -1 0" range="-150 0"/>
          <geom name="leg_geom" fromto="0 0 0.6  0 0 0.1" size="0.04"/>
          <body name="foot">
            <joint name="foot_joint" pos="0 0 0.1" axis="0 -1 0" range="-45 45"/>
            <geom name="foot_geom" fromto="0 0 0.1  0.2 0 0.1" size="0.06"/>
          </body>
        </body>
      </body>
      <body name="thigh_left">
        <joint name="thigh_left_joint" pos="0 0 1.05" axis="0 -1 0" range="-150 0"/>
        <geom name="thigh_left_geom" fromto="0 0 1.05  0 0 0.6" size="0.05"/>
        <body name="leg_left">
          <joint name="leg_left_joint" pos="0 0 0.6" axis="0 -1 0" range="-150 0"/>
          <geom name="leg_left_geom" fromto="0 0 0.6  0 0 0.1" size="0.04"/>
          <body name="foot_left">
            <joint name="foot_left_joint" pos="0 0 0.1" axis="0 -1 0" range="-45 45"/>
            <geom name="foot_left_geom" fromto="0 0 0.1  0.2 0 0.1" size="0.06"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor joint="thigh_joint" gear="40"/>
    <motor joint="leg_joint" gear="40"/>
    <motor joint="foot_joint" gear="12"/>
    <motor joint="thigh_left_joint" gear="40"/>
    <motor joint="leg_left_joint" gear="40"/>
    <motor joint="foot_left_joint" gear="12"/>
  </actuator>
</mujoco>
